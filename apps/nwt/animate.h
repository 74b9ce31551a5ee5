// nwt animate RUN: a film of a run from its snapshots, made by apps/plots/nwt_animate.py
// (docs/figures.md, "A film of the run"). Implemented in animate.cpp.
#pragma once

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace nwt::app {

struct AnimateOptions {
  std::string run;                   ///< the run folder (the output folder of nwt run)
  std::optional<std::string> out;    ///< the film; default RUN/plots/tank.mp4 (.gif: a GIF)
  std::optional<double> fps;         ///< [1/s] frames a second; default 25
  std::optional<double> from, to;    ///< [s] the snapshots' window; default all
  std::optional<double> exaggerate;  ///< [-] factor on the beams' deflection; default as in beam.png
};

/// Adds the `animate` subcommand, its options stored in `o`.
CLI::App* addAnimateCommand(CLI::App& app, AnimateOptions& o);

/// Runs nwt_animate.py on the run folder. Returns its exit code: 0 ok, 1 the writer failed,
/// 2 bad arguments or no snapshot. Throws std::runtime_error when the script is not found or
/// python3 does not start.
int runAnimate(const AnimateOptions& o);

}  // namespace nwt::app
