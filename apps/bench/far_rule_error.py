#!/usr/bin/env python3
"""Error of a lower-order far-field Gauss rule in the BEM assembly (issue 17, candidate 5).

usage: /usr/bin/python3 apps/bench/far_rule_error.py [SNAPSHOT.vtp]

bem/src/solver/bem_assembly.cpp integrates an element with kFarOrder = 4 Gauss-Legendre points
when the collocation point is farther than kFarRatio = 4 chords from it. This prints, for
a straight element of unit chord on [0, 1] with the cubic Lagrange basis of an interior
element (interpolation nodes at s = -1, 0, 1, 2 chords: the element's ends and their
neighbours, BoundaryMesh::Element), the largest error of the n-point rule (n = 2, 3, 4)
against a 64-point reference, over collocation points at R chords from the element's
midpoint in 73 directions:
  G: |G_a(n) - G_a(64)| / max_a |G_a(64)|, G_a = int N_a(s) (-1 / (2 pi)) ln r ds
  H: |H_a(n) - H_a(64)| / 0.5,             H_a = int N_a(s) dG/dn ds (0.5 = c, H's diagonal
     on a smooth boundary and the row's largest entry)
The n-point rule integrates N_a (cubic) times an analytic kernel: its error falls like
(4 R)^-(2 n - 3), i.e. R^-3 for 3 points and R^-5 for 4 points.

With a snapshot of a run (OUT/snapshots/tank_*.vtp) it also prints which share of the
far pairs (boundary node, element) lie beyond R chords: the work a lower-order rule
beyond R could save. The boundary is the snapshot's lines less the structure's (the
hull outlines and beam links: lines of 2 and of 8 points, as for data/catamaran.yaml).
"""
import re
import sys

import numpy as np

NODES = np.array([-1.0, 0.0, 1.0, 2.0])


def basis(s):
    out = []
    for a in range(4):
        v = np.ones_like(s)
        for b in range(4):
            if b != a:
                v *= (s - NODES[b]) / (NODES[a] - NODES[b])
        out.append(v)
    return np.array(out)


def entries(n, x):
    g, w = np.polynomial.legendre.leggauss(n)
    s, w = 0.5 * (g + 1.0), 0.5 * w
    rx, ry = s - x[0], -x[1]  # the element lies on y = 0, normal (0, -1)
    r2 = rx * rx + ry * ry
    G = basis(s) @ (w * (-0.5 / (2.0 * np.pi)) * np.log(r2))
    H = basis(s) @ (w * (-1.0 / (2.0 * np.pi)) * (-ry) / r2)
    return G, H


def main():
    print("| R [chords] | G 2 pt | G 3 pt | G 4 pt | H 2 pt | H 3 pt | H 4 pt |")
    print("|---|---|---|---|---|---|---|")
    for R in [4, 6, 8, 12, 16, 24, 32, 48, 64, 100, 150]:
        eg = {2: 0.0, 3: 0.0, 4: 0.0}
        eh = dict(eg)
        for ang in np.linspace(0.0, 2.0 * np.pi, 73):
            x = np.array([0.5 + R * np.cos(ang), R * np.sin(ang)])
            G64, H64 = entries(64, x)
            for n in (2, 3, 4):
                G, H = entries(n, x)
                eg[n] = max(eg[n], np.max(np.abs(G - G64)) / np.max(np.abs(G64)))
                eh[n] = max(eh[n], np.max(np.abs(H - H64)) / 0.5)
        print(f"| {R} | " + " | ".join(f"{e[n]:.1e}" for e in (eg, eh) for n in (2, 3, 4)) + " |")


def far_pairs(vtp):
    text = open(vtp).read()

    def array(name, where=text):
        m = re.search(r'<DataArray[^>]*Name="%s"[^>]*>(.*?)</DataArray>' % name, where, re.S)
        return np.array(m.group(1).split(), float)

    pts = array("Points").reshape(-1, 3)[:, :2]
    lines_xml = re.search(r"<Lines>(.*?)</Lines>", text, re.S).group(1)
    conn = array("connectivity", lines_xml).astype(int)
    ends = array("offsets", lines_xml).astype(int)
    elems, begin = [], 0
    for end in ends:
        line = conn[begin:end]
        begin = end
        if len(line) in (2, 8):
            continue
        elems += list(zip(line[:-1], line[1:]))
    nodes = sorted({i for e in elems for i in e})
    a = pts[[e[0] for e in elems]]
    b = pts[[e[1] for e in elems]]
    chord = np.linalg.norm(b - a, axis=1)
    ratio = np.linalg.norm(pts[nodes][:, None, :] - 0.5 * (a + b)[None, :, :], axis=2) / chord[None, :]
    far = np.sum(ratio > 4)
    print(f"\n{len(nodes)} boundary nodes, {len(elems)} elements, {far} far pairs (distance > 4 chords)")
    print("| R [chords] | share of far pairs beyond R |\n|---|---|")
    for R in (12, 24, 32, 64, 100):
        print(f"| {R} | {np.sum(ratio > R) / far:.3f} |")


if __name__ == "__main__":
    main()
    if len(sys.argv) > 1:
        far_pairs(sys.argv[1])
