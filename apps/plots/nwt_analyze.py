#!/usr/bin/env python3
"""nwt analyze: spectra, transfer functions and extremes of a run folder (docs/waves.md,
"What nwt analyze computes").

usage: nwt_analyze.py RUN [--from T] [--reference NAME] [--segment S] [--scenario FILE]
       nwt_analyze.py RUN --decay {sway,heave,roll} [--body NAME] [--stiffness C] [--from T] ...
       (the decay of one body dof instead: nwt_decay.py)

Signals: every gauge of gauges.csv [m], every body dof of bodies.csv (<body>.x, .y [m],
.roll [rad]) and every joint moment of joints.csv (<joint>.moment [N m]), over
[--from, end of the record]. Writes into RUN:
  spectra.csv    f [Hz] and the one-sided PSD of every signal [unit^2/Hz]: Welch, Hann
                 window, segments of --segment S [s] overlapping by half, the mean of each
                 segment removed; integral S df (rectangle rule) = the record's variance;
  transfer.csv   f [Hz] and, for every body dof and joint moment y, H = S_xy / S_xx from the
                 reference gauge x: |H| [unit/m], phase [rad] in (-pi, pi] (a response that
                 lags the gauge by tau has phase -2 pi f tau) and the coherence
                 |S_xy|^2 / (S_xx S_yy) [-];
  extremes.csv   per signal: max, min, mean, the significant value (4 sqrt(m0) for a gauge;
                 the mean of the highest third of the peaks above the mean otherwise), the
                 number of zero up-crossings about the mean and their mean period [s];
  analysis.json  the window, the segment, the reference and how --from was chosen;
  plots/spectra.png, plots/transfer.png;
  with airgap.csv (a run with beams, nwt_airgap.py): airgap_minima.csv (the least air gap of
                 every wave and P(least <= it)), a <beam>.clearance row of extremes.csv,
                 analysis.json's air_gap, plots/airgap_exceedance.png.
Defaults: --from = ramp + x_max / c_g(f_p), the end of the ramp plus the travel time at
the linear group speed of the peak frequency (1/tp, or wavemaker.frequency) from the paddle
at x = 0 to the farthest gauge or body; --segment = the record / 4.5 (8 half-overlapping
segments), at most 32 / f_p (32 bins from 0 to f_p: more averages in a long record);
--reference = the first gauge. A focused group is analysed from 0. The scenario: --scenario
FILE (a resolved one, as `nwt check` prints), else the one saved in RUN/checkpoint/LATEST,
else summary.json's scenario_file. Exit codes: 0 ok, 2 bad arguments or a run folder without gauges.csv and
summary.json (the message names the value).
"""
import argparse
import json
import math
import os
import re
import struct
import sys

import numpy as np
import yaml
from scipy import integrate, signal

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import nwt_decay  # noqa: E402
from nwt_phase import group_speed  # noqa: E402
from nwt_plot import read_csv  # noqa: E402
import nwt_airgap  # noqa: E402

G = 9.81  # [m/s^2] when the scenario does not say


class InputError(Exception):
    """Bad input: exit code 2 with the message."""


# ---------------------------------------------------------------- the run folder


def read_checkpoint_scenario(path):
    """The records 'scenario.yaml' and 'scenario.path' (text) of an nwt checkpoint file
    (layout: apps/output/checkpoint_file.h), or None when the file is not one or is damaged."""
    with open(path, "rb") as fh:
        b = fh.read()
    if b[:8] != b"NWTCKPT1":
        return None
    out, pos, size = {}, 16, {"d": 8, "i": 8, "s": 1}
    try:
        for _ in range(struct.unpack_from("<Q", b, 8)[0]):
            (n,) = struct.unpack_from("<I", b, pos)
            name, kind = b[pos + 4:pos + 4 + n].decode(), chr(b[pos + 4 + n])
            (m,) = struct.unpack_from("<Q", b, pos + 5 + n)
            pos += 13 + n
            if kind == "s":
                out[name] = b[pos:pos + m].decode()
            pos += m * size.get(kind, 8)
    except (struct.error, IndexError, UnicodeDecodeError):
        return None
    return out.get("scenario.yaml"), out.get("scenario.path", "")


