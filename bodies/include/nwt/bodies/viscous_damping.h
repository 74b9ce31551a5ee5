// Viscous damping of a hull, the part of the real damping that potential flow lacks (eddy
// making, skin friction; docs/scenario.md, `bodies.N.damping`): a Simbody force element on
// the body's velocity, per metre of width like the tank's loads,
//   F_x = -b_x v_x - q_x v_x |v_x|,   F_y = -b_y v_y - q_y v_y |v_y|   at the station P,
//   M_z = -b_r w - q_r w |w|          (a couple),
// v = (v_x, v_y) the velocity of P in the tank frame W [m/s], w the body's angular rate
// [rad/s]. Units: b_x, b_y [N s/m^2], b_r [N m s/rad], q_x, q_y [N s^2/m^3], q_r
// [N m s^2/rad^2] (all per metre of width). P is the centre of mass by default; a body rolling
// about a rig's axle should put P on the axle, so that the translational terms act on the
// motions the rig lets the body make and a roll about the axle feels the roll terms only.
// The power -F.v - M w <= 0 is dissipated (no potential energy).
// Files including this header need -UNDEBUG (linking nwt_bodies adds it).
#pragma once

#include <Simbody.h>

#include <string>

namespace nwt::bodies {

struct ViscousDampingOptions {
  SimTK::Vec3 linear{0, 0, 0};     ///< [b_x N s/m^2, b_y N s/m^2, b_r N m s/rad] >= 0
  SimTK::Vec3 quadratic{0, 0, 0};  ///< [q_x N s^2/m^3, q_y N s^2/m^3, q_r N m s^2/rad^2] >= 0
  SimTK::Vec2 point_B{0, 0};       ///< the station P [m] in the body frame B
  bool enabled() const { return linear != SimTK::Vec3(0) || quadratic != SimTK::Vec3(0); }
};

/// Adds the damping of `body` to `forces` and returns the force element. Throws
/// InputError(key + ".linear" / ".quadratic") for a negative or non-finite coefficient (the
/// message names its component, value and unit), InputError(key) for a non-finite point.
/// `key` names the input in messages (e.g. "bodies.0.damping").
SimTK::Force::Custom addViscousDamping(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& body,
                                       const ViscousDampingOptions& d, const std::string& key = "damping");

/// The load [F_x N/m, F_y N/m, M_z N m/m] of the damping at a state realised to Velocity
/// (the force at P, the couple).
SimTK::Vec3 calcViscousDampingLoad(const SimTK::State& s, const SimTK::MobilizedBody& body,
                                   const ViscousDampingOptions& d);

}  // namespace nwt::bodies
