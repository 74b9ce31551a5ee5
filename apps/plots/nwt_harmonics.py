#!/usr/bin/env python3
"""First harmonics of gauge records: computed (a run's gauges.csv) against measured.

Fits eta(t) ~ m + sum_{n=1..N} [a_n cos(n w t) + b_n sin(n w t)] by least squares
(numpy.linalg.lstsq) over a window of whole periods and prints the amplitudes
A_n = hypot(a_n, b_n) [mm] of every gauge, and their ratio computed / measured.

    nwt_harmonics.py RUN/gauges.csv --measured data/bar_tank_measured.csv \
        --frequency 0.35 --window 40 --periods 4

The measured file: '#' comment lines, then a header `time,<gauge>...` whose gauge
columns pair with the run's gauge columns in order. Its window is its last
`--periods` periods; the run's ends at `--window` [s] (default: its end). The
frequency of the measured record is fitted (the one of most fitted variance at its
first gauge, within 2% of --frequency); the run's is --frequency.
"""
import argparse
import sys

import numpy as np


def harmonics(t, eta, f, n):
    """Amplitudes [same unit as eta] of harmonics 1..n of frequency f [Hz]."""
    w = 2 * np.pi * f
    cols = [np.ones_like(t)]
    for k in range(1, n + 1):
        cols += [np.cos(k * w * t), np.sin(k * w * t)]
    c, *_ = np.linalg.lstsq(np.column_stack(cols), eta, rcond=None)
    return np.hypot(c[1::2], c[2::2])


def read(path):
    """(time, [column per gauge], gauge names) of a CSV with '#' comment lines."""
    with open(path) as f:
        lines = [ln for ln in f if ln.strip() and not ln.startswith("#")]
    names = lines[0].strip().split(",")
    data = np.loadtxt(lines[1:], delimiter=",", ndmin=2)
    return data[:, 0], [data[:, j] for j in range(1, len(names))], names[1:]


def window(t, periods, f, end=None):
    end = t[-1] if end is None else end
    return (t > end - periods / f - 1e-9) & (t <= end + 1e-9)


def fit_frequency(t, eta, f):
    """The frequency within 2% of f whose harmonics explain the most variance."""
    best, pick = -1.0, f
    for g in np.linspace(0.98 * f, 1.02 * f, 401):
        e = np.sum(harmonics(t, eta, g, 3) ** 2)
        if e > best:
            best, pick = e, g
    return pick


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("gauges", help="a run's gauges.csv")
    p.add_argument("--measured", required=True, help="measured series (see above)")
    p.add_argument("--frequency", type=float, required=True, help="wave frequency [Hz]")
    p.add_argument("--periods", type=int, default=4, help="whole periods in each window")
    p.add_argument("--window", type=float, default=None, help="end of the run's window [s]")
    p.add_argument("--harmonics", type=int, default=3)
    a = p.parse_args()
    if a.periods < 1 or a.harmonics < 1 or a.frequency <= 0:
        p.error("--periods, --harmonics and --frequency must be positive")
    tr, er, names = read(a.gauges)
    tm, em, mnames = read(a.measured)
    if len(mnames) != len(names):
        sys.exit(f"nwt_harmonics: {len(names)} run gauges, {len(mnames)} measured")
    mw = window(tm, a.periods, a.frequency)
    fm = fit_frequency(tm[mw], em[0][mw], a.frequency)
    mw = window(tm, a.periods, fm)
    rw = window(tr, a.periods, a.frequency, a.window)
    print(f"measured: f = {fm:.4f} Hz fitted, t = {tm[mw][0]:.2f}-{tm[mw][-1]:.2f} s; "
          f"run: f = {a.frequency} Hz, t = {tr[rw][0]:.2f}-{tr[rw][-1]:.2f} s; amplitudes in mm")
    head = " ".join(f"{'A' + str(k) + ' meas':>8} {'A' + str(k) + ' BEM':>8} {'ratio':>6}"
                    for k in range(1, a.harmonics + 1))
    print(f"{'gauge':>6} {head}")
    for g in range(len(names)):
        am = 1e3 * harmonics(tm[mw], em[g][mw], fm, a.harmonics)
        ar = 1e3 * harmonics(tr[rw], er[g][rw], a.frequency, a.harmonics)
        row = " ".join(f"{m:8.2f} {r:8.2f} {r / m:6.3f}" for m, r in zip(am, ar))
        print(f"{names[g]:>6} {row}")


if __name__ == "__main__":
    main()
