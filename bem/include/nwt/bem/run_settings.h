// The settings of one run of a tank (how long, how the structure is sub-stepped,
// what the outputs call the gauges): not part of the tank model (TankOptions), so
// the same Tank runs to any end time. The scenario loader fills them from the keys
// time.end, time.structure_substeps and gauges.#.name (docs/scenario.md).
#pragma once

#include <string>
#include <vector>

#include "nwt/bem/tank_options.h"

namespace nwt::bem {

struct RunSettings {
  double end = 10.0;  ///< [s] simulated end time: > 0, time.dt <= end <= 1e8 time.dt
  /// [-] RK4 sub-steps of the structure per ABM4 step (coupled runs; 1 = none): the
  /// last argument of coupling::CoupledSimulation's constructor; > 1 needs ABM4.
  int structure_substeps = 1;
  /// The gauges.csv column of each gauge, in the order of TankOptions::gauges (one
  /// name per gauge; the scenario's gauges.#.name).
  std::vector<std::string> gauge_names;
};

/// Checks `run` against the model `tank` it runs: time.end > 0 and finite, time.dt in
/// (0, time.end] with at most 1e8 steps (time.end / time.dt), time.structure_substeps
/// (checkStructureSubsteps) and one gauge name per gauge. Throws InputError naming
/// time.end, time.dt, time.structure_substeps or gauges.
void checkRunSettings(const RunSettings& run, const TankOptions& tank);

/// The steps of `dt` [s] that a run to time `t` [s] from 0 takes: the fewest that reach
/// t (to 1e-9 of a step), ceil(t / dt - 1e-9), so the last output time t is inside the
/// run (`nwt run` to time.end, the Python module's advance_to).
long calcNumSteps(double t, double dt);

}  // namespace nwt::bem
