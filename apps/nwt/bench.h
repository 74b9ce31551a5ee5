// nwt bench: one timed run of a scenario (default: the seed's catamaran) with the
// cost per step split into assembly, LU factorisation, solves, structure sub-steps
// (Simbody), output and the rest, against one dense LU of the same size
// (docs/benchmarks.md).
#pragma once

#include "nwt/scenario/scenario.h"

namespace nwt::app {

/// Runs `scenario` (outputs to a temporary folder, removed afterwards; plots off) on
/// `threads` assembly threads and prints the table to stdout. Returns the run's exit code.
int runBench(Scenario scenario, int threads);

}  // namespace nwt::app
