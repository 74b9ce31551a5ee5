#!/usr/bin/env python3
"""Issue 15, check 3: a body's RAO from one irregular run against regular runs.

The irregular run's transfer.csv (`nwt analyze RUN`: H = S_xy / S_xx from the reference
gauge to the response, Welch, scipy.signal) is interpolated linearly at each regular run's
frequency f. The regular run's RAO is the ratio of first-harmonic amplitudes, response over
gauge, fitted by least squares (numpy.linalg.lstsq: mean + cos + sin at f) over the window
[--from, end of the run] of whole periods. Prints f, both |RAO|, their relative difference
and the coherence, and exits 1 when a frequency with coherence > --coherence differs by
more than --tolerance.

    nwt_rao_check.py runs/circle_irregular runs/circle_1.1 runs/circle_1.3 runs/circle_1.5 \
        --response cylinder.y --gauge g3 --from 15 --tolerance 0.05
"""
import argparse
import csv
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import nwt_analyze  # noqa: E402  (the run folder's scenario, as nwt analyze reads it)


def read_csv(path):
    """{column: numpy array} of a CSV with '#' comment lines."""
    with open(path) as f:
        rows = [r for r in csv.reader(ln for ln in f if ln.strip() and not ln.startswith("#"))]
    head, data = rows[0], np.array(rows[1:], dtype=float)
    return {h: data[:, j] for j, h in enumerate(head)}


def first_harmonic(t, y, f):
    """Amplitude of the cos/sin pair at f [Hz] fitted with a mean: hypot(a, b)."""
    w = 2 * np.pi * f
    a = np.column_stack([np.ones_like(t), np.cos(w * t), np.sin(w * t)])
    c, *_ = np.linalg.lstsq(a, y, rcond=None)
    return float(np.hypot(c[1], c[2]))


def regular_rao(run, response, gauge, t_from):
    """(f, |response_1| / |gauge_1|) of a regular run folder."""
    sc, _ = nwt_analyze.load_scenario(run)  # the run's own scenario (its checkpoint), --set included
    f = float(sc.get("wavemaker", {}).get("frequency", "nan"))
    if not f > 0 or sc.get("wavemaker", {}).get("signal", "regular") != "regular":
        raise SystemExit(f"{run}: not a regular run (wavemaker.frequency = {f} Hz)")
    g, b = read_csv(os.path.join(run, "gauges.csv")), read_csv(os.path.join(run, "bodies.csv"))
    t_end = min(g["t"][-1], b["t"][-1])
    t0 = t_end - np.floor((t_end - t_from) * f) / f  # whole periods ending at the end
    sg, sb = (g["t"] >= t0 - 1e-9), (b["t"] >= t0 - 1e-9)
    return f, first_harmonic(b["t"][sb], b[response][sb], f) / first_harmonic(g["t"][sg], g[gauge][sg], f)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("irregular", help="run folder of the irregular run, analysed (transfer.csv)")
    ap.add_argument("regular", nargs="+", help="run folders of regular runs")
    ap.add_argument("--response", default="cylinder.y", help="bodies.csv column (default cylinder.y)")
    ap.add_argument("--gauge", default="g3", help="the reference gauge of both (default g3)")
    ap.add_argument("--from", dest="t_from", type=float, default=15.0, help="start of the regular fit [s]")
    ap.add_argument("--tolerance", type=float, default=0.05, help="relative |RAO| difference allowed")
    ap.add_argument("--coherence", type=float, default=0.9, help="checked where the coherence exceeds this")
    a = ap.parse_args()
    tr = read_csv(os.path.join(a.irregular, "transfer.csv"))
    mag, coh = tr[f"{a.response}.mag"], tr[f"{a.response}.coherence"]
    print(f"{'f [Hz]':>7} {'regular':>10} {'irregular':>10} {'rel diff':>9} {'coherence':>9}")
    bad = 0
    for run in a.regular:
        f, r = regular_rao(run, a.response, a.gauge, a.t_from)
        hi, ci = float(np.interp(f, tr["f"], mag)), float(np.interp(f, tr["f"], coh))
        d = hi / r - 1
        checked = ci > a.coherence
        bad += checked and abs(d) > a.tolerance
        print(f"{f:7.3f} {r:10.4f} {hi:10.4f} {d:+9.2%} {ci:9.3f}{'' if checked else '  (coherence too low: not checked)'}")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
