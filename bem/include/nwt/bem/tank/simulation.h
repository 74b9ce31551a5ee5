// Runs a Tank in time: the free-surface state, the integrator and the last two
// evaluations (double buffer), with the per-step checks of a run that goes bad.
#pragma once

#include <functional>
#include <memory>

#include <utility>

#include "nwt/bem/waves/breaking.h"
#include "nwt/bem/tank/driver.h"
#include "nwt/bem/tank/run_settings.h"
#include "nwt/bem/tank/tank.h"
#include "nwt/bem/tank/time_stepper.h"

namespace nwt::bem {

/// Prescribed body motion: the body states and accelerations ([a_x, a_y, alpha] of
/// each origin, 3 nb) at time t. For radiation problems; free bodies go through
/// Simbody (coupling/).
using PrescribedBodies = std::function<void(double t, std::vector<BodyState>& bodies, Eigen::VectorXd& accel)>;

/// The tank's Driver: its stepping state is of kind "tank", y the free surface
/// FreeSurfaceState::pack() and the history the integrator's derivatives.
class TankSimulation : public Driver {
 public:
  explicit TankSimulation(const Tank& tank);
  TankSimulation(const Tank& tank, FreeSurfaceState initial, double t0 = 0.0);
  /// A tank whose bodies move as prescribed.
  TankSimulation(const Tank& tank, PrescribedBodies motion, double t0 = 0.0);

  const char* getKind() const override { return "tank"; }
  double getTime() const override { return t_; }
  double getStepSize() const override { return stepper_.getStepSize(); }
  long getNumSteps() const override { return steps_; }
  long getNumEvaluations() const override { return stepper_.getNumEvaluations(); }
  /// Free-surface remaps so far (steps after which regridIfDue or treatWaterlines changed
  /// the surface).
  long getNumRegrids() const override { return regrids_; }
  /// The sum of the profiles of the two evaluation slots' solvers (the BEM work of
  /// this simulation's steps and of current()).
  Profile getProfile() const override;
  /// Threads of the assembly of both slots' solvers (BemSolver::setNumThreads).
  void setNumThreads(int n) override;
  FreeSurfaceState getSurface() const { return FreeSurfaceState::unpack(y_, segments_); }
  const TimeStepper& getStepper() const { return stepper_; }
  TimeStepper& updStepper() { return stepper_; }

  /// The evaluation at the current (time, state), computed on demand; with
  /// `pressure` also the dPhi/dt problem and the pressure on every node (by the
  /// method chosen in TimeOptions::dphidt).
  const TankEvaluation& current(bool pressure = false);

  /// One step of dt, then the smoothing, the waterlines' treatment (treatWaterlines,
  /// jet_cut.h: with prescribed bodies; its events go to takeEvents()) and the regrid
  /// (regridIfDue) that are due after it. The smoothing and a treatment that changed the
  /// surface restart the integrator's history (ABM4 starts up again with RK4 steps, as
  /// at t = 0; a treatment counts in getNumRegrids()); a regrid alone carries it to the
  /// new nodes (RegridMap). Before the step, the breaking crests of the current state
  /// (BreakingTracker::update on current(), the evaluation the step starts from): their
  /// zones damp this step and the next ones. Throws RunError (state left at the last
  /// good step; with waves.breaking: stop, at a breaking crest; a cut with
  /// bodies.N.green_water: stop throws at the step's end).
  void step() override;
  /// The events (events.h) of the steps since the last call.
  EventList takeEvents() override { return std::exchange(events_, {}); }
  /// The breaking crests still being damped (BreakingTracker::unfinishedEvents).
  EventList getUnfinishedEvents() const override { return breaking_.unfinishedEvents(); }
  /// The breaking events' state (its zones: part of the stepping state, `model`).
  const BreakingTracker& getBreaking() const { return breaking_; }
  BreakingTracker& updBreaking() { return breaking_; }

  /// Advances to time `t_end` [s] in whole steps (a run: RunSettings::end).
  void runTo(double t_end);

  /// The stepping state (time, free surface, integrator history, counters, and in
  /// `model` the breaking zones open, BreakingTracker::pack, empty when none).
  SteppingState getSteppingState() const override;
  /// Restores a state from getSteppingState() of a simulation of the same tank and
  /// options. The backward-difference pressure (time.dphidt) needs no more: the
  /// next step keeps the evaluation at its start, as the uninterrupted run does.
  /// Throws InputError (key "restart") when the kind is not "tank", or the node
  /// count, the segments, the history or the breaking state do not fit this tank.
  void setSteppingState(const SteppingState& s) override;

 private:
  void rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt);
  const Tank& tank_;
  PrescribedBodies motion_;
  TimeStepper stepper_;
  double t_ = 0.0;
  long steps_ = 0;
  long regrids_ = 0;
  EventList events_;  // since the last takeEvents()
  BreakingTracker breaking_;
  Eigen::VectorXd y_;
  std::vector<int> segments_;
  std::unique_ptr<TankEvaluation> ev_[2];
  int last_ = -1;  // slot of the last evaluation
  bool reuseNext_ = false;  // the next rhs() is an ABM4 corrector's (Tank::reevaluate on slot last_)
  // For the backward-difference pressure: the evaluation of the previous step.
  std::unique_ptr<TankEvaluation> prevEv_;
  bool prevValid_ = false;
};

}  // namespace nwt::bem
