// The interface between the Simbody force element (HydroForce) and a fluid model
// (the BEM tank, or a synthetic model in tests). See docs/coupling.md.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "nwt/bem/tank/events.h"
#include "nwt/bem/geometry/body.h"
#include "nwt/bem/error.h"
#include "nwt/bem/solver/bem_solver.h"
#include "nwt/bem/solver/profile.h"

namespace nwt::coupling {

/// A fluid model that HydroForce evaluates at every force evaluation of the
/// multibody system (each Runge-Kutta stage: e.g. 5 calls per RungeKuttaMerson step).
///
/// The fluid state z (free-surface x, y, phi, ...) is integrated by Simbody as
/// auxiliary Z states of HydroForce's force subsystem: Simbody owns z, the model
/// only maps (t, z, body states) -> (dz/dt, loads). A model therefore must not keep
/// its own copy of the time-stepped state; it may cache work per call.
class HydroModel {
 public:
  virtual ~HydroModel() = default;
  /// Number of bodies nb; loads are 3 nb long.
  virtual int getNumBodies() const = 0;
  /// Size of the fluid state z (>= 0).
  virtual int getFluidStateSize() const = 0;
  /// z at the start of the run (size getFluidStateSize()).
  virtual Eigen::VectorXd getInitialFluidState() const = 0;
  /// At time t [s] with fluid state z and body states (pose/velocity of each body
  /// frame B in the tank frame W, see bem/geometry/body.h), returns dz/dt (size of z) and the
  /// loads F0 (3 nb) and Ma (3 nb x 3 nb, symmetric): the load on body k, at B_k in W,
  /// is  F0_k - sum_j Ma_kj a_j,  a_j = [ax, ay, alpha] of body j's origin, in W.
  /// May throw RunError (the exception goes out through Simbody's realize/step call).
  virtual void evaluate(double t, const Eigen::VectorXd& z, const std::vector<bem::BodyState>& bodies,
                        Eigen::VectorXd& zdot, bem::BodyLoads& loads) = 0;
  /// Called right after evaluate(), in the same force evaluation, with the body
  /// accelerations a (3 nb: [ax, ay, alpha] of each origin in W) that Simbody will
  /// produce (for pressure output: p = p0 - dp/da a). Default: no-op.
  virtual void setAccelerations(const Eigen::VectorXd& a) { (void)a; }
  /// Carries a vector laid out like z (a derivative of it) from the old fluid state to
  /// the remapped one, in place (remapFluidState).
  using FluidCarry = std::function<void(Eigen::Ref<Eigen::VectorXd>)>;
  /// Called by CoupledSimulation after step number `step` (>= 1): the model may
  /// redistribute its fluid state z in place (free-surface regridding). Returns true
  /// when it changed z. With `carry` set (here to a function), the integrator carries
  /// its history of z's derivatives to the new z with it; left empty, the history
  /// restarts. It must depend only on `step` and z (restarts repeat it). Default: no change.
  virtual bool remapFluidState(long step, Eigen::VectorXd& z, FluidCarry& carry) {
    (void)step;
    (void)z;
    (void)carry;
    return false;
  }
  /// The same with the time t [s] and the body states at the step's end (what a model
  /// needs to treat the contacts of its fluid with the bodies: TankHydro's waterlines).
  /// It may throw RunError (a cut the model was told to stop at). It must depend only on
  /// its arguments. `carry` as above: a model that changes z in other ways than by a
  /// map of the old variables to the new leaves it empty. Default:
  /// remapFluidState(step, z, carry).
  virtual bool remapFluidState(long step, double t, Eigen::VectorXd& z, const std::vector<bem::BodyState>& bodies,
                               FluidCarry& carry) {
    (void)t;
    (void)bodies;
    return remapFluidState(step, z, carry);
  }
  /// The node count of each free-surface segment of z, for the stepping state
  /// (checkpoints are checked against it); empty when z has no such layout. Default: empty.
  virtual std::vector<int> getFluidSegments() const { return {}; }
  /// The events (bem/tank/events.h) of the model since the last call, which it forgets
  /// (CoupledSimulation::takeEvents); none by default.
  virtual bem::EventList takeEvents() { return {}; }
  /// The events still under way (bem::Driver::getUnfinishedEvents); none by default.
  virtual bem::EventList getUnfinishedEvents() const { return {}; }
  /// Called by CoupledSimulation at the end of every step, with the state realised at
  /// the step's end: time t [s] and fluid state z, the model's last evaluate() being at
  /// them. The model may update its memory between steps (getMemory: TankHydro's breaking
  /// crests) and throw RunError (a breaking crest with waves.breaking: stop). Default:
  /// nothing.
  virtual void endStep(double t, const Eigen::VectorXd& z) {
    (void)t;
    (void)z;
  }
  /// The model's memory between evaluations, packed: what evaluate() keeps from one
  /// call to the next besides caches that it recomputes (a lagging scheme's previous
  /// accelerations, ...). It belongs to the stepping state (bem::SteppingState::model,
  /// CoupledSimulation's checkpoints): setMemory(getMemory()) on a model in the same
  /// configuration continues the run bit for bit. Default: none (empty).
  virtual Eigen::VectorXd getMemory() const { return {}; }
  /// Restores getMemory() (an empty `memory`: the state at the start of a run). Throws
  /// InputError (key "restart") when `memory` does not fit the model. Default: accepts
  /// only an empty memory.
  virtual void setMemory(const Eigen::VectorXd& memory) {
    if (memory.size() != 0)
      throw InputError("restart", "the checkpoint has a fluid-model memory of " + std::to_string(memory.size()) +
                                      " values; this model keeps none");
  }
  /// Called by CoupledSimulation right before the corrector's evaluation of an
  /// Adams step: the next evaluate() (at the time of the previous one) may solve on
  /// the previous evaluation's boundary. Default: ignored.
  virtual void offerBoundaryReuse() {}
  /// The times and counts of the model's BEM solver(s) so far (bem/solver/profile.h).
  /// Default: none (zero).
  virtual bem::Profile getProfile() const { return {}; }
  /// Threads of the model's BEM assembly (bem::BemSolver::setNumThreads: InputError
  /// for n < 1). Default: no solver, nothing to split (n is only checked).
  virtual void setNumThreads(int n) { bem::checkNumThreads(n); }
};

}  // namespace nwt::coupling
