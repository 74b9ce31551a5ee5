// The `nwt` command line tool (docs/scenario.md):
//   nwt run SCENARIO.yaml [--out DIR] [--set KEY=VALUE]... [--quiet] [--force]
//   nwt check SCENARIO.yaml [--set KEY=VALUE]...
//   nwt modes SCENARIO.yaml [--set KEY=VALUE]...   dry natural frequencies [Hz]
// Exit codes: 0 ok, 1 internal error, 2 bad input (nothing written), 3 the run went bad.
#include <CLI/CLI.hpp>

#include <iostream>

#include "nwt/bem/error.h"
#include "nwt/bodies/dry_modes.h"
#include "nwt/run.h"
#include "nwt/scenario/scenario.h"
#include "nwt/structure.h"

int main(int argc, char** argv) {
  CLI::App app{"nwt: 2D fully nonlinear BEM numerical wave tank"};
  app.set_version_flag("--version", std::string("nwt ") + NWT_VERSION);
  app.require_subcommand(1);

  std::string file;
  std::vector<std::string> sets;
  nwt::app::RunOptions run_options;
  auto add_common = [&](CLI::App* sub) {
    sub->add_option("scenario", file, "scenario file (YAML, see docs/scenario.md)")->required();
    sub->add_option("--set", sets, "override a scenario key, e.g. --set wavemaker.frequency=0.9 "
                                   "or --set gauges.1.x=4.5 (repeatable)")
        ->allow_extra_args(false);
  };
  CLI::App* run = app.add_subcommand("run", "run a scenario and write its outputs");
  add_common(run);
  run->add_option("--out", run_options.out_dir, "output folder (default: runs/<scenario name>)");
  run->add_flag("--quiet,-q", run_options.quiet, "no progress output and no warnings");
  run->add_flag("--force,-f", run_options.force, "overwrite an existing output folder");
  CLI::App* check = app.add_subcommand("check", "validate a scenario and print it resolved (YAML)");
  add_common(check);
  CLI::App* modes = app.add_subcommand(
      "modes", "print the natural frequencies [Hz] of the dry structure (no water, no gravity), lowest first, "
               "rigid-body modes as 0");
  add_common(modes);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help / --version: 0; bad usage: 2
  }

  try {
    const nwt::app::Scenario scenario = nwt::app::loadScenario(file, sets);
    if (check->parsed() || !run_options.quiet)
      for (const auto& w : scenario.warnings) std::cerr << "nwt: warning: " << w << "\n";
    if (check->parsed()) {
      std::cout << nwt::app::resolvedYaml(scenario);
      return 0;
    }
    if (modes->parsed()) {
      if (scenario.bodies.empty()) throw nwt::InputError("bodies", "nwt modes: the scenario has no bodies");
      SimTK::MultibodySystem system;
      SimTK::SimbodyMatterSubsystem matter(system);
      SimTK::GeneralForceSubsystem forces(system);
      nwt::app::buildStructure(scenario, matter, forces);
      const SimTK::State s = system.realizeTopology();
      for (double f : nwt::bodies::calcDryModes(system, s)) std::cout << f << "\n";
      return 0;
    }
    return nwt::app::runScenario(scenario, run_options);
  } catch (const nwt::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const nwt::RunError& e) {
    std::cerr << "nwt: the run went bad at t = " << e.time() << " s: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "nwt: internal error: " << e.what() << "\n";
    return 1;
  }
}
