// The Python scripts of apps/plots/ (nwt_plot.py, nwt_compare.py, nwt_analyze.py): where
// they are and how `nwt` runs them. Implemented in apps/output/python_script.cpp (nwt::output).
#pragma once

#include <string>
#include <vector>

namespace nwt::app {

/// The installed script <prefix>/share/multihull-nwt/NAME beside <prefix>/bin/ of the
/// running program (nwt, catamaran, trimaran), else the one under the configured install
/// prefix (a program of your own linking nwt::output), else the source tree's
/// apps/plots/NAME; "" if none exists.
std::string plotScript(const std::string& name);

/// /usr/bin/python3 when present (Debian's numpy, scipy and matplotlib live with it, and a
/// python3 earlier on PATH may lack them), else "python3" looked up on PATH.
std::string pythonExe();

/// Runs pythonExe() SCRIPT ARGS... with this process's stdin, stdout and stderr and waits
/// for it. Returns its exit code (128 + the signal that ended it). Throws std::runtime_error
/// when it cannot start.
int runPythonScript(const std::string& script, const std::vector<std::string>& args);

}  // namespace nwt::app
