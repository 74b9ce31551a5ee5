"""Tests of apps/plots/nwt_analyze.py (`nwt analyze`) on synthetic run folders whose
signals are known: python3 -m pytest tests/plots/test_nwt_analyze.py (ctest: nwt_analyze_py)."""
import json
import math
import os
import struct
import sys
import warnings

import numpy as np
import pytest
import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "plots"))
import nwt_analyze as na  # noqa: E402

# The still-water tank of the synthetic runs: 1 m deep, a flap with a 2 s ramp at 1 Hz.
SCENARIO = {"fluid": {"gravity": 9.81}, "tank": {"length": 9.0, "depth": 1.0},
            "wavemaker": {"type": "flap", "frequency": 1.0, "ramp": 2.0},
            "gauges": [{"name": "g1", "x": 2.0}], "bodies": [{"name": "hull", "position": [4.0, 0.0]}]}


def write_csv(path, t, cols):
    with open(path, "w") as fh:
        fh.write(",".join(["t"] + list(cols)) + "\n")
        for i, ti in enumerate(t):
            fh.write(",".join([f"{ti:.10g}"] + [f"{v[i]:.12g}" for v in cols.values()]) + "\n")


def make_run(tmp, t, gauges, bodies=None, joints=None, scenario=None):
    """A run folder in tmp: gauges.csv (and bodies.csv, joints.csv), summary.json, scenario.yaml."""
    run = tmp / "run"
    run.mkdir()
    write_csv(run / "gauges.csv", t, gauges)
    if bodies:
        write_csv(run / "bodies.csv", t, bodies)
    if joints:
        write_csv(run / "joints.csv", t, joints)
    (run / "summary.json").write_text(json.dumps({"status": "completed", "scenario_file": ""}))
    (tmp / "scenario.yaml").write_text(yaml.safe_dump(scenario or SCENARIO))
    return str(run), str(tmp / "scenario.yaml")


def read_table(path):
    with open(path) as fh:
        lines = fh.readlines()
    head = lines[0].strip().split(",")
    return head, [ln.strip().split(",") for ln in lines[1:]]


def numeric(path):
    """The columns of a numeric table, read as a user would (numpy, names from the first line)."""
    d = np.genfromtxt(path, delimiter=",", names=True, deletechars="")
    return {h: d[h] for h in d.dtype.names}


def test_sine_gives_its_peak_and_variance(tmp_path):
    # a sin(2 pi f0 t + 1), a = 0.02 m, f0 = 0.7031 Hz (between bins), 200 s at dt = 0.01 s, 20 s segments.
    # Parseval: sum_k S_k df = sum w^2 y^2 / sum w^2 per segment (Hann w, y = segment - its mean m).
    # For y a sine of c = 2 f0 T_seg = 28.1 cycles per segment that differs from a^2/2 by the leakage of
    # w^2 = sin^4 at c, |W(c)/W(0)| <= 4 / (pi c (c^2 - 1)(c^2 - 4)) = 7e-8, and by the removed mean,
    # 2 m^2 / a^2 <= 2 / (pi f0 T_seg)^2 = 1.03e-3 (|m| <= a / (pi f0 T_seg)). Tolerance 1.1e-3 (measured 2e-5).
    a, f0, dt = 0.02, 0.7031, 0.01
    t = np.arange(0, 200 + dt / 2, dt)
    run, sc = make_run(tmp_path, t, {"g1": a * np.sin(2 * math.pi * f0 * t + 1.0)})
    assert na.main([run, "--from", "0", "--segment", "20", "--scenario", sc]) == 0
    s = numeric(os.path.join(run, "spectra.csv"))
    df = s["f"][1] - s["f"][0]
    assert df == pytest.approx(0.05, rel=1e-9)
    assert abs(s["f"][np.argmax(s["g1"])] - f0) <= df / 2
    m0 = np.sum(s["g1"]) * df
    assert m0 == pytest.approx(a * a / 2, rel=1.1e-3)
    head, rows = read_table(os.path.join(run, "extremes.csv"))
    e = dict(zip(head, rows[0]))
    assert float(e["significant"]) == pytest.approx(4 * math.sqrt(m0), rel=1e-9)  # 4 sqrt(m0) for a gauge
    assert float(e["significant"]) == pytest.approx(2 * math.sqrt(2) * a, rel=6e-4)  # sqrt of the above
    assert float(e["max"]) == pytest.approx(a, rel=1e-3) and float(e["min"]) == pytest.approx(-a, rel=1e-3)
    meta = json.load(open(os.path.join(run, "analysis.json")))
    assert meta["segment_samples"] == 2000 and meta["window"] == "hann" and meta["units"] == {"g1": "m"}


