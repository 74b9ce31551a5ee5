"""Fixtures of the Python module's tests (run by ctest: tests/CMakeLists.txt sets
PYTHONPATH=build/python, NWT_EXE, NWT_SOURCE_DIR)."""

import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("NWT_SOURCE_DIR", Path(__file__).resolve().parents[2]))
NWT_EXE = os.environ.get("NWT_EXE", str(SOURCE / "build" / "apps" / "nwt"))


@pytest.fixture
def data():
    """The scenario folder data/."""
    return SOURCE / "data"


def nwt_cli(*args, **kwargs):
    """Runs the `nwt` executable; returns the CompletedProcess (text output)."""
    return subprocess.run([NWT_EXE, *map(str, args)], capture_output=True, text=True, **kwargs)


def csv_rows(path):
    """A CSV file as (header, rows of floats) parsed by Python's own float()."""
    lines = Path(path).read_text().splitlines()
    return lines[0].split(","), [[float(v) for v in line.split(",")] for line in lines[1:]]
