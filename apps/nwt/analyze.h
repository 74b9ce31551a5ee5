// nwt analyze RUN: the spectra, transfer functions and extremes of a run folder, computed
// by apps/plots/nwt_analyze.py (docs/waves.md, "What nwt analyze computes"). Implemented
// in analyze.cpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace nwt::app {

struct AnalyzeOptions {
  std::string run;                 ///< the run folder (the output folder of nwt run)
  std::optional<double> from;      ///< [s] start of the analysed record; default: ramp + first arrival
  std::optional<std::string> reference;  ///< the gauge of the transfer functions; default: the first
  std::optional<double> segment;   ///< [s] Welch segment length; default: the record / 4.5, at most 32 / f_p
  /// --decay sway|heave|roll: the free decay of one body dof instead (decay.cpp, nwt_decay.py).
  std::optional<std::string> decay;
  std::optional<std::string> body;        ///< its body (default: the first)
  std::optional<double> stiffness;        ///< its restoring C; default: the lone body's hydrostatic one
  std::optional<double> min_amplitude;    ///< half cycles used while above this fraction of the first
  std::optional<int> skip;                ///< half cycles left out at the start (default 4)
};

/// The arguments nwt_decay.py gets for `o.decay` besides the run and --from: --body, and
/// --stiffness (o.stiffness, else the body's hydrostatic stiffness at its equilibrium: heave
/// K33, roll K44 about G, sway its mooring's k), --mass (its mass or inertia about G) and
/// --equilibrium (summary.json `statics`: the pose it was released from) when known. The
/// scenario is the run's checkpoint's (RUN/checkpoint/LATEST), else summary.json's
/// scenario_file. Throws nwt::InputError (exit 2) for a body or scenario not found.
std::vector<std::string> decayArguments(const AnalyzeOptions& o);

/// Adds the `analyze` subcommand, its options stored in `o`.
CLI::App* addAnalyzeCommand(CLI::App& app, AnalyzeOptions& o);

/// Runs nwt_analyze.py on the run folder (writes RUN/spectra.csv, transfer.csv,
/// extremes.csv, analysis.json, plots/spectra.png and plots/transfer.png). Returns its exit
/// code: 0 ok, 2 bad arguments or a folder that is not a run. Throws std::runtime_error
/// when the script is not found or python3 does not start.
int runAnalyze(const AnalyzeOptions& o);

}  // namespace nwt::app
