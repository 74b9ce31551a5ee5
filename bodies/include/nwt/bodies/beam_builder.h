// An elastic beam between hulls as a chain of n rigid uniform links joined by
// rotational springs and dashpots (the seed's model, Eq. 16), built into a Simbody tree.
// See docs/structure.md.
//
// Geometry (2D, z out of the plane): link k (k = 1..n) has its frame L_k at its inboard
// end, x along the link; its centre of mass is at (l/2, 0). Joint i (i = 1..n-1) is at
// the outboard end (l, 0) of link i, the origin of link i+1. phi_k is link k's angle
// about z in Ground.
//
// Mobilizers (Simbody tree, parent -> child):
//   A -> link 1      BeamOptions::root: Weld (seed: link 1 welded to hull 1), Pin (a
//                    pinned end, free rotation, no spring) or Free (Planar: a free end);
//                    F frame on A at p_A, rotated alpha_A about z, M = L_1.
//   link i -> link i+1   Pin about z, with Force::MobilityLinearSpring(c, q0 = 0) and
//                    Force::MobilityLinearDamper(d); a Weld when BeamOptions::rigid.
//   link n -> B      Weld (only when massB is given): a new body B, the second hull.
// The seed catamaran: A = hull 1 (Planar), root = Weld, massB = hull 2, giving the 9
// coordinates [theta1, x1, y1 of hull 1, q of pins 2..7] = [phi1, x, y, phi2 - phi1, ...].
// A free-free chain (modes tests): A = Ground, root = Free, no B.
//
// Units per unit width like the hulls (hull_builder.h): link_mass in kg/m, c in N m/rad/m,
// d in N m s/m; the chain is then "a metre wide".
//
// Files including this header need -UNDEBUG (linking nwt_bodies adds it).
#pragma once

#include <Simbody.h>

#include <string>
#include <vector>

#include "nwt/bem/geometry/body.h"

