"""apps/examples/python/catamaran_sweep.ipynb runs (nbconvert --execute), where
python3-nbconvert and python3-ipykernel are installed."""

import os
import subprocess
import sys

import pytest

from conftest import SOURCE

pytest.importorskip("nbconvert")
pytest.importorskip("ipykernel")


def test_catamaran_sweep_notebook_runs(tmp_path):
    nb = SOURCE / "apps" / "examples" / "python" / "catamaran_sweep.ipynb"
    env = dict(os.environ, NWT_RUNS=str(tmp_path / "runs"), NWT_SOURCE_DIR=str(SOURCE), MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, "-m", "nbconvert", "--to", "notebook", "--execute",
                        "--ExecutePreprocessor.timeout=300", "--output-dir", str(tmp_path), str(nb)],
                       capture_output=True, text=True, env=env, cwd=nb.parent)
    assert r.returncode == 0, r.stderr[-3000:]
    assert (tmp_path / "runs" / "roll_phase.png").is_file()
    out = (tmp_path / "catamaran_sweep.ipynb").read_text()
    assert "phase of hull 2" in out
