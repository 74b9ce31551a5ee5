"""Reading run folders (``nwt run``) and sweep folders (``nwt sweep``) into pandas."""

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np


def _read_csv(path):
    import pandas as pd

    # round_trip: every value equals its printed decimal exactly.
    return pd.read_csv(path, index_col="t", float_precision="round_trip")


class Snapshot:
    """One boundary snapshot (snapshots/*.vtp, see apps/output/vtk_writer.h).

    Attributes: ``t`` [s]; ``file``; ``points`` numpy (N, 2) x, y [m] in the tank;
    ``lines``: list of index arrays into points (the boundary pieces, hull outlines,
    beam links); ``point_data``: {"phi" [m^2/s], "phi_n" [m/s], "pressure" [Pa],
    "piece_kind", "body"} per point; shortcuts ``phi``, ``phi_n``, ``p``.
    """

    def __init__(self, t, file):
        self.t = t
        self.file = Path(file)
        piece = ET.parse(self.file).getroot().find("PolyData/Piece")
        self.point_data = {}
        for a in piece.find("PointData"):
            dtype = float if a.get("type", "").startswith("Float") else int
            self.point_data[a.get("Name")] = np.array((a.text or "").split(), dtype=dtype)
        pts = np.array(piece.find("Points/DataArray").text.split(), dtype=float)
        self.points = pts.reshape(-1, 3)[:, :2]
        lines = {a.get("Name"): np.array(a.text.split(), dtype=np.int64) for a in piece.find("Lines")}
        starts = np.concatenate(([0], lines["offsets"][:-1]))
        self.lines = [lines["connectivity"][a:b] for a, b in zip(starts, lines["offsets"])]

    @property
    def phi(self):
        return self.point_data["phi"]

    @property
    def phi_n(self):
        return self.point_data["phi_n"]

    @property
    def p(self):
        return self.point_data["pressure"]

    def __repr__(self):
        return f"<multihull_nwt.Snapshot t = {self.t} s, {len(self.points)} points>"


class Run:
    """The results of one run folder: ``gauges``, ``bodies``, ``joints``, ``tank``, ``airgap``
    (pandas DataFrames indexed by t [s], columns and units as in the CSV files;
    None when the run has no such file), ``summary`` (summary.json as a dict),
    ``snapshots`` (an iterator of Snapshot) and ``checkpoint`` (the latest, or None).
    """

    def __init__(self, path):
        self.path = Path(path)
        if not self.path.is_dir():
            raise FileNotFoundError(f"run folder `{self.path}` not found")
        self._frames = {}

    def _frame(self, name):
        if name not in self._frames:
            f = self.path / f"{name}.csv"
            self._frames[name] = _read_csv(f) if f.is_file() else None
        return self._frames[name]

    @property
    def gauges(self):
        """gauges.csv: the surface elevation [m] at every gauge."""
        return self._frame("gauges")

    @property
    def bodies(self):
        """bodies.csv: per body and beam link NAME.x, NAME.y [m], NAME.roll [rad], NAME.fx, NAME.fy [N/m], NAME.mz [N m/m]."""
        return self._frame("bodies")

    @property
    def joints(self):
        """joints.csv: per joint the rotation [rad], moment [N m], reactions rx, ry [N], rmz [N m]."""
        return self._frame("joints")

    @property
    def tank(self):
        """tank.csv: fluid volume, energies, wavemaker work, force and moment."""
        return self._frame("tank")

    @property
    def airgap(self):
        """airgap.csv (runs with beams): per beam BEAM.clearance [m] between the free surface and
        its wet deck, BEAM.x [m] where it is least, BEAM.velocity [m/s] at which they close."""
        return self._frame("airgap")

    @property
    def summary(self):
        """summary.json as a dict ({} when absent)."""
        f = self.path / "summary.json"
        return json.loads(f.read_text()) if f.is_file() else {}

    @property
    def snapshots(self):
        """The snapshots listed in tank.pvd, in time order (read one at a time)."""
        pvd = self.path / "tank.pvd"
        if not pvd.is_file():
            return iter(())
        sets = ET.parse(pvd).getroot().iter("DataSet")
        return (Snapshot(float(d.get("timestep")), self.path / d.get("file")) for d in sets)

    @property
    def checkpoint(self):
        """The latest checkpoint file (checkpoint/LATEST), or None."""
        latest = self.path / "checkpoint" / "LATEST"
        return latest.parent / latest.read_text().strip() if latest.is_file() else None

    def __repr__(self):
        return f"<multihull_nwt.Run {str(self.path)!r} ({self.summary.get('status', 'no summary')})>"


def open_run(path):
    """The results of a run folder (of ``nwt run``, ``nwt sweep`` or run()): a Run."""
    return Run(path)


def _value(text):
    """A manifest value ("0.8", "true", "piston") as float, bool or str."""
    if text in ("true", "false"):
        return text == "true"
    try:
        return float(text)
    except ValueError:
        return text


class Sweep:
    """The results of a sweep folder (``nwt sweep``, docs/sweep.md).

    ``sweep[q]`` is one DataFrame per quantity q (any column of gauges.csv,
    bodies.csv, joints.csv or tank.csv, e.g. "hull_port.roll"): indexed by t [s], one
    row per case and time, with the swept keys (``keys``), ``case`` (the folder) and
    q as columns. ``cases`` is the manifest as a DataFrame, ``runs`` {folder: Run}.
    """

    def __init__(self, path):
        import pandas as pd

        self.path = Path(path)
        manifest = json.loads((self.path / "manifest.json").read_text())
        self.keys = list(manifest.get("keys", []))
        rows = []
        for c in manifest["cases"]:
            row = {"case": c["folder"], "status": c.get("status"), "exit_code": c.get("exit_code")}
            row.update({k: _value(v) for k, v in c.get("values", {}).items()})
            rows.append(row)
        self.cases = pd.DataFrame(rows)
        self.runs = {c["folder"]: Run(self.path / c["folder"]) for c in manifest["cases"]
                     if (self.path / c["folder"]).is_dir()}
        self._where = {}  # quantity -> CSV stem
        for run in self.runs.values():
            for stem in ("gauges", "bodies", "joints", "tank"):
                if (run.path / f"{stem}.csv").is_file():
                    with open(run.path / f"{stem}.csv") as f:
                        for col in f.readline().strip().split(",")[1:]:
                            self._where.setdefault(col, stem)

    @property
    def quantities(self):
        return list(self._where)

    def __getitem__(self, quantity):
        import pandas as pd

        stem = self._where[quantity]
        parts = []
        for _, case in self.cases.iterrows():
            run = self.runs.get(case["case"])
            frame = run._frame(stem) if run else None
            if frame is None or quantity not in frame:
                continue
            part = frame[[quantity]].copy()
            for k in self.keys:
                part[k] = case[k]
            part["case"] = case["case"]
            parts.append(part[self.keys + ["case", quantity]])
        return pd.concat(parts).sort_index(kind="stable")

    def __contains__(self, quantity):
        return quantity in self._where

    def __iter__(self):
        return iter(self._where)

    def __len__(self):
        return len(self._where)

    def items(self):
        return ((q, self[q]) for q in self._where)


def open_sweep(path):
    """The results of a sweep folder (with manifest.json): a Sweep, one DataFrame per quantity."""
    return Sweep(path)
