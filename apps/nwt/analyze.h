// nwt analyze RUN: the spectra, transfer functions and extremes of a run folder, computed
// by apps/plots/nwt_analyze.py (docs/waves.md, "What nwt analyze computes"). Implemented
// in analyze.cpp.
#pragma once

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace nwt::app {

struct AnalyzeOptions {
  std::string run;                 ///< the run folder (the output folder of nwt run)
  std::optional<double> from;      ///< [s] start of the analysed record; default: ramp + first arrival
  std::optional<std::string> reference;  ///< the gauge of the transfer functions; default: the first
  std::optional<double> segment;   ///< [s] Welch segment length; default: the record / 4.5, at most 32 / f_p
};

/// Adds the `analyze` subcommand, its options stored in `o`.
CLI::App* addAnalyzeCommand(CLI::App& app, AnalyzeOptions& o);

/// Runs nwt_analyze.py on the run folder (writes RUN/spectra.csv, transfer.csv,
/// extremes.csv, analysis.json, plots/spectra.png and plots/transfer.png). Returns its exit
/// code: 0 ok, 2 bad arguments or a folder that is not a run. Throws std::runtime_error
/// when the script is not found or python3 does not start.
int runAnalyze(const AnalyzeOptions& o);

}  // namespace nwt::app
