// HydroForce: the hydrodynamic loads of a HydroModel applied to Simbody bodies,
// with the added mass solved exactly (implicitly) and the fluid state integrated as
// Simbody auxiliary (Z) states. Design and equations: docs/coupling.md.
//
// Files including this header need -UNDEBUG (Debian's Simbody is built without
// NDEBUG); linking nwt_coupling adds it.
#pragma once

#include <Simbody.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "nwt/bem/geometry/body.h"
#include "nwt/coupling/hydro_model.h"

namespace nwt::coupling {

class HydroForceImpl;

/// Adds the loads of `model` to `bodies` of `system`.
///
/// Construction creates a NEW GeneralForceSubsystem holding only this force, so it
/// must be constructed AFTER the user has created their own force subsystem(s) and
/// AFTER all their forces (gravity, springs, dampers, ...) are added: from a later
/// subsystem the system's Stage::Dynamics force totals are complete when calcForce
/// runs (from the same subsystem, position-only forces such as MobilityLinearSpring
/// are added after every calcForce). A force subsystem created after this one is
/// rejected at realizeTopology.
///
/// At every force evaluation (Stage::Dynamics), with u the generalized speeds, F the
/// free (not prescribed/locked) and K the known-udot ones:
///  1. B_k pose/velocity -> bem::BodyState; model.evaluate(t, z, ...) -> zdot, F0, Ma.
///  2. r = M udot0 + f_inertial - f_applied(other forces), udot0 = [0 on F, known on K]
///     (calcResidualForceIgnoringConstraints); M = calcM.
///  3. Jp (3 nb x n): rows vx, vy, wz of each body origin of calcFrameJacobian; the
///     bias b' = Jdot u (calcBiasForFrameJacobian) + Jp_K udot_K.
///  4. (M_FF + Jp_F^T Ma Jp_F) udot_F = -r_F + Jp_F^T (F0 - Ma b')   (LDLT)
///  5. a = Jp udot + b', and each body gets F_k = F0_k - (Ma a)_k at its origin, in
///     Ground ([fx, fy] force, mz torque), so Simbody's own forward dynamics gives
///     exactly udot of step 4: the added mass is implicit and exact, stable for
///     bodies lighter than their added mass. With Ma = 0, F = F0 exactly.
///
/// Prescribed motion (a Motion on a mobilizer, or a locked mobilizer) is supported:
/// its u's are in M and in the residual but their udot are taken as known (computed by
/// Simbody from the Motion); its body gets the hydro load too (it goes into the motion
/// force). Welded bodies have no u's and a = 0.
/// Constraints are NOT supported yet: realizeTopology throws InputError when the
/// matter subsystem has any Constraint.
///
/// Units: loads per unit width [N/m, N/m, N m/m] as the 2D tank gives them; the
/// Simbody masses must be per unit width too [kg/m, kg m^2/m] (docs/coupling.md).
///
/// The Force and subsystem are owned by `system`; this handle and `model` must
/// outlive any use of `system` (the force keeps references to both).
class HydroForce {
 public:
  /// Throws InputError: no bodies, Ground in `bodies`, a body twice, a body of another
  /// matter subsystem, model.getNumBodies() != bodies.size(), a model with
  /// getInitialFluidState().size() != getFluidStateSize(), or constraints present; and, for a
  /// TankHydro model, a joint to a hull (a beam's link or end; not a lone welded mass) at a point
  /// more than bem::HullSection::attachmentTolerance() outside the hull's section.
  HydroForce(SimTK::MultibodySystem& system, HydroModel& model, std::vector<SimTK::MobilizedBody> bodies);
  HydroForce(const HydroForce&) = delete;
  HydroForce& operator=(const HydroForce&) = delete;
  ~HydroForce();

  /// The results of the force evaluation at `state` (Simbody's idiom: a lazy
  /// Stage::Dynamics cache entry of the State, written by calcForce), valid while
  /// `state` stays realised to Dynamics; the references point into `state`'s cache.
  /// Each throws SimTK::Exception::CacheEntryOutOfDate when `state` was not realised
  /// to Stage::Dynamics since its last change.
  ///
  /// F0 and Ma (under frozen loads: the frozen ones).
  const bem::BodyLoads& getLoads(const SimTK::State& state) const;
  /// Loads actually applied: F0 - Ma a (3 nb) [N/m, N/m, N m/m].
  const Eigen::VectorXd& getAppliedLoads(const SimTK::State& state) const;
  /// a_j = [ax, ay, alpha] of each body origin in W (3 nb) [m/s^2, m/s^2, rad/s^2]:
  /// equal to what realize(Stage::Acceleration) gives.
  const Eigen::VectorXd& getAccelerations(const SimTK::State& state) const;
  /// Body states passed to the model.
  const std::vector<bem::BodyState>& getBodyStates(const SimTK::State& state) const;
  /// Number of calcForce calls that evaluated the model, over every State, so far.
  long getNumEvaluations() const;
  /// Number of bodies nb.
  int getNumBodies() const;

  /// Multirate sub-stepping (CoupledSimulation): while `state` holds frozen loads (a
  /// discrete variable of the State, Stage::Dynamics), its force evaluations do not
  /// call the model; they apply F0 - Ma a with the frozen F0 (3 nb), Ma (3 nb x 3 nb)
  /// (a still solved exactly) and set dz/dt = 0. Not counted in getNumEvaluations().
  /// Throws InputError when the sizes are not 3 nb.
  void setFrozenLoads(SimTK::State& state, const bem::BodyLoads& loads) const;
  /// Back to evaluating the model at `state`.
  void clearFrozenLoads(SimTK::State& state) const;
  bool isFrozen(const SimTK::State& state) const;
  /// First index of z in the system's Y vector, and its size.
  int getFluidYIndex(const SimTK::State& state) const;
  int getFluidStateSize() const;

  /// HydroModel::remapFluidState(step, t, z, bodies, carry) of the model
  /// (CoupledSimulation, after a step) with the time and the body
  /// states of `state` (realised to Stage::Velocity at least).
  bool remapFluidState(const SimTK::State& state, long step, Eigen::VectorXd& z, HydroModel::FluidCarry& carry);
  /// The body states of `state` as the model sees them (realised to Stage::Velocity);
  /// RunError when a body left the x-y plane.
  std::vector<bem::BodyState> calcBodyStates(const SimTK::State& state) const;
  /// The fluid model (CoupledSimulation: its segments and memory for the stepping state).
  const HydroModel& getModel() const;
  HydroModel& updModel();

  /// The fluid state z in `state` (a copy).
  Eigen::VectorXd getFluidState(const SimTK::State& state) const;
  /// Overwrite z in `state` (e.g. after initialising from a restart); size must match.
  void setFluidState(SimTK::State& state, const Eigen::VectorXd& z) const;

  const SimTK::GeneralForceSubsystem& getForceSubsystem() const { return *forces_; }
  const SimTK::Force::Custom& getForce() const { return force_; }

 private:
  std::unique_ptr<SimTK::GeneralForceSubsystem> forces_;  // non-owning handle after adoption
  SimTK::Force::Custom force_;
  HydroForceImpl* impl_ = nullptr;  // owned by force_ (i.e. by the system)
};

}  // namespace nwt::coupling
