"""open_sweep on a two-case sweep of `nwt sweep`: two rows per time and quantity."""

import pytest

import multihull_nwt as nwt
from conftest import nwt_cli


def box_sweep(data, path, grid="wavemaker.frequency: [0.8, 1.0]", end=0.2):
    """A two-case sweep file of data/floating_box.yaml at `path`, without plots or snapshots."""
    path.write_text(f"scenario: {data / 'floating_box.yaml'}\n"
                    f"grid:\n  {grid}\n"
                    f"set:\n  time.end: {end}\n  output.plots: false\n  output.snapshot_every: 0\n")
    return path


def test_open_sweep_gives_two_rows_per_time(data, tmp_path):
    sweep = box_sweep(data, tmp_path / "sweep.yaml")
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


def test_sweep_from_python_runs_the_cases_in_parallel_as_nwt_sweep(data, tmp_path):
    """nwt.sweep (each case a `python3 -m multihull_nwt run` child, two at once) writes
    what `nwt sweep` writes: the same case folders with byte-identical CSVs, the same
    manifest but for the wall times; a failing case raises RunError with the results."""
    sweep = box_sweep(data, tmp_path / "sweep.yaml")
    r = nwt_cli("sweep", sweep, "--out", tmp_path / "cli", "--jobs", "1", "--quiet")
    assert r.returncode == 0, r.stderr
    s = nwt.sweep(sweep, out=tmp_path / "py", jobs=2)
    assert list(s.cases["status"]) == ["completed", "completed"]
    cli = nwt.open_sweep(tmp_path / "cli")
    assert list(s.cases["case"]) == list(cli.cases["case"])
    for case in s.cases["case"]:
        for f in ("gauges.csv", "tank.csv", "bodies.csv", "events.csv"):
            assert (tmp_path / "py" / case / f).read_bytes() == (tmp_path / "cli" / case / f).read_bytes(), (case, f)
    # Run again: both cases are complete, so nothing runs.
    again = nwt.sweep(sweep, out=tmp_path / "py", jobs=2)
    assert list(again.cases["status"]) == ["skipped", "skipped"]
    with pytest.raises(nwt.InputError):
        nwt.sweep(sweep, out=tmp_path / "py", jobs=0)
    # The 3 m wave at 1 Hz breaks the run at once.
    bad = box_sweep(data, tmp_path / "bad.yaml", grid="wavemaker.wave_height: [0.02, 3.0]", end=2.0)
    with pytest.raises(nwt.RunError) as e:
        nwt.sweep(bad, out=tmp_path / "bad", jobs=2)
    assert list(e.value.sweep.cases["status"]) == ["completed", "failed"]


def test_module_runs_the_nwt_command_line(data, tmp_path):
    """`python3 -m multihull_nwt` is the nwt command line: the same exit codes."""
    import subprocess
    import sys

    ok = subprocess.run([sys.executable, "-m", "multihull_nwt", "check", data / "floating_box.yaml"],
                        capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert "floating_box" in ok.stdout
    bad = subprocess.run([sys.executable, "-m", "multihull_nwt", "check", data / "floating_box.yaml",
                          "--set", "time.dt=-1"], capture_output=True, text=True)
    assert bad.returncode == 2 and "time.dt" in bad.stderr
