"""Tests of apps/plots/nwt_airgap.py (the air gap in `nwt analyze` and plots/airgap.png) on a
synthetic run folder whose waves are known: python3 -m pytest tests/plots/test_nwt_airgap.py
(ctest: nwt_airgap_py)."""
import json
import math
import os
import sys

import numpy as np
import pytest
import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "plots"))
import nwt_airgap  # noqa: E402
import nwt_analyze as na  # noqa: E402
import nwt_plot  # noqa: E402

# A deck h = 0.1 m above the still water, waves of period T whose k-th (k = 1..N) passes under
# it with amplitude A_k: a(t) = h - A_k cos(2 pi t / T) between the up-crossings T/4 + (k-1) T and
# T/4 + k T, so wave k's least clearance is h - A_k, at t = k T (a row of the file).
H, T, N = 0.1, 1.25, 20


def synthetic(tmp_path):
    rng = np.random.default_rng(3)
    amp = rng.uniform(0.01, 0.12, N + 2)  # amp[0]: before the first up-crossing, amp[N + 1]: after the last
    dt = T / 200
    t = np.arange(0, round((N + 0.5) * T / dt) + 1) * dt
    k = np.clip(np.floor((t - T / 4) / T).astype(int) + 1, 0, N + 1)
    a = H - amp[k] * np.cos(2 * math.pi * t / T)
    run = tmp_path / "run"
    (run / "plots").mkdir(parents=True)
    with open(run / "airgap.csv", "w") as fh:
        fh.write("t,deck.clearance,deck.x,deck.velocity\n")
        for ti, ai, ki in zip(t, a, k):
            fh.write(f"{ti:.10g},{ai:.17g},{4.0 + 0.01 * ki:.10g},{-amp[ki] * 2 * math.pi / T * math.sin(2 * math.pi * ti / T):.10g}\n")
    with open(run / "gauges.csv", "w") as fh:
        fh.write("t,g1\n" + "".join(f"{ti:.10g},{0.01 * math.sin(2 * math.pi * ti / T):.10g}\n" for ti in t))
    wet = [kk for kk in range(1, N + 1) if H - amp[kk] <= 0]
    with open(run / "events.csv", "w") as fh:
        fh.write("t,kind,x,body,side,beam,energy,volume,runup,velocity,span\n")
        for kk in wet:
            fh.write(f"{kk * T - 0.05:.10g},wet_deck_contact,4.5,,,deck,,,,0.3,0.2\n")
    (run / "summary.json").write_text(json.dumps({"status": "completed", "scenario_file": ""}))
    sc = tmp_path / "scenario.yaml"
    sc.write_text(yaml.safe_dump({"tank": {"length": 9.0, "depth": 1.0}, "wavemaker": {"type": "none"},
                                  "gauges": [{"name": "g1", "x": 2.0}]}))
    return str(run), str(sc), amp, len(wet)


def test_minima_per_wave_and_their_exceedance(tmp_path):
    run, sc, every, contacts = synthetic(tmp_path)
    amp = every[1:N + 1]
    assert contacts > 0  # some waves reach the deck
    assert na.main([run, "--scenario", sc]) == 0
    d = np.genfromtxt(os.path.join(run, "airgap_minima.csv"), delimiter=",", names=True, dtype=None, encoding=None)
    assert len(d) == N
    assert np.allclose(d["t"], T * np.arange(1, N + 1), atol=1e-9)
    assert np.allclose(d["clearance"], H - amp, atol=1e-12)
    # P(least <= a): the rank of each wave's least among the N, over N + 1.
    rank = np.argsort(np.argsort(d["clearance"])) + 1
    assert np.allclose(d["probability_below"], rank / (N + 1.0), atol=1e-12)
    rows = {r.split(",")[0]: r.strip().split(",") for r in open(os.path.join(run, "extremes.csv")).readlines()[1:]}
    e = rows["deck.clearance"]
    assert float(e[3]) == pytest.approx(float(np.min(H - amp)), abs=1e-9)       # min
    assert float(e[2]) == pytest.approx(float(H + np.max(every[1:])), abs=1e-9)  # the crests between, at (k - 1/2) T
    assert float(e[5]) == pytest.approx(float(np.mean(np.sort(H - amp)[:N // 3])), abs=1e-9)  # lowest third
    assert int(e[7]) == N and float(e[8]) == pytest.approx(T, rel=1e-3)
    meta = json.load(open(os.path.join(run, "analysis.json")))["air_gap"]["deck"]
    assert meta["contacts"] == contacts and meta["waves"] == N
    assert meta["t_min_s"] == pytest.approx(T * (1 + int(np.argmax(amp))), abs=1e-9)
    assert os.path.getsize(os.path.join(run, "plots", "airgap_exceedance.png")) > 1000


def test_plot_of_the_run(tmp_path):
    run, _, _, contacts = synthetic(tmp_path)
    assert nwt_plot.main(["nwt_plot.py", run]) == 0
    assert os.path.getsize(os.path.join(run, "plots", "airgap.png")) > 1000
    assert len(nwt_airgap.read_contacts(run)["deck"]) == contacts


def test_no_airgap_file_no_air_gap(tmp_path):
    assert nwt_airgap.read_airgap(str(tmp_path)) is None
    assert nwt_airgap.analyse(str(tmp_path), 0.0) is None
