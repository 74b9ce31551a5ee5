// Static equilibrium of a scenario's structure in still water (docs/statics.md):
// the scenario side of coupling::solveStatics, used by `nwt run` (CoupledRunner starts
// from it when initial.statics is on) and by `nwt statics SCENARIO`, which prints the
// same report without running.
#pragma once

#include <Simbody.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "nwt/coupling/statics.h"
#include "nwt/scenario/scenario.h"
#include "nwt/scenario/structure.h"

namespace nwt::app {

/// Solves the equilibrium of `structure` (built by buildStructure from `sc`, with
/// gravity, no HydroForce yet) from the q of `state`, writes it into `state` and then
/// adds each free root body's release offsets (bodies.#.initial: dx, dy, droll) to its
/// Planar q. Throws InputError (exit 2) naming the body as coupling::solveStatics does.
coupling::StaticsResult solveScenarioStatics(const Scenario& sc, const SimTK::MultibodySystem& system,
                                             SimTK::State& state, const Structure& structure);

/// The same on a model of its own (nwt statics): builds the structure and gravity.
coupling::StaticsResult solveScenarioStatics(const Scenario& sc);

/// The summary.json record: {iterations, evaluations, residual, bodies: {name: {draft_m,
/// heel_deg, offset: {dx_m, dy_m, droll_deg}}}}.
nlohmann::json staticsJson(const coupling::StaticsResult& r);

/// The report lines (each "  statics ...\n") of the run's end report and of nwt statics.
std::string staticsReport(const coupling::StaticsResult& r);

}  // namespace nwt::app
