// Runs a MultibodySystem holding a HydroForce: fixed steps of our own RK4 or
// ABM4 over Simbody's whole state vector Y = [q; u; z] (z: the fluid, as Z
// states), so that the fluid and the bodies advance as one system at fourth
// order. Each evaluation is one realize(Stage::Acceleration), i.e. one BEM solve:
// RK4 costs 4 a step, ABM4 2 (Simbody's RungeKuttaMerson would cost 5).
//
// Structure sub-stepping (multirate ABM4, docs/coupling.md). A stiff structure
// (the catamaran's beam has dry modes up to 40 Hz: omega dt = 2.5 at dt = 0.01 s)
// is beyond ABM4's stability limit. With m = structureSubsteps > 1 the fluid z
// still takes ABM4 PECE steps of H = dt (two BEM evaluations a step), while q, u
// (and any other Z states) take one RK4 step of H in the predictor phase (the
// prediction only feeds the predicted evaluation: the corrector starts again from
// t_n) and m RK4 sub-steps of H/m in the corrector phase, under hydrodynamic loads
// F0(t), Ma(t) that are the cubic
// through the BEM evaluations at t_n, t_{n-1}, t_{n-2} and t_{n-3} (predictor:
// extrapolated) or t_{n+1}^P, t_n, t_{n-1}, t_{n-2} (corrector: interpolated).
// The added mass stays implicit in every sub-step (HydroForce::setFrozenLoads: a
// discrete variable of the State),
// the load interpolation is O(H^4), so the scheme stays fourth order; a sub-step
// costs one Simbody realize and no BEM solve. The first three steps are RK4 steps
// of the whole system with step H/m, landing on the macro points.
#pragma once

#include <Simbody.h>

#include <array>
#include <functional>
#include <vector>

#include "nwt/bem/driver.h"
#include "nwt/bem/time_stepper.h"
#include "nwt/coupling/hydro_force.h"

namespace nwt::coupling {

/// The coupled run's Driver: its stepping state is of kind "coupled", y Simbody's
/// Y = [q; u; z] (z: the fluid), the history the integrator's (opaque; with
/// sub-steps each entry is [ydot; F0; vec(Ma)] at a macro point), the segments and
/// memory (bem::SteppingState::model) those of the HydroForce's model.
class CoupledSimulation : public bem::Driver {
 public:
  /// Observer called after every step (and once at the start) with the state
  /// realised to Stage::Acceleration.
  using Observer = std::function<void(const SimTK::State&)>;

  /// `system` must have realised its topology; `initial` is copied.
  CoupledSimulation(const SimTK::MultibodySystem& system, const SimTK::State& initial, double dt,
                    bem::Integrator method);
  /// With structure sub-stepping: `hydro` is the system's HydroForce (it must
  /// outlive this object), `structureSubsteps` >= 1 (1: the plain scheme). Throws
  /// InputError when structureSubsteps < 1, or > 1 with an integrator other than ABM4.
  CoupledSimulation(const SimTK::MultibodySystem& system, const SimTK::State& initial, double dt,
                    bem::Integrator method, HydroForce& hydro, int structureSubsteps);
  int getStructureSubsteps() const { return m_; }
  /// Wall time [s] spent in structure sub-steps so far (Simbody realizations under
  /// frozen loads, no BEM), for the timing split.
  double getSubstepTime() const { return substepTime_; }

