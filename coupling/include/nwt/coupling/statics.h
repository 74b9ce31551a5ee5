// Static equilibrium in still water of a Simbody structure of floating hulls
// (docs/statics.md): every free generalized coordinate (hull poses, beam link angles)
// balances gravity, the springs and the hydrostatic loads.
//
// Hydrostatics: in still water (p = -rho g y below y = level) the pressure load on hull
// k per unit width is exactly
//   F_k = rho g A_k(q) e_y   at the centroid c_k(q) of the submerged area A_k
// (bem::HullSection::calcSubmerged: the section clipped at the still water level).
// Residual (generalized forces on the free coordinates, u = 0, udot = 0):
//   f(q) = -r,  r = calcResidualForceIgnoringConstraints(applied mobility forces,
//                   applied body forces of every force element + F_k at c_k, udot = 0)
// i.e. f = J^T (body forces) + mobility forces: Simbody's gravity and springs plus the
// buoyancy, with the dampers at u = 0 giving nothing. The system must not contain a
// HydroForce (solve before adding it).
//
// Newton: J = df/dq by central differences of f (h = 1e-7 m or rad); step dq = -J^-1 f
// (Eigen ColPivHouseholderQR), limited to 0.1 rad / 0.1 L per coordinate; backtracking
// line search on |f_s|^2 (halving, Armijo 1e-4); converged when
//   |f_s|_inf = max_i |f_i| / s_i <= tolerance,  s_i = W (translation) or W L (rotation),
// W = g x the mass of the whole structure [N/m], L the largest hull size [m].
//
// Mobilizers: Planar, Pin and Slider (a rig's, bodies/rig.h); Weld and prescribed ones
// keep their q.
// Sway: in still water no load is horizontal, so the x coordinate of a free hull on
// Ground (a Planar's x, or a Slider on Ground along x: a rig's sway) has no stiffness
// (neutral equilibrium, a singular J). Those x are held at
// their given values; their residual is still evaluated and must vanish (the
// horizontal forces on the structure sum to zero exactly).
//
// At the solution the stiffness K = -(J + J^T)/2 (J of the last iteration) must be
// positive definite: a negative eigenvalue is an unstable equilibrium (it capsizes).
//
// Files including this header need -UNDEBUG (linking nwt_coupling adds it).
#pragma once

#include <Simbody.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nwt/bem/body.h"

namespace nwt::coupling {

/// A hull of the structure that feels buoyancy.
struct StaticsHull {
  SimTK::MobilizedBody body;  ///< its Simbody body (frame = the section's frame B)
  bem::HullSection section;   ///< in B
  std::string name;           ///< for reports and errors (the scenario's body name)
  bem::BodyState given;       ///< the given pose (offsets are reported from it)
};

struct StaticsOptions {
  double density = 1000.0;   ///< rho [kg/m^3]
  double gravity = 9.81;     ///< g [m/s^2]
  double level = 0.0;        ///< still water level y_W [m]
  double tolerance = 1e-10;  ///< on |f_s|_inf [-] (> 0)
  int max_iterations = 50;   ///< Newton iterations (>= 1)
};

/// One hull at equilibrium.
struct StaticsBodyResult {
  std::string name;
  bem::BodyState pose;           ///< of B in W [m, rad], at rest
  double draft = 0.0;            ///< deepest point of the section below the still water level [m]
  double heel = 0.0;             ///< roll angle theta [rad]
  Eigen::Vector3d offset{0, 0, 0};  ///< pose - given pose: dx [m], dy [m], droll [rad]
  double area = 0.0;             ///< submerged area [m^2] (per unit width)
};

struct StaticsResult {
  std::vector<StaticsBodyResult> bodies;  ///< in the order of the hulls given
  int iterations = 0;                     ///< Newton iterations
  long evaluations = 0;                   ///< residual evaluations (each: every hull's calcSubmerged)
  double residual = 0.0;                  ///< final |f_s|_inf [-]
  int free_coordinates = 0;               ///< coordinates solved for (the sway x excluded)
  double min_stiffness = 0.0;             ///< smallest eigenvalue of K (scaled, [-]); > 0 = stable
  double wall_s = 0.0;                    ///< wall time of the solve [s]
};

/// Finds the equilibrium starting from the q of `state` and writes it into `state`
/// (q of the free coordinates; u = 0). Prescribed (Motion) and welded mobilizers are
/// kept as they are, at t = state's time.
/// Throws InputError (key "initial.statics", naming the body and the last residual)
/// when no equilibrium is found: a hull sinks (fully submerged), leaves the water, the
/// equilibrium is unstable or heels past 90 deg (capsizes), the Jacobian is singular,
/// the line search or max_iterations fails; InputError for bad options, an empty
/// `hulls`, or a hull of another system.
StaticsResult solveStatics(const SimTK::MultibodySystem& system, SimTK::State& state,
                           const std::vector<StaticsHull>& hulls, const StaticsOptions& options = {});

/// The pose of a body frame in Ground at `state` (Stage::Position), as a bem::BodyState
/// with zero velocities.
bem::BodyState calcBodyPose(const SimTK::State& state, const SimTK::MobilizedBody& body);

}  // namespace nwt::coupling
