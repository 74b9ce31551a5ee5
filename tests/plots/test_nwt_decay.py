"""Tests of apps/plots/nwt_decay.py (`nwt analyze --decay`) on decays integrated here from the
model it fits, (M + A) x'' + B1 x' + B2 x'|x'| + C x = 0, whose coefficients are known:
python3 -m pytest tests/plots/test_nwt_decay.py (ctest: nwt_decay_py)."""
import json
import math
import os
import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "plots"))
import nwt_analyze as na  # noqa: E402
import nwt_decay as nd  # noqa: E402

# A roll decay like the seed hull's: I + A = 24.3 kg m^2/m, C = 211.9 N m/rad (w0 = 2.953 rad/s).
INERTIA, C = 24.3, 211.9


def decay(B1, B2, x0, offset=0.0, T=40.0, dt=0.01):
    """t, x(t) + offset of the model from rest at x0 (RK45 to 1e-12, sampled every dt)."""
    def f(_, y):
        return [y[1], -(B1 * y[1] + B2 * y[1] * abs(y[1]) + C * y[0]) / INERTIA]

    t = np.arange(0.0, T + 0.5 * dt, dt)
    s = solve_ivp(f, (0.0, T), [x0, 0.0], t_eval=t, rtol=1e-12, atol=1e-14, method="DOP853")
    return t, s.y[0] + offset


def write_run(tmp, t, x):
    run = tmp / "run"
    run.mkdir()
    with open(run / "bodies.csv", "w") as fh:
        fh.write("t,hull.x,hull.y,hull.roll,hull.fx\n")
        for ti, xi in zip(t, x):
            fh.write(f"{ti:.10g},5,0,{xi:.12g},0\n")
    (run / "gauges.csv").write_text("t,g\n0,0\n")
    (run / "summary.json").write_text(json.dumps({"status": "completed", "scenario_file": ""}))
    return str(run)


# Both fits give B1 and B2 back, B1 within 1 % of the equivalent damping at the first amplitude
# B_eq(x0) = B1 + (8 / 3 pi) w0 x0 B2 and B2 within 1 % for equivalent damping ratios up to 7 %;
# w0 within 0.1 %. The Froude method is exact to first order in the damping only: a half cycle's
# decrement against its mean amplitude is biased by O((dphi / phi_m)^2), which at zeta_eq 0.15
# (dphi / phi_m = 0.45) makes B2 3 % low (Froude) and 1.6 % (equivalent linear): 4 % there.
@pytest.mark.parametrize("B1,B2,x0,tol", [(2.0, 0.0, 0.1, 0.01), (2.0, 30.0, 0.1, 0.01), (1.0, 20.0, 0.1, 0.01),
                                          (3.0, 15.0, 0.05, 0.01), (6.0, 60.0, 0.1, 0.04), (0.5, 80.0, 0.1, 0.04)])
def test_fits_give_back_the_coefficients(B1, B2, x0, tol):
    t, x = decay(B1, B2, x0)
    r = nd.analyse(t, x, 0.0, stiffness=C, body_inertia=20.0)
    w0 = math.sqrt(C / INERTIA)
    beq = B1 + 8.0 / (3.0 * math.pi) * w0 * x0 * B2
    assert r["omega0_rad_s"] == pytest.approx(w0, rel=1e-3)
    assert r["inertia_total"] == pytest.approx(INERTIA, rel=2e-3)
    assert r["inertia_added"] == pytest.approx(INERTIA - 20.0, rel=1e-2)
    for fit in ("froude", "equivalent_linear"):
        assert r[fit]["B1"] == pytest.approx(B1, abs=0.01 * beq), fit
        assert r[fit]["B2"] == pytest.approx(B2, rel=tol, abs=1e-3), fit
    assert r["froude"]["zeta1"] == pytest.approx(B1 / (2 * w0 * INERTIA), abs=0.01 * beq / (2 * w0 * INERTIA))


# The equilibrium (a heel of 0.0657 rad) is found from the smoothness of the amplitudes to
# 1e-5 rad, and the coefficients are as good as with it given.
def test_equilibrium_is_estimated():
    t, x = decay(2.0, 30.0, 0.035, offset=0.065755)
    e = nd.estimate_equilibrium(t, x)
    assert e == pytest.approx(0.065755, abs=1e-5)
    r = nd.analyse(t, x, e, stiffness=C)
    assert r["froude"]["B1"] == pytest.approx(2.0, rel=0.02)
    assert r["froude"]["B2"] == pytest.approx(30.0, rel=0.05)


# The script: decay.csv (one row an extremum), decay.json and plots/decay.png; without a
# stiffness only a, b, zeta and w0; a body that is not there and a record without extrema exit 2.
def test_script_writes_tables_and_plot(tmp_path, capsys):
    t, x = decay(2.0, 30.0, 0.1)
    run = write_run(tmp_path, t, x)
    assert na.main([run, "--decay", "roll", "--stiffness", str(C), "--equilibrium", "0"]) == 0
    j = json.load(open(os.path.join(run, "decay.json")))
    assert j["body"] == "hull" and j["column"] == "hull.roll" and j["units"]["B2"] == "N m s^2/rad^2"
    assert j["froude"]["B2"] == pytest.approx(30.0, rel=0.02)
    head = open(os.path.join(run, "decay.csv")).readline().strip()
    assert head == "n,t_s,extremum_rad,next_extremum_rad,amplitude_rad,phi_m_rad,dphi_rad,zeta,B_eq"
    assert os.path.getsize(os.path.join(run, "plots", "decay.png")) > 1000
    assert na.main([run, "--decay", "roll", "--equilibrium", "0"]) == 0
    j = json.load(open(os.path.join(run, "decay.json")))
    assert "B1" not in j["froude"] and j["froude"]["a"] > 0
    with pytest.raises(SystemExit) as e:
        na.main([run, "--decay", "roll", "--body", "nope"])
    assert e.value.code == 2
    assert "no column nope.roll" in capsys.readouterr().err
    with pytest.raises(SystemExit) as e:
        na.main([run, "--decay", "roll", "--stiffness", "-1"])
    assert e.value.code == 2
    (tmp_path / "flat").mkdir()
    flat = write_run(tmp_path / "flat", t, 0 * t)
    with pytest.raises(SystemExit) as e:
        na.main([flat, "--decay", "heave"])
    assert e.value.code == 2
