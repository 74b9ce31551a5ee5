#!/usr/bin/env python3
"""The air gap of an nwt run folder: its plot (plots/airgap.png, drawn by nwt_plot.py) and
what `nwt analyze` adds (extremes, the least air gap of every wave and its exceedance plot).

Reads RUN/airgap.csv (t [s], per beam <beam>.clearance [m], <beam>.x [m], <beam>.velocity
[m/s]: the least vertical clearance between the free surface and the beam's wet-deck
underside, where it is, and the rate at which the two close there; nan where no free surface
lies under the deck) and the wet_deck_contact rows of RUN/events.csv.

Waves: the cycles between successive up-crossings of the clearance about its mean (linear
interpolation between rows), complete cycles only; each wave's least clearance is its
minimum (the crest under the deck). The exceedance plot gives P(a wave's least clearance
<= a) against a, with the Weibull plotting position i / (n + 1) for the i-th smallest of n.
The deck is not a boundary of the tank: after a contact the water passes through it, so the
clearance goes negative (the surface above the underside) instead of staying at 0.
"""
import csv
import json
import math
import os

import numpy as np


def read_airgap(run):
    """(t [s], {beam: {"clearance", "x", "velocity": arrays}}) of RUN/airgap.csv; None when
    the file is missing or has no rows. Rows of the wrong length (a killed run) are skipped."""
    path = os.path.join(run, "airgap.csv")
    if not os.path.isfile(path):
        return None
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    if len(rows) < 2 or not rows[0] or rows[0][0] != "t":
        return None
    head = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:] if len(r) == len(head)], dtype=float)
    if data.size == 0:
        return None
    beams = {}
    for i, c in enumerate(head[1:], start=1):
        beam, _, field = c.rpartition(".")
        beams.setdefault(beam, {})[field] = data[:, i]
    return data[:, 0], beams


def read_contacts(run):
    """{beam: [(t [s], x [m], velocity [m/s], span [m])]} of the wet_deck_contact rows of RUN/events.csv."""
    path = os.path.join(run, "events.csv")
    out = {}
    if not os.path.isfile(path):
        return out
    with open(path, newline="") as fh:
        for r in csv.DictReader(fh):
            if r.get("kind") == "wet_deck_contact":
                val = [float(r[k]) if r.get(k) else math.nan for k in ("t", "x", "velocity", "span")]
                out.setdefault(r.get("beam", ""), []).append(tuple(val))
    return out


def upcrossings(t, a):
    """(rows i with a_i - mean < 0 <= a_(i+1) - mean, their times by linear interpolation [s])."""
    y = a - a.mean()
    up = np.nonzero((y[:-1] < 0) & (y[1:] >= 0))[0]
    return up, t[up] + (t[up + 1] - t[up]) * (-y[up]) / (y[up + 1] - y[up])


def wave_minima(t, a):
    """[(t_min [s], a_min [m], row)] of every complete wave of the clearance a(t): the cycles
    between successive up-crossings of a - mean(a); rows where a is nan are left out."""
    ok = np.isfinite(a)
    t, a, rows = t[ok], a[ok], np.nonzero(ok)[0]
    if len(a) < 3 or np.ptp(a) <= 1e-12 * max(1.0, float(np.max(np.abs(a)))):
        return []
    up, _ = upcrossings(t, a)
    out = []
    for i0, i1 in zip(up[:-1], up[1:]):
        k = i0 + 1 + int(np.argmin(a[i0 + 1:i1 + 1]))
        out.append((float(t[k]), float(a[k]), int(rows[k])))
    return out


def exceedance(minima):
    """(sorted least clearances [m], P(least <= a) [-]) with the plotting position i / (n + 1)."""
    a = np.sort(np.array([m[1] for m in minima], dtype=float))
    return a, np.arange(1, len(a) + 1) / (len(a) + 1.0)


