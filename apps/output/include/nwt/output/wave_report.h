// The wave report of a regular-wave run (summary.json `gauges` and `incident_wave`, the
// wave lines of `nwt run`'s end report): the wave the paddle made, told apart from what
// the bodies, the bottom and the far wall send back (docs/waves.md, "The wave report").
//
// Times come from the linear group speed cg at the paddle's depth h, omega = 2 pi f,
// T = 1/f, T_r the ramp: a wave that leaves the paddle at t is steady at x from
// T_r + x / cg + T on. x_R, the first reflector, is the least of the first body's
// up-wave face at rest, the start of the first bottom slope and the far wall (unless a
// beach ends the tank); its reflection reaches x at (2 x_R - x) / cg.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "nwt/bem/tank_options.h"

namespace nwt::app {

/// x_R [m] (header): the least of `bodyX` (the first body's smallest x at rest, +inf
/// without bodies), the last point at the paddle's depth before the bottom first leaves
/// it, and tank.length unless the beach is on; +inf when nothing reflects.
double firstReflectorX(const bem::TankOptions& o, double bodyX);

/// summary.json `gauges.NAME` of gauge `g` (regular moving wavemaker; null otherwise):
/// `linear_height_m` (Biesel), `window_s` [t0, t1], `height_m` = 2 x the first-harmonic
/// amplitude over it (null, with a `note`, when it holds less than two periods), `mean_m`.
/// t0 = T_r + x / cg + T; t1 = min(record end, stop + x / cg, (2 x_R - x) / cg) for a
/// gauge before x_R: the wave before the first reflection can reach it. Behind x_R only
/// the far wall's return limits it (the wave that passed x_R; `behind_m` = x_R). An
/// incident gauge (`gauges.N.incident`) sees no reflection.
nlohmann::json gaugeHeight(const bem::TankOptions& o, int g, double bodyX, const std::vector<double>& t,
                           const std::vector<double>& eta);

/// summary.json `incident_wave` (regular moving wavemaker; null otherwise). The gauges
/// not `incident`, in (0, x_R) and outside the absorbing zone stand on the paddle's flat
/// depth in front of the first reflector; with two or more of them, over the window
///   t0 = T_r + T + max(x_max / cg, (2 x_R - x_min) / cg)   (incident and reflected steady),
///   t1 = min(end, stop + x_min / cg, (2 x_R + x_min) / cg  (the paddle re-reflects; not
///        with an absorbing zone or active absorption), (2 L - x_max) / cg (the far wall's return
///        through the bodies, no beach)),
/// cut to whole periods (at least 2), their first harmonics are split into the incident
/// and the reflected wave: Goda & Suzuki (1976) for two gauges, Mansard & Funke (1980)
/// for more (bem/analytic/reflection.h). Fields: `method` ("goda_suzuki_1976",
/// "mansard_funke_1980", or else "before_first_reflection": the height of the gauge with
/// the longest window of gaugeHeight, or "none"), `gauges`, `window_s`, `height_m` (the
/// incident H), `linear_height_m`, `reflected_height_m`, `reflection_coefficient`,
/// `residual`, `spacing_number`, `well_spaced`, `reflector_x_m`, `note`.
nlohmann::json incidentWave(const bem::TankOptions& o, const std::vector<std::string>& names, double bodyX,
                            const std::vector<double>& t, const std::vector<std::vector<double>>& eta);

/// The end report's wave lines, "  waves ...\n" then one "  gauge ...\n" per gauge, from
/// summary.json's `incident_wave` and `gauges` (`names` in the order of o.gauges).
std::string waveReport(const nlohmann::json& summary, const bem::TankOptions& o, const std::vector<std::string>& names);

}  // namespace nwt::app
