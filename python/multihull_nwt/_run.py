"""Running a scenario (as ``nwt run``) and stepping it from Python."""

import os
import sys
import time as _time
import warnings
from pathlib import Path

from . import _core
from ._errors import RunError


class _Progress:
    """A progress bar of simulated time [s]: tqdm (terminal or notebook) where
    installed, otherwise one line on stderr rewritten at most every 0.2 s."""

    def __init__(self, end):
        self.end = end
        self.bar = None
        self.last = 0.0
        try:
            from tqdm.auto import tqdm
            try:
                self.bar = tqdm(total=end, unit="s", desc="nwt run", bar_format=_BAR)
            except Exception:  # tqdm.notebook without ipywidgets: the text bar
                from tqdm.std import tqdm as text_tqdm
                self.bar = text_tqdm(total=end, unit="s", desc="nwt run", bar_format=_BAR)
        except ImportError:
            pass

    def update(self, t, end):
        if self.bar is not None:
            self.bar.update(min(t, end) - self.bar.n)
            return
        now = _time.monotonic()
        if now - self.last >= 0.2 or t >= end:
            self.last = now
            sys.stderr.write(f"\rnwt run: t = {t:.2f}/{end:.2f} s ({100 * t / end if end else 100:.0f}%)")
            sys.stderr.flush()

    def close(self):
        if self.bar is not None:
            self.bar.close()
        else:
            sys.stderr.write("\n")


_BAR = "{desc}: {percentage:3.0f}%|{bar}| t = {n:.2f}/{total:.2f} s [{elapsed}<{remaining}]"


def _checkpoint_file(path):
    """The checkpoint a path names: a ckpt_*.bin, a LATEST pointer, a checkpoint/
    folder or a run folder (as ``nwt run --restart``)."""
    p = Path(path)
    if (p / "checkpoint").is_dir():
        p = p / "checkpoint"
    if p.is_dir():
        p = p / "LATEST"
    if p.name == "LATEST" and p.is_file():
        p = p.parent / p.read_text().strip()
    return p


def read_checkpoint(path):
    """The integrator state in a checkpoint (``path`` as for run(restart=...)):
    {"kind": "tank"|"coupled", "t" [s], "steps", "evaluations", "y" (numpy: the
    state vector, bit-for-bit), "segments"}. Raises InputError for a missing or
    damaged file."""
    return _core.read_checkpoint(os.fspath(_checkpoint_file(path)))


def run(scenario, out=None, *, progress=True, force=False, report=False, checkpoint_every=None,
        restart=None, initial_state=None, threads=1):
    """Runs ``scenario`` as ``nwt run`` does and returns its results (open_run of the folder).

    Args:
        out: output folder (default runs/<scenario name>; a restart: the checkpoint's).
        progress: a progress bar (tqdm where installed, else a line on stderr).
        force: overwrite an existing output folder.
        report: print the CLI's warnings and one-screen report on stderr (without it
            the scenario's warnings come as Python warnings).
        checkpoint_every: [s] simulated time between checkpoints (default: only at the end).
        restart: a checkpoint to continue (docs/restart.md); ``scenario`` must match it.
        initial_state: a checkpoint whose fluid and bodies start this run at t = 0.
        threads: threads of the BEM assembly (OpenMP).

    The GIL is released while it steps. Ctrl-C (SIGINT) stops it after the current
    step, writes a checkpoint (continue with ``restart=OUT``) and raises
    KeyboardInterrupt; SIGTERM does the same and raises SystemExit(143).
    Raises InputError for bad input (nothing written) and RunError (with ``.run``,
    the results so far) when the run goes bad.
    """
    from ._results import open_run

    if not report:
        for w in scenario.warnings:  # the CLI prints them unless --quiet
            warnings.warn(f"nwt: {w}", stacklevel=2)
    bar = _Progress(scenario.end) if progress else None
    try:
        code = _core.run_scenario(
            scenario._native, os.fspath(out) if out is not None else "", force, not report,
            float(checkpoint_every or 0.0), checkpoint_every is not None,
            os.fspath(restart) if restart is not None else "",
            os.fspath(initial_state) if initial_state is not None else "", int(threads),
            bar.update if bar else None)
    finally:
        if bar:
            bar.close()
    if restart is not None:
        folder = _checkpoint_file(restart).parent.parent
    else:
        folder = Path(out) if out is not None else Path("runs") / scenario.name
    if code == 130:
        raise KeyboardInterrupt(f"nwt run interrupted; checkpoint in {folder / 'checkpoint'} "
                                f"(continue with run(scenario, restart={str(folder)!r}))")
    if code == 143:
        raise SystemExit(143)
    result = open_run(folder)
    if code == 3:
        raise RunError(result.summary.get("error", "the run went bad"), run=result)
    return result


class Simulation:
    """The stepping form of a run, for control loops: the same system and
    integrator as ``nwt run`` (no files written).

    >>> sim = Simulation(sc)
    >>> while sim.time < 1.0:
    ...     sim.step()
    ...     x, y, roll, fx, fy, mz = sim.bodies[0]
    """

    def __init__(self, scenario):
        self._sim = _core.Simulation(scenario._native)
        self.scenario = scenario

    def step(self, n=1):
        """Advances ``n`` time steps of time.dt (the GIL released)."""
        self._sim.step(n)

    def advance_to(self, t):
        """Steps until the step count is round(t / dt): the state ``nwt run`` ends in at time.end = t [s]."""
        self._sim.advance_to(t)

    @property
    def time(self):
        """Simulated time [s]."""
        return self._sim.time

    @property
    def steps(self):
        """Time steps taken."""
        return self._sim.steps

    @property
    def dt(self):
        """time.dt [s]."""
        return self._sim.dt

    @property
    def bodies(self):
        """numpy (bodies + beam links, 6): x, y [m], roll [rad] of each body frame's
        origin in the tank, fx, fy [N/m], mz [N m/m] the loads on it (zero on links);
        the row of bodies.csv, in the order of body_names."""
        return self._sim.bodies

    @property
    def body_names(self):
        """The bodies, then the links of every beam ("beam.link1", ...)."""
        return self._sim.body_names

    @property
    def joints(self):
        """numpy (joints, 5): relative rotation [rad], bending moment [N m], Simbody's
        reaction rx, ry [N], rmz [N m]; the row of joints.csv, in the order of joint_names."""
        return self._sim.joints

    @property
    def joint_names(self):
        """The joints of every beam ("beam.root", "beam.j1", ..., "beam.end")."""
        return self._sim.joint_names

    @property
    def state(self):
        """The integrator's state vector (numpy), as a checkpoint's ``y``."""
        return self._sim.state

    def surface(self):
        """The free surface: {"x" [m], "y" [m] (elevation), "phi" [m^2/s]: numpy per
        node, left to right; "segments": node count per segment}."""
        return self._sim.surface()
