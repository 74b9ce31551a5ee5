#include "nwt/bem/time_stepper.h"

#include "nwt/bem/error.h"

#include <string>

namespace nwt::bem {

void checkStructureSubsteps(int substeps, Integrator method) {
  if (substeps < 1)
    throw InputError("time.structure_substeps",
                     "time.structure_substeps = " + std::to_string(substeps) + ": must be an integer >= 1");
  if (substeps > 1 && method != Integrator::ABM4)
    throw InputError("time.structure_substeps", "time.structure_substeps = " + std::to_string(substeps) +
                                                    ": needs time.integrator: abm4 (RK4 steps the structure with the fluid)");
}

void TimeStepper::push(const Eigen::VectorXd& fn) {
  for (int k = 3; k > 0; --k) hist_[k] = hist_[k - 1];
  hist_[0] = fn;
  nhist_ = std::min(nhist_ + 1, 4);
  have_ = true;
}

void TimeStepper::setHistory(const std::vector<Eigen::VectorXd>& h) {
  NWT_ASSERT(h.size() <= 4, "history holds at most 4 derivatives");
  nhist_ = static_cast<int>(h.size());
  for (int k = 0; k < nhist_; ++k) hist_[k] = h[k];
  have_ = nhist_ > 0;
}

void TimeStepper::restore(const std::vector<Eigen::VectorXd>& h, long evaluations, Eigen::Index size) {
  if (h.size() > 4)
    throw InputError("restart", "the checkpoint's integrator history has " + std::to_string(h.size()) +
                                    " derivatives (at most 4)");
  for (const auto& f : h)
    if (f.size() != size)
      throw InputError("restart", "the checkpoint's integrator history has a derivative of " +
                                      std::to_string(f.size()) + " values, the state " + std::to_string(size));
  reset();
  if (!h.empty()) setHistory(h);
  setNumEvaluations(evaluations);
}

void TimeStepper::carryHistory(const std::function<void(Eigen::VectorXd&)>& carry, double t,
                               const Eigen::VectorXd& y, const Rhs& f) {
  if (!have_) return;
  for (int k = 1; k < nhist_; ++k) carry(hist_[k]);
  eval(f, t, y, hist_[0]);
}

void TimeStepper::prepare(double t, const Eigen::VectorXd& y, const Rhs& f) {
  if (have_) return;
  Eigen::VectorXd f0;
  eval(f, t, y, f0);
  push(f0);
  nhist_ = 1;  // a fresh start: older derivatives are not of this trajectory
}

void TimeStepper::step(double& t, Eigen::VectorXd& y, const Rhs& f, const std::function<void()>& beforeCorrector) {
  prepare(t, y, f);
  const double h = dt_;
  const Eigen::VectorXd& k1 = hist_[0];
  if (method_ == Integrator::RK4 || nhist_ < 4) {
    tmp_ = y + 0.5 * h * k1;
    eval(f, t + 0.5 * h, tmp_, k2_);
    tmp_ = y + 0.5 * h * k2_;
    eval(f, t + 0.5 * h, tmp_, k3_);
    tmp_ = y + h * k3_;
    eval(f, t + h, tmp_, k4_);
    y += h / 6.0 * (k1 + 2.0 * k2_ + 2.0 * k3_ + k4_);
    t += h;
    if (method_ == Integrator::RK4) {
      have_ = false;  // f at the new point is not known yet
      nhist_ = 0;
    } else {  // ABM4 start-up: keep the derivative history
      Eigen::VectorXd fn;
      eval(f, t, y, fn);
      push(fn);
    }
    return;
  }
  // ABM4, PECE.
  const Eigen::VectorXd& f1 = hist_[1];
  const Eigen::VectorXd& f2 = hist_[2];
  const Eigen::VectorXd& f3 = hist_[3];
  tmp_ = y + h / 24.0 * (55.0 * k1 - 59.0 * f1 + 37.0 * f2 - 9.0 * f3);
  eval(f, t + h, tmp_, k2_);
  y += h / 24.0 * (9.0 * k2_ + 19.0 * k1 - 5.0 * f1 + f2);
  t += h;
  if (beforeCorrector) beforeCorrector();
  Eigen::VectorXd fn;
  eval(f, t, y, fn);
  push(fn);
}

}  // namespace nwt::bem
