// Viscous roll damping of a hull section from its own geometry (key bodies.N.damping.roll:
// ikeda, docs/scenario.md): the section's beam, draft, area coefficient, bilge, wetted girth and
// the roll axis' depth, and from them Ikeda's eddy making and Kato's skin friction
// (nwt/bem/analytic/ikeda_roll_damping.h, the formulas and their sources). Never the wave
// part, which the BEM has. Per metre of length (the tank is 2D), SI units.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "nwt/bem/analytic/ikeda_roll_damping.h"
#include "nwt/bem/body.h"

namespace nwt::bem {

/// A section upright in its frame B, cut at the still water level y_B = level.
struct RollDampingSection {
  double level = 0.0;         ///< the still waterline O in B [m]
  double beam = 0.0;          ///< B: the waterline beam [m]
  double draft = 0.0;         ///< d: the deepest point below the waterline [m]
  double area = 0.0;          ///< A: the submerged area [m^2]
  double sigma = 0.0;         ///< A / (B d) [-]
  double centroid_y = 0.0;    ///< y_B of the centre of buoyancy [m]
  double girth = 0.0;         ///< S_f: the wetted girth [m] (the wetted area per metre)
  double mean_radius = 0.0;   ///< r_f: (1 / S_f) int |p - axis| ds over the wetted girth [m]
  double OG = 0.0;            ///< the axis' depth below the waterline [m] (> 0: below)
  /// Polygons: the beam between [m] and the mean depth below the waterline [m] of the outermost
  /// convex submerged vertices on each side (the bilge corners, or the hard chines: for the
  /// seed's hull its chines, 0.6 m apart and 0.432 m deep); 0 for circles. One such vertex only
  /// (a V section): corner_beam 0 and its depth.
  double corner_beam = 0.0, corner_depth = 0.0;
};

/// The section's quantities (a circle as a regular 4096-gon: girth and area within 4e-7).
/// Throws InputError("damping") when the section does not pierce the level (no submerged part,
/// or nothing above it).
RollDampingSection calcRollDampingSection(const HullSection& hull, double level, const Eigen::Vector2d& axis_B);

/// Inputs of calcIkedaRollDamping.
struct IkedaRollDampingOptions {
  double density = 1000.0;   ///< rho [kg/m^3]
  double viscosity = 1e-6;   ///< nu [m^2/s] (fresh water at 20 deg C: 1.00e-6)
  double frequency = 0.0;    ///< w [rad/s] of Kato's laminar friction (> 0)
  double amplitude = 0.1;    ///< phi_a [rad] of Kato's turbulent Reynolds number (> 0)
  /// R [m]: use the round-bilge eddy making of [I78] with this bilge radius (a polygon that
  /// stands for a round-bilge hull). Default: a circle's radius (round bilge); a polygon has
  /// sharp corners, so Ikeda's barge formula [I93] at its corners.
  std::optional<double> bilge_radius;
};

/// The roll terms of a section: M = -B1 phi' - B2 phi' |phi'| about the axis [N m per metre].
struct IkedaRollDamping {
  RollDampingSection section;
  std::string eddy_method;     ///< "round_bilge" [I78] or "barge" [I93]
  double C_R = 0.0;            ///< eddy-making coefficient [-]
  double eddy_B2 = 0.0;        ///< rho d^4 C_R / 2 [N m s^2/rad^2], d the draft (barge: the corner depth)
  std::optional<analytic::RoundBilgeEddy> round_bilge;  ///< its parts, for "round_bilge"
  analytic::KatoFriction friction;
  double B1() const { return friction.B1; }             ///< [N m s/rad]
  double B2() const { return eddy_B2 + friction.B2; }   ///< [N m s^2/rad^2]
};

/// Ikeda's eddy making and Kato's friction of `hull` rolling about axis_B, upright, cut at
/// y_B = level. Throws InputError from the section (key "damping"), the Lewis form
/// ("damping.sigma": no Lewis form of this section), the formulas' ranges ("damping.OG":
/// the axis at or below the keel or corners; "damping.bilge_radius") and Kato's arguments
/// ("damping.frequency", "damping.amplitude", "damping.viscosity").
IkedaRollDamping calcIkedaRollDamping(const HullSection& hull, double level, const Eigen::Vector2d& axis_B,
                                      const IkedaRollDampingOptions& options);

}  // namespace nwt::bem
