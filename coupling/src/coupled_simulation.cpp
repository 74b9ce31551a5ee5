#include "nwt/coupling/coupled_simulation.h"

#include "nwt/bem/error.h"

#include <string>

namespace nwt::coupling {

CoupledSimulation::CoupledSimulation(const SimTK::MultibodySystem& system, const SimTK::State& initial, double dt,
                                     bem::Integrator method)
    : system_(system), state_(initial), stepper_(method, dt) {
  system_.realize(state_, SimTK::Stage::Acceleration);
  const SimTK::Vector& Y = state_.getY();
  y_ = Eigen::Map<const Eigen::VectorXd>(&Y[0], Y.size());
}

void CoupledSimulation::rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot) {
  state_.setTime(t);
  SimTK::Vector& Y = state_.updY();
  for (int i = 0; i < y.size(); ++i) Y[i] = y(i);
  system_.realize(state_, SimTK::Stage::Acceleration);
  const SimTK::Vector& Yd = state_.getYDot();
  ydot.resize(Yd.size());
  for (int i = 0; i < Yd.size(); ++i) ydot(i) = Yd[i];
  lastEvalTime_ = t;
  lastEvalY_ = y;
}

SteppingState CoupledSimulation::getSteppingState() const {
  SteppingState s;
  s.t = getTime();
  s.steps = steps_;
  s.evaluations = stepper_.evaluations();
  s.y = y_;
  if (stepper_.hasCurrent())
    for (int k = 0; k < stepper_.historySize(); ++k) s.history.push_back(stepper_.history(k));
  return s;
}

void CoupledSimulation::setSteppingState(const SteppingState& s) {
  if (s.y.size() != y_.size()) {
    throw InputError("restart", "the checkpoint's state has " + std::to_string(s.y.size()) +
                                    " entries, this system has " + std::to_string(y_.size()));
  }
  if (s.history.size() > 4) {
    throw InputError("restart", "the checkpoint's integrator history has " + std::to_string(s.history.size()) +
                                    " entries (at most 4)");
  }
  for (const auto& h : s.history)
    if (h.size() != y_.size()) throw InputError("restart", "the checkpoint's integrator history has the wrong size");
  y_ = s.y;
  steps_ = s.steps;
  state_.setTime(s.t);
  SimTK::Vector& Y = state_.updY();
  for (int i = 0; i < y_.size(); ++i) Y[i] = y_(i);
  lastEvalTime_ = NAN;
  stepper_.reset();
  if (!s.history.empty()) stepper_.setHistory(s.history);
  stepper_.setEvaluations(static_cast<int>(s.evaluations));
  system_.realize(state_, SimTK::Stage::Position);
}

void CoupledSimulation::realizeCurrent() {
  const double t = getTime();
  if (lastEvalTime_ == t && lastEvalY_.size() == y_.size() && lastEvalY_ == y_) return;
  Eigen::VectorXd d;
  rhs(t, y_, d);
  stepper_.provideCurrent(d);
}

void CoupledSimulation::step() {
  auto f = [this](double t, const Eigen::VectorXd& y, Eigen::VectorXd& d) { rhs(t, y, d); };
  double t = getTime();
  const double t0 = t;
  const Eigen::VectorXd y0 = y_;
  try {
    stepper_.step(t, y_, f);
  } catch (const RunError&) {
    y_ = y0;
    stepper_.reset();
    Eigen::VectorXd d;
    state_.setTime(t0);
    rhs(t0, y_, d);  // leave the state realised at the last good step
    throw;
  }
  ++steps_;
  // Leave the state realised at (t, y): ABM4's last evaluation is there already;
  // after RK4 the evaluation made here is the next step's first stage.
  if (!stepper_.hasCurrent()) {
    Eigen::VectorXd d;
    rhs(t, y_, d);
    stepper_.provideCurrent(d);
  }
}

void CoupledSimulation::runTo(double t_end, const Observer& observer) {
  realizeCurrent();
  if (observer && steps_ == 0) observer(state_);
  const long n = std::lround((t_end - getTime()) / stepper_.dt());
  for (long i = 0; i < n; ++i) {
    step();
    if (observer) observer(state_);
  }
}

}  // namespace nwt::coupling
