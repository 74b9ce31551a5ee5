#!/usr/bin/env python3
"""Map the seed's check 1 (phase of phi7 against phi1) over the two catamaran values the
seed does not give and its three stated frequencies do not fix: the hull spacing d and the
height of the beam above the still waterline.

For every (d, height) it runs SCENARIO (default data/catamaran.yaml) at the flap
frequencies 0.6, 0.8, 1.0 and 1.2 Hz, with hull 2 moved to x1 + d and the beam's end
points at (+-(d - 1.4) / 2, height) in the hull frames (the beam stays 7 x 0.2 m), and
fits the first harmonic of each hull's roll with a cubic trend (nwt_phase.py --trend 3)
over nwt_phase.py's default window; 0.6 Hz over 6-10 s, since its default window is under
two periods. The hull section, and so the single hull's roll and the rigid catamaran's
heave frequencies, are unchanged by d and the height.

Prints a Markdown table: the phase phi7 - phi1 [deg] at each frequency, the amplitudes
[deg], and the distance from the seed's pattern (0, 180, 180, 0 deg), the sum of the four
absolute phase errors [deg].

usage: nwt_phase_map.py --spacing D [D...] --height H [H...] [--nwt build/apps/nwt]
                        [--scenario data/catamaran.yaml] [--out runs/phase_map] [--jobs 2]
                        [--set KEY=VALUE ...]
Cost: 54 s of simulated time per (d, height): 44 s of CPU, 27 s of wall time with --jobs 2
on the README's 2-core machine.
"""
import argparse
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import nwt_phase  # noqa: E402

# flap frequency [Hz] -> (run end [s], fit window or None for nwt_phase's default, seed's phase [deg])
CASES = {0.6: (10.0, (6.0, 10.0), 0.0), 0.8: (12.6, None, 180.0), 1.0: (15.8, None, 180.0), 1.2: (16.0, None, 0.0)}


def case_dir(out, d, height, f):
    """The output folder of one run of the map."""
    return os.path.join(out, f"d{d:g}_h{height:g}", f"f{f:g}")


def run_case(nwt, scenario, out, x1, d, height, f, extra=()):
    a = (d - 1.4) / 2.0
    cmd = [nwt, "run", scenario, "--out", out, "-f", "-q",
           "--set", f"wavemaker.frequency={f}", "--set", f"time.end={CASES[f][0]}",
           "--set", "output.snapshot_every=0",
           "--set", f"bodies.1.position=[{x1 + d:.6f},0]",
           "--set", f"beams.0.from_point=[{a:.6f},{height:.6f}]",
           "--set", f"beams.0.to_point=[{-a:.6f},{height:.6f}]"]
    for kv in extra:
        cmd += ["--set", kv]
    # A run that goes bad (e.g. crossing free-surface nodes) still leaves its bodies.csv up to the stop.
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, check=False)


def phase(run, f, depth, length, ramp):
    """(phi1 amplitude [deg], phi7 amplitude [deg], phi7 - phi1 [deg]) of one run with the
    cubic trend, or None if its window is under two periods."""
    t0, t1 = CASES[f][1] if CASES[f][1] is not None else (None, None)
    _, _, A1, A2, dphi = nwt_phase.calc_phase(run, f, t0=t0, t1=t1, ramp=ramp, depth=depth, length=length, trend=3)
    return None if dphi is None else (A1, A2, dphi)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--spacing", type=float, nargs="+", required=True, help="hull centre-line spacing d [m]")
    ap.add_argument("--height", type=float, nargs="+", required=True, help="beam height above the waterline [m]")
    ap.add_argument("--nwt", default="build/apps/nwt")
    ap.add_argument("--scenario", default="data/catamaran.yaml")
    ap.add_argument("--out", default="runs/phase_map")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--x1", type=float, default=3.575, help="hull 1's position [m] (the scenario's)")
    ap.add_argument("--depth", type=float, default=1.0, help="water depth [m]")
    ap.add_argument("--length", type=float, default=9.0, help="tank length [m]")
    ap.add_argument("--ramp", type=float, default=2.0, help="wavemaker ramp [s]")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="passed on to every nwt run (e.g. another hull section)")
    a = ap.parse_args()
    for d in a.spacing:
        if not 0.6 < d < 3.0:
            ap.error(f"--spacing {d} m: give 0.6 m < d < 3 m (hulls 0.6 m wide, beam 1.4 m)")
    jobs = []
    for d in a.spacing:
        for h in a.height:
            for f in CASES:
                jobs.append((d, h, f, case_dir(a.out, d, h, f)))
    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        list(pool.map(lambda j: run_case(a.nwt, a.scenario, j[3], a.x1, j[0], j[1], j[2], a.set), jobs))
    print("| d [m] | beam height [m] | 0.6 Hz | 0.8 Hz | 1.0 Hz | 1.2 Hz | distance from the seed [deg] |")
    print("|---|---|---|---|---|---|---|")
    for d in a.spacing:
        for h in a.height:
            cells, dist = [], 0.0
            for f in CASES:
                try:
                    r = phase(case_dir(a.out, d, h, f), f, a.depth, a.length, a.ramp)
                except (OSError, ValueError, IndexError):
                    r = None
                if r is None:
                    cells.append("no result")
                    dist = float("nan")
                    continue
                A1, A2, dphi = r
                cells.append(f"{dphi:+.0f}° ({A1:.2f}° / {A2:.2f}°)")
                dist += abs(((dphi - CASES[f][2]) + 180.0) % 360.0 - 180.0)
            print(f"| {d:g} | {h:g} | " + " | ".join(cells) + f" | {dist:.0f} |")


if __name__ == "__main__":
    main()
