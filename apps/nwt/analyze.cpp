#include "nwt/analyze.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <stdexcept>
#include <vector>

#include "nwt/output/python_script.h"

namespace nwt::app {

CLI::App* addAnalyzeCommand(CLI::App& app, AnalyzeOptions& o) {
  CLI::App* a = app.add_subcommand(
      "analyze", "spectra, transfer functions from a gauge and extremes of a run folder (docs/waves.md)");
  a->add_option("run", o.run, "the run folder (the output folder of nwt run)")->required();
  a->add_option("--from", o.from, "start of the analysed record [s] (default: after the ramp and the first "
                                  "arrival at the farthest gauge or body)");
  a->add_option("--reference", o.reference, "the gauge of the transfer functions (default: the first gauge)");
  a->add_option("--segment", o.segment, "Welch segment length [s] (default: the record / 4.5, at most 32 / the peak frequency)");
  a->add_option("--decay", o.decay, "fit w0, zeta, B1, B2 of the free decay of this body dof instead (docs/waves.md)")
      ->check(CLI::IsMember({"sway", "heave", "roll"}));
  a->add_option("--body", o.body, "the body of --decay (default: the first)");
  a->add_option("--stiffness", o.stiffness, "--decay: its restoring stiffness [N/m^2 or N m/rad per metre] "
                                           "(default: the lone body's hydrostatic one)");
  a->add_option("--min-amplitude", o.min_amplitude, "--decay: half cycles used while above this fraction of the first (0.05)");
  a->add_option("--skip", o.skip, "--decay: half cycles left out at the start (default 4: two cycles, the release's transient)");
  return a;
}

int runAnalyze(const AnalyzeOptions& o) {
  const std::string script = plotScript("nwt_analyze.py");
  if (script.empty()) throw std::runtime_error("nwt_analyze.py not found (neither installed nor in the source tree)");
  std::vector<std::string> args{o.run};
  if (o.from) args.insert(args.end(), {"--from", fmt::format("{}", *o.from)});
  if (o.reference) args.insert(args.end(), {"--reference", *o.reference});
  if (o.segment) args.insert(args.end(), {"--segment", fmt::format("{}", *o.segment)});
  if (o.decay) {
    const std::vector<std::string> d = decayArguments(o);
    args.insert(args.end(), d.begin(), d.end());
  }
  return runPythonScript(script, args);
}

}  // namespace nwt::app
