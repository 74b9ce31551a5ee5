#!/usr/bin/env python3
"""nwt animate: a film of an nwt run from its snapshots (docs/figures.md, "A film of the run").

usage: nwt_animate.py RUN [--out FILE] [--fps F] [--from T] [--to T] [--exaggerate K]

Reads RUN/tank.pvd and the snapshots it lists (RUN/snapshots/*.vtp, written every
output.snapshot_every s; read with xml.etree, no VTK), and RUN/airgap.csv when the run has
beams. One frame per snapshot with time in [--from, --to] [s]: below, the whole tank (bottom,
wavemaker, free surface, hulls) to scale; above, the structure close up, to scale: the free
surface, the wetted hulls and their outlines, each beam's links (grey: true) and their
deflection from the beam's chord exaggerated by K (red; default as in beam.png: the largest
power-of-ten step 1, 2, 5 ... that keeps the largest deflection of the film under 0.15 m),
the wet deck's underside (purple, dashed, true to scale: beams.N.wet_deck.offset below the
links, from summary.json), the least air gap under each beam (airgap.csv, at the frame's
time: its value, and a dotted line at its x) and the time.
Written with matplotlib's animation: FFMpegWriter (H.264, yuv420p) to --out (default
RUN/plots/tank.mp4) when ffmpeg is on the PATH, else PillowWriter to the same name with .gif
(said on stdout). Frames are 960 x 540 pixels; --fps (default 25) frames a second, so the film
runs at fps * snapshot_every times real time. Exit codes: 0 ok (prints the file, its frames and
size), 2 bad arguments or no snapshot in the window, 1 the writer failed.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from nwt_plot import deflection, read_snapshots, read_vtp_pieces  # noqa: E402

FIGSIZE, DPI = (8.0, 4.5), 120  # 960 x 540 pixels (even: yuv420p)
KIND_SURFACE, KIND_BOTTOM, KIND_WALL, KIND_WAVEMAKER, KIND_BODY, KIND_OUTLINE, KIND_LINK = range(7)


def beams_of(pieces):
    """The beam links of a snapshot (piece_kind 6, in order) joined into chains: a link that
    starts where the previous one ends (to 1e-9 m) continues its beam. [[(x, y)] joint points]."""
    beams = []
    for kind, pts in pieces:
        if kind != KIND_LINK or len(pts) < 2:
            continue
        if beams and math.dist(beams[-1][-1], pts[0]) <= 1e-9:
            beams[-1].append(pts[-1])
        else:
            beams.append([pts[0], pts[-1]])
    return beams


def exaggerated(pts, k):
    """The points moved off the chord first-last by (k - 1) times their deflection from it."""
    w, (nx, ny) = deflection(pts)
    return [(x + (k - 1) * wi * nx, y + (k - 1) * wi * ny) for (x, y), wi in zip(pts, w)]


def auto_factor(frames):
    """The exaggeration of beam.png: the largest of 1, 2, 5, ..., 1000 with K * w_max <= 0.15 m."""
    wmax = max((abs(w) for _, pieces in frames for b in beams_of(pieces) for w in deflection(b)[0]), default=0.0)
    k = 1.0
    if wmax > 1e-6:
        for f in (1, 2, 5, 10, 20, 50, 100, 200, 500, 1000):
            if f * wmax <= 0.15:
                k = f
    return k, wmax


def read_airgap_rows(run):
    """(t, {beam: (clearance, x)}) of RUN/airgap.csv, or None."""
    try:
        from nwt_airgap import read_airgap
    except ImportError:
        return None
    got = read_airgap(run)
    if got is None:
        return None
    t, beams = got
    return t, {b: (f["clearance"], f["x"]) for b, f in beams.items()}


def deck_offsets(run, airgap):
    """The wet decks' offsets [m] below the links, in the order of the beams (airgap.csv's
    columns), from summary.json's air_gap; [] when either is missing."""
    import json
    try:
        with open(os.path.join(run, "summary.json")) as fh:
            beams = json.load(fh)["air_gap"]["beams"]
        return [float(beams[b]["offset_m"]) for b in airgap[1]] if airgap else []
    except (OSError, ValueError, KeyError, TypeError):
        return []


