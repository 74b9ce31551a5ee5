"""Scenarios and a short run from Python: load, change, run, read back."""

import json
import math

import numpy as np
import pytest

import multihull_nwt as nwt
from conftest import csv_rows, nwt_cli


def test_load_change_run_and_read_back(data, tmp_path):
    sc = nwt.load_scenario(data / "floating_box.yaml", set={"time.end": 0.5, "output.plots": False})
    assert sc["time.end"] == 0.5 and sc["bodies.0.name"] == "box"
    sc["wavemaker.frequency"] = 0.9
    sc.update({"output.snapshot_every": 0.2})
    assert sc["wavemaker.frequency"] == 0.9
    run = nwt.run(sc, out=tmp_path / "box", progress=False)
    assert run.summary["status"] == "completed"
    # The bodies DataFrame equals bodies.csv to the printed precision (%.10g).
    header, rows = csv_rows(tmp_path / "box" / "bodies.csv")
    assert list(run.bodies.columns) == header[1:] and run.bodies.index.name == "t"
    assert len(rows) == 26  # t = 0 and 25 steps of 0.02 s
    np.testing.assert_array_equal(run.bodies.index.to_numpy(), [r[0] for r in rows])
    np.testing.assert_array_equal(run.bodies.to_numpy(), [r[1:] for r in rows])
    assert run.gauges is not None and run.tank is not None and run.joints is None and run.airgap is None
    # The same run through the CLI writes the same rows.
    cli = tmp_path / "cli"
    r = nwt_cli("run", data / "floating_box.yaml", "--set", "time.end=0.5", "--set", "output.plots=false",
                "--set", "wavemaker.frequency=0.9", "--set", "output.snapshot_every=0.2", "--out", cli, "--quiet")
    assert r.returncode == 0, r.stderr
    assert (cli / "bodies.csv").read_text() == (tmp_path / "box" / "bodies.csv").read_text()
    snaps = list(run.snapshots)
    assert [s.t for s in snaps] == pytest.approx([0.0, 0.2, 0.4])
    for s in snaps:
        assert len(s.phi) == len(s.phi_n) == len(s.p) == len(s.points)
        assert all(len(line) >= 2 for line in s.lines)
    assert run.checkpoint is not None and run.checkpoint.is_file()


def test_bad_key_in_the_file_raises_input_error_with_its_line(tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text("tank: {length: 10, depth: 1}\ntime: {dt: 0.1, end: 1}\nwavemaker:\n  frequencyy: 1\n")
    with pytest.raises(nwt.InputError) as e:
        nwt.load_scenario(f)
    assert e.value.line == 4 and e.value.file == str(f) and e.value.key == "wavemaker.frequencyy"
    assert isinstance(e.value, ValueError)


def test_bad_change_raises_and_leaves_the_scenario(data):
    sc = nwt.load_scenario(data / "floating_box.yaml")
    with pytest.raises(nwt.InputError) as e:
        sc["wavemaker.frequency"] = -1.0
    assert e.value.key == "wavemaker.frequency" and e.value.line is None
    assert e.value.file == str(data / "floating_box.yaml") and "-1" in str(e.value)
    with pytest.raises(nwt.InputError) as e:
        sc["wavemaker.frequncy"] = 1.0
    assert "did you mean `wavemaker.frequency`" in str(e.value)
    assert sc["wavemaker.frequency"] == 1.0 and sc.sets == {}
    with pytest.raises(KeyError):
        sc["wavemaker.nothing"]
    assert "bodies.0.mass" in sc and "bodies.7" not in sc


def test_modes_are_those_of_nwt_modes(data):
    f = nwt.modes(nwt.load_scenario(data / "catamaran.yaml"))
    r = nwt_cli("modes", data / "catamaran.yaml")
    assert r.returncode == 0, r.stderr
    cli = [float(v) for v in r.stdout.split()]
    assert len(f) == len(cli) and np.allclose(f, cli, rtol=1e-5, atol=0)  # printed with 6 digits
    assert f[0] == 0.0 and math.isclose(f[-1], cli[-1], rel_tol=1e-5)
    with pytest.raises(nwt.InputError):
        nwt.modes(nwt.load_scenario(data / "flap_tank.yaml"))


def test_statics_is_the_equilibrium_nwt_run_starts_from(data, tmp_path):
    sc = nwt.load_scenario(data / "catamaran.yaml")
    eq = nwt.statics(sc)
    assert eq["residual"] <= 1e-10 and set(eq["bodies"]) == {"hull1", "hull2"}
    # The twin hull is symmetric: the hulls heel apart by the same angle (docs/statics.md).
    h1, h2 = eq["bodies"]["hull1"], eq["bodies"]["hull2"]
    assert h1["heel_deg"] != 0.0 and math.isclose(h1["heel_deg"], -h2["heel_deg"], rel_tol=1e-6)
    # The same solve as the one `nwt run` starts from (its summary.json record).
    out = tmp_path / "run"
    r = nwt_cli("run", data / "catamaran.yaml", "--out", out, "--quiet", "--set", "time.end=0.01",
                "--set", "output.plots=false", "--set", "output.snapshot_every=0")
    assert r.returncode == 0, r.stderr
    run = json.loads((out / "summary.json").read_text())["statics"]
    for name in ("hull1", "hull2"):
        for key in ("draft_m", "heel_deg", "x_m", "y_m"):
            assert eq["bodies"][name][key] == run["bodies"][name][key], (name, key)
    with pytest.raises(nwt.InputError, match="`hull` sinks"):
        nwt.statics(nwt.load_scenario(data / "seed_hull_roll.yaml", set={"bodies.0.mass": 600}))


def test_scenario_from_yaml_and_changed(data):
    text = (data / "flap_tank.yaml").read_text()
    sc = nwt.scenario_from_yaml(text, origin="tank.yaml", set={"time.end": 1.0})
    assert sc.path == "tank.yaml" and sc["time.end"] == 1.0
    other = sc.changed({"wavemaker.frequency": 0.65, "gauges.0.x": 2.5})
    assert other["wavemaker.frequency"] == 0.65 and other["gauges.0.x"] == 2.5
    assert sc["wavemaker.frequency"] != 0.65 and "wavemaker.frequency" not in sc.sets
    assert "  end: 1  # [s]" in other.yaml() and other.to_dict()["time"]["end"] == 1.0
    with pytest.raises(nwt.InputError) as e:
        nwt.scenario_from_yaml("tank: {length: -1, depth: 1}\ntime: {dt: 0.1, end: 1}\n", origin="bad.yaml")
    assert (e.value.file, e.value.line, e.value.key) == ("bad.yaml", 1, "tank.length")