def test_zero_upcrossings_are_counted_and_peaks_give_the_significant_value(tmp_path):
    # a sin(2 pi f0 t + 1), f0 = 0.7 Hz on [0, 100] s: up-crossings at t_k = (k - 1/(2 pi)) / f0,
    # k = 1..70 (t_70 = 99.77 s, t_71 = 101.2 s): 70, one period 1/f0 apart. A body at 3.5 m
    # moving so: the same count about its mean, and every peak is a above the mean, so the mean of
    # the highest third of the peaks is a (the record is 70 whole periods, so its mean is 3.5 m; sampling
    # at 0.01 s misses a crest by < a (1 - cos(pi f0 dt)) = 2.4e-4 a).
    a, f0, dt = 0.05, 0.7, 0.01
    t = np.arange(0, 100 + dt / 2, dt)
    y = a * np.sin(2 * math.pi * f0 * t + 1.0)
    run, sc = make_run(tmp_path, t, {"g1": y}, bodies={"hull.x": 3.5 + y, "hull.fx": 0 * y, "fixed.y": 0 * y})
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the body at rest: no 0/0 warning either
        assert na.main([run, "--from", "0", "--scenario", sc]) == 0
    head, rows = read_table(os.path.join(run, "extremes.csv"))
    e = {r[0]: dict(zip(head, r)) for r in rows}
    assert set(e) == {"g1", "hull.x", "fixed.y"}  # forces are no dof
    assert e.pop("fixed.y")["upcrossings"] == "0"
    for k in e:
        assert int(e[k]["upcrossings"]) == 70
        assert float(e[k]["tz_s"]) == pytest.approx(1 / f0, rel=1e-4)
    assert float(e["hull.x"]["significant"]) == pytest.approx(a, rel=1e-3)
    assert e["hull.x"]["unit"] == "m" and e["hull.x"]["significant_definition"].startswith("mean of highest")


def test_delayed_double_of_the_gauge_gives_its_transfer_function(tmp_path):
    # x: 40 components of equal amplitude in 0.3-1.5 Hz with random phases (seed 7); the body heave
    # y = 2 x(t - tau), tau = 0.15 s, and a joint moment -x: H = 2 exp(-2 pi i f tau) and -1.
    # A segment of y holds tau / T_seg = 0.6 % of samples that x's segment lacks: that bounds the bias
    # of |H| (tolerance 1 %, measured 0.14 %), of the phase (0.01 rad, measured 6e-4) and of the
    # coherence (>= 1 - 2 tau / T_seg = 0.988; measured 0.9995).
    rng = np.random.default_rng(7)
    fs = np.linspace(0.3, 1.5, 40)
    ph = rng.uniform(0, 2 * math.pi, fs.size)
    dt, tau = 0.05, 0.15
    t = np.arange(0, 400 + dt / 2, dt)

    def sea(tt):
        return 0.01 * np.cos(2 * math.pi * fs[:, None] * tt[None, :] + ph[:, None]).sum(axis=0)

    x = sea(t)
    run, sc = make_run(tmp_path, t, {"g1": x, "g2": 0 * x}, bodies={"hull.y": 2 * sea(t - tau)},
                       joints={"beam.j1.moment": -x, "beam.j1.angle": x})
    assert na.main([run, "--from", "0", "--segment", "25.6", "--reference", "g1", "--scenario", sc]) == 0
    h = numeric(os.path.join(run, "transfer.csv"))
    assert set(h) == {"f", "hull.y.mag", "hull.y.phase_rad", "hull.y.coherence", "beam.j1.moment.mag",
                      "beam.j1.moment.phase_rad", "beam.j1.moment.coherence"}
    band = (h["f"] > 0.4) & (h["f"] < 1.4)
    np.testing.assert_allclose(h["hull.y.mag"][band], 2.0, rtol=1e-2)
    want = np.angle(np.exp(-2j * math.pi * h["f"][band] * tau))
    np.testing.assert_allclose(np.angle(np.exp(1j * (h["hull.y.phase_rad"][band] - want))), 0, atol=1e-2)
    assert np.all(h["hull.y.coherence"][band] > 0.988)
    np.testing.assert_allclose(h["beam.j1.moment.mag"][band], 1.0, rtol=1e-9)
    np.testing.assert_allclose(np.abs(h["beam.j1.moment.phase_rad"][band]), math.pi, atol=1e-9)
    for png in ("spectra.png", "transfer.png"):
        assert os.path.getsize(os.path.join(run, "plots", png)) > 1000


