#!/usr/bin/env python3
"""Fit a six-segment catamaran hull section to the seed's three numbers, by free decay.

The seed (section 3) states, for its twin hull of 237.3 kg and 20 kg m^2 (per unit width):
the submerged area is m / rho, a single hull's roll frequency is about 0.47 Hz and the
rigid catamaran's heave frequency is 0.56 Hz. Its section (Fig. 6) is not in the text.
This script builds the family of data/catamaran.yaml's section (docs/catamaran.md), left
hull, counter-clockwise, symmetric about x = 0:

    keel (0, -(Tc + deadrise)), chine (B/2, -Tc), knuckle (w, yk), deck (w, deck), mirror

with the maximum beam B [m], the knuckle depth yk < 0 [m], the waterline half-beam w [m]
and the chine depth Tc [m] solved from the area. It then

1. finds w by a secant iteration on the rigid catamaran's heave frequency: nwt runs
   data/catamaran_rigid.yaml in still water (16 m tank, beaches at both ends, the hulls
   `--spacing` apart, released 10 mm above their equilibrium, 7 s, dt = 0.02 s), and the
   frequency comes from the zero crossings of hull 1's heave;
2. finds the height of the centre of mass (6 mm outboard of the centre of buoyancy) by a
   secant iteration on the single hull's roll: nwt runs data/seed_hull_roll.yaml (released
   2 deg beyond its static heel, 9 s), the frequency from the zero crossings of the roll.

Both runs use the nwt and data files given. Targets default to what data/catamaran.yaml's
own section measures this way (0.5471 Hz heave, 0.4688 Hz roll; tests/coupling/
test_seed_hull.cpp measures it at 0.559 / 0.470 Hz with its own set-up), so a fitted
section is comparable with it. Prints the vertices of both hulls and the centre of mass in
the form of `--set` arguments, for nwt or nwt_phase_map.py.

usage: nwt_hull_fit.py --knuckle YK --beam B [--w0 0.2] [--heave 0.5471] [--roll 0.4688]
                       [--spacing 1.85] [--nwt build/apps/nwt] [--data data] [--out runs/hull_fit]
"""
import argparse
import math
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import nwt_phase  # noqa: E402

RHO, MASS, OUTBOARD, BEAM_MASS, DEADRISE, DECK = 1000.0, 237.3, 0.006, 6.3, 0.06, 0.2


def section(w, yk, B):
    """Left hull vertices [m], CCW, for waterline half-beam w, knuckle depth yk, beam B."""
    area = MASS / RHO
    tc = abs(yk) + (area - 2 * w * abs(yk) - B * DEADRISE / 2) / ((2 * w + B) / 2)
    if not (tc > abs(yk) and w > 0 and B > 0):
        raise ValueError(f"no section with w = {w} m, knuckle {yk} m, beam {B} m has the area {area} m^2")
    return [[0.0, -(tc + DEADRISE)], [B / 2, -tc], [w, yk], [w, DECK], [-w, DECK], [-w, yk], [-B / 2, -tc]]


def submerged(verts, y, th):
    """Area [m^2] and centroid [m] of the part of the posed polygon below y = 0."""
    c, s = math.cos(th), math.sin(th)
    p = [[c * x - s * v, s * x + c * v + y] for x, v in verts]
    q = []
    for i in range(len(p)):
        a, b = p[i], p[(i + 1) % len(p)]
        if a[1] <= 0:
            q.append(a)
        if (a[1] <= 0) != (b[1] <= 0):
            t = -a[1] / (b[1] - a[1])
            q.append([a[0] + t * (b[0] - a[0]), 0.0])
    A = cx = cy = 0.0
    for i in range(len(q)):
        (x0, y0), (x1, y1) = q[i], q[(i + 1) % len(q)]
        k = x0 * y1 - x1 * y0
        A += k
        cx += (x0 + x1) * k
        cy += (y0 + y1) * k
    A /= 2
    return A, cx / (6 * A), cy / (6 * A)


def equilibrium(verts, com, area):
    """Pose (y [m], theta [rad]) with the submerged area `area` and B under G. Newton."""
    def res(y, th):
        A, bx, _ = submerged(verts, y, th)
        return np.array([A - area, bx - (math.cos(th) * com[0] - math.sin(th) * com[1])])
    y = th = 0.0
    for _ in range(50):
        r = res(y, th)
        if np.linalg.norm(r) < 1e-13:
            break
        h = 1e-7
        J = np.column_stack([(res(y + h, th) - r) / h, (res(y, th + h) - r) / h])
        dy, dth = np.linalg.solve(J, -r)
        y, th = y + dy, th + dth
    return y, th


def vstr(v):
    return "[" + ",".join(f"[{x:.6f},{y:.6f}]" for x, y in v) + "]"


def mirror(v):
    return [[0.0 - x, y] for x, y in reversed(v)]  # 0.0 - x: no "-0.000000"


def crossing_frequency(t, x, n=8):
    tc = [t[i - 1] + (t[i] - t[i - 1]) * x[i - 1] / (x[i - 1] - x[i])
          for i in range(1, len(x)) if (x[i - 1] < 0) != (x[i] < 0)]
    if len(tc) < 3:
        raise RuntimeError("fewer than 3 zero crossings: the decay run is too short or overdamped")
    k = min(len(tc), n)
    return 1.0 / (2.0 * (tc[k - 1] - tc[0]) / (k - 1))


