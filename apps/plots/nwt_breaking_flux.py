#!/usr/bin/env python3
"""The energy flux a wave group loses between two gauges, as Rapp & Melville (1990) measured it.

For each run folder (nwt run's output), the time-integrated energy flux past a gauge by
linear theory over the record's window [a, b]:

    int F dt = rho g int c_g(f) E(f) df,  E(f) = 2 |X(f)|^2,  X(f) = sum eta e^{-2 pi i f t} dt

(numpy.fft.rfft of the window, the one-sided energy density, c_g the linear group speed at
the depth --depth, summed over the band --band), the loss 1 - F(down) / F(up), and what the
breaking model booked (summary.json events: count, energy removed). With --plot, the loss
and the booked fraction against each run's steepness (RUN=S on the command line), with
Rapp & Melville's measured range (10% for a spilling breaker to 25% for plunging ones).
tests/apps/test_breaking_validation.cpp computes the same flux in C++.

    nwt_breaking_flux.py runs/rm020=0.20 runs/rm030=0.30 --depth 0.6 \
        --up-window 2 17 --down-window 10 26 --plot docs/figures/breaking_rapp_melville.png
"""
import argparse
import csv
import json
import os
import sys

import numpy as np

RHO, G = 1000.0, 9.81


def group_speed(f, h):
    """Linear group speed [m/s] at frequencies f [Hz] (array) in depth h [m] (Newton on the dispersion)."""
    w = 2 * np.pi * np.asarray(f, dtype=float)
    k = w * w / G
    for _ in range(100):
        k = k - (G * k * np.tanh(k * h) - w * w) / (G * np.tanh(k * h) + G * k * h / np.cosh(k * h) ** 2)
    return 0.5 * w / k * (1 + 2 * k * h / np.sinh(2 * k * h))


def flux(t, eta, a, b, h, band):
    """int F dt [J/m] of the record eta(t) over [a, b] [s], linear theory over `band` [Hz]."""
    m = (t >= a) & (t <= b)
    tt, e = t[m], eta[m]
    dt = tt[1] - tt[0]
    X = np.fft.rfft(e) * dt
    f = np.fft.rfftfreq(len(e), dt)
    sel = (f >= band[0]) & (f <= band[1])
    return RHO * G * np.sum(group_speed(f[sel], h) * 2 * np.abs(X[sel]) ** 2) * (f[1] - f[0])


def read_gauges(path):
    with open(path) as fh:
        rows = list(csv.reader(ln for ln in fh if ln.strip() and not ln.startswith("#")))
    data = np.array(rows[1:], dtype=float)
    return {name: data[:, i] for i, name in enumerate(rows[0])}


def analyse(run, args):
    g = read_gauges(os.path.join(run, "gauges.csv"))
    for name in (args.up, args.down):
        if name not in g:
            sys.exit(f"nwt_breaking_flux.py: {run}/gauges.csv has no gauge `{name}`")
    up = flux(g["t"], g[args.up], *args.up_window, args.depth, args.band)
    down = flux(g["t"], g[args.down], *args.down_window, args.depth, args.band)
    with open(os.path.join(run, "summary.json")) as fh:
        ev = json.load(fh)["events"]
    return up, down, ev["total"], ev["energy_removed_J_per_m"]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="+", help="run folders, each RUN or RUN=S (its steepness, for --plot)")
    p.add_argument("--up", default="up", help="the gauge before the break (a gauges.csv column; default up)")
    p.add_argument("--down", default="down", help="the gauge after it (default down)")
    p.add_argument("--up-window", nargs=2, type=float, required=True, metavar=("A", "B"), help="its window [s]")
    p.add_argument("--down-window", nargs=2, type=float, required=True, metavar=("A", "B"), help="its window [s]")
    p.add_argument("--depth", type=float, required=True, help="water depth at the gauges [m]")
    p.add_argument("--band", nargs=2, type=float, default=[0.3, 3.0], metavar=("F1", "F2"),
                   help="frequencies summed [Hz] (default 0.3 3)")
    p.add_argument("--plot", help="PNG of the loss against S (needs RUN=S)")
    args = p.parse_args(argv)
    print("run, S, flux up [J/m], flux down [J/m], loss, events, energy removed [J/m], removed / flux up")
    rows = []
    for spec in args.runs:
        run, _, s = spec.partition("=")
        up, down, n, removed = analyse(run, args)
        S = float(s) if s else float("nan")
        rows.append((S, 1 - down / up, removed / up))
        print(f"{run}, {S:g}, {up:.3f}, {down:.3f}, {1 - down / up:.4f}, {n}, {removed:.3f}, {removed / up:.4f}")
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        rows.sort()
        S, loss, booked = (np.array(c) for c in zip(*rows))
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.axhspan(0.10, 0.25, color="0.85", label="Rapp & Melville (1990): 10% spilling to 25% plunging")
        ax.plot(S, loss, "o-", label=f"flux lost, gauge {args.up} to {args.down}")
        ax.plot(S, booked, "s--", label="energy the breaking model removed / flux at " + args.up)
        ax.set_xlabel("linear steepness S = sum a_n k_n")
        ax.set_ylabel("fraction of the group's energy flux")
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