def underside(pts, d):
    """The points of a chain of links moved d below each link (along its normal with n_y >= 0),
    the ends of consecutive links joined: the wet deck as nwt measures it (bem/air_gap.h)."""
    out = []
    for (x0, y0), (x1, y1) in zip(pts[:-1], pts[1:]):
        L = math.hypot(x1 - x0, y1 - y0)
        nx, ny = -(y1 - y0) / L, (x1 - x0) / L
        if ny < 0:
            nx, ny = -nx, -ny
        out += [(x0 - d * nx, y0 - d * ny), (x1 - d * nx, y1 - d * ny)]
    return out


def airgap_at(airgap, t):
    """[(beam, clearance [m], x [m])] at the row nearest t."""
    if airgap is None or len(airgap[0]) == 0:
        return []
    import numpy as np
    i = int(np.argmin(np.abs(airgap[0] - t)))
    return [(b, float(c[i]), float(x[i])) for b, (c, x) in airgap[1].items()]


def limits(frames):
    """((x0, x1), (y0, y1)) of the close-up: the hulls and beams of the first frame, with margins
    as beam.png's; and the whole tank's."""
    pieces = frames[0][1]
    near = [p for kind, pts in pieces if kind in (KIND_OUTLINE, KIND_LINK) for p in pts]
    every = [p for _, pts in pieces for p in pts]
    if not near:  # no bodies: the tank is the close-up
        near = every
    xs, ys = [p[0] for p in near], [p[1] for p in near]
    close = ((min(xs) - 0.8, max(xs) + 0.8), (min(ys) - 0.3, max(ys) + 0.25))
    xa, ya = [p[0] for p in every], [p[1] for p in every]
    return close, ((min(xa) - 0.05, max(xa) + 0.05), (min(ya) - 0.05, max(max(ya), 0.0) + 0.1))


def draw_frame(axes, t, pieces, k, airgap, lims, offsets=()):
    """Draws one frame on (close-up, whole tank); the least air gap of each beam as a dotted line at its x."""
    close, whole = axes
    for ax in axes:
        for a in list(ax.lines) + list(ax.texts) + list(ax.patches):
            a.remove()
    style = {KIND_SURFACE: dict(color="tab:blue", lw=1.2), KIND_BODY: dict(color="k", lw=1.4),
             KIND_OUTLINE: dict(color="0.35", lw=0.8), KIND_BOTTOM: dict(color="0.5", lw=1.0),
             KIND_WALL: dict(color="0.5", lw=1.0), KIND_WAVEMAKER: dict(color="tab:green", lw=1.5)}
    for kind, pts in pieces:
        if kind in style:
            xs, ys = [p[0] for p in pts], [p[1] for p in pts]
            whole.plot(xs, ys, **style[kind])
            if kind in (KIND_SURFACE, KIND_BODY, KIND_OUTLINE):
                close.plot(xs, ys, **style[kind])
    for i, b in enumerate(beams_of(pieces)):
        close.plot([p[0] for p in b], [p[1] for p in b], color="0.6", lw=0.8)
        if i < len(offsets) and offsets[i] > 0:  # the wet deck's underside, true to scale
            u = underside(b, offsets[i])
            close.plot([p[0] for p in u], [p[1] for p in u], color="tab:purple", lw=1.0, ls="--")
        ex = exaggerated(b, k)
        close.plot([p[0] for p in ex], [p[1] for p in ex], "o-", color="tab:red", lw=1.6, ms=2.5)
        whole.plot([p[0] for p in b], [p[1] for p in b], color="tab:red", lw=1.0)
    gaps = []
    for beam, c, x in airgap_at(airgap, t):
        if math.isfinite(c):
            close.axvline(x, color="tab:purple", lw=0.8, ls=":")
            gaps.append(f"{beam} {1000 * c:.0f} mm at x = {x:.2f} m")
    close.set_title(f"t = {t:6.2f} s" + (f"   least air gap: {', '.join(gaps)}" if gaps else ""), fontsize=9,
                    loc="left")
    close.text(0.995, 0.97, f"beam deflection x{k:g} (red; grey: true)" +
               ("; wet deck: purple" if offsets else ""), transform=close.transAxes,
               ha="right", va="top", fontsize=7, color="tab:red")


