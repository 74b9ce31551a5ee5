"""The stepping form (Simulation) against `nwt run`: 0.2 s of the catamaran."""

import numpy as np

import multihull_nwt as nwt
from conftest import csv_rows, nwt_cli


def test_stepping_matches_nwt_run(data, tmp_path):
    out = tmp_path / "cat"
    sets = ["time.end=0.2", "output.plots=false", "output.snapshot_every=0"]
    r = nwt_cli("run", data / "catamaran.yaml", *sum((["--set", s] for s in sets), []), "--out", out, "--quiet")
    assert r.returncode == 0, r.stderr
    ckpt = nwt.read_checkpoint(out)
    sim = nwt.Simulation(nwt.load_scenario(data / "catamaran.yaml", set={"time.end": 0.2}))
    assert sim.time == 0.0 and sim.body_names[:2] == ["hull1", "hull2"]
    sim.advance_to(0.2)
    assert sim.steps == ckpt["steps"] == 20 and abs(sim.time - 0.2) < 1e-12
    # The integrator state (free surface, bodies, beam links) to 1e-12.
    y = sim.state
    assert y.shape == ckpt["y"].shape
    assert np.max(np.abs(y - ckpt["y"])) <= 1e-12
    # The rows of bodies.csv and joints.csv (printed with 10 digits).
    header, rows = csv_rows(out / "bodies.csv")
    assert len(header) == 1 + 6 * len(sim.body_names)
    np.testing.assert_allclose(sim.bodies.ravel(), rows[-1][1:], rtol=1e-9, atol=1e-12)
    header, rows = csv_rows(out / "joints.csv")
    assert sim.joints.shape == (len(sim.joint_names), 5)
    np.testing.assert_allclose(sim.joints.ravel(), rows[-1][1:], rtol=1e-9, atol=1e-9)
    s = sim.surface()
    assert len(s["x"]) == len(s["y"]) == len(s["phi"]) == sum(s["segments"])
    assert np.all(np.diff(s["x"][: s["segments"][0]]) > 0)


def test_tank_without_bodies_steps_and_has_no_rows(data):
    sim = nwt.Simulation(nwt.load_scenario(data / "flap_tank.yaml"))
    dt = sim.dt
    sim.step(3)
    assert sim.steps == 3 and abs(sim.time - 3 * dt) < 1e-12
    assert sim.bodies.shape == (0, 6) and sim.joints.shape == (0, 5) and sim.body_names == []
    s = sim.surface()
    assert s["segments"] == [len(s["x"])] and np.all(np.isfinite(s["phi"]))


def test_step_releases_the_gil(data):
    """A Python thread keeps running while step() computes: its longest pause is
    far shorter than the step() call (with the GIL held it would span the call)."""
    import threading
    import time

    sim = nwt.Simulation(nwt.load_scenario(data / "floating_box.yaml"))
    stamps, stop = [], threading.Event()

    def spin():
        while not stop.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=spin)
    thread.start()
    time.sleep(0.05)
    t0 = time.perf_counter()
    sim.step(40)
    t1 = time.perf_counter()
    stop.set()
    thread.join()
    inside = [t for t in stamps if t0 <= t <= t1]
    gaps = np.diff([t0] + inside + [t1])
    assert t1 - t0 > 0.05 and gaps.max() < 0.5 * (t1 - t0), (t1 - t0, gaps.max())