def test_jonswap_target_integrates_to_hs_squared_over_16():
    hs, tp = 0.05, 1.4
    f = np.linspace(1e-3, 30.0, 300001)
    s = na.jonswap(f, hs, tp, 3.3)
    assert np.trapz(s, f) == pytest.approx(hs * hs / 16, rel=1e-4)  # 1.5625e-4 m^2
    assert f[np.argmax(s)] == pytest.approx(1 / tp, abs=2e-4)
    # Pierson-Moskowitz (gamma = 1): int f^-5 exp(-5/4 (fp/f)^4) df = 1 / (5 fp^4), so
    # S(fp) = 5/16 hs^2 tp exp(-5/4) = 3.134e-4 m^2/Hz by hand.
    assert na.jonswap(np.array([1 / tp]), hs, tp, 1.0)[0] == pytest.approx(
        5 / 16 * hs * hs * tp * math.exp(-1.25), rel=1e-8)


def test_jonswap_sea_gives_its_target_and_hs(tmp_path):
    # A linear JONSWAP sea (hs 0.05 m, tp 1.4 s) at the first gauge: 200 components of amplitude
    # a_i = sqrt(2 S(f_i) df_c) on 0.5-3 fp, random phases (seed 3), 1200 s at 0.05 s. Its variance is
    # sum a_i^2 / 2 (the cross terms average out over the record: < 1/(pi df_c T) = 1e-3 each, random
    # in sign): 4 sqrt(m0) within 1 % of that value's, and within 2 % of hs (the tails below 0.5 fp and
    # above 3 fp hold 1.0 % of m0, lowering Hm0 by 0.5 %). The Welch estimate of 60 s segments (39
    # averages) lies on the target from 0.8 to 1.3 fp: a chi^2 estimate of 2 x 39 degrees of freedom
    # scatters by 2 sqrt(1/39) = 32 % per bin at 2 sigma and 7 % over the mean of those 21 bins (random
    # amplitudes; these deterministic ones scatter less: seeds 3-5 measured <= 6 % and <= 1 %). The peak
    # bin lies within 1.5 bins of fp.
    hs, tp, dt = 0.05, 1.4, 0.05
    fc = np.linspace(0.5 / tp, 3.0 / tp, 200)
    dfc = fc[1] - fc[0]
    amp = np.sqrt(2.0 * na.jonswap(fc, hs, tp, 3.3) * dfc)
    ph = np.random.default_rng(3).uniform(0, 2 * math.pi, fc.size)
    t = np.arange(0, 1200 + dt / 2, dt)
    eta = np.zeros_like(t)
    for a, f, p in zip(amp, fc, ph):
        eta += a * np.cos(2 * math.pi * f * t + p)
    sc = dict(SCENARIO, wavemaker={"type": "flap", "signal": "irregular", "spectrum": "jonswap", "hs": hs,
                                   "tp": tp, "gamma": 3.3, "ramp": 0.0})
    run, scf = make_run(tmp_path, t, {"g1": eta}, scenario=sc)
    assert na.main([run, "--segment", "60", "--scenario", scf]) == 0
    meta = json.load(open(os.path.join(run, "analysis.json")))
    assert meta["t_from_s"] == pytest.approx(4.0 / na.group_speed(2 * math.pi / tp, 1.0), abs=dt)  # no ramp
    s = numeric(os.path.join(run, "spectra.csv"))
    df = s["f"][1] - s["f"][0]
    head, rows = read_table(os.path.join(run, "extremes.csv"))
    hm0 = float(dict(zip(head, rows[0]))["significant"])
    assert hm0 == pytest.approx(4 * math.sqrt(np.sum(amp ** 2) / 2), rel=1e-2)
    assert hm0 == pytest.approx(hs, rel=2e-2)
    assert abs(s["f"][np.argmax(s["g1"])] - 1 / tp) <= 1.5 * df
    band = (s["f"] > 0.8 / tp) & (s["f"] < 1.3 / tp)
    ratio = s["g1"][band] / na.jonswap(s["f"][band], hs, tp, 3.3)
    assert np.all(np.abs(ratio - 1) < 0.32) and abs(ratio.mean() - 1) < 0.07
    assert os.path.getsize(os.path.join(run, "plots", "spectra.png")) > 1000


