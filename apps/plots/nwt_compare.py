#!/usr/bin/env python3
"""Overlay the hull motions of several nwt runs and print their largest differences.

Usage: python3 apps/plots/nwt_compare.py RUN_DIR RUN_DIR... [--labels L L...]
           [--bodies NAME...] [--diff] [--out PNG]

Reads RUN_DIR/bodies.csv of each run (nwt run, or a case folder of nwt sweep). Draws,
per body (default: the bodies of the first run that are not beam links and are in every
run), the sway x - x0 [mm], the heave y - y0 [mm] and the roll [deg] of every run
against time (the seed's Fig. 11: the elastic against the rigid catamaran), or with
--diff the differences of every run from the first, the reference, in um and deg
(the seed's Fig. 12: the coarsest against the finest discretisation). The runs are
compared on the reference's times over the time they share (linear interpolation).
Writes --out (default compare.png) and prints, per run against the reference and per
body, the largest |dx| (with the time, and relative to the reference's largest |x - x0|),
|dy| and |droll|, then the largest sway difference between any two runs.
Exit status: 0 ok; 1 a run without bodies.csv, a malformed CSV or no common body;
2 bad usage.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from nwt_plot import DPI, hulls_of, read_csv  # noqa: E402  (installed side by side)


def interp(t, ts, vs):
    """vs(ts) linearly interpolated at the times t (ts increasing)."""
    out, j = [], 0
    for x in t:
        while j + 2 < len(ts) and ts[j + 1] < x:
            j += 1
        if len(ts) == 1:
            out.append(vs[0])
            continue
        t0, t1 = ts[j], ts[j + 1]
        w = 0.0 if t1 == t0 else min(max((x - t0) / (t1 - t0), 0.0), 1.0)
        out.append(vs[j] + w * (vs[j + 1] - vs[j]))
    return out


def load(run_dir):
    data = read_csv(os.path.join(run_dir, "bodies.csv"))
    if data is None:
        raise ValueError(f"{run_dir}: no bodies.csv")
    header, rows = data
    if len(rows) < 2:
        raise ValueError(f"{run_dir}/bodies.csv: fewer than 2 rows")
    return header, rows


# (field, panel title, unit of values, unit of differences, values from the column)
FIELDS = [("x", "sway x - x0", "mm", "um", lambda v: [1000.0 * (a - v[0]) for a in v]),
          ("y", "heave y - y0", "mm", "um", lambda v: [1000.0 * (a - v[0]) for a in v]),
          ("roll", "roll", "deg", "deg", lambda v: [math.degrees(a) for a in v])]


def main(argv):
    p = argparse.ArgumentParser(prog="nwt_compare.py", description=__doc__.split("\n")[0])
    p.add_argument("runs", nargs="+", help="run folders (the first is the reference)")
    p.add_argument("--labels", nargs="+", help="one label per run (default: the folder names)")
    p.add_argument("--bodies", nargs="+", help="bodies to compare (default: the hulls)")
    p.add_argument("--diff", action="store_true", help="draw the differences from the first run")
    p.add_argument("--out", default="compare.png", help="the PNG to write (default compare.png)")
    a = p.parse_args(argv[1:])
    labels = a.labels or [os.path.basename(os.path.normpath(r)) for r in a.runs]
    if len(labels) != len(a.runs):
        p.error(f"{len(a.runs)} runs but {len(labels)} labels")
    if a.diff and len(a.runs) < 2:
        p.error("--diff needs two runs or more")
    try:
        runs = [load(r) for r in a.runs]
    except (OSError, ValueError) as e:
        print(f"nwt_compare: {e}", file=sys.stderr)
        return 1
    names = a.bodies or list(hulls_of(runs[0][0]))
    cols = []  # per run: {body: {field: column index}}
    for (header, _), r in zip(runs, a.runs):
        idx = {c: i for i, c in enumerate(header)}
        missing = [f"{b}.{f}" for b in names for f, *_ in FIELDS if f"{b}.{f}" not in idx]
        if missing:
            print(f"nwt_compare: {r}/bodies.csv has no column {missing[0]}", file=sys.stderr)
            return 1
        cols.append({b: {f: idx[f"{b}.{f}"] for f, *_ in FIELDS} for b in names})
    if not names:
        print("nwt_compare: no body to compare", file=sys.stderr)
        return 1

    # Every run on the reference's times over the common span.
    t_end = min(rows[-1][0] for _, rows in runs)
    t = [row[0] for row in runs[0][1] if row[0] <= t_end + 1e-12]
    series = []  # [run][body][field] -> values at t
    for (header, rows), c in zip(runs, cols):
        ts = [row[0] for row in rows]
        series.append({b: {f: conv(interp(t, ts, [row[c[b][f]] for row in rows]))
                           for f, _, _, _, conv in FIELDS} for b in names})

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(names), len(FIELDS), sharex=True, squeeze=False,
                             figsize=(13, 1.2 + 2.4 * len(names)))
    for i, b in enumerate(names):
        for j, (f, title, unit, dunit, _) in enumerate(FIELDS):
            ax = axes[i][j]
            ref = series[0][b][f]
            if a.diff:
                scale = 1000.0 if dunit == "um" else 1.0
                for k in range(1, len(runs)):
                    ax.plot(t, [scale * (v - r) for v, r in zip(series[k][b][f], ref)], lw=1,
                            label=f"{labels[k]} - {labels[0]}")
                ax.set_ylabel(f"difference [{dunit}]")
                ax.set_title(f"{b}: {title}, difference from {labels[0]}", fontsize=9)
            else:
                for k in range(len(runs)):
                    ax.plot(t, series[k][b][f], lw=1, label=labels[k])
                ax.set_ylabel(f"[{unit}]")
                ax.set_title(f"{b}: {title}", fontsize=9)
            ax.grid(True, alpha=0.3)
    axes[0][0].legend(fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("t [s]")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    fig.savefig(a.out, dpi=DPI)
    plt.close(fig)

    print(f"compared over t = {t[0]:g} to {t[-1]:g} s, reference {labels[0]}")
    for k in range(1, len(runs)):
        for b in names:
            d = {f: [abs(v - r) for v, r in zip(series[k][b][f], series[0][b][f])]
                 for f, *_ in FIELDS}
            dx = max(d["x"])
            at = t[d["x"].index(dx)]
            sway = max(abs(v) for v in series[0][b]["x"])
            rel = f"{100.0 * dx / sway:.3g} % of" if sway > 0 else "reference"
            print(f"{labels[k]} vs {labels[0]}, {b}: max |dx| = {1000.0 * dx:.4g} um at t = {at:g} s "
                  f"({rel} the reference's max |x - x0| = {sway:.4g} mm); "
                  f"max |dy| = {1000.0 * max(d['y']):.4g} um; max |droll| = {max(d['roll']):.4g} deg")
    worst = (0.0, "", "", "")
    for k in range(len(runs)):
        for m in range(k + 1, len(runs)):
            for b in names:
                dx = max(abs(v - r) for v, r in zip(series[m][b]["x"], series[k][b]["x"]))
                if dx >= worst[0]:
                    worst = (dx, labels[m], labels[k], b)
    if len(runs) > 1:
        print(f"largest sway difference between two runs: {1000.0 * worst[0]:.4g} um "
              f"({worst[1]} vs {worst[2]}, {worst[3]})")
    print(a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
