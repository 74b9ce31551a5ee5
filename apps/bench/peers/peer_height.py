#!/usr/bin/env python3
"""First-harmonic wave height at the 3 m gauge of the peer case (shared/notes/peers.md):
least squares of a0 + a cos(w t) + b sin(w t), w = 2 pi 0.9 Hz, over 10-18.9 s; H = 2 |(a, b)|.

Usage: peer_height.py hos RESULTS/probes.dat     (HOS-NWT: t [s], eta at the first probe [m])
       peer_height.py nwt RUN_DIR/gauges.csv      (nwt: the column g3 [m])
Prints H [m] and its error against the linear 10 mm.
"""
import csv
import sys

import numpy as np

F_HZ, T0, T1, H_LINEAR = 0.9, 10.0, 18.9, 0.010


def first_harmonic_height(t, eta):
    m = (t >= T0) & (t <= T1)
    w = 2.0 * np.pi * F_HZ
    a = np.column_stack([np.ones(m.sum()), np.cos(w * t[m]), np.sin(w * t[m])])
    c, *_ = np.linalg.lstsq(a, eta[m], rcond=None)
    return 2.0 * np.hypot(c[1], c[2]), int(m.sum())


def read_hos(path):
    rows = []
    for line in open(path):
        v = line.replace("D", "E").split()
        if len(v) >= 2 and not line.lstrip().startswith("#"):
            try:
                rows.append((float(v[0]), float(v[1])))
            except ValueError:
                continue
    a = np.array(rows)
    return a[:, 0], a[:, 1]


def read_nwt(path):
    with open(path, newline="") as f:
        r = list(csv.reader(f))
    head = [h.strip() for h in r[0]]
    a = np.array([[float(x) for x in row] for row in r[1:] if len(row) == len(head)])
    return a[:, 0], a[:, head.index("g3")]


def main(argv):
    if len(argv) != 3 or argv[1] not in ("hos", "nwt"):
        print(__doc__, file=sys.stderr)
        return 2
    t, eta = (read_hos if argv[1] == "hos" else read_nwt)(argv[2])
    h, n = first_harmonic_height(t, eta)
    print(f"H(3 m) = {h:.6f} m ({100.0 * (h / H_LINEAR - 1.0):+.2f} % of 10 mm; {n} samples in {T0:g}-{T1:g} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
