// Runs a MultibodySystem holding a HydroForce: fixed steps of our own RK4 or
// ABM4 over Simbody's whole state vector Y = [q; u; z] (z: the fluid, as Z
// states), so that the fluid and the bodies advance as one system at fourth
// order. Each evaluation is one realize(Stage::Acceleration), i.e. one BEM solve:
// RK4 costs 4 a step, ABM4 2 (Simbody's RungeKuttaMerson would cost 5).
#pragma once

#include <Simbody.h>

#include <functional>
#include <vector>

#include "nwt/bem/time_stepper.h"

namespace nwt::coupling {

/// Everything that determines the rest of a coupled run, for checkpoints: restoring
/// it with setSteppingState() and stepping on gives bit-for-bit the same states as
/// the uninterrupted run.
struct SteppingState {
  double t = 0.0;                        ///< time [s]
  long steps = 0;                        ///< steps taken so far
  long evaluations = 0;                  ///< model evaluations so far
  Eigen::VectorXd y;                     ///< Simbody's Y = [q; u; z] (z: the fluid)
  std::vector<Eigen::VectorXd> history;  ///< integrator history, newest first (opaque; empty after RK4)
};

class CoupledSimulation {
 public:
  /// Observer called after every step (and once at the start) with the state
  /// realised to Stage::Acceleration.
  using Observer = std::function<void(const SimTK::State&)>;

  /// `system` must have realised its topology; `initial` is copied.
  CoupledSimulation(const SimTK::MultibodySystem& system, const SimTK::State& initial, double dt,
                    bem::Integrator method);

  const SimTK::State& getState() const { return state_; }
  SimTK::State& updState() { return state_; }
  double getTime() const { return state_.getTime(); }
  long getNumSteps() const { return steps_; }
  int getNumEvaluations() const { return stepper_.evaluations(); }
  const bem::TimeStepper& stepper() const { return stepper_; }
  bem::TimeStepper& updStepper() { return stepper_; }

  /// The state of the stepping (time, Y, history) for a checkpoint.
  SteppingState getSteppingState() const;
  /// Restores a state from getSteppingState() of a simulation of the same system and
  /// options. Throws InputError when the sizes of Y or of the history do not match.
  void setSteppingState(const SteppingState& s);

  /// One step of dt. Throws RunError from the tank (the state stays at the last good step).
  void step();
  /// Steps until t_end [s] (whole steps), calling `observer` after each.
  void runTo(double t_end, const Observer& observer = {});
  /// Makes the state realised to Acceleration at the current time (for outputs).
  void realizeCurrent();

 private:
  void rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot);
  const SimTK::MultibodySystem& system_;
  SimTK::State state_;
  bem::TimeStepper stepper_;
  long steps_ = 0;
  Eigen::VectorXd y_;
  double lastEvalTime_ = NAN;
  Eigen::VectorXd lastEvalY_;
};

}  // namespace nwt::coupling