def extremes(t, beam, t0=-math.inf, contacts=()):
    """The air gap's extremes of one beam over t >= t0: min (its t and x), max, mean, the
    number of complete waves, the significant least clearance (the mean of the lowest third
    of the per-wave minima) and the wet-deck contacts that start in the window."""
    sel = t >= t0
    a = beam["clearance"][sel]
    ok = np.isfinite(a)
    if not ok.any():
        return None
    i = int(np.nanargmin(a))
    minima = wave_minima(t[sel], a)
    low = sorted(m[1] for m in minima)[:len(minima) // 3]
    _, tc = upcrossings(t[sel][ok], a[ok]) if len(minima) else (None, [])
    return dict(min_m=float(a[i]), t_min_s=float(t[sel][i]), x_min_m=float(beam["x"][sel][i]),
                max_m=float(np.nanmax(a)), mean_m=float(np.nanmean(a)), waves=len(minima),
                tz_s=float((tc[-1] - tc[0]) / (len(tc) - 1)) if len(tc) > 1 else math.nan,
                significant_least_m=float(np.mean(low)) if low else math.nan,
                contacts=sum(1 for c in contacts if c[0] >= t0)), minima


def plot_airgap(plt, run, out, save):
    """plots/airgap.png: per beam the least clearance [mm], where it is [m] and the closing
    velocity [m/s] against time, the contacts marked. `save(plt, fig, out)` writes it.
    Returns False when the run has no airgap.csv."""
    got = read_airgap(run)
    if got is None:
        return False
    t, beams = got
    contacts = read_contacts(run)
    fig, axes = plt.subplots(3 * len(beams), 1, sharex=True, squeeze=False, figsize=(8, 1.0 + 6.0 * len(beams)))
    for b, (name, f) in enumerate(beams.items()):
        ax, axx, axv = (axes[3 * b + k][0] for k in range(3))
        c = f["clearance"]
        ax.plot(t, 1000.0 * c, lw=1)
        ax.axhline(0.0, color="tab:red", lw=0.8, ls="--", label="the underside")
        cs = contacts.get(name, [])
        if cs:
            ax.plot([e[0] for e in cs], [0.0] * len(cs), "v", color="tab:red", ms=6,
                    label=f"{len(cs)} contact{'s' if len(cs) != 1 else ''} (the water passes through the deck)")
        if np.isfinite(c).any():
            i = int(np.nanargmin(c))
            ax.plot(t[i], 1000.0 * c[i], "ko", ms=4, label=f"least {1000 * c[i]:.1f} mm at {t[i]:.2f} s, "
                                                              f"x = {f['x'][i]:.3f} m")
        ax.set_title(f"{name}: least clearance between the free surface and the wet deck")
        ax.set_ylabel("air gap [mm]")
        ax.legend(fontsize=7, loc="lower left")
        axx.plot(t, f["x"], ".", ms=1.5)
        axx.set_title(f"{name}: where the least is")
        axx.set_ylabel("x [m]")
        axv.plot(t, f["velocity"], lw=1)
        axv.set_title(f"{name}: relative velocity there (surface towards deck > 0)")
        axv.set_ylabel("velocity [m/s]")
        for a in (ax, axx, axv):
            a.grid(True, alpha=0.3)
    axes[-1][0].set_xlabel("t [s]")
    save(plt, fig, out)
    return True


def analyse(run, t0):
    """nwt analyze's part: RUN/airgap_minima.csv (beam, t [s], the least clearance [m], x [m],
    velocity [m/s] and P(least <= clearance) of every wave), the extremes ({beam: dict} for
    analysis.json and extremes.csv) and the per-wave minima for the plot; None without airgap.csv."""
    got = read_airgap(run)
    if got is None:
        return None
    t, beams = got
    contacts = read_contacts(run)
    result, lines = {}, ["beam,t,clearance,x,velocity,probability_below"]
    for name, f in beams.items():
        e = extremes(t, f, t0, contacts.get(name, []))
        if e is None:
            continue
        ext, minima = e
        a, p = exceedance(minima)
        rank = {m[2]: k for k, m in enumerate(sorted(minima, key=lambda m: m[1]))}
        for tm, am, row in minima:
            lines.append(f"{name},{tm:.10g},{am:.10g},{f['x'][row]:.10g},{f['velocity'][row]:.10g},"
                         f"{p[rank[row]]:.10g}")
        result[name] = dict(ext=ext, sorted=a, probability=p)
    with open(os.path.join(run, "airgap_minima.csv"), "w") as fh:
        fh.write("\n".join(lines) + "\n")
    return result


def plot_exceedance(plt, out, result, note):
    """plots/airgap_exceedance.png: P(a wave's least air gap <= a) against a [mm], per beam."""
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name, r in result.items():
        if len(r["sorted"]):
            ax.semilogy(1000.0 * r["sorted"], r["probability"], "o-", ms=3, lw=1,
                        label=f"{name}: {r['ext']['waves']} waves, {r['ext']['contacts']} contacts")
    ax.axvline(0.0, color="tab:red", lw=0.8, ls="--", label="the underside (contact)")
    ax.set_xlabel("least air gap of a wave, a [mm]")
    ax.set_ylabel("P(least air gap <= a)")
    ax.set_title("Air gap per wave (minima between up-crossings of the mean)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.suptitle(note, fontsize=7, wrap=True, y=0.995)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    plt.close(fig)


def write_extremes(run, result):
    """Appends each beam's <beam>.clearance row to RUN/extremes.csv (the significant value: the
    mean of the lowest third of the per-wave minima; up-crossings: the waves) and its extremes
    to RUN/analysis.json's `air_gap` [m, s]."""
    def num(v):
        return "nan" if not math.isfinite(v) else f"{v:.10g}"
    with open(os.path.join(run, "extremes.csv"), "a") as fh:
        for name, r in result.items():
            e = r["ext"]
            fh.write(",".join([f"{name}.clearance", "m", num(e["max_m"]), num(e["min_m"]), num(e["mean_m"]),
                               num(e["significant_least_m"]), "mean of the lowest 1/3 of the per-wave minima",
                               str(e["waves"]), num(e["tz_s"])]) + "\n")
    path = os.path.join(run, "analysis.json")
    meta = json.load(open(path)) if os.path.isfile(path) else {}
    meta["air_gap"] = {name: {k: (v if not isinstance(v, float) or math.isfinite(v) else None)
                              for k, v in r["ext"].items()} for name, r in result.items()}
    meta["air_gap_note"] = ("least clearance between the free surface and each beam's wet deck [m]; per wave: "
                            "the minimum between up-crossings of the mean (airgap_minima.csv); significant_least_m: "
                            "the mean of the lowest third of them; the deck is not a boundary of the tank")
    with open(path, "w") as fh:
        json.dump(meta, fh, indent=2, sort_keys=True)