namespace nwt::bodies {

/// How link 1 is attached to body A.
enum class BeamRoot {
  Weld,  ///< welded (the seed: link 1 rigidly fixed to hull 1)
  Pin,   ///< a Pin about z at p_A, no spring (pinned end)
  Free,  ///< a Planar mobilizer (3 dof, q = [theta, x, y] of L_1 relative to the F frame)
};

struct BeamOptions {
  int links = 7;             ///< n >= 1
  double link_mass = 0.9;    ///< m [kg] (per unit width, as the hull masses)
  double link_length = 0.2;  ///< l [m]
  double stiffness = 67.71;  ///< c [N m/rad] of each joint (>= 0)
  double damping = 0.1;      ///< d [N m s] of each joint (>= 0)
  bool rigid = false;        ///< weld every joint i (no springs/dampers); the root is kept
  BeamRoot root = BeamRoot::Weld;
  std::string name = "beam";  ///< the beam's name in messages (the scenario's `beams.#.name`)
};

/// The hull sections a beam's ends must lie on (addBeam checks them when given, naming
/// the beam; coupling::HydroForce checks every joint on a hull again). An end
/// point passes when it is on or inside the section's outline, or at most
/// bem::HullSection::attachmentTolerance() outside it (a quarter of the section's size:
/// a deck pillar, a bracket), in the body's frame; farther, the beam would hang in the air.
struct BeamEnds {
  const bem::HullSection* A = nullptr;  ///< body A's section, in A's frame (null: not checked)
  const bem::HullSection* B = nullptr;  ///< body B's section, in B's frame (null: not checked; needs massB)
};

struct Beam {
  std::vector<SimTK::MobilizedBody> links;   ///< link 1..n (index k-1)
  std::vector<SimTK::MobilizedBody> joints;  ///< joint i (index i-1): link i+1, whose inboard mobilizer (Pin or Weld) is joint i
  SimTK::MobilizedBody endBody;              ///< B welded to link n, if any (else an empty handle)
  std::vector<SimTK::Force::MobilityLinearSpring> springs;  ///< joint i (index i-1); empty when rigid
  std::vector<SimTK::Force::MobilityLinearDamper> dampers;  ///< joint i (index i-1); empty when rigid
  int size() const { return static_cast<int>(links.size()); }
};

/// Mass properties of a uniform link (mass m, length l) in its frame L (inboard end, x along
/// the link): com (l/2, 0, 0), inertia about the com Izz = m l^2/12 (in-plane), Iyy = Izz (a
/// thin rod) and Ixx = 1e-3 Izz. Ixx, Iyy have no effect in the plane (those rotations are not
/// mobile) but must be nonzero and obey the triangle inequality Izz <= Ixx + Iyy, which is
/// why both cannot be small. Throws InputError for m <= 0 or l <= 0.
SimTK::MassProperties linkMassProperties(double mass, double length);

/// Adds a beam of n = opts.links uniform links from the point p_A [m] of body A, link 1
/// along the direction alpha_A [rad] (in A's frame), joined as described at the top of the
/// file. When massB is given, a new body B with those mass properties (about B's origin, in
/// B) is welded to link n with X_{E B} = *X_endB (identity if null), E being the frame at
/// link n's end ((l, 0) of L_n, axes of L_n): for a straight beam with B's frame parallel to
/// A's and the beam ending at B's origin, pass nothing. Without massB the end of link n is
/// free (nothing is added; add a Constraint for pinned/clamped ends).
/// With `ends`, the start p_A must lie on ends.A and the end of link n, the point
/// (~X_endB).p() in B's frame, on ends.B (the rule at BeamEnds).
/// Throws InputError for n < 1, m <= 0, l <= 0, c < 0, d < 0, non-finite inputs, X_endB
/// or ends.B without massB, or an end off its section ("beam `name`: its start p_A = [x, y] m
/// is d m outside the section of body `hull1` ..."; keys beam.p_A, beam.X_endB);
/// std::invalid_argument if A is not in `matter`.
Beam addBeam(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
             const SimTK::MobilizedBody& A, const SimTK::Vec2& p_A, double alpha_A, const BeamOptions& opts,
             const SimTK::MassProperties* massB = nullptr, const SimTK::Transform* X_endB = nullptr,
             const BeamEnds& ends = {});

/// phi_{i+1} - phi_i [rad] at joint i (1 <= i <= n-1), from the links' rotations in Ground,
/// wrapped to (-pi, pi]; equals the Pin's q (0 for a weld). Stage::Position.
/// Throws std::out_of_range for a bad i.
double calcJointAngle(const SimTK::State& s, const Beam& beam, int i);

/// The bending moment [N m] at joint i, with Eq. 16's sign: the moment about z that joint i
/// applies to link i (link i+1 gets minus it).
///  - Pin: Eq. 16, M_i = c (phi_{i+1} - phi_i - q0) + d (phidot_{i+1} - phidot_i), with c, q0,
///    d read from the joint's spring and damper in s (Stage::Velocity); equals minus the
///    mobility force they apply, and -rmz of jointReaction (which includes it).
///  - Weld: -rmz of jointReaction, the weld's reaction moment (Stage::Acceleration).
/// Throws std::out_of_range for a bad i; Simbody throws if s is not realized far enough.
double calcJointMoment(const SimTK::State& s, const Beam& beam, int i);

/// Simbody's reaction at joint i (1 <= i <= n-1) from calcMobilizerReactionForces: the
/// force and moment the joint applies to link i+1, at the joint point (its M frame origin),
/// in Ground: (rx [N], ry [N], rmz [N m]). Includes the mobility (spring, damper) torque.
/// Stage::Acceleration. Throws std::out_of_range for a bad i.
SimTK::Vec3 calcJointReaction(const SimTK::State& s, const Beam& beam, int i);

/// The same for every mobilized body of the beam at once (one reaction solve): index 0 is
/// the root mobilizer (A -> link 1), index i joint i, and index n the B weld if present; each
/// at its joint point (the B weld: link n's end, not B's origin), on the outboard body, in Ground.
std::vector<SimTK::Vec3> calcBeamReactions(const SimTK::State& s, const Beam& beam);

}  // namespace nwt::bodies
