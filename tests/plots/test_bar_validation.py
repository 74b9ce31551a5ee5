"""The bar case (docs/validation.md, B3): `nwt run data/bar_tank.yaml` against the measured
series of Dingemans (1994, case A; data/bar_tank_measured.csv), the first three harmonic
amplitudes at the 6 gauges over the last 4 periods, by nwt_harmonics.py (the measured
record's frequency fitted by least squares). Tolerance: every amplitude within 15 % of the
measured one (issue 16). Six of the 18 are not (below); the test states which, so that
the figure it reports is the honest one: it fails when any of the twelve leaves the 15 %
or when one of the six comes within it (then move it to the checked ones).

ctest -R bar_validation (label validation): one 70 s run, 140 s of CPU, 18 min of wall
time under a load of 17 on 2 cores. NWT_EXE names the nwt program."""
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
sys.path.insert(0, os.path.join(ROOT, "apps", "plots"))
import nwt_harmonics as nh  # noqa: E402

# (gauge index, harmonic) outside 15 % at 0.35 Hz (docs/validation.md, B3): the first
# two gauges' second and third harmonics (0.1-1 mm; the lab's paddle made free harmonics
# of its own), the last gauge's second and third (the flume dissipates; potential flow
# does not)
OUTSIDE = {(0, 2), (0, 3), (1, 2), (1, 3), (5, 2), (5, 3)}


def test_bar_harmonics_against_the_measured_series(tmp_path):
    out = tmp_path / "bar"
    subprocess.run([os.environ["NWT_EXE"], "run", os.path.join(ROOT, "data", "bar_tank.yaml"), "--out", str(out),
                    "--quiet"], check=True)
    f = 0.35
    tr, er, _ = nh.read(str(out / "gauges.csv"))
    tm, em, _ = nh.read(os.path.join(ROOT, "data", "bar_tank_measured.csv"))
    fm = nh.fit_frequency(tm[nh.window(tm, 4, f)], em[0][nh.window(tm, 4, f)], f)
    assert abs(fm - 0.35) < 0.0005, fm  # the measured series' own frequency (least squares)
    mw, rw = nh.window(tm, 4, fm), nh.window(tr, 4, f)
    inside, outside = [], []
    for g in range(6):
        am = nh.harmonics(tm[mw], em[g][mw], fm, 3)
        ar = nh.harmonics(tr[rw], er[g][rw], f, 3)
        for n in range(3):
            ratio = ar[n] / am[n]
            print(f"gauge {g + 1} A{n + 1}: measured {1e3 * am[n]:.2f} mm, computed {1e3 * ar[n]:.2f} mm, ratio {ratio:.3f}")
            (inside if abs(ratio - 1) <= 0.15 else outside).append((g, n + 1))
    assert set(outside) == OUTSIDE, f"outside 15 %: {sorted(outside)}, documented {sorted(OUTSIDE)}"
    assert len(inside) == 12
