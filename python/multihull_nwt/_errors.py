"""The exceptions of multihull_nwt: InputError (bad user input, as the CLI's exit
code 2) and RunError (a run that went bad, as exit code 3)."""

import re

# "file:line:col: message" (the loader's located errors) and
# "file (--set KEY=VALUE): message" (an override of the file).
_LOCATED = re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<column>\d+): ")
_SET = re.compile(r"^(?P<file>.+?) \(--set (?P<set>[^)]*)\): ")


class InputError(ValueError):
    """Bad input: a scenario key, value or option, as `nwt` reports it (exit code 2).

    Attributes:
        key: the dotted scenario key (e.g. ``"wavemaker.frequency"``) or option name.
        file: the scenario file named in the message, or None.
        line, column: 1-based position in ``file``, or None when the value came from
            an override (``set=``) or the message names no position.
        message: the full message, ``"file:line:col: key = value unit: what was expected"``.
    """

    def __init__(self, message, key=""):
        super().__init__(message)
        self.message = message
        self.key = key
        self.file = self.line = self.column = None
        m = _LOCATED.match(message)
        if m:
            self.file, self.line, self.column = m["file"], int(m["line"]), int(m["column"])
        else:
            m = _SET.match(message)
            if m:
                self.file = m["file"]


class RunError(RuntimeError):
    """A run that went bad (non-finite values, crossing nodes, a body leaving the tank).

    Attributes:
        time: the simulated time [s] at which it was detected (nan when unknown).
        run: the run folder's results (multihull_nwt.Run) when it came from run(), else None.
    """

    def __init__(self, message, time=float("nan"), run=None):
        super().__init__(message)
        self.time = time
        self.run = run
