#!/usr/bin/env python3
"""The survival table of a catamaran sweep (issue 30, docs/validation.md "The survival table").

    python3 apps/plots/nwt_survival.py runs/catamaran_survival [--png docs/figures/survival_table.png]

Reads the sweep folder's manifest.csv (the cases' wavemaker.hs [m] and wavemaker.tp [s]) and,
per case folder, summary.json (status, simulated time [s], events by kind, the volume the
events removed [m^2 per m], the smallest air gap under the cross-deck [m]), bodies.csv (the
largest |roll| of each hull [deg]) and joints.csv (the largest |moment| at the beam's root
and end joints [N m per m]). Prints the markdown table, writes survival.csv into the sweep
folder and the figure (one panel per quantity over the Hs x Tp grid).
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np


def column_max_abs(path, suffixes):
    """The largest |value| of each column whose name ends with one of `suffixes` (nan: no file)."""
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        r = csv.reader(f)
        head = next(r)
        idx = [i for i, h in enumerate(head) if any(h.endswith(s) for s in suffixes)]
        best = {head[i]: 0.0 for i in idx}
        for row in r:
            for i in idx:
                if i < len(row) and row[i]:
                    v = float(row[i])
                    if math.isfinite(v):
                        best[head[i]] = max(best[head[i]], abs(v))
    return best


def case_row(folder, hs, tp):
    s = json.load(open(os.path.join(folder, "summary.json")))
    ev = s.get("events", {})
    counts = ev.get("counts", {})
    roll = column_max_abs(os.path.join(folder, "bodies.csv"), ["hull1.roll", "hull2.roll"])
    mom = column_max_abs(os.path.join(folder, "joints.csv"), [".root.moment", ".end.moment"])
    gap = s.get("air_gap", {}).get("min_clearance_m", float("nan"))
    return {
        "hs_m": hs, "tp_s": tp, "status": s.get("status"), "t_s": s.get("simulated_time_s"),
        "error": (s.get("error") or "")[:120], "dt_s": s.get("dt_s"),
        "breaking": counts.get("breaking", 0), "jet_cut": counts.get("jet_cut", 0),
        "overtopping": counts.get("overtopping", 0), "waterline_repair": counts.get("waterline_repair", 0),
        "wet_deck_contact": counts.get("wet_deck_contact", 0),
        "volume_removed_m2": ev.get("volume_removed_m2", 0.0),
        "energy_removed_J_per_m": ev.get("energy_removed_J_per_m", 0.0),
        "roll1_deg": math.degrees(roll.get("hull1.roll", float("nan"))),
        "roll2_deg": math.degrees(roll.get("hull2.roll", float("nan"))),
        "root_moment_Nm": max(mom.values()) if mom else float("nan"),
        "min_air_gap_m": gap,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep", help="the sweep's output folder (manifest.csv, one folder per case)")
    ap.add_argument("--png", default=None, help="the figure (default SWEEP/survival.png)")
    a = ap.parse_args()
    rows = []
    with open(os.path.join(a.sweep, "manifest.csv")) as f:
        for m in csv.DictReader(f):
            folder = os.path.join(a.sweep, m["folder"])
            if not os.path.exists(os.path.join(folder, "summary.json")):
                continue
            rows.append(case_row(folder, float(m["wavemaker.hs"]), float(m["wavemaker.tp"])))
    if not rows:
        sys.exit(f"{a.sweep}: no case with a summary.json")
    keys = list(rows[0])
    with open(os.path.join(a.sweep, "survival.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, keys)
        w.writeheader()
        w.writerows(rows)
    print("| Hs [m] | Tp [s] | dt [s] | result | breaking | jet cut | overtopping | repair | wet deck "
          "| volume removed [m²/m] | max roll hull1 / hull2 [deg] | max root moment [N m/m] | min air gap [m] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        res = "completes" if r["status"] == "completed" else f"stops at {r['t_s']:.1f} s"
        print(f"| {r['hs_m']:.2f} | {r['tp_s']:.1f} | {r['dt_s']} | {res} | {r['breaking']} | {r['jet_cut']} "
              f"| {r['overtopping']} | {r['waterline_repair']} | {r['wet_deck_contact']} "
              f"| {r['volume_removed_m2']:.2e} | {r['roll1_deg']:.1f} / {r['roll2_deg']:.1f} "
              f"| {r['root_moment_Nm']:.2f} | {r['min_air_gap_m']:.3f} |")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    hs = sorted({r["hs_m"] for r in rows})
    tp = sorted({r["tp_s"] for r in rows})
    panels = [("t_s", "simulated time [s] (x: stopped)"), ("roll1_deg", "max roll, hull 1 [deg]"),
              ("root_moment_Nm", "max beam root moment [N m/m]"), ("min_air_gap_m", "min air gap [m]")]
    fig, axs = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.6))
    for ax, (k, title) in zip(axs, panels):
        Z = np.full((len(hs), len(tp)), np.nan)
        for r in rows:
            Z[hs.index(r["hs_m"]), tp.index(r["tp_s"])] = r[k]
        im = ax.imshow(Z, origin="lower", aspect="auto", cmap="viridis")
        for r in rows:
            i, j = hs.index(r["hs_m"]), tp.index(r["tp_s"])
            ev = r["jet_cut"] + r["overtopping"] + r["waterline_repair"] + r["breaking"]
            txt = f"{r[k]:.3g}" + ("" if r["status"] == "completed" else " x") + f"\n{ev} ev"
            ax.text(j, i, txt, ha="center", va="center", fontsize=7, color="w")
        ax.set_xticks(range(len(tp)), [f"{t:.1f}" for t in tp])
        ax.set_yticks(range(len(hs)), [f"{h:.2f}" for h in hs])
        ax.set_xlabel("Tp [s]")
        ax.set_ylabel("Hs [m]")
        ax.set_title(title, fontsize=9)
        fig.colorbar(im, ax=ax)
    fig.suptitle(f"catamaran survival sweep ({a.sweep}); 'ev': waterline, green-water and breaking events")
    fig.tight_layout()
    png = a.png or os.path.join(a.sweep, "survival.png")
    fig.savefig(png, dpi=110)
    print(f"figure {png}", file=sys.stderr)


if __name__ == "__main__":
    main()
