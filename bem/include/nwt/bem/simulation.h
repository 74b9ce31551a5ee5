// Runs a Tank in time: the free-surface state, the integrator and the last two
// evaluations (double buffer), with the per-step checks of a run that goes bad.
#pragma once

#include <functional>
#include <memory>

#include "nwt/bem/tank.h"
#include "nwt/bem/time_stepper.h"

namespace nwt::bem {

/// Prescribed body motion: the body states and accelerations ([a_x, a_y, alpha] of
/// each origin, 3 nb) at time t. For radiation problems; free bodies go through
/// Simbody (coupling/).
using PrescribedBodies = std::function<void(double t, std::vector<BodyState>& bodies, Eigen::VectorXd& accel)>;

/// Everything that determines the rest of a TankSimulation's run, for checkpoints:
/// restoring it with setSteppingState() on a simulation of the same tank and
/// stepping on gives bit-for-bit the states of the uninterrupted run.
struct TankSteppingState {
  double t = 0.0;                        ///< time [s]
  long steps = 0;                        ///< steps taken so far
  long evaluations = 0;                  ///< tank evaluations so far
  long regrids = 0;                      ///< free-surface regrids so far (bem/regrid.h)
  Eigen::VectorXd y;                     ///< FreeSurfaceState::pack(): [x; y; phi] [m, m, m^2/s]
  std::vector<int> segments;             ///< node count of each free-surface segment
  std::vector<Eigen::VectorXd> history;  ///< integrator derivatives, newest first (empty when none is known)
};

class TankSimulation {
 public:
  explicit TankSimulation(const Tank& tank);
  TankSimulation(const Tank& tank, FreeSurfaceState initial, double t0 = 0.0);
  /// A tank whose bodies move as prescribed.
  TankSimulation(const Tank& tank, PrescribedBodies motion, double t0 = 0.0);

  double time() const { return t_; }
  long steps() const { return steps_; }
  /// Free-surface regrids so far (steps after which regridIfDue changed the surface).
  long regrids() const { return regrids_; }
  FreeSurfaceState state() const { return FreeSurfaceState::unpack(y_, segments_); }
  const TimeStepper& stepper() const { return stepper_; }
  TimeStepper& updStepper() { return stepper_; }

  /// The evaluation at the current (time, state), computed on demand; with
  /// `pressure` also the dPhi/dt problem and the pressure on every node (by the
  /// method chosen in TimeOptions::dphidt).
  const TankEvaluation& current(bool pressure = false);

  /// One step of dt, then the smoothing and the regrid (regridIfDue) that are due
  /// after it; either restarts the integrator's history (ABM4 starts up again with
  /// RK4 steps, as at t = 0). Throws RunError (state left at the last good step).
  void step();

  /// Advances to time `t_end` [s] in whole steps.
  void runTo(double t_end);

  /// The stepping state (time, free surface, integrator history, counters).
  TankSteppingState getSteppingState() const;
  /// Restores a state from getSteppingState() of a simulation of the same tank and
  /// options. The backward-difference pressure (time.dphidt) needs no more: the
  /// next step keeps the evaluation at its start, as the uninterrupted run does.
  /// Throws InputError (key "restart") when the node count, the segments or the
  /// history do not fit this tank.
  void setSteppingState(const TankSteppingState& s);

 private:
  void rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt);
  const Tank& tank_;
  PrescribedBodies motion_;
  TimeStepper stepper_;
  double t_ = 0.0;
  long steps_ = 0;
  long regrids_ = 0;
  Eigen::VectorXd y_;
  std::vector<int> segments_;
  std::unique_ptr<TankEvaluation> ev_[2];
  int last_ = -1;  // slot of the last evaluation
  // For the backward-difference pressure: the evaluation of the previous step.
  std::unique_ptr<TankEvaluation> prevEv_;
  bool prevValid_ = false;
};

}  // namespace nwt::bem
