#include "nwt/animate.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <stdexcept>
#include <vector>

#include "nwt/output/python_script.h"

namespace nwt::app {

CLI::App* addAnimateCommand(CLI::App& app, AnimateOptions& o) {
  CLI::App* a = app.add_subcommand(
      "animate", "a film of a run folder from its snapshots: the free surface, the hulls, the beams (docs/figures.md)");
  a->add_option("run", o.run, "the run folder (the output folder of nwt run)")->required();
  a->add_option("--out", o.out, "the film (default RUN/plots/tank.mp4; a .gif name, or no ffmpeg: a GIF)");
  a->add_option("--fps", o.fps, "frames a second (default 25); one frame per snapshot");
  a->add_option("--from", o.from, "first snapshot time [s] (default: the first)");
  a->add_option("--to", o.to, "last snapshot time [s] (default: the last)");
  a->add_option("--exaggerate", o.exaggerate, "factor on the beams' deflection from their chord (default: as beam.png)");
  return a;
}

int runAnimate(const AnimateOptions& o) {
  const std::string script = plotScript("nwt_animate.py");
  if (script.empty()) throw std::runtime_error("nwt_animate.py not found (neither installed nor in the source tree)");
  std::vector<std::string> args{o.run};
  if (o.out) args.insert(args.end(), {"--out", *o.out});
  for (const auto& [flag, v] : {std::pair{"--fps", o.fps}, {"--from", o.from}, {"--to", o.to},
                                {"--exaggerate", o.exaggerate}})
    if (v) args.insert(args.end(), {flag, fmt::format("{}", *v)});
  return runPythonScript(script, args);
}

}  // namespace nwt::app