def load_scenario(run, path=None):
    """(scenario dict, its file [for relative paths]) of the run: `path`, else the scenario of
    RUN/checkpoint/LATEST, else summary.json's scenario_file; ({}, '') when none is found.
    Raises InputError for a file that is no YAML mapping."""
    text, origin = None, ""
    if path:
        if not os.path.isfile(path):
            raise InputError(f"--scenario {path}: no such file")
        origin = path
    else:
        latest = os.path.join(run, "checkpoint", "LATEST")
        if os.path.isfile(latest):
            with open(latest) as fh:
                ck = os.path.join(run, "checkpoint", fh.read().strip())
            got = read_checkpoint_scenario(ck) if os.path.isfile(ck) else None
            if got and got[0]:
                text, origin = got
        if text is None:
            try:
                with open(os.path.join(run, "summary.json")) as fh:
                    origin = json.load(fh).get("scenario_file", "")
            except ValueError as e:
                raise InputError(f"RUN {run}: summary.json is no JSON ({e})") from None
            if not origin or not os.path.isfile(origin):
                return {}, ""
    try:
        if text is None:
            with open(origin) as fh:
                text = fh.read()
        sc = yaml.safe_load(text) or {}
    except yaml.YAMLError as e:
        raise InputError(f"scenario {origin}: {e}") from None
    if not isinstance(sc, dict):
        raise InputError(f"scenario {origin}: not a YAML mapping")
    return sc, origin


def unit_of(name):
    """The unit of a signal column: gauges [m], body x, y [m], roll [rad], moments [N m]."""
    if name.endswith(".roll"):
        return "rad"
    if name.endswith(".moment"):
        return "N m"
    return "m"


def load_signals(run):
    """(t [s], {name: values}, gauge names, response names) of a run folder: the gauges,
    the body dofs (.x, .y, .roll) and the joint moments, on the time rows of gauges.csv."""
    if not os.path.isdir(run):
        raise InputError(f"RUN {run}: no such folder")
    for need in ("gauges.csv", "summary.json"):
        if not os.path.isfile(os.path.join(run, need)):
            raise InputError(f"RUN {run}: no {need} (not an nwt run folder)")
    try:
        tables = {n: read_csv(os.path.join(run, n + ".csv")) for n in ("gauges", "bodies", "joints")}
    except ValueError as e:
        raise InputError(str(e)) from None
    head, rows = tables["gauges"]
    if len(head) < 2 or len(rows) < 2:
        raise InputError(f"RUN {run}: gauges.csv has no gauge or fewer than 2 rows")
    g = increasing(np.array(rows))
    more = {n: (tables[n][0], increasing(np.array(tables[n][1])))
            for n in ("bodies", "joints") if tables[n] is not None and tables[n][1]}
    g = g[g[:, 0] <= min([g[-1, 0]] + [d[-1, 0] for _, d in more.values()])]  # the rows all files hold
    if len(g) < 2:
        raise InputError(f"RUN {run}: fewer than 2 rows of increasing time that every CSV holds")
    t, sig = g[:, 0], {h: g[:, i] for i, h in enumerate(head) if i}
    gauges, responses = list(sig), []
    for name, pick in (("bodies", r"\.(x|y|roll)$"), ("joints", r"\.moment$")):
        if name not in more:
            continue
        h, d = more[name]
        for i, c in enumerate(h):
            if i and re.search(pick, c):
                sig[c] = np.interp(t, d[:, 0], d[:, i])  # same rows as gauges.csv (a no-op on them)
                responses.append(c)
    return t, sig, gauges, responses


def increasing(d):
    """The rows of a table (time in column 0) whose time is above every earlier one."""
    return d[np.concatenate(([True], d[1:, 0] > np.maximum.accumulate(d[:, 0])[:-1]))]


