"""``python3 -m multihull_nwt ARGS``: the ``nwt`` command line (the same commands,
options and exit codes as the ``nwt`` binary: docs/scenario.md), from the module.
multihull_nwt.sweep runs each case of a sweep this way."""

import sys

from . import _core

if __name__ == "__main__":
    sys.exit(_core.cli_main(["nwt", *sys.argv[1:]]))
