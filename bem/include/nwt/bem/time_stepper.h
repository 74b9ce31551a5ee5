// Fixed-step integrators for y' = f(t, y): classic fourth-order Runge-Kutta
// (4 evaluations a step) and the fourth-order Adams-Bashforth-Moulton
// predictor-corrector in PECE mode, as in the seed (2 evaluations a step,
// started with three RK4 steps).
#pragma once

#include <Eigen/Core>

#include "nwt/bem/detail/isa_check.h"
#include <array>
#include <functional>

#include "nwt/bem/tank_options.h"

namespace nwt::bem {

/// The structure's RK4 sub-steps per fluid step of a coupled run (RunSettings::
/// structure_substeps, coupling::CoupledSimulation): an integer >= 1, and > 1 only
/// with ABM4 (RK4 steps the structure with the fluid). Throws InputError
/// (time.structure_substeps) otherwise.
void checkStructureSubsteps(int substeps, Integrator method);

class TimeStepper {
 public:
  using Rhs = std::function<void(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt)>;

  TimeStepper(Integrator method, double dt) : method_(method), dt_(dt) {}

  /// Makes sure f(t, y) at the current point is known; evaluates it unless the
  /// last evaluation was already there (ABM4's final E). After prepare(), the
  /// caller's last evaluation is the one at (t, y).
  void prepare(double t, const Eigen::VectorXd& y, const Rhs& f);
  /// Advances (t, y) by dt. ABM4 calls `beforeCorrector` (when given) right before
  /// the evaluation at the corrected point of a PECE step, which follows the
  /// predicted point's evaluation at the same time (Tank::reevaluate may use it).
  void step(double& t, Eigen::VectorXd& y, const Rhs& f, const std::function<void()>& beforeCorrector = nullptr);
  /// True when f at the current point is known (ABM4 after a step).
  bool hasCurrent() const { return have_; }
  /// Hands over f(t, y) at the current point, evaluated by the caller (for its
  /// outputs), so that the next step does not evaluate it again.
  void provideCurrent(const Eigen::VectorXd& f) {
    if (have_) return;
    push(f);
    if (method_ == Integrator::RK4) nhist_ = 1;
  }
  /// Forgets the history (after a change of state outside the integrator).
  void reset() { have_ = false; nhist_ = 0; }
  /// After a change of variables of the state outside the integrator (a regrid): `carry`
  /// maps each older derivative of the history to the new variables, and f at the new
  /// current point (t, y) is evaluated (counted). Without a current derivative (RK4
  /// between steps) there is nothing to carry: the history stays empty.
  void carryHistory(const std::function<void(Eigen::VectorXd&)>& carry, double t, const Eigen::VectorXd& y,
                    const Rhs& f);
  long getNumEvaluations() const { return evals_; }
  /// Restores the evaluation count (restarts).
  void setNumEvaluations(long n) { evals_ = n; }
  Integrator getMethod() const { return method_; }
  double getStepSize() const { return dt_; }

  /// History, for checkpoints: the derivatives f_n, f_{n-1}, f_{n-2}, f_{n-3}.
  int getHistorySize() const { return nhist_; }
  const Eigen::VectorXd& getHistory(int k) const { return hist_[k]; }
  void setHistory(const std::vector<Eigen::VectorXd>& h);
  /// Restores a checkpoint: forgets the history, then sets `h` (newest first) and
  /// the evaluation count. Throws InputError (key "restart") for more than 4
  /// derivatives or one whose size is not `size`.
  void restore(const std::vector<Eigen::VectorXd>& h, long evaluations, Eigen::Index size);

 private:
  void eval(const Rhs& f, double t, const Eigen::VectorXd& y, Eigen::VectorXd& out) {
    f(t, y, out);
    ++evals_;
  }
  void push(const Eigen::VectorXd& fn);
  Integrator method_;
  double dt_;
  bool have_ = false;       // hist_[0] holds f at the current point
  int nhist_ = 0;
  std::array<Eigen::VectorXd, 4> hist_;
  Eigen::VectorXd k2_, k3_, k4_, tmp_;
  long evals_ = 0;
};

}  // namespace nwt::bem