def test_restart_overlap_is_dropped_and_an_uneven_step_resampled():
    t = np.array([0.0, 0.1, 0.2, 0.3, 0.2, 0.3, 0.4])  # a restart from 0.2 s repeats two rows
    d = na.increasing(np.column_stack([t, 10 * t]))
    np.testing.assert_array_equal(d[:, 0], [0.0, 0.1, 0.2, 0.3, 0.4])
    tu, sig, dt, resampled = na.uniform(np.array([0.0, 0.1, 0.25, 0.3]), {"g": np.array([0.0, 1.0, 2.5, 3.0])})
    assert resampled and dt == pytest.approx(0.1) and len(tu) == 4
    np.testing.assert_allclose(sig["g"], 10 * tu)  # linear in t: exact
    assert not na.uniform(np.arange(5) * 0.01, {"g": np.zeros(5)})[3]


def test_default_from_is_the_ramp_plus_the_arrival_at_the_peak_group_speed():
    # Deep water (f_p = 3 Hz in 1 m: k h = 36): c_g = g / (2 omega) = 9.81 / (12 pi) = 0.26021 m/s;
    # the farthest of the gauge (2 m) and the body (4 m) is 4 m away: from = 2 + 4 / 0.26021 s.
    sc = dict(SCENARIO, wavemaker={"type": "flap", "signal": "irregular", "tp": 1 / 3, "ramp": 2.0})
    t0, how = na.default_from(sc)
    assert t0 == pytest.approx(2.0 + 4.0 / (9.81 / (12 * math.pi)), rel=1e-9)
    assert "ramp 2 s" in how
    assert na.default_from(dict(SCENARIO, wavemaker={"type": "none"}))[0] == 0.0
    assert na.default_from(dict(SCENARIO, wavemaker={"type": "flap", "signal": "focused", "tp": 1.0}))[0] == 0.0


def test_spectrum_file_is_the_target(tmp_path):
    p = tmp_path / "s.csv"
    p.write_text("f,S\n0.5,0.001\n1.0,0.004\n1.5,0.002\n")
    sc = {"wavemaker": {"signal": "irregular", "spectrum": "file", "spectrum_file": "s.csv"}}
    f, s = na.spectrum_target(sc, str(tmp_path / "scenario.yaml"))
    np.testing.assert_array_equal(f, [0.5, 1.0, 1.5])
    np.testing.assert_array_equal(s, [0.001, 0.004, 0.002])
    assert na.spectrum_target(SCENARIO, "") is None  # regular: no target