def uniform(t, sig):
    """The rows on a uniform time grid, resampled linearly where the step varies by more
    than 1e-6 of its median. Returns (t, sig, dt [s], resampled?)."""
    dt = float(f"{np.median(np.diff(t)):.12g}")  # the output step, without the rounding of t
    if np.max(np.abs(np.diff(t) - dt)) <= 1e-6 * dt:
        return t, sig, dt, False
    tu = t[0] + dt * np.arange(int(math.floor((t[-1] - t[0]) / dt + 1e-9)) + 1)
    return tu, {k: np.interp(tu, t, v) for k, v in sig.items()}, dt, True


# ---------------------------------------------------------------- the sea asked for


def spectrum_target(sc, base):
    """(f [Hz], S [m^2/Hz]) of the scenario's irregular/focused sea at the paddle, or None:
    JONSWAP / Pierson-Moskowitz scaled so that m0 = hs^2/16, or the CSV of spectrum_file."""
    w = sc.get("wavemaker") or {}
    if w.get("signal", "regular") not in ("irregular", "focused"):
        return None
    kind = w.get("spectrum", "jonswap")
    if kind == "file":
        p = str(w.get("spectrum_file", ""))
        if not os.path.isabs(p) and base:
            p = os.path.join(os.path.dirname(os.path.abspath(base)), p)
        d = np.genfromtxt(p, delimiter=",", comments="#", ndmin=2)  # a header row reads as NaN
        d = d[np.isfinite(d[:, :2]).all(axis=1)]
        return d[:, 0], d[:, 1]
    hs, tp = float(w["hs"]), float(w["tp"])
    gamma = float(w.get("gamma", 3.3)) if kind == "jonswap" else 1.0
    f = np.linspace(0.2 / tp, 5.0 / tp, 2000)
    return f, jonswap(f, hs, tp, gamma, float((sc.get("fluid") or {}).get("gravity", G)))


def jonswap(f, hs, tp, gamma=3.3, g=G):
    """JONSWAP S(f) [m^2/Hz] = alpha g^2 (2 pi)^-4 f^-5 exp(-5/4 (fp/f)^4) gamma^r,
    r = exp(-(f - fp)^2 / (2 sigma^2 fp^2)), sigma = 0.07 (f <= fp) or 0.09, fp = 1/tp [Hz];
    alpha such that m0 = int_0^inf S df = hs^2/16 (hs [m], tp [s]); gamma = 1: Pierson-Moskowitz."""
    fp = 1.0 / tp

    def shape(x):
        x = np.asarray(x, dtype=float)
        out = np.zeros_like(x)
        p = x > 0
        s = np.where(x[p] <= fp, 0.07, 0.09)
        r = np.exp(-((x[p] - fp) ** 2) / (2.0 * s * s * fp * fp))
        out[p] = g * g * (2 * math.pi) ** -4 * x[p] ** -5 * np.exp(-1.25 * (fp / x[p]) ** 4) * gamma ** r
        return out

    def one(x):
        return float(shape(np.array([x]))[0])

    m0 = sum(integrate.quad(one, a, b, limit=200)[0] for a, b in ((0.0, fp), (fp, 10.0 * fp), (10.0 * fp, np.inf)))
    return hs * hs / 16.0 / m0 * shape(f)


def peak_frequency(sc):
    """The frequency [Hz] of the asked sea: 1/tp for an irregular or focused signal, else
    wavemaker.frequency; None when the wavemaker does not move or the scenario gives neither."""
    w = sc.get("wavemaker") or {}
    if w.get("type", "flap") == "none":
        return None
    if w.get("signal", "regular") in ("irregular", "focused") and w.get("tp"):
        return 1.0 / float(w["tp"])
    return float(w["frequency"]) if w.get("frequency") else None


