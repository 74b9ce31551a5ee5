// Runs a loaded scenario and writes its outputs (implemented in run.cpp).
#pragma once

#include <string>

#include "nwt/scenario/scenario.h"

namespace nwt::app {

struct RunOptions {
  std::string out_dir;  ///< output folder; "" = runs/<scenario name>
  bool quiet = false;   ///< no progress output at all
  bool force = false;   ///< overwrite an existing output folder
};

/// Runs the scenario. Returns the process exit code: 0 ok, 3 the run went bad.
/// Throws nwt::InputError for bad input (exit 2, no output folder created).
int runScenario(const Scenario& scenario, const RunOptions& options);

}  // namespace nwt::app