def test_scenario_comes_from_the_checkpoint(tmp_path):
    # A checkpoint file as apps/output/checkpoint_file.h lays it out, with a doubles record first.
    def rec(name, kind, payload, count):
        return struct.pack("<I", len(name)) + name.encode() + kind.encode() + struct.pack("<Q", count) + payload
    text = yaml.safe_dump(dict(SCENARIO, name="from_checkpoint"))
    body = (rec("a.doubles", "d", struct.pack("<3d", 1, 2, 3), 3) + rec("scenario.path", "s", b"/x/s.yaml", 9) +
            rec("scenario.yaml", "s", text.encode(), len(text.encode())))
    t = np.arange(0, 1, 0.1)
    run, _ = make_run(tmp_path, t, {"g1": np.sin(t)})
    os.makedirs(os.path.join(run, "checkpoint"))
    with open(os.path.join(run, "checkpoint", "ckpt_00000010.bin"), "wb") as fh:
        fh.write(b"NWTCKPT1" + struct.pack("<Q", 3) + body + b"NWTCKEND")
    with open(os.path.join(run, "checkpoint", "LATEST"), "w") as fh:
        fh.write("ckpt_00000010.bin\n")
    sc, path = na.load_scenario(run)
    assert sc["name"] == "from_checkpoint" and path == "/x/s.yaml"


@pytest.mark.parametrize("args, says", [
    (["--segment", "0"], "--segment 0 s: must be > 0"),
    (["--segment", "30"], "--segment 30 s: must lie in"),
    (["--reference", "g9"], "--reference g9: no such gauge"),
    (["--from", "19.99"], "--from 19.99 s"),
    (["--from", "nan"], "--from nan"),
])
def test_bad_arguments_exit_2_naming_the_value(tmp_path, capsys, args, says):
    t = np.arange(0, 20.001, 0.01)
    run, sc = make_run(tmp_path, t, {"g1": np.sin(t)})
    with pytest.raises(SystemExit) as e:
        na.main([run, "--scenario", sc, "--from", "0"] + args)
    assert e.value.code == 2
    assert says in capsys.readouterr().err


def test_folder_that_is_no_run_exits_2(tmp_path, capsys):
    for run, says in ((tmp_path / "missing", "no such folder"), (tmp_path, "no gauges.csv")):
        with pytest.raises(SystemExit) as e:
            na.main([str(run)])
        assert e.value.code == 2 and says in capsys.readouterr().err


def test_scenario_that_is_no_yaml_mapping_exits_2(tmp_path, capsys):
    t = np.arange(0, 20.001, 0.01)
    run, _ = make_run(tmp_path, t, {"g1": np.sin(t)})
    for text in ("wavemaker: [unclosed\n", "- a list\n"):
        (tmp_path / "bad.yaml").write_text(text)
        with pytest.raises(SystemExit) as e:
            na.main([run, "--scenario", str(tmp_path / "bad.yaml")])
        assert e.value.code == 2 and "bad.yaml" in capsys.readouterr().err


def test_default_segment_is_the_record_over_4_5_at_most_32_over_fp(tmp_path):
    # 1 Hz in SCENARIO: 32 s at most; 200 s from 0: min(200 / 4.5, 32) = 32 s; 100 s: 22.2 s.
    for end, want in ((200.0, 32.0), (100.0, 100.0 / 4.5)):
        t = np.arange(0, end + 0.005, 0.01)
        sub = tmp_path / f"r{end:g}"
        sub.mkdir()
        run, sc = make_run(sub, t, {"g1": np.sin(2 * math.pi * t)})
        assert na.main([run, "--from", "0", "--scenario", sc]) == 0
        meta = json.load(open(os.path.join(run, "analysis.json")))
        assert meta["segment_s"] == pytest.approx(want, abs=0.005)
