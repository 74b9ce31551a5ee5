// The `nwt` command line as a function (cli.cpp): `nwt run|check|modes|statics|bench|
// sweep|analyze ...` (docs/scenario.md), for the `nwt` binary and the Python module.
#pragma once

namespace nwt::app {

/// Parses `argv` (argv[0] the program's name) as the `nwt` command line and runs it.
/// Returns the exit code: 0 ok, 1 internal error, 2 bad input or usage (nothing
/// written), 3 the run went bad, 130 / 143 interrupted (docs/scenario.md).
int runCli(int argc, char** argv);

}  // namespace nwt::app
