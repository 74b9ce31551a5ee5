"""open_sweep on a two-case sweep of `nwt sweep`: two rows per time and quantity."""

import multihull_nwt as nwt
from conftest import nwt_cli


def test_open_sweep_gives_two_rows_per_time(data, tmp_path):
    sweep = tmp_path / "sweep.yaml"
    sweep.write_text(f"scenario: {data / 'floating_box.yaml'}\n"
                     "grid:\n  wavemaker.frequency: [0.8, 1.0]\n"
                     "set:\n  time.end: 0.2\n  output.plots: false\n  output.snapshot_every: 0\n")
    r = nwt_cli("sweep", sweep, "--out", tmp_path / "out", "--jobs", "1", "--quiet")
    assert r.returncode == 0, r.stderr
    s = nwt.open_sweep(tmp_path / "out")
    assert s.keys == ["wavemaker.frequency"]
    assert list(s.cases["wavemaker.frequency"]) == [0.8, 1.0]
    assert "box.roll" in s and "box.y" in s.quantities
    roll = s["box.roll"]
    assert list(roll.columns) == ["wavemaker.frequency", "case", "box.roll"]
    per_time = roll.groupby(level="t").size()
    assert len(per_time) == 11 and (per_time == 2).all()  # t = 0 .. 0.2 s in steps of 0.02 s
    for f, part in roll.groupby("wavemaker.frequency"):
        case = s.cases.loc[s.cases["wavemaker.frequency"] == f, "case"].item()
        assert part["box.roll"].equals(s.runs[case].bodies["box.roll"])
