#!/usr/bin/env python3
"""nwt analyze RUN --decay DOF: the natural frequency and the damping of a free decay
(docs/waves.md, "Decay tests"), for one body dof of bodies.csv: sway (<body>.x [m]), heave
(<body>.y [m]) or roll (<body>.roll [rad]).

Model: (M + A) x'' + B1 x' + B2 x' |x'| + C x = 0 about the equilibrium, C the restoring
stiffness (given: --stiffness; nwt analyze passes the lone body's hydrostatic one), M + A the
total inertia (body and added), x the dof's offset from the equilibrium.

Extrema. The record's zero crossings about the equilibrium (--equilibrium, else estimated:
only to split the record) divide it into half cycles; in each, the extremum x_n (a parabola
through the largest |x| sample and its neighbours; the record's first sample when the decay
starts there, at rest). The amplitude of half cycle n is half its height, A_n = |x_n - x_n+1| / 2:
an error of the equilibrium, and a mean that drifts slowly with the amplitude (a heeled or
asymmetric hull's), cancel in it. The first --skip half cycles (default 4, two cycles) are left
out: a body released from rest in still water starts without the memory of its radiated
waves, which builds up over about two cycles (the seed's hull upright, zeta per half cycle
0.0106, 0.0075, 0.0081, 0.0076, then 0.0082, 0.0080, 0.0080, 0.0081, ...). Half cycles are
then kept while A_n >= --min-amplitude (a fraction of the first kept, default 0.05).

Frequency. T_d = 2 (t_last - t_first) / n over the extrema of the n half cycles used;
w_d = 2 pi / T_d and w0 = w_d / sqrt(1 - zeta^2) with zeta the equivalent damping ratio at the
mean amplitude.

1. Froude's extinction method. Per half cycle dphi_n = A_n - A_n+1 at the mean amplitude
   phi_m = (A_n + A_n+1) / 2; least squares through the origin of dphi = a phi_m + b phi_m^2.
   The energy lost over a half cycle of x = phi_m cos(w0 t) gives (exact to first order in
   the damping)
     a = pi w0 B1 / (2 C),  b = 4 w0^2 B2 / (3 C),  i.e.  B1 = 2 C a / (pi w0),  B2 = 3 C b / (4 w0^2),
   and the linear damping ratio zeta1 = B1 / (2 w0 (M + A)) = a / pi.
2. The equivalent linear damping against the amplitude. Per half cycle delta_n = ln(A_n /
   A_n+1), zeta_n = delta_n / sqrt(pi^2 + delta_n^2) (exact for linear damping), B_eq,n =
   2 zeta_n w0 (M + A) = 2 zeta_n C / w0; least squares of B_eq = B1 + (8 / 3 pi) w0 phi_m B2
   (the equivalent linearisation of the quadratic term at amplitude phi_m).

Writes RUN/decay.csv (per half cycle), RUN/decay.json (both fits, w0, the
inputs) and RUN/plots/decay.png. Without a stiffness only a, b, zeta and w0 are reported (B1,
B2 need C). Exit 2 for a dof not recorded, a body not found or fewer than 4 half cycles.
"""
import json
import math
import os

import numpy as np
from scipy import optimize

DOFS = {"sway": ("x", "m"), "heave": ("y", "m"), "roll": ("roll", "rad")}
UNITS = {  # B1, B2, C, inertia
    "m": ("N s/m^2", "N s^2/m^3", "N/m^2", "kg/m"),
    "rad": ("N m s/rad", "N m s^2/rad^2", "N m/rad", "kg m^2/m"),
}


class DecayError(Exception):
    """Bad input or a record that is no decay: exit code 2 with the message."""


# ---------------------------------------------------------------- the record


def extrema(t, y, start_at_rest=True):
    """(times [s], signed extrema) of y, one a half cycle between the zero crossings of y, and
    the crossing times [s]. The first half cycle's extremum is the first sample when it is the
    largest of its segment (a decay released at rest); inner ones are refined by the parabola
    through the largest |y| sample and its two neighbours."""
    s = np.sign(y)
    idx = np.nonzero(s[:-1] * s[1:] < 0)[0]
    tz = t[idx] - y[idx] * (t[idx + 1] - t[idx]) / (y[idx + 1] - y[idx])
    bounds = [0] + list(idx + 1) + [len(y)]
    te, xe = [], []
    for k in range(len(bounds) - 1):
        a, b = bounds[k], bounds[k + 1]
        if b - a < 1:
            continue
        i = a + int(np.argmax(np.abs(y[a:b])))
        if k == len(bounds) - 2 and i == b - 1:
            break  # the record ends before this half cycle's extremum
        if i == 0 and start_at_rest:
            te.append(t[0])
            xe.append(y[0])
            continue
        if i == 0:
            continue
        y0, y1, y2 = y[i - 1], y[i], y[i + 1]
        den = y0 - 2 * y1 + y2
        u = 0.5 * (y0 - y2) / den if den != 0 else 0.0
        u = max(-1.0, min(1.0, u))
        te.append(t[i] + u * (t[i + 1] - t[i]))
        xe.append(y1 - 0.25 * (y0 - y2) * u)
    return np.array(te), np.array(xe), tz