def default_from(sc):
    """(t [s], how) of the default --from: ramp + x_max / c_g(f_p), x_max the farthest gauge
    or body from the paddle at x = 0; 0 for a focused group (a transient) or a wavemaker at
    rest; the ramp alone without a peak frequency."""
    w, g = sc.get("wavemaker") or {}, float((sc.get("fluid") or {}).get("gravity", G))
    ramp = float(w.get("ramp", 2.0))
    if w.get("type", "flap") == "none":
        return 0.0, "the wavemaker does not move: from the start"
    if w.get("signal", "regular") == "focused":
        return 0.0, "a focused group is a transient: the whole record"
    fp = peak_frequency(sc)
    if fp is None:
        return ramp, f"the end of the ramp ({ramp:g} s; no peak frequency in the scenario)"
    depth = float((sc.get("tank") or {}).get("depth", 1.0))
    xs = [float(x["x"]) for x in sc.get("gauges") or []]
    xs += [float(b.get("position", [0, 0])[0]) for b in sc.get("bodies") or []]
    x = max(xs + [0.0])
    cg = group_speed(2 * math.pi * fp, depth, g)
    return ramp + x / cg, (f"ramp {ramp:g} s + arrival at x = {x:g} m with c_g({fp:.4g} Hz) = {cg:.4g} m/s "
                           f"in {depth:g} m of water")


# ---------------------------------------------------------------- estimates


