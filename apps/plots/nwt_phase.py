#!/usr/bin/env python3
"""Roll of the two hulls of a catamaran run: first-harmonic amplitude and phase.

The seed's check (its Figs. 7-10): phi1 and phi7, the rolls of hull 1 (weather side)
and hull 2, are nearly in phase at 0.6 Hz, mostly in counter-phase at 0.8 and 1.0 Hz
and nearly in phase again at 1.2 Hz. This script fits a + b cos(w t) + c sin(w t) to
each hull's roll (bodies.csv, column <hull>.roll [rad]) by least squares over a window
before reflections reach the hulls, and prints the amplitudes [deg] and the phase of
hull 2 relative to hull 1 [deg] (0 = in phase, +-180 = counter-phase).

Default window (linear theory, depth h, flap at x = 0, far wall at x = L): from the
arrival of the steady train at hull 1 plus two periods, t0 = ramp + x1/cg + 2 T, to the
earlier of the return of hull 1's radiated waves from the flap, t0 - 2 T + 2 x1/cg, and
the return of the train from the far wall to hull 2, ramp + (2 L - x2)/cg.

--trend N adds a polynomial of degree N in t to the fit (0, the default, is the constant a).
A catamaran whose beam does not balance the hulls at rest starts with a slow symmetric
roll (the hulls heel apart and back over about 8 s, docs/validation.md); over a window of
a few periods that drift leaks into the first harmonic, and --trend 3 removes it.

usage: nwt_phase.py RUN_DIR [RUN_DIR...] --frequency F [F...] [--ramp 2] [--depth 1]
                    [--length 9] [--t0 S --t1 S] [--hulls hull1 hull2] [--trend N]
"""
import argparse
import csv
import math
import sys

import numpy as np


def wave_number(omega, h, g=9.81):
    k = omega * omega / g
    for _ in range(100):  # Newton on omega^2 = g k tanh(k h)
        f = g * k * math.tanh(k * h) - omega * omega
        df = g * math.tanh(k * h) + g * k * h / math.cosh(k * h) ** 2
        k -= f / df
    return k


def group_speed(omega, h, g=9.81):
    k = wave_number(omega, h, g)
    c = omega / k
    return 0.5 * c * (1.0 + 2.0 * k * h / math.sinh(2.0 * k * h))


def default_window(f, x1, x2, ramp, depth, length):
    """The clean window [t0, t1] [s] of the module docstring for flap frequency f [Hz] and
    hulls at x1, x2 [m]: steady train at hull 1 plus two periods, to the first reflection."""
    omega, T = 2.0 * math.pi * f, 1.0 / f
    cg = group_speed(omega, depth)
    t0 = ramp + x1 / cg + 2.0 * T
    return t0, min(t0 - 2.0 * T + 2.0 * x1 / cg, ramp + (2.0 * length - x2) / cg)


def fit(t, y, omega, trend=0):
    """Least squares y ~ amp cos(w t + phase) + sum_j a_j s^j, j = 0..trend, with s the
    time scaled to [-1/2, 1/2] over the window (well conditioned). Returns (amp, phase)."""
    s = (t - t.mean()) / max(t.max() - t.min(), 1e-300)
    A = np.column_stack([np.cos(omega * t), np.sin(omega * t)] + [s ** j for j in range(trend + 1)])
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    amp = math.hypot(coef[0], coef[1])
    phase = math.atan2(-coef[1], coef[0])
    return amp, phase


def read_csv(path):
    """(header, rows as a float array) of an nwt CSV file (bodies.csv, joints.csv)."""
    with open(path) as fh:
        rows = list(csv.reader(fh))
    return rows[0], np.array([[float(v) for v in r] for r in rows[1:]])


def calc_phase(run, f, hulls=("hull1", "hull2"), t0=None, t1=None, ramp=2.0, depth=1.0, length=9.0, trend=0):
    """Roll of two hulls of RUN/bodies.csv at flap frequency f [Hz] over [t0, t1] [s]
    (default_window where None; t1 cut at the run's end). Returns (t0, t1, A1, A2, dphi):
    the amplitudes [deg] and phi2 - phi1 [deg] in (-180, 180], or A1 = A2 = dphi = None
    where the window is shorter than two periods."""
    omega, T = 2.0 * math.pi * f, 1.0 / f
    head, data = read_csv(f"{run}/bodies.csv")
    t = data[:, 0]
    w0, w1 = default_window(f, data[0, head.index(hulls[0] + ".x")], data[0, head.index(hulls[1] + ".x")],
                            ramp, depth, length)
    t0 = w0 if t0 is None else t0
    t1 = min(w1 if t1 is None else t1, t[-1])
    sel = (t >= t0) & (t <= t1)
    if t1 - t0 < 2.0 * T or sel.sum() < 10:
        return t0, t1, None, None, None
    A1, p1 = fit(t[sel], data[sel, head.index(hulls[0] + ".roll")], omega, trend)
    A2, p2 = fit(t[sel], data[sel, head.index(hulls[1] + ".roll")], omega, trend)
    return t0, t1, math.degrees(A1), math.degrees(A2), math.degrees(math.remainder(p2 - p1, 2.0 * math.pi))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--frequency", type=float, nargs="+", required=True, help="flap frequency of each run [Hz]")
    ap.add_argument("--ramp", type=float, default=2.0, help="wavemaker ramp [s]")
    ap.add_argument("--depth", type=float, default=1.0, help="water depth [m]")
    ap.add_argument("--length", type=float, default=9.0, help="tank length [m]")
    ap.add_argument("--t0", type=float)
    ap.add_argument("--t1", type=float)
    ap.add_argument("--hulls", nargs=2, default=["hull1", "hull2"])
    ap.add_argument("--trend", type=int, default=0, help="degree of the polynomial trend fitted with the harmonic")
    a = ap.parse_args()
    if a.trend < 0:
        ap.error(f"--trend {a.trend}: give a degree >= 0")
    if len(a.frequency) not in (1, len(a.runs)):
        sys.exit("nwt_phase: give one --frequency, or one per run")
    print("| run | f [Hz] | window [s] | phi1 amplitude [deg] | phi7 amplitude [deg] | phase phi7 - phi1 [deg] |")
    print("|---|---|---|---|---|---|")
    for i, run in enumerate(a.runs):
        f = a.frequency[i if len(a.frequency) > 1 else 0]
        t0, t1, A1, A2, dphi = calc_phase(run, f, a.hulls, a.t0, a.t1, a.ramp, a.depth, a.length, a.trend)
        if dphi is None:
            print(f"| {run} | {f:g} | [{t0:.2f}, {t1:.2f}] | window shorter than 2 periods | | |")
            continue
        print(f"| {run} | {f:g} | [{t0:.2f}, {t1:.2f}] | {A1:.3f} | {A2:.3f} | {dphi:+.1f} |")

if __name__ == "__main__":
    main()
