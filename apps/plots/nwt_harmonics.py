#!/usr/bin/env python3
"""First harmonics of gauge records: computed (a run's gauges.csv) against measured.

Fits eta(t) ~ m + sum_{n=1..N} [a_n cos(n w t) + b_n sin(n w t)] by least squares
(numpy.linalg.lstsq) over a window of whole periods and prints the amplitudes
A_n = hypot(a_n, b_n) [mm] of every gauge, and their ratio computed / measured.

    nwt_harmonics.py RUN/gauges.csv --measured data/bar_tank_measured.csv \
        --frequency 0.35 --window 40 --periods 4

The measured file: '#' comment lines, then a header `time,<gauge>...` whose gauge
columns pair with the run's gauge columns in order. Its window is its last
`--periods` periods; the run's ends at `--window` [s] (default: its end). The
frequency of the measured record is fitted by least squares at its first gauge (the
f within 2% of --frequency whose mean and first three harmonics leave the smallest
residual); the run's is --frequency.

    nwt_harmonics.py --period data/bar_tank_measured.csv --frequency 0.35 --periods 4

prints, for every gauge of a measured file, that least-squares frequency over its last
`--periods` periods and over the whole record, and the mean zero up-crossing period
(crossings of the record's mean, interpolated linearly; meaningful where the first
harmonic dominates, so that each period crosses once).

With `--separate X1 X2 --depth H` the first harmonic at the first two gauges (at x = X1
and X2 [m], both in water of depth H [m], the bottom flat between them) is also split
into its incident and reflected waves (Goda & Suzuki 1976): the complex amplitudes
Z_j = a_1 - i b_1 at x_j solve Z_j = a_I exp(-i k x_j) + a_R exp(i k x_j), with k from
omega^2 = g k tanh kh. It prints |a_I|, |a_R| and R = |a_R| / |a_I| for both records, so
that a run can be set to the measured incident wave rather than to one gauge's sum of
incident and reflected waves. Singular where k (X2 - X1) is a multiple of pi.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from nwt_phase import wave_number  # noqa: E402  omega^2 = g k tanh(k h)


def fit(t, eta, f, n):
    """Least-squares coefficients [m, a_1, b_1, ..., a_n, b_n] of
    eta(t) ~ m + sum_k [a_k cos(k w t) + b_k sin(k w t)], w = 2 pi f [unit of eta]."""
    w = 2 * np.pi * f
    cols = [np.ones_like(t)]
    for k in range(1, n + 1):
        cols += [np.cos(k * w * t), np.sin(k * w * t)]
    c, *_ = np.linalg.lstsq(np.column_stack(cols), eta, rcond=None)
    return c


def harmonics(t, eta, f, n):
    """Amplitudes [same unit as eta] of harmonics 1..n of frequency f [Hz]."""
    c = fit(t, eta, f, n)
    return np.hypot(c[1::2], c[2::2])


def complex_first(t, eta, f):
    """Z = a_1 - i b_1 of the first harmonic (eta = Re(Z exp(i w t)) + ...) [unit of eta],
    fitted with the second and third harmonics beside it."""
    c = fit(t, eta, f, 3)
    return c[1] - 1j * c[2]


def separate(t, e1, e2, f, x1, x2, h):
    """(|a_I|, |a_R|) of the first harmonic from two gauges at x1, x2 [m], depth h [m]."""
    k = wave_number(2 * np.pi * f, h)
    if abs(np.sin(k * (x2 - x1))) < 0.1:
        sys.exit(f"nwt_harmonics: k (X2 - X1) = {k * (x2 - x1):.3f} rad is too near a multiple of pi")
    m = np.array([[np.exp(-1j * k * x1), np.exp(1j * k * x1)], [np.exp(-1j * k * x2), np.exp(1j * k * x2)]])
    a_i, a_r = np.linalg.solve(m, [complex_first(t, e1, f), complex_first(t, e2, f)])
    return abs(a_i), abs(a_r)


def read(path):
    """(time, [column per gauge], gauge names) of a CSV with '#' comment lines."""
    with open(path) as f:
        lines = [ln for ln in f if ln.strip() and not ln.startswith("#")]
    names = lines[0].strip().split(",")
    data = np.loadtxt(lines[1:], delimiter=",", ndmin=2)
    return data[:, 0], [data[:, j] for j in range(1, len(names))], names[1:]


def window(t, periods, f, end=None):
    end = t[-1] if end is None else end
    return (t > end - periods / f - 1e-9) & (t <= end + 1e-9)


def residual(t, eta, f, n=3):
    """Sum of squares [unit of eta ^ 2] left by the fit of the mean and n harmonics of f."""
    w = 2 * np.pi * f
    cols = [np.ones_like(t)]
    for k in range(1, n + 1):
        cols += [np.cos(k * w * t), np.sin(k * w * t)]
    a = np.column_stack(cols)
    c, *_ = np.linalg.lstsq(a, eta, rcond=None)
    return float(np.sum((a @ c - eta) ** 2))


def fit_frequency(t, eta, f):
    """The frequency [Hz] within 2% of f whose mean and first three harmonics fit eta by
    least squares with the smallest residual: the best of 401 on the grid, then refined by
    golden-section search between its neighbours to 1e-9 f. (Until 2026-12 this picked the
    largest sum of the squared amplitudes instead, which is not the least-squares fit on a
    window of a non-integer number of periods: 0.3488 Hz where the fit gives 0.3500 Hz.)"""
    grid = np.linspace(0.98 * f, 1.02 * f, 401)
    r = [residual(t, eta, g) for g in grid]
    i = int(np.argmin(r))
    a, b = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    q = (np.sqrt(5) - 1) / 2
    c, d = b - q * (b - a), a + q * (b - a)
    while b - a > 1e-9 * f:
        if residual(t, eta, c) < residual(t, eta, d):
            b, d = d, c
            c = b - q * (b - a)
        else:
            a, c = c, d
            d = a + q * (b - a)
    return 0.5 * (a + b)


def zero_crossing_period(t, eta):
    """Mean zero up-crossing period [s] of eta about its mean, the crossing times
    interpolated linearly: (last - first) / (count - 1); and the count."""
    e = eta - np.mean(eta)
    i = np.where((e[:-1] < 0) & (e[1:] >= 0))[0]
    tc = t[i] - e[i] * (t[i + 1] - t[i]) / (e[i + 1] - e[i])
    return (tc[-1] - tc[0]) / (len(tc) - 1), len(tc)


def print_periods(path, f, periods):
    """The --period report of a measured file."""
    t, e, names = read(path)
    w = window(t, periods, f)
    print(f"{path}: t = {t[0]:.2f}-{t[-1]:.2f} s; least squares (mean + 3 harmonics) and zero up-crossings")
    for g, name in enumerate(names):
        f_win, f_all = fit_frequency(t[w], e[g][w], f), fit_frequency(t, e[g], f)
        tz, n = zero_crossing_period(t, e[g])
        print(f"{name:>6}: last {periods} periods ({t[w][0]:.2f}-{t[w][-1]:.2f} s) {f_win:.5f} Hz, "
              f"whole record {f_all:.5f} Hz; zero up-crossings {tz:.4f} s = {1 / tz:.5f} Hz ({n} crossings)")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("gauges", nargs="?", help="a run's gauges.csv")
    p.add_argument("--measured", help="measured series (see above)")
    p.add_argument("--period", metavar="MEASURED", help="only print the periods of a measured file (see above)")
    p.add_argument("--frequency", type=float, required=True, help="wave frequency [Hz]")
    p.add_argument("--periods", type=int, default=4, help="whole periods in each window")
    p.add_argument("--window", type=float, default=None, help="end of the run's window [s]")
    p.add_argument("--harmonics", type=int, default=3)
    p.add_argument("--separate", type=float, nargs=2, metavar=("X1", "X2"),
                   help="x [m] of the first two gauges: split their first harmonic into incident and reflected")
    p.add_argument("--depth", type=float, default=None, help="water depth [m] at the two gauges (with --separate)")
    a = p.parse_args()
    if a.period is not None:
        if a.frequency <= 0 or a.periods < 1:
            p.error("--frequency and --periods must be positive")
        print_periods(a.period, a.frequency, a.periods)
        return
    if a.gauges is None or a.measured is None:
        p.error("give a run's gauges.csv and --measured (or --period MEASURED)")
    if a.separate is not None and (a.depth is None or a.depth <= 0):
        p.error("--separate needs --depth H > 0 [m]")
    if a.periods < 1 or a.harmonics < 1 or a.frequency <= 0:
        p.error("--periods, --harmonics and --frequency must be positive")
    tr, er, names = read(a.gauges)
    tm, em, mnames = read(a.measured)
    if len(mnames) != len(names):
        sys.exit(f"nwt_harmonics: {len(names)} run gauges, {len(mnames)} measured")
    mw = window(tm, a.periods, a.frequency)
    fm = fit_frequency(tm[mw], em[0][mw], a.frequency)
    mw = window(tm, a.periods, fm)
    rw = window(tr, a.periods, a.frequency, a.window)
    print(f"measured: f = {fm:.4f} Hz fitted, t = {tm[mw][0]:.2f}-{tm[mw][-1]:.2f} s; "
          f"run: f = {a.frequency} Hz, t = {tr[rw][0]:.2f}-{tr[rw][-1]:.2f} s; amplitudes in mm")
    head = " ".join(f"{'A' + str(k) + ' meas':>8} {'A' + str(k) + ' BEM':>8} {'ratio':>6}"
                    for k in range(1, a.harmonics + 1))
    print(f"{'gauge':>6} {head}")
    for g in range(len(names)):
        am = 1e3 * harmonics(tm[mw], em[g][mw], fm, a.harmonics)
        ar = 1e3 * harmonics(tr[rw], er[g][rw], a.frequency, a.harmonics)
        row = " ".join(f"{m:8.2f} {r:8.2f} {r / m:6.3f}" for m, r in zip(am, ar))
        print(f"{names[g]:>6} {row}")
    if a.separate is not None and len(names) >= 2:
        x1, x2 = a.separate
        for label, t, e, w, f in (("measured", tm, em, mw, fm), ("run", tr, er, rw, a.frequency)):
            a_i, a_r = separate(t[w], e[0][w], e[1][w], f, x1, x2, a.depth)
            print(f"{label:>8}: first harmonic at x = {x1:g}, {x2:g} m: incident {1e3 * a_i:.2f} mm, "
                  f"reflected {1e3 * a_r:.2f} mm, R = {a_r / a_i:.3f}")


if __name__ == "__main__":
    main()
