#!/usr/bin/env python3
"""A run from Python (multihull_nwt.run) against the same run of the CLI (`nwt run`).

usage: PYTHONPATH=build/python python3 apps/bench/python_vs_cli.py [--nwt build/apps/nwt]
           [--scenario data/catamaran.yaml] [--end 2.0] [--repeats 3]

Runs the scenario to time.end = END, alternating CLI and Python, REPEATS times each,
plots and snapshots off, and prints per repeat the wall time [s] of the whole call
(the CLI: process start included; Python: the nwt.run call) and the step loop's own
wall time from summary.json (wall_time_s), then the medians (docs/benchmarks.md).
"""
import argparse
import json
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import multihull_nwt as nwt


def main():
    root = Path(__file__).resolve().parents[2]
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nwt", default=str(root / "build" / "apps" / "nwt"))
    ap.add_argument("--scenario", default=str(root / "data" / "catamaran.yaml"))
    ap.add_argument("--end", type=float, default=2.0, help="time.end [s]")
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    sets = {"time.end": a.end, "output.plots": False, "output.snapshot_every": 0}
    sc = nwt.load_scenario(a.scenario, set=sets)
    rows = {"cli": [], "python": []}
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(a.repeats):
            out = Path(tmp) / f"cli{k}"
            cmd = [a.nwt, "run", a.scenario, "--out", str(out), "--quiet"]
            for key, v in sets.items():
                cmd += ["--set", f"{key}={json.dumps(v)}"]
            t0 = time.perf_counter()
            subprocess.run(cmd, check=True)
            rows["cli"].append((time.perf_counter() - t0, json.loads((out / "summary.json").read_text())["wall_time_s"]))
            t0 = time.perf_counter()
            run = nwt.run(sc, out=Path(tmp) / f"py{k}", progress=False)
            rows["python"].append((time.perf_counter() - t0, run.summary["wall_time_s"]))
            print(f"repeat {k}: cli {rows['cli'][-1][0]:.2f} s (loop {rows['cli'][-1][1]:.2f} s), "
                  f"python {rows['python'][-1][0]:.2f} s (loop {rows['python'][-1][1]:.2f} s)")
    for name, r in rows.items():
        print(f"median {name:6s}: call {statistics.median(x for x, _ in r):.2f} s, "
              f"step loop {statistics.median(y for _, y in r):.2f} s")


if __name__ == "__main__":
    main()
