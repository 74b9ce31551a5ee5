// A hull on a model-test rig (docs/scenario.md `bodies.N.motion.dofs`, docs/coupling.md
// "Restrained hulls"): some of its planar motions (sway x, heave y, roll theta) free,
// the others held by the rig, and a guide mass that moves with it in sway only.
//
// Frames: W is Ground; B the hull's frame; A the rig's axis point, fixed in B (a_B [m]:
// the centre of mass by default, or a roll axle). The rig is a chain of Simbody
// mobilizers from Ground, each free motion one coordinate, A's motion in W:
//   sway:   MobilizedBody::Slider along W's x, q = x_A - x_A0 [m]
//   heave:  MobilizedBody::Slider along W's y (its F and M frames turned +90 deg about
//           z), q = y_A - y_A0 [m]
//   roll:   MobilizedBody::Pin about z through A, q = theta of B in W [rad]
// in that order; between two of them a rig body that moves with the hull in the
// earlier ones: massless, but for the sway carriage, which carries the sway rig mass
// M [kg/m] (then the carriage is there also alone, with the hull welded to it). All
// three free and M = 0 is addFreeHull's Planar (q = [theta, x, y] of B's origin).
// With roll held, B keeps theta0; with a translation held, A keeps its x0 or y0.
//
// The rig's force on the hull (what a dynamometer between the model and the rig reads)
// is Simbody's reaction at the hull's own mobilizer, at A, in W: [rx, ry, rmz] per metre
// of width [N/m, N/m, N m/m]. A free motion's component is 0 (no mobility force), but rx
// with a sway carriage of mass M: -M times its acceleration.
// Files including this header need -UNDEBUG (linking nwt_bodies adds it).
#pragma once

#include <Simbody.h>

namespace nwt::bodies {

struct RigOptions {
  bool sway = true, heave = true, roll = true;  ///< the free motions (at least one)
  SimTK::Vec2 axis_B{0, 0};                     ///< A in B [m]
  double sway_mass = 0.0;                       ///< M [kg/m] >= 0, moving in sway only (needs sway)
  /// The hull is on addFreeHull's Planar: every motion free and no sway mass.
  bool isPlanar() const { return sway && heave && roll && sway_mass == 0.0; }
};

/// The hull and the mobilized bodies whose coordinate is each free motion (an empty
/// handle for a held one).
struct Rig {
  SimTK::MobilizedBody hull;  ///< the hull's body (B)
  SimTK::MobilizedBody sway;  ///< Slider: q = x_A - x_A0 [m]
  SimTK::MobilizedBody heave; ///< Slider: q = y_A - y_A0 [m]
  SimTK::MobilizedBody roll;  ///< the hull on its Pin: q = theta [rad]
  SimTK::MobilizedBody carriage;  ///< the sway carriage (mass M, or massless), when there is one
  RigOptions options;
  /// The reference roll [rad] of the rig's angle (joints.csv `.angle`): the roll it was
  /// built at; the scenario sets the given roll `bodies.N.roll` (without statics a rig is
  /// built at the released roll).
  double theta0 = 0.0;
};

/// Adds the hull (mass [kg/m] at com_B, inertia_about_com [kg m^2/m], B at p_WB0 [m]
/// with roll theta0 [rad]) on the rig of `rig`. Throws InputError for no free motion,
/// a negative or non-finite sway mass, a sway mass without sway, a non-finite axis or
/// the hull's mass properties (planarMassProperties).
Rig addRigHull(SimTK::SimbodyMatterSubsystem& matter, double mass, double inertia_about_com,
               const SimTK::Vec2& com_B, const SimTK::Vec2& p_WB0, double theta0, const RigOptions& rig);

/// The rig's force on the hull at A in W, [rx, ry, rmz] [N/m, N/m, N m/m], at a state
/// realised to Acceleration (calcMobilizerReactionForces). Zero on a Planar hull.
SimTK::Vec3 calcRigReaction(const SimTK::State& s, const Rig& rig);

/// Adds [dx, dy, droll] [m, m, rad] to the free coordinates of the rig (A moved by dx,
/// dy, B turned by droll about A; on a Planar hull B's origin moved); InputError(key)
/// for an offset on a held motion.
void addRigOffsets(SimTK::State& s, const Rig& rig, const SimTK::Vec3& d, const std::string& key = "initial");

}  // namespace nwt::bodies
