#!/usr/bin/env python3
"""First-harmonic wave height at the 3 m gauge of the peer case (shared/notes/peers.md):
the least-squares fit of nwt_harmonics.py (a mean and the first harmonic of 0.9 Hz) over
10-18.9 s; H = 2 A_1.

Usage: peer_height.py hos RESULTS/probes.dat     (HOS-NWT: t [s], eta at the first probe [m])
       peer_height.py nwt RUN_DIR/gauges.csv      (nwt: the column g3 [m])
Prints H [m] and its error against the linear 10 mm.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "plots"))
from nwt_harmonics import harmonics, read  # noqa: E402

F_HZ, T0, T1, H_LINEAR = 0.9, 10.0, 18.9, 0.010


def read_hos(path):
    """(t [s], eta [m] at the first probe) of HOS-NWT's Results/probes.dat (Fortran D exponents)."""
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
    t, columns, names = read(path)
    return t, columns[names.index("g3")]


def main(argv):
    if len(argv) != 3 or argv[1] not in ("hos", "nwt"):
        print(__doc__, file=sys.stderr)
        return 2
    t, eta = (read_hos if argv[1] == "hos" else read_nwt)(argv[2])
    m = (t >= T0) & (t <= T1)
    h = 2.0 * harmonics(t[m], eta[m], F_HZ, 1)[0]
    print(f"H(3 m) = {h:.6f} m ({100.0 * (h / H_LINEAR - 1.0):+.2f} % of 10 mm; {m.sum()} samples in {T0:g}-{T1:g} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