def welch_args(fs, n):
    return dict(fs=fs, window="hann", nperseg=n, noverlap=n // 2, detrend="constant")


def extremes(x, is_elevation, m0, dt):
    """Max, min, mean, significant value, zero up-crossings about the mean and their mean
    period [s] (NaN with fewer than 2) of one record. Significant: 4 sqrt(m0) for an
    elevation; else the mean of the highest third of the peaks (the largest x - mean
    between two up-crossings). A record constant to 1e-12 of its size (a fixed body, in the
    CSV's 10 digits) has no crossings."""
    y = x - x.mean()
    flat = np.ptp(x) <= 1e-12 * max(1.0, float(np.max(np.abs(x))))
    up = np.array([], dtype=int) if flat else np.nonzero((y[:-1] < 0) & (y[1:] >= 0))[0]
    tc = (up + (-y[up]) / (y[up + 1] - y[up])) * dt  # linear interpolation of each crossing
    tz = (tc[-1] - tc[0]) / (len(tc) - 1) if len(tc) > 1 else float("nan")
    if is_elevation:
        sig = 4.0 * math.sqrt(m0)
    else:
        peaks = np.sort([y[a:b + 1].max() for a, b in zip(up[:-1], up[1:])])[::-1]
        n3 = len(peaks) // 3
        sig = float(peaks[:n3].mean()) if n3 else float("nan")
    return dict(max=float(x.max()), min=float(x.min()), mean=float(x.mean()), significant=sig,
                upcrossings=int(len(up)), tz=float(tz))


def analyse(t, sig, gauges, responses, reference, segment):
    """Welch spectra, transfer functions from `reference` and extremes. Returns
    (f, {name: S}, {name: (H, coherence)}, {name: extremes dict}, samples per segment)."""
    dt = t[1] - t[0]
    n = int(round(segment / dt))
    kw = welch_args(1.0 / dt, n)
    spectra = {}
    for k, v in sig.items():
        f, spectra[k] = signal.welch(v, scaling="density", **kw)
    df = f[1] - f[0]
    x = sig[reference]
    transfer = {}
    for k in responses:
        with np.errstate(divide="ignore", invalid="ignore"):  # a response at rest: coherence 0/0 = NaN
            _, pxy = signal.csd(x, sig[k], **kw)
            _, coh = signal.coherence(x, sig[k], **kw)
            transfer[k] = (pxy / spectra[reference], coh)
    ext = {k: extremes(v, k in gauges, float(np.sum(spectra[k]) * df), dt) for k, v in sig.items()}
    return f, spectra, transfer, ext, n


# ---------------------------------------------------------------- writing


def fmt(v):
    return "nan" if not np.isfinite(v) else f"{v:.10g}"


def write_table(path, header, rows):
    with open(path, "w") as fh:
        fh.write(",".join(header) + "\n")
        for r in rows:
            fh.write(",".join(r) + "\n")


def numeric_rows(columns):
    return [[fmt(v) for v in r] for r in np.column_stack(columns)]


def write_tables(run, f, spectra, transfer, ext, gauges, meta):
    """spectra.csv, transfer.csv, extremes.csv and analysis.json (meta, with the units and
    the definitions) in `run`."""
    names = list(spectra)
    write_table(os.path.join(run, "spectra.csv"), ["f"] + names, numeric_rows([f] + [spectra[k] for k in names]))
    cols, head = [f], ["f"]
    for k, (h, coh) in transfer.items():
        cols += [np.abs(h), np.angle(h), coh]
        head += [f"{k}.mag", f"{k}.phase_rad", f"{k}.coherence"]
    write_table(os.path.join(run, "transfer.csv"), head, numeric_rows(cols))
    rows = []
    for k, e in ext.items():
        kind = "4 sqrt(m0)" if k in gauges else "mean of highest 1/3 peaks above mean"
        rows.append([k, unit_of(k)] + [fmt(e[c]) for c in ("max", "min", "mean", "significant")] +
                    [kind, str(e["upcrossings"]), fmt(e["tz"])])
    write_table(os.path.join(run, "extremes.csv"), ["signal", "unit", "max", "min", "mean", "significant",
                "significant_definition", "upcrossings", "tz_s"], rows)
    meta = dict(meta, units={k: unit_of(k) for k in names},
                spectra="one-sided PSD [unit^2/Hz] of each signal, f [Hz]; m0 = sum S df",
                transfer=(f"H = S_xy / S_xx, x = gauge {meta['reference']} [m], y = the response: mag [unit/m], "
                          "phase_rad in (-pi, pi] (a lag tau gives -2 pi f tau), coherence |S_xy|^2/(S_xx S_yy) [-]"))
    with open(os.path.join(run, "analysis.json"), "w") as fh:
        json.dump(meta, fh, indent=2, sort_keys=True)


# ---------------------------------------------------------------- plots


def plotted(names):
    """Signals drawn: all but the links of the beams (<beam>.linkN.*)."""
    return [k for k in names if not re.search(r"\.link\d+\.", k)]


def groups(names):
    """(title, unit, names): translations, rolls, joint moments."""
    out = [("translations x, y", "m", [k for k in names if re.search(r"\.(x|y)$", k)]),
           ("roll", "rad", [k for k in names if k.endswith(".roll")]),
           ("joint moments", "N m", [k for k in names if k.endswith(".moment")])]
    return [g for g in out if g[2]]


def f_limit(f, s, fp):
    """Upper frequency of the plots [Hz]: 3 f_p, else 1.5 x where 99.5 % of m0 lies."""
    if fp:
        return min(f[-1], 3.0 * fp)
    c = np.cumsum(s)
    return min(f[-1], 1.5 * f[np.searchsorted(c, 0.995 * c[-1])]) if c[-1] > 0 else f[-1]


def plot_spectra(plt, out, f, spectra, gauges, responses, target, fp, fmax, note):
    gs = groups(plotted(responses))
    fig, axes = plt.subplots(1 + len(gs), 1, figsize=(8, 2.8 * (1 + len(gs))), squeeze=False)
    ax = axes[0, 0]
    for k in gauges:
        ax.plot(f, spectra[k], label=k)
    if target is not None:
        ax.plot(target[0], target[1], "k--", label=f"target ({gauges[0]})")
    elif fp:
        ax.axvline(fp, color="k", ls=":", lw=0.8, label=f"wavemaker {fp:g} Hz")
    ax.set_ylabel("S [m^2/Hz]")
    ax.set_title("gauges")
    for ax, (title, unit, names) in zip(axes[1:, 0], gs):
        for k in names:
            ax.plot(f, spectra[k], label=k)
        ax.set_ylabel(f"S [{squared(unit)}/Hz]")
        ax.set_title(title)
    for ax in axes[:, 0]:
        ax.set_xlim(0, fmax)
        ax.legend(fontsize=7, ncol=3)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("f [Hz]")
    fig.suptitle(note, fontsize=7, wrap=True)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def squared(unit):
    return f"({unit})^2" if " " in unit else f"{unit}^2"


def plot_transfer(plt, out, f, transfer, reference, sxx, fmax):
    """|H|, phase and coherence where the reference gauge holds energy, S_xx >= 1 % of its peak."""
    gs = groups(plotted(list(transfer)))
    fig, axes = plt.subplots(3, max(1, len(gs)), figsize=(4.5 * max(1, len(gs)), 8), squeeze=False)
    hide = (sxx < 0.01 * sxx.max()) | (f > fmax)
    for j, (title, unit, names) in enumerate(gs):
        for k in names:
            h, coh = (np.where(hide, np.nan, v) for v in transfer[k])
            axes[0, j].plot(f, np.abs(h), ".-", label=k)
            axes[1, j].plot(f, np.angle(h), ".-", label=k)
            axes[2, j].plot(f, coh, ".-", label=k)
        axes[0, j].set_title(f"{title} / {reference} (where S_{reference} >= 1 % of its peak)", fontsize=9)
        axes[0, j].set_ylabel(f"|H| [{unit}/m]")
        axes[1, j].set_ylabel("phase [rad]")
        axes[2, j].set_ylabel("coherence [-]")
        axes[2, j].set_ylim(0, 1.05)
        axes[2, j].set_xlabel("f [Hz]")
        axes[0, j].legend(fontsize=7)
    for ax in axes.ravel():
        ax.set_xlim(0, fmax)
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


# ---------------------------------------------------------------- main


def parse(argv):
    ap = argparse.ArgumentParser(prog="nwt analyze", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", metavar="RUN", help="the output folder of nwt run")
    ap.add_argument("--from", dest="t_from", type=float, metavar="T", help="start of the analysed record [s]")
    ap.add_argument("--reference", metavar="NAME", help="the gauge of the transfer functions (default: the first)")
    ap.add_argument("--segment", type=float, metavar="S", help="Welch segment length [s] (default: record / 4.5, at most 32 / f_p)")
    ap.add_argument("--scenario", metavar="FILE", help="the run's scenario (default: its checkpoint's)")
    d = ap.add_argument_group("decay tests (nwt_decay.py; docs/waves.md, \"Decay tests\")")
    d.add_argument("--decay", choices=sorted(nwt_decay.DOFS), help="fit w0, zeta, B1 and B2 of a free decay of this dof")
    d.add_argument("--body", metavar="NAME", help="the body of the decay (default: the first)")
    d.add_argument("--stiffness", type=float, metavar="C", help="its restoring stiffness [N/m^2 or N m/rad per metre]")
    d.add_argument("--stiffness-source", help=argparse.SUPPRESS)
    d.add_argument("--mass", type=float, metavar="M", help="the body's own mass or inertia of the dof (for the added part)")
    d.add_argument("--equilibrium", type=float, metavar="X", help="the level it decays about (default: estimated)")
    d.add_argument("--min-amplitude", type=float, default=0.05, metavar="F",
                   help="half cycles used while above F times the first (default 0.05)")
    d.add_argument("--skip", type=int, default=4, metavar="N", help="half cycles left out at the start (default 4)")
    a = ap.parse_args(argv)
    for name, v in (("--stiffness", a.stiffness), ("--mass", a.mass), ("--min-amplitude", a.min_amplitude)):
        if v is not None and not (math.isfinite(v) and v > 0):
            ap.error(f"{name} {v}: must be a finite number > 0")
    if a.skip < 0:
        ap.error(f"--skip {a.skip}: must be >= 0")
    for name, v in (("--from", a.t_from), ("--segment", a.segment)):
        if v is not None and not math.isfinite(v):
            ap.error(f"{name} {v}: give a finite number of seconds")
    if a.segment is not None and a.segment <= 0:
        ap.error(f"--segment {a.segment:g} s: must be > 0")
    return ap, a


def window(ap, a, t, sc):
    """(t0 [s], segment [s], note) of the analysed record (default segment: the record / 4.5,
    at most 32 / f_p); ap.error (exit 2) when it does not fit."""
    t0, how = (a.t_from, "--from given") if a.t_from is not None else default_from(sc)
    dt = t[1] - t[0]
    if t0 > t[-1] - 16 * dt:
        ap.error(f"--from {t0:g} s ({how}): the record ends at {t[-1]:g} s; give an earlier --from "
                 "(at least 16 steps before the end)")
    length = t[-1] - max(t0, t[0])
    fp = peak_frequency(sc)
    seg = a.segment if a.segment is not None else min(length / 4.5, 32.0 / fp if fp else math.inf)
    if seg > length + 0.5 * dt or seg < 4 * dt:
        ap.error(f"--segment {seg:g} s: must lie in [{4 * dt:g}, {length:g}] s (4 steps to the record "
                 f"from {max(t0, t[0]):g} s)")
    return max(t0, t[0]), seg, how


def main(argv):
    ap, a = parse(argv)
    if a.decay:
        return nwt_decay.run_decay(ap, a, read_csv)
    try:
        t, sig, gauges, responses = load_signals(a.run)
        sc, base = load_scenario(a.run, a.scenario)
    except InputError as e:
        ap.error(str(e))
    ref = a.reference if a.reference is not None else gauges[0]
    if ref not in gauges:
        ap.error(f"--reference {ref}: no such gauge (gauges: {', '.join(gauges)})")
    t, sig, dt, resampled = uniform(t, sig)
    t0, seg, how = window(ap, a, t, sc)
    sel = t >= t0 - 1e-9 * dt
    f, spectra, transfer, ext, n = analyse(t[sel], {k: v[sel] for k, v in sig.items()}, gauges, responses,
                                           ref, seg)
    fp = peak_frequency(sc)
    note = (f"Welch, Hann window, segment {n * dt:g} s ({n} samples, 50 % overlap, mean removed), df = "
            f"{f[1] - f[0]:.6g} Hz, record {t[sel][0]:g} to {t[-1]:g} s (from: {how}), dt = {dt:g} s" +
            (" (resampled to a uniform step)" if resampled else ""))
    meta = dict(t_from_s=float(t[sel][0]), t_end_s=float(t[-1]), from_note=how, segment_s=float(f"{n * dt:.12g}"),
                segment_samples=n, overlap=0.5, window="hann", df_hz=float(f[1] - f[0]), dt_s=dt,
                reference=ref, resampled=resampled, peak_frequency_hz=fp, window_note=note)
    write_tables(a.run, f, spectra, transfer, ext, gauges, meta)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(os.path.join(a.run, "plots"), exist_ok=True)
    fmax = f_limit(f, spectra[ref], fp)
    plot_spectra(plt, os.path.join(a.run, "plots", "spectra.png"), f, spectra, gauges, responses,
                 spectrum_target(sc, base), fp, fmax, note)
    if transfer:
        plot_transfer(plt, os.path.join(a.run, "plots", "transfer.png"), f, transfer, ref, spectra[ref], fmax)
    names = ["spectra.csv", "transfer.csv", "extremes.csv", "analysis.json"]
    gaps = nwt_airgap.analyse(a.run, t0)  # the wet decks' air gap over the same window
    if gaps:
        nwt_airgap.write_extremes(a.run, gaps)
        nwt_airgap.plot_exceedance(plt, os.path.join(a.run, "plots", "airgap_exceedance.png"), gaps,
                                   f"record {t0:g} to {t[-1]:g} s (from: {how})")
        names.append("airgap_minima.csv")
    for name in names:
        print(os.path.join(a.run, name))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