def parse(argv):
    ap = argparse.ArgumentParser(prog="nwt animate", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", metavar="RUN", help="the output folder of nwt run")
    ap.add_argument("--out", help="the film (default RUN/plots/tank.mp4; .gif: a GIF)")
    ap.add_argument("--fps", type=float, default=25.0, help="frames a second (default 25)")
    ap.add_argument("--from", dest="t_from", type=float, default=-math.inf, metavar="T",
                    help="first snapshot time [s] (default: the first)")
    ap.add_argument("--to", dest="t_to", type=float, default=math.inf, metavar="T",
                    help="last snapshot time [s] (default: the last)")
    ap.add_argument("--exaggerate", type=float, metavar="K", help="factor on the beams' deflection (default: auto)")
    a = ap.parse_args(argv)
    if not (a.fps > 0 and math.isfinite(a.fps)):
        ap.error(f"--fps {a.fps:g}: must be > 0 frames a second")
    if a.exaggerate is not None and not (a.exaggerate >= 1 and math.isfinite(a.exaggerate)):
        ap.error(f"--exaggerate {a.exaggerate:g}: must be >= 1 (1 = the true deflection)")
    if a.t_to < a.t_from:
        ap.error(f"--from {a.t_from:g} s is after --to {a.t_to:g} s")
    return ap, a


def main(argv):
    ap, a = parse(argv)
    if not os.path.isfile(os.path.join(a.run, "tank.pvd")):
        ap.error(f"RUN {a.run}: no tank.pvd (not an nwt run folder, or output.snapshot_every was 0)")
    snaps = [(t, f) for t, f in read_snapshots(a.run) if a.t_from - 1e-9 <= t <= a.t_to + 1e-9
             and not f.endswith("_last_good.vtp")]
    if not snaps:
        ap.error(f"RUN {a.run}: no snapshot in [{a.t_from:g}, {a.t_to:g}] s")
    frames = []
    for t, f in snaps:
        try:
            frames.append((t, read_vtp_pieces(f)))
        except (OSError, ValueError, KeyError, AttributeError, IndexError) as e:
            ap.error(f"snapshot {f}: unreadable ({e})")
    k, wmax = (a.exaggerate, None) if a.exaggerate is not None else auto_factor(frames)
    airgap = read_airgap_rows(a.run)
    offsets = deck_offsets(a.run, airgap)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import animation
    out = a.out or os.path.join(a.run, "plots", "tank.mp4")
    gif = out.lower().endswith(".gif")
    if not gif and not animation.writers.is_available("ffmpeg"):
        out = os.path.splitext(out)[0] + ".gif"
        gif = True
        print("nwt animate: ffmpeg not found (Debian: apt-get install ffmpeg); writing a GIF with Pillow instead")
    writer = (animation.PillowWriter(fps=a.fps) if gif else
              animation.FFMpegWriter(fps=a.fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"]))
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)

    lims = limits(frames)
    fig = plt.figure(figsize=FIGSIZE, dpi=DPI)
    close = fig.add_axes([0.08, 0.38, 0.9, 0.55])
    whole = fig.add_axes([0.08, 0.1, 0.9, 0.19])
    for ax, (xl, yl) in zip((close, whole), lims):
        ax.set_xlim(*xl)
        ax.set_ylim(*yl)
        ax.set_aspect("equal", adjustable="datalim" if ax is whole else "box")
        ax.grid(True, alpha=0.3)
        ax.set_ylabel("y [m]", fontsize=8)
        ax.tick_params(labelsize=7)
    whole.set_xlabel("x [m]", fontsize=8)
    whole.set_title("the whole tank", fontsize=8, loc="left")
    try:
        with writer.saving(fig, out, DPI):
            for t, pieces in frames:
                draw_frame((close, whole), t, pieces, k, airgap, lims, offsets)
                writer.grab_frame()
    except (OSError, RuntimeError, ValueError) as e:
        print(f"nwt animate: writing {out} failed: {e}", file=sys.stderr)
        return 1
    plt.close(fig)
    size = os.path.getsize(out)
    span = f"{frames[0][0]:g} to {frames[-1][0]:g} s"
    print(f"{out}: {len(frames)} frames ({span}) at {a.fps:g} fps, {FIGSIZE[0] * DPI:.0f} x {FIGSIZE[1] * DPI:.0f}, "
          f"{size / 1e6:.2f} MB; beam deflection x{k:g}" + (f" (largest {1000 * wmax:.1f} mm)" if wmax else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