def column(run, name):
    head, d = nwt_phase.read_csv(os.path.join(run, "bodies.csv"))
    return d[:, 0], d[:, head.index(name)]


def nwt(a, scenario, out, sets):
    cmd = [a.nwt, "run", os.path.join(a.data, scenario), "--out", out, "-f", "-q"]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True)


def heave_frequency(a, verts, tag):
    y, _ = equilibrium(verts, [0.0, -0.3], (MASS + BEAM_MASS / 2) / RHO)  # symmetric: upright
    d, x1, e = a.spacing, 8.0 - a.spacing / 2, (a.spacing - 1.4) / 2
    out = os.path.join(a.out, f"heave_{tag}")
    nwt(a, "catamaran_rigid.yaml", out, [
        "tank.length=16", "wavemaker.type=none", "wavemaker.frequency=0.56", "beach.enabled=true",
        "beach.length=5.0", "beach.left_length=5.0", "mesh.free_surface_spacing=0.08", "mesh.body_spacing=0",
        "mesh.wall_spacing=0.16", "mesh.bottom_spacing=0.32", "time.dt=0.02", "time.end=7",
        "output.snapshot_every=0", f"bodies.0.vertices={vstr(verts)}", f"bodies.1.vertices={vstr(mirror(verts))}",
        f"bodies.0.position=[{x1:.6f},{y + 0.01:.6f}]", f"bodies.1.position=[{x1 + d:.6f},{y + 0.01:.6f}]",
        f"beams.0.from_point=[{e:.6f},{DECK}]", f"beams.0.to_point=[{-e:.6f},{DECK}]"])
    t, z = column(out, "hull1.y")
    return crossing_frequency(t, z - y)


def roll_frequency(a, verts, ycom, tag):
    com = [-OUTBOARD, ycom]  # the section is symmetric: B is on x = 0
    y, th = equilibrium(verts, com, MASS / RHO)
    out = os.path.join(a.out, f"roll_{tag}")
    nwt(a, "seed_hull_roll.yaml", out, [
        f"bodies.0.vertices={vstr(verts)}", f"bodies.0.center_of_mass=[{com[0]:.6f},{com[1]:.6f}]",
        f"bodies.0.position=[8.0,{y:.6f}]", f"bodies.0.roll={th:.6f}", "time.end=9", "output.snapshot_every=0"])
    t, r = column(out, "hull.roll")
    return crossing_frequency(t, r - th)


def secant(fun, x0, x1, target, tol, iters=8):
    f0, f1 = fun(x0) - target, fun(x1) - target
    for _ in range(iters):
        if abs(f1) < tol or f1 == f0:
            break
        x0, x1, f0 = x1, x1 - f1 * (x1 - x0) / (f1 - f0), f1
        f1 = fun(x1) - target
    return x1, f1 + target


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--knuckle", type=float, required=True, help="knuckle depth yk < 0 [m]")
    ap.add_argument("--beam", type=float, required=True, help="maximum beam B (at the chines) [m]")
    ap.add_argument("--w0", type=float, default=0.2, help="first guess of the waterline half-beam [m]")
    ap.add_argument("--heave", type=float, default=0.5471, help="target rigid heave frequency [Hz]")
    ap.add_argument("--roll", type=float, default=0.4688, help="target single-hull roll frequency [Hz]")
    ap.add_argument("--spacing", type=float, default=1.85, help="hull centre-line spacing of the heave run [m]")
    ap.add_argument("--tol", type=float, default=0.002, help="frequency tolerance [Hz]")
    ap.add_argument("--nwt", default="build/apps/nwt")
    ap.add_argument("--data", default="data")
    ap.add_argument("--out", default="runs/hull_fit")
    a = ap.parse_args()
    if not a.knuckle < 0:
        ap.error(f"--knuckle {a.knuckle} m: give a depth below the waterline (< 0)")
    if not a.beam > 0:
        ap.error(f"--beam {a.beam} m: give a positive beam")
    n = [0]

    def heave(w):
        n[0] += 1
        f = heave_frequency(a, section(w, a.knuckle, a.beam), n[0])
        print(f"  w = {w:.4f} m: heave {f:.4f} Hz", flush=True)
        return f

    w, fh = secant(heave, a.w0, a.w0 + 0.03, a.heave, a.tol)
    verts = section(w, a.knuckle, a.beam)

    def roll(yc):
        n[0] += 1
        f = roll_frequency(a, verts, yc, n[0])
        print(f"  y_G = {yc:.4f} m: roll {f:.4f} Hz", flush=True)
        return f

    yc, fr = secant(roll, -0.30, -0.31, a.roll, a.tol)
    print(f"section: waterline beam {2 * w:.4f} m, keel {-verts[0][1]:.4f} m deep, heave {fh:.4f} Hz, "
          f"G at y = {yc:.4f} m, roll {fr:.4f} Hz")
    print(f"--set bodies.0.vertices={vstr(verts)} --set bodies.1.vertices={vstr(mirror(verts))} "
          f"--set bodies.0.center_of_mass=[{-OUTBOARD},{yc:.4f}] --set bodies.1.center_of_mass=[{OUTBOARD},{yc:.4f}]")


if __name__ == "__main__":
    main()
