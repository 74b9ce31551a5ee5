// The command line of the installed apps `catamaran` and `trimaran` (examples 03, 04),
// for a program of your own that writes the outputs of `nwt run` the same way:
//   APP [--end T_s] [--out DIR] [--plots background|wait|none]
#pragma once

#include <string>

namespace nwt::app {

struct AppOptions {
  double end = 20.0;                 ///< [s] the simulated time to run to (> 0)
  std::string out = "runs/app";      ///< the output folder (RunRecorder's `out`)
  std::string plots = "background";  ///< plots/ by drawPlots: "background" (as nwt run), "wait" or "none"
  int exit_code = -1;                ///< >= 0: return it from main (0 after --help, 2 for a bad option or value)
};

/// Parses argv (CLI11) over `defaults`. Prints the help or the error itself and sets
/// exit_code (then return it from main): 0 after --help, 2 for an unknown option, a bad
/// value or --end not > 0 (as nwt's exit code for bad input); -1 when the program should run.
AppOptions parseAppOptions(int argc, char** argv, const std::string& description, AppOptions defaults);

/// Draws the plots of `options.out` as `options.plots` asks (drawPlots); false when they
/// were asked for and could not be drawn (no python3 or nwt_plot.py, or it failed).
bool drawAppPlots(const AppOptions& options);

}  // namespace nwt::app
