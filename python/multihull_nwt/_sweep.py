"""Running a sweep file (as ``nwt sweep``) from Python, its cases in parallel."""

import os
import sys
from pathlib import Path

from . import _core


def sweep(file, out=None, *, jobs=None, force=False, quiet=True):
    """Runs the sweep file ``file`` as ``nwt sweep`` does and returns its results
    (open_sweep of the folder).

    Each case is a child process, ``python3 -m multihull_nwt run ...`` (the same
    command line as the ``nwt`` binary), at most ``jobs`` at once (default: the cores
    this process may use), so the cases run in parallel whatever the GIL; the
    folder, manifest and case records are those of ``nwt sweep`` (docs/sweep.md), and
    completed cases are skipped unless ``force``.

    Args:
        out: the sweep's folder (default runs/<the sweep's name>).
        jobs: cases at once (>= 1).
        force: rerun completed cases too.
        quiet: no progress lines on stderr (failures still print).

    Raises InputError for a bad sweep file or option (nothing run), and RunError
    (with ``.sweep``, the results) when a case failed.
    """
    from ._errors import InputError, RunError
    from ._results import open_sweep

    if jobs is not None and (not isinstance(jobs, int) or jobs < 1):
        raise InputError(f"jobs = {jobs!r}: expected a whole number of cases at once, at least 1", "jobs")
    runner = [sys.executable, "-m", "multihull_nwt"]
    code, folder = _core.run_sweep(os.fspath(file), os.fspath(out) if out is not None else "", int(jobs or 0),
                                   bool(force), bool(quiet), runner)
    folder = Path(folder)
    result = open_sweep(folder)
    if code != 0:
        failed = [c for c, s in zip(result.cases["case"], result.cases["status"]) if s == "failed"]
        err = RunError(f"nwt sweep: {len(failed)} case(s) failed: {', '.join(failed)} (logs in {folder / 'logs'})")
        err.sweep = result
        raise err
    return result

