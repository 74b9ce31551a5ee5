"""The module imports in under 1 s (a fresh interpreter; pandas is imported only
when results are read)."""

import subprocess
import sys


def test_import_is_fast():
    code = ("import time; t = time.perf_counter(); import multihull_nwt; "
            "print(time.perf_counter() - t)")
    times = []
    for _ in range(3):  # the best of three: the machine may be busy
        r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
        times.append(float(r.stdout))
    assert min(times) < 1.0, times