def estimate_equilibrium(t, x):
    """The level the decay settles about [unit of x]: the offset e for which the half-cycle
    amplitudes |x_n - e| form the smoothest sequence (least squares of a cubic in n through
    ln |x_n - e|); an offset error makes them alternate."""
    def amplitudes(e):
        _, xe, _ = extrema(t, x - e)
        return xe

    e0 = float(np.mean(x[len(x) // 2:]))
    a0 = np.abs(amplitudes(e0))
    if len(a0) < 5:
        return e0
    span = 0.5 * float(np.min(a0[:5]))

    def roughness(e):
        a = np.abs(amplitudes(e))
        a = a[a >= 0.05 * a[0]] if len(a) else a
        if len(a) < 5:
            return 1e9
        n = np.arange(len(a))
        res = np.polynomial.polynomial.polyfit(n, np.log(a), 3, full=True)[1]
        return float(res[0]) if len(res) else 0.0

    r = optimize.minimize_scalar(roughness, bounds=(e0 - span, e0 + span), method="bounded",
                                 options={"xatol": 1e-9 * max(1.0, span)})
    return float(r.x)


# ---------------------------------------------------------------- the fits


def froude_fit(amplitudes):
    """(a, b, phi_m, dphi) of dphi = a phi_m + b phi_m^2 per half cycle (least squares)."""
    A = np.asarray(amplitudes)
    phi_m, dphi = 0.5 * (A[:-1] + A[1:]), A[:-1] - A[1:]
    M = np.column_stack([phi_m, phi_m ** 2])
    (a, b), *_ = np.linalg.lstsq(M, dphi, rcond=None)
    return float(a), float(b), phi_m, dphi


def equivalent_fit(amplitudes, omega0, stiffness):
    """(B1, B2, phi_m, zeta_n, B_eq_n) of B_eq = B1 + (8 / 3 pi) w0 phi_m B2 per half cycle;
    B_eq in units of C / w0 (B1, B2 are None without a stiffness, zeta_n always)."""
    A = np.asarray(amplitudes)
    phi_m = 0.5 * (A[:-1] + A[1:])
    delta = np.log(A[:-1] / A[1:])
    zeta = delta / np.sqrt(math.pi ** 2 + delta ** 2)
    scale = stiffness if stiffness else 1.0
    beq = 2.0 * zeta * scale / omega0
    M = np.column_stack([np.ones_like(phi_m), 8.0 / (3.0 * math.pi) * omega0 * phi_m])
    (b1, b2), *_ = np.linalg.lstsq(M, beq, rcond=None)
    return float(b1), float(b2), phi_m, zeta, beq


def analyse(t, x, equilibrium, stiffness=None, body_inertia=None, min_amplitude=0.05, skip=4):
    """The decay of x(t) about `equilibrium`: a dict of the extrema, the frequency and both fits
    (decay.json's content, with the arrays under "half_cycles" and "extrema"); the first `skip`
    half cycles are left out."""
    y = x - equilibrium
    te, xe, _ = extrema(t, y)
    te, xe = te[skip:], xe[skip:]
    if len(xe) < 2:
        raise DecayError("fewer than 2 extrema in the record: is it a decay?")
    A = 0.5 * np.abs(np.diff(xe))  # half the height of each half cycle: no offset in it
    keep = np.nonzero(A < min_amplitude * A[0])[0]
    n = int(keep[0]) if len(keep) else len(A)
    te, xe, A = te[:n + 1], xe[:n + 1], A[:n]
    if n < 4:
        raise DecayError(f"{n} half cycles above {min_amplitude:g} of the first height {A[0]:.4g}: need >= 4 "
                         "(a longer record, or a smaller --min-amplitude)")
    Td = 2.0 * (te[-1] - te[0]) / n
    wd = 2.0 * math.pi / Td
    a, b, phi_m, dphi = froude_fit(A)
    zeta_mean = (a + b * float(np.mean(phi_m))) / math.pi
    w0 = wd / math.sqrt(1.0 - zeta_mean ** 2)
    C = stiffness
    out = dict(half_cycles_used=n, amplitude_first=float(A[0]), amplitude_last=float(A[-1]),
               period_damped_s=Td, omega_d_rad_s=wd, omega0_rad_s=w0, f0_hz=w0 / (2 * math.pi),
               zeta_at_mean_amplitude=zeta_mean, stiffness=C)
    fr = dict(a=a, b=b, zeta1=a / math.pi, rms_residual=float(np.sqrt(np.mean((dphi - a * phi_m - b * phi_m ** 2) ** 2))))
    b1e, b2e, _, zeta_n, beq = equivalent_fit(A, w0, C)
    eq = dict(zeta_n_mean=float(np.mean(zeta_n)))
    if C:
        inertia = C / w0 ** 2
        fr.update(B1=2.0 * C * a / (math.pi * w0), B2=3.0 * C * b / (4.0 * w0 ** 2))
        eq.update(B1=b1e, B2=b2e)
        out.update(inertia_total=inertia)
        if body_inertia:
            out.update(inertia_body=body_inertia, inertia_added=inertia - body_inertia)
    else:
        eq.update(B1_over_C_per_w0=b1e, B2_over_C_per_w0=b2e)
    out.update(froude=fr, equivalent_linear=eq)
    out["extrema"] = dict(t_s=te.tolist(), value=xe.tolist())
    out["half_cycles"] = dict(t_s=(0.5 * (te[:-1] + te[1:])).tolist(), amplitude=A.tolist(), phi_m=phi_m.tolist(),
                              dphi=dphi.tolist(), zeta=zeta_n.tolist(), B_eq=beq.tolist())
    return out


# ---------------------------------------------------------------- the run folder


def read_dof(run, body, dof, read_csv):
    """(t [s], x, column name, body name) of `dof` of `body` (default: the first body) in
    RUN/bodies.csv."""
    path = os.path.join(run, "bodies.csv")
    if not os.path.isfile(path):
        raise DecayError(f"RUN {run}: no bodies.csv (a run without bodies has no decay)")
    head, rows = read_csv(path)
    d = np.array(rows)
    names = [h[:-len(".roll")] for h in head if h.endswith(".roll")]
    if body is None:
        if not names:
            raise DecayError(f"RUN {run}: bodies.csv has no body")
        body = names[0]
    col = f"{body}.{DOFS[dof][0]}"
    if col not in head:
        raise DecayError(f"--body {body}: no column {col} in bodies.csv (bodies: {', '.join(names)})")
    keep = np.concatenate(([True], d[1:, 0] > np.maximum.accumulate(d[:, 0])[:-1]))  # restart overlaps
    d = d[keep]
    return d[:, 0], d[:, head.index(col)], col, body


def write(run, res, meta, dof):
    unit = DOFS[dof][1]
    u = UNITS[unit]
    e, h = res["extrema"], res["half_cycles"]
    with open(os.path.join(run, "decay.csv"), "w") as fh:
        fh.write(f"n,t_s,extremum_{unit},next_extremum_{unit},amplitude_{unit},phi_m_{unit},dphi_{unit},zeta,B_eq\n")
        for i, a in enumerate(h["amplitude"]):
            cells = [str(i), f"{h['t_s'][i]:.10g}", f"{e['value'][i]:.10g}", f"{e['value'][i + 1]:.10g}", f"{a:.10g}"]
            if i < len(h["phi_m"]):
                cells += [f"{h[k][i]:.10g}" for k in ("phi_m", "dphi", "zeta", "B_eq")]
            else:
                cells += [""] * 4
            fh.write(",".join(cells) + "\n")
    j = dict(meta, **{k: v for k, v in res.items() if k not in ("extrema", "half_cycles")})
    j["units"] = dict(x=unit, B1=u[0], B2=u[1], stiffness=u[2], inertia=u[3], omega="rad/s")
    j["definitions"] = ("(M + A) x'' + B1 x' + B2 x'|x'| + C x = 0; froude: dphi = a phi_m + b phi_m^2 per half "
                        "cycle, B1 = 2 C a / (pi w0), B2 = 3 C b / (4 w0^2); equivalent_linear: B_eq = 2 zeta_n C / w0 "
                        "= B1 + (8 / 3 pi) w0 phi_m B2")
    with open(os.path.join(run, "decay.json"), "w") as fh:
        json.dump(j, fh, indent=2, sort_keys=True)
    return j


def plot(run, t, x, equilibrium, res, meta, dof):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    unit = DOFS[dof][1]
    e, h = res["extrema"], res["half_cycles"]
    fig, ax = plt.subplots(3, 1, figsize=(8, 9))
    ax[0].plot(t, x - equilibrium, lw=0.8, label=meta["column"])
    ax[0].plot(e["t_s"], e["value"], "o", ms=4, label="extrema of the half cycles used")
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel(f"x - x_eq [{unit}]")
    ax[0].set_title(f"decay of {meta['column']} about {equilibrium:.6g} {unit}: f0 = {res['f0_hz']:.4g} Hz, "
                    f"zeta = {res['zeta_at_mean_amplitude']:.4g} at the mean amplitude", fontsize=9)
    pm = np.array(h["phi_m"])
    fr = res["froude"]
    s = np.linspace(0, pm.max() * 1.05, 50)
    ax[1].plot(pm, h["dphi"], "o", label="per half cycle")
    ax[1].plot(s, fr["a"] * s + fr["b"] * s ** 2, "-", label=f"a phi_m + b phi_m^2: a = {fr['a']:.4g}, b = {fr['b']:.4g}")
    ax[1].set_xlabel(f"phi_m [{unit}]")
    ax[1].set_ylabel(f"dphi [{unit}]")
    ax[1].set_title("Froude's extinction curve", fontsize=9)
    eq = res["equivalent_linear"]
    ax[2].plot(pm, h["B_eq"], "o", label="2 zeta_n C / w0 per half cycle")
    if "B1" in eq:
        ax[2].plot(s, eq["B1"] + 8.0 / (3.0 * math.pi) * res["omega0_rad_s"] * s * eq["B2"], "-",
                   label=f"B1 + (8/3pi) w0 phi_m B2: B1 = {eq['B1']:.4g}, B2 = {eq['B2']:.4g}")
        ax[2].set_ylabel(f"B_eq [{UNITS[unit][0]}]")
    else:
        ax[2].set_ylabel("B_eq / C [s]")
    ax[2].set_xlabel(f"phi_m [{unit}]")
    ax[2].set_title("equivalent linear damping against the amplitude", fontsize=9)
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    fig.tight_layout()
    os.makedirs(os.path.join(run, "plots"), exist_ok=True)
    fig.savefig(os.path.join(run, "plots", "decay.png"), dpi=120)
    plt.close(fig)


def run_decay(ap, a, read_csv):
    """nwt_analyze.py's --decay: reads, fits, writes; ap.error (exit 2) on bad input."""
    try:
        t, x, col, body = read_dof(a.run, a.body, a.decay, read_csv)
        sel = t >= (a.t_from if a.t_from is not None else t[0]) - 1e-12
        t, x = t[sel], x[sel]
        if len(t) < 16:
            raise DecayError(f"--from {a.t_from:g} s: fewer than 16 rows left")
        given = a.equilibrium is not None
        eq = a.equilibrium if given else estimate_equilibrium(t, x)
        res = analyse(t, x, eq, a.stiffness, a.mass, a.min_amplitude, a.skip)
    except DecayError as e:
        ap.error(str(e))
    meta = dict(body=body, dof=a.decay, column=col, equilibrium=eq,
                equilibrium_source="--equilibrium" if given else "estimated (smoothest amplitudes)",
                stiffness_source=a.stiffness_source or ("--stiffness" if a.stiffness else None),
                t_from_s=float(t[0]), t_end_s=float(t[-1]), min_amplitude=a.min_amplitude, skipped_half_cycles=a.skip)
    j = write(a.run, res, meta, a.decay)
    plot(a.run, t, x, eq, res, meta, a.decay)
    fr, el = j["froude"], j["equivalent_linear"]
    u = UNITS[DOFS[a.decay][1]]
    print(f"{col}: f0 = {j['f0_hz']:.5g} Hz (w0 {j['omega0_rad_s']:.5g} rad/s), zeta {j['zeta_at_mean_amplitude']:.4g} "
          f"at the mean amplitude, {j['half_cycles_used']} half cycles from {j['amplitude_first']:.4g} to "
          f"{j['amplitude_last']:.4g} {DOFS[a.decay][1]}")
    if "B1" in fr:
        print(f"  froude:            B1 = {fr['B1']:.5g} {u[0]}, B2 = {fr['B2']:.5g} {u[1]} (a {fr['a']:.4g}, b {fr['b']:.4g})")
        print(f"  equivalent linear: B1 = {el['B1']:.5g} {u[0]}, B2 = {el['B2']:.5g} {u[1]}")
        print(f"  stiffness {j['stiffness']:.6g} {u[2]} ({j['stiffness_source']}), inertia M + A = "
              f"{j['inertia_total']:.5g} {u[3]}")
    for name in ("decay.csv", "decay.json"):
        print(os.path.join(a.run, name))
    return 0
