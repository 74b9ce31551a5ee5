#!/usr/bin/env python3
"""compare_sweeps.py LOCAL CLUSTER: are two output folders of `nwt sweep` of the same file
and overrides the same results? LOCAL ran every case itself (status `completed`); CLUSTER
was run by Slurm array tasks (`nwt sweep --case-index K`) and then collected by a plain
`nwt sweep`, which found every case complete (status `skipped`). Checks, with exit code 1
and a line per difference:
  - every case's CSV files and ParaView snapshots (.vtp, .pvd): the same names, byte for byte;
  - the case records cases/NNN_....json: equal but for wall_time_s (> 0 in both);
  - manifest.json and manifest.csv: equal but for wall_time_s and the status;
  - compare.txt (nwt_compare.py's printout): equal but for the folder's own path, and a
    compare.png in CLUSTER.
"""
import csv
import filecmp
import json
import pathlib
import sys

RESULTS = (".csv", ".vtp", ".pvd")  # what a case's run writes that must not depend on where it ran


def results(folder):
    """The case's result files, relative to its folder, sorted."""
    return sorted(p.relative_to(folder) for p in folder.rglob("*") if p.suffix in RESULTS)


def compare_case(local, cluster, folder, bad):
    """The case's result files and record; returns the number of files compared."""
    names = results(local / folder)
    if not any(n.suffix == ".csv" for n in names):
        bad.append(f"{folder}: no CSV files in the local sweep")
    for n in names:
        if not (cluster / folder / n).is_file():
            bad.append(f"{folder}/{n}: missing on the cluster")
        elif not filecmp.cmp(local / folder / n, cluster / folder / n, shallow=False):
            bad.append(f"{folder}/{n}: differs")
    extra = sorted(set(results(cluster / folder)) - set(names))
    if extra:
        bad.append(f"{folder}: files only on the cluster: {[str(e) for e in extra]}")
    rl = json.loads((local / "cases" / f"{folder}.json").read_text())
    rc = json.loads((cluster / "cases" / f"{folder}.json").read_text())
    if rl.pop("wall_time_s") <= 0 or rc.pop("wall_time_s") <= 0 or rl != rc or rc["status"] != "completed":
        bad.append(f"cases/{folder}.json: {rc} against {rl}")
    return len(names)


def manifest_json(path, status, bad):
    """manifest.json without the counts and each case's status (which must be `status`) and wall time."""
    m = json.loads(path.read_text())
    n = len(m["cases"])
    if m.pop("counts").get(status) != n:
        bad.append(f"{path}: counts do not say {n} {status}")
    for c in m["cases"]:
        if c.pop("status") != status or not c.pop("wall_time_s") > 0:
            bad.append(f"{path}: case {c['folder']} is not {status} with a wall time")
    return m


def manifest_csv(path, status, bad):
    """manifest.csv's rows without the status (which must be `status`) and the wall time."""
    rows = []
    for r in csv.DictReader(path.open()):
        if r.pop("status") != status or not float(r.pop("wall_time_s") or 0) > 0:
            bad.append(f"{path}: row {r} is not {status} with a wall time")
        rows.append(r)
    return rows


def main(local, cluster):
    bad = []
    lm = manifest_json(local / "manifest.json", "completed", bad)
    cm = manifest_json(cluster / "manifest.json", "skipped", bad)
    if lm != cm:
        bad.append(f"manifest.json differs:\n{json.dumps(cm, indent=1)}\nagainst\n{json.dumps(lm, indent=1)}")
    if manifest_csv(local / "manifest.csv", "completed", bad) != manifest_csv(cluster / "manifest.csv", "skipped", bad):
        bad.append("manifest.csv differs")
    files = sum(compare_case(local, cluster, c["folder"], bad) for c in lm["cases"])
    # nwt_compare.py's printout names the output path of compare.png.
    text = [(d / "compare.txt").read_text().replace(str(d), "OUT") for d in (local, cluster)]
    if text[0] != text[1] or not (cluster / "compare.png").is_file():
        bad.append("compare.txt differs, or no compare.png on the cluster")
    print(f"compared {files} files of {len(lm['cases'])} cases, the manifests, the records and compare.txt")
    for b in bad:
        print("  " + b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(*map(pathlib.Path, sys.argv[1:3])))
