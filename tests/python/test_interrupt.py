"""Ctrl-C: SIGINT to a child process running nwt.run leaves a readable run folder
and a checkpoint, raises KeyboardInterrupt, and gives Python its handler back."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import multihull_nwt as nwt

CHILD = textwrap.dedent("""
    import os, signal, sys, time
    import multihull_nwt as nwt
    sc = nwt.load_scenario(sys.argv[1], set={"time.end": 20.0, "output.plots": False})
    try:
        nwt.run(sc, out=sys.argv[2], progress=False)
    except KeyboardInterrupt as e:
        print("interrupted:", e, flush=True)
        # Python's own SIGINT handler is back: a second SIGINT raises KeyboardInterrupt again.
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
        try:
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(5)
        except KeyboardInterrupt:
            print("handler restored", flush=True)
            sys.exit(42)
    sys.exit(1)
""")


def test_sigint_writes_a_checkpoint_and_raises_keyboard_interrupt(data, tmp_path):
    out = tmp_path / "cat"
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(data / "catamaran.yaml"), str(out)],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=os.environ)
    try:
        deadline = time.monotonic() + 60
        gauges = out / "gauges.csv"
        # A few rows written: the run is in its step loop, with its signal handler.
        while not (gauges.is_file() and len(gauges.read_text().splitlines()) >= 4):
            assert child.poll() is None, child.communicate()
            assert time.monotonic() < deadline
            time.sleep(0.02)
        child.send_signal(signal.SIGINT)
        stdout, stderr = child.communicate(timeout=60)
    finally:
        if child.poll() is None:
            child.kill()
    assert child.returncode == 42, (stdout, stderr)
    assert "interrupted:" in stdout and "handler restored" in stdout
    run = nwt.open_run(out)
    assert run.summary["status"] == "interrupted" and run.summary["exit_code"] == 130
    assert run.checkpoint is not None and run.checkpoint.is_file()
    ckpt = nwt.read_checkpoint(out)
    assert 0 < ckpt["t"] < 20.0 and ckpt["kind"] == "coupled"
    assert run.bodies.index[-1] == ckpt["t"]  # the rows end where the checkpoint is
    # Continued from the checkpoint by run(restart=...): a few more steps, in the same folder.
    end = round(ckpt["t"] + 0.05, 6)
    sc = nwt.load_scenario(data / "catamaran.yaml", set={"time.end": end, "output.plots": False})
    more = nwt.run(sc, restart=out, progress=False)
    assert more.path == out and more.summary["status"] == "completed"
    assert abs(more.bodies.index[-1] - end) < 1e-9 and more.bodies.index.is_monotonic_increasing
