"""Tests of apps/plots/nwt_harmonics.py on synthetic records whose harmonics are known:
python3 -m pytest tests/plots/test_nwt_harmonics.py (ctest: nwt_harmonics_py)."""
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "apps", "plots"))
import nwt_harmonics as nh  # noqa: E402


def test_wavenumber_solves_the_dispersion_relation():
    # The bar's case: T = 2.857 s in 0.8 m of water, kh = 0.67 (docs/validation.md, B3).
    f, h = 0.35, 0.8
    k = nh.wave_number(2 * np.pi * f, h)
    assert (2 * np.pi * f) ** 2 == pytest.approx(9.81 * k * np.tanh(k * h), rel=1e-12)
    assert k * h == pytest.approx(0.67, abs=0.005)


def test_harmonics_of_a_known_series():
    t = np.arange(0.0, 4 / 0.35, 0.05)
    w = 2 * np.pi * 0.35
    eta = 0.003 + 0.02 * np.cos(w * t - 0.4) + 0.005 * np.sin(2 * w * t) + 0.001 * np.cos(3 * w * t + 1.0)
    np.testing.assert_allclose(nh.harmonics(t, eta, 0.35, 3), [0.02, 0.005, 0.001], rtol=0, atol=1e-14)


def test_separation_recovers_incident_and_reflected_waves():
    # eta(x, t) = aI cos(w t - k x + pI) + aR cos(w t + k x + pR) at the bar's gauges 1 and 2,
    # plus a bound second harmonic that the first-harmonic split must ignore.
    f, h, x1, x2 = 0.35, 0.8, 3.04, 9.44
    w = 2 * np.pi * f
    k = nh.wave_number(w, h)
    t = np.arange(40.0, 40.0 + 4 / f, 0.02)
    a_i, a_r = 0.0204, 0.0015

    def eta(x):
        return (a_i * np.cos(w * t - k * x + 0.3) + a_r * np.cos(w * t + k * x - 1.1)
                + 0.001 * np.cos(2 * (w * t - k * x)))

    got_i, got_r = nh.separate(t, eta(x1), eta(x2), f, x1, x2, h)
    assert got_i == pytest.approx(a_i, rel=1e-9)
    assert got_r == pytest.approx(a_r, rel=1e-7)


def test_separation_refuses_gauges_half_a_wavelength_apart():
    f, h = 0.35, 0.8
    half = np.pi / nh.wave_number(2 * np.pi * f, h)
    t = np.arange(0.0, 10.0, 0.05)
    with pytest.raises(SystemExit):
        nh.separate(t, np.cos(t), np.cos(t), f, 1.0, 1.0 + half, h)


def test_fit_frequency_is_the_least_squares_frequency():
    # A record of 0.3503 Hz with a mean and three harmonics over a window that is not a
    # whole number of its periods (the bar's 58.5-69.9 s, 0.1 s samples): the least-squares
    # frequency comes back to 1e-7 of it, and its residual is round-off.
    f0 = 0.3503
    t = np.arange(58.5, 69.9 + 1e-9, 0.1)
    w = 2 * np.pi * f0
    eta = 0.8 + 0.021 * np.cos(w * t - 0.7) + 0.004 * np.cos(2 * w * t + 0.2) + 0.001 * np.sin(3 * w * t)
    f = nh.fit_frequency(t, eta, 0.35)
    assert f == pytest.approx(f0, rel=1e-7)
    assert nh.residual(t, eta, f) < 1e-12


def test_zero_crossing_period_of_a_sine():
    # 2.857 s sampled every 0.05 s over 10-70 s: 21 up-crossings about the mean, the period
    # to the linear interpolation's error (1e-4 s here).
    T = 2.857
    t = np.arange(10.0, 70.0, 0.05)
    tz, n = nh.zero_crossing_period(t, 0.8 + 0.02 * np.sin(2 * np.pi * t / T + 0.3))
    assert n == 21
    assert tz == pytest.approx(T, abs=1e-4)
