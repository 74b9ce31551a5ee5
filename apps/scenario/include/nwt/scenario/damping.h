// The viscous damping of a scenario's bodies (bodies.N.damping, docs/scenario.md) as
// summary.json reports it and as the end report of nwt run prints it: the coefficients
// applied and, with `roll: ikeda`, the section's quantities and Ikeda's and Kato's terms.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "nwt/scenario/scenario.h"

namespace nwt::app {

/// True when a body of `sc` has damping.
bool hasDamping(const Scenario& sc);

/// summary.json `damping`: {body name: {linear: [3], quadratic: [3] (applied: the given plus
/// Ikeda's), given: {linear, quadratic}, ikeda: {method, C_R, eddy_B2, friction: {B1, B2,
/// reynolds, Cf_laminar, Cf_turbulent}, section: {beam_m, draft_m, sigma, OG_m, ...},
/// options: {frequency_rad_s, amplitude_rad, viscosity_m2_s, bilge_radius_m}}}} for the
/// bodies that have it; units in the key names, per metre of width.
nlohmann::json dampingJson(const Scenario& sc);

/// The end report's lines ("  damping ...\n"), one or two a body with damping.
std::string dampingReport(const Scenario& sc);

}  // namespace nwt::app