  const SimTK::State& getState() const { return state_; }
  SimTK::State& updState() { return state_; }
  const char* getKind() const override { return "coupled"; }
  double getTime() const override { return state_.getTime(); }
  double getStepSize() const override { return stepper_.getStepSize(); }
  long getNumSteps() const override { return steps_; }
  /// Steps after which the model remapped its fluid state (HydroModel::remapFluidState).
  long getNumRegrids() const override { return regrids_; }
  /// The profile of the BEM solver of the HydroForce's model given to the constructor
  /// (HydroModel::getProfile); zero when constructed without a HydroForce.
  bem::Profile getProfile() const override;
  /// Threads of the model's BEM assembly (HydroModel::setNumThreads; InputError for
  /// n < 1); without a HydroForce given to the constructor, n is only checked.
  void setNumThreads(int n) override;
  /// BEM (model) evaluations so far; structure sub-steps do not count.
  long getNumEvaluations() const override { return m_ > 1 ? evals_ : stepper_.getNumEvaluations(); }
  const bem::TimeStepper& getStepper() const { return stepper_; }
  bem::TimeStepper& updStepper() { return stepper_; }

  /// The state of the stepping (time, Y, history, and with the HydroForce given the
  /// model's segments and memory) for a checkpoint.
  bem::SteppingState getSteppingState() const override;
  /// Restores a state from getSteppingState() of a simulation of the same system and
  /// options. Throws InputError (key "restart") when the kind is not "coupled", or
  /// the sizes of Y or of the history, the segments or the model memory do not fit.
  void setSteppingState(const bem::SteppingState& s) override;

  /// One step of dt, then the model's fluid remap (HydroModel::remapFluidState: the
  /// free-surface regrid); after a remap the integrator's history of the fluid's
  /// derivatives is carried to the new nodes (bem::RegridMap) and the derivative at the
  /// new state evaluated, so ABM4 goes on without start-up steps (RK4 has no history);
  /// then the model's end of step with the state realised at its end
  /// (HydroModel::endStep: the breaking crests). Throws RunError from the tank (the
  /// state stays at the last good step; from endStep, at the step's end).
  void step() override;
  /// The events of the HydroForce's model (HydroModel::takeEvents) since the last call;
  /// none without a HydroForce given to the constructor.
  bem::EventList takeEvents() override;
  /// The model's events still under way (HydroModel::getUnfinishedEvents).
  bem::EventList getUnfinishedEvents() const override;
  /// Steps until t_end [s] (whole steps), calling `observer` after each.
  void runTo(double t_end, const Observer& observer = {});
  /// Makes the state realised to Acceleration at the current time (for outputs).
  void realizeCurrent();

 private:
  // ydot = f(t, y) from Simbody (realised to Acceleration). structureOnly: y's fluid
  // range is not copied into the State and ydot's is zero (sub-steps under frozen loads).
  void rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot, bool structureOnly = false);
  // Multirate: a full evaluation (BEM) returning ydot and the loads [F0; vec(Ma)].
  void fullEval(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot, Eigen::VectorXd& loads);
  // Multirate: m RK4 sub-steps of q, u from (t, y) over dt under loads(tau).
  void subSteps(double t, Eigen::VectorXd& y, const std::array<Eigen::VectorXd, 4>& L, const double tau[4], int m);
  void stepMultirate();
  // After a step: the model's remap of z; restarts the history when it changed z.
  bool remapFluid();
  // After a step, the state realised at its end: HydroModel::endStep.
  void endStep();
  HydroForce* hydro_ = nullptr;
  int m_ = 1;
  int z0_ = 0, nz_ = 0;  // the fluid's range in Y
  long evals_ = 0;
  double substepTime_ = 0.0;
  int nhist_ = 0;        // multirate history: 0..4 entries, newest first
  std::array<Eigen::VectorXd, 4> fh_, lh_;  // ydot and loads at t_n, t_{n-1}, ...
  bem::BodyLoads frozen_;
  Eigen::VectorXd k1_, k2_, k3_, k4_, tmp_;
  const SimTK::MultibodySystem& system_;
  SimTK::State state_;
  bem::TimeStepper stepper_;
  long steps_ = 0;
  long regrids_ = 0;
  Eigen::VectorXd y_;
  double lastEvalTime_ = NAN;
  Eigen::VectorXd lastEvalY_;
};

}  // namespace nwt::coupling
