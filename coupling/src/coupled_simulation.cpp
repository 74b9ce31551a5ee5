#include "nwt/coupling/coupled_simulation.h"

#include <algorithm>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/solver/profile.h"

#include <string>

namespace nwt::coupling {

CoupledSimulation::CoupledSimulation(const SimTK::MultibodySystem& system, const SimTK::State& initial, double dt,
                                     bem::Integrator method)
    : system_(system), state_(initial), stepper_(method, dt) {
  system_.realize(state_, SimTK::Stage::Acceleration);
  const SimTK::Vector& Y = state_.getY();
  y_ = Eigen::Map<const Eigen::VectorXd>(&Y[0], Y.size());
}

CoupledSimulation::CoupledSimulation(const SimTK::MultibodySystem& system, const SimTK::State& initial, double dt,
                                     bem::Integrator method, HydroForce& hydro, int structureSubsteps)
    : CoupledSimulation(system, initial, dt, method) {
  bem::checkStructureSubsteps(structureSubsteps, method);
  hydro_ = &hydro;
  m_ = structureSubsteps;
  z0_ = hydro.getFluidYIndex(state_);
  nz_ = hydro.getFluidStateSize();
  NWT_ASSERT(z0_ >= 0 && z0_ + nz_ <= y_.size(), "HydroForce's z outside Y");
}

void CoupledSimulation::fullEval(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot, Eigen::VectorXd& loads) {
  hydro_->clearFrozenLoads(state_);
  rhs(t, y, ydot);
  ++evals_;
  const bem::BodyLoads& L = hydro_->getLoads(state_);
  const int n3 = static_cast<int>(L.F0.size());
  loads.resize(n3 + n3 * n3);
  loads.head(n3) = L.F0;
  loads.tail(n3 * n3) = Eigen::Map<const Eigen::VectorXd>(L.Ma.data(), n3 * n3);
}

// Lagrange weights at tau of the cubic through the nodes tn[0..3].
static void lagrange(const double tn[4], double tau, double w[4]) {
  for (int i = 0; i < 4; ++i) {
    w[i] = 1.0;
    for (int j = 0; j < 4; ++j)
      if (j != i) w[i] *= (tau - tn[j]) / (tn[i] - tn[j]);
  }
}

void CoupledSimulation::subSteps(double t, Eigen::VectorXd& y, const std::array<Eigen::VectorXd, 4>& L,
                                 const double tau[4], int m) {
  bem::ScopedTimer timer(substepTime_);
  const double H = stepper_.getStepSize(), h = H / m;
  const int n3 = 3 * hydro_->getNumBodies();
  Eigen::VectorXd loads(L[0].size());
  auto f = [&](double ts, const Eigen::VectorXd& ys, Eigen::VectorXd& d) {
    double w[4];
    lagrange(tau, (ts - t) / H, w);
    loads = w[0] * L[0] + w[1] * L[1] + w[2] * L[2] + w[3] * L[3];
    frozen_.F0 = loads.head(n3);
    frozen_.Ma = Eigen::Map<const Eigen::MatrixXd>(loads.data() + n3, n3, n3);
    frozen_.Ma = 0.5 * (frozen_.Ma + frozen_.Ma.transpose()).eval();
    hydro_->setFrozenLoads(state_, frozen_);
    rhs(ts, ys, d, /*structureOnly=*/true);
  };
  for (int k = 0; k < m; ++k) {
    const double ts = t + k * h;
    f(ts, y, k1_);
    tmp_ = y + 0.5 * h * k1_;
    f(ts + 0.5 * h, tmp_, k2_);
    tmp_ = y + 0.5 * h * k2_;
    f(ts + 0.5 * h, tmp_, k3_);
    tmp_ = y + h * k3_;
    f(ts + h, tmp_, k4_);
    y += h / 6.0 * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
  }
  hydro_->clearFrozenLoads(state_);
  lastEvalTime_ = NAN;  // the state is no longer realised at a full evaluation
}

void CoupledSimulation::stepMultirate() {
  const double H = stepper_.getStepSize(), t = getTime();
  if (nhist_ == 0) {
    fullEval(t, y_, fh_[0], lh_[0]);
    nhist_ = 1;
  }
  if (nhist_ < 4) {
    // Start-up: RK4 of the whole system with step H/m, landing on t + H.
    const double h = H / m_;
    Eigen::VectorXd loads;
    for (int k = 0; k < m_; ++k) {
      const double ts = t + k * h;
      if (k == 0) k1_ = fh_[0];
      else fullEval(ts, y_, k1_, loads);
      tmp_ = y_ + 0.5 * h * k1_;
      fullEval(ts + 0.5 * h, tmp_, k2_, loads);
      tmp_ = y_ + 0.5 * h * k2_;
      fullEval(ts + 0.5 * h, tmp_, k3_, loads);
      tmp_ = y_ + h * k3_;
      fullEval(ts + h, tmp_, k4_, loads);
      y_ += h / 6.0 * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
    }
  } else {
    const Eigen::VectorXd y0 = y_;
    // P: fluid by AB4, the structure by one RK4 step of dt under the extrapolated
    // loads. The predicted state only feeds the predicted evaluation (no recursion:
    // C starts again from t_n), so the prediction needs no sub-steps: with m = 3 on
    // data/catamaran.yaml the rolls, joint moments and reactions of 1.5 s stay within
    // 3e-8 rad, 2e-6 N m and 4e-5 N of the sub-stepped predictor (docs/structure.md §5).
    static constexpr double kPred[4] = {0.0, -1.0, -2.0, -3.0};
    Eigen::VectorXd yp = y0;
    subSteps(t, yp, lh_, kPred, 1);
    yp.segment(z0_, nz_) = y0.segment(z0_, nz_) + H / 24.0 *
                           (55.0 * fh_[0] - 59.0 * fh_[1] + 37.0 * fh_[2] - 9.0 * fh_[3]).segment(z0_, nz_);
    // E
    Eigen::VectorXd fp, lp;
    fullEval(t + H, yp, fp, lp);
    // C: fluid by AM4, structure again from t_n under the interpolated loads.
    static constexpr double kCorr[4] = {1.0, 0.0, -1.0, -2.0};
    const std::array<Eigen::VectorXd, 4> Lc{lp, lh_[0], lh_[1], lh_[2]};
    y_ = y0;
    subSteps(t, y_, Lc, kCorr, m_);
    y_.segment(z0_, nz_) =
        y0.segment(z0_, nz_) + H / 24.0 * (9.0 * fp + 19.0 * fh_[0] - 5.0 * fh_[1] + fh_[2]).segment(z0_, nz_);
  }
  // E: the derivative and loads at the new point.
  Eigen::VectorXd fn, ln;
  // After the corrector only: the predictor's evaluation is this step's (restarts
  // repeat the choice), its boundary within O(dt^5) of the corrected one.
  if (nhist_ >= 4) hydro_->updModel().offerBoundaryReuse();
  fullEval(t + H, y_, fn, ln);
  for (int k = 3; k > 0; --k) {
    fh_[k] = fh_[k - 1];
    lh_[k] = lh_[k - 1];
  }
  fh_[0] = fn;
  lh_[0] = ln;
  nhist_ = std::min(nhist_ + 1, 4);
}

void CoupledSimulation::rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& ydot, bool structureOnly) {
  state_.setTime(t);
  SimTK::Vector& Y = state_.updY();
  const int ny = static_cast<int>(y.size()), zEnd = z0_ + nz_;
  NWT_ASSERT(Y.size() == ny && Y.hasContiguousData(), "rhs: Y of the wrong size or not contiguous");
  // Raw copies: SimTK's element access is index-checked in Debian's build.
  double* Yp = &Y[0];
  if (structureOnly) {  // frozen loads ignore the fluid's z: copy q, u and other z only
    std::copy(y.data(), y.data() + z0_, Yp);
    std::copy(y.data() + zEnd, y.data() + ny, Yp + zEnd);
  } else {
    std::copy(y.data(), y.data() + ny, Yp);
  }
  system_.realize(state_, SimTK::Stage::Acceleration);
  const SimTK::Vector& Yd = state_.getYDot();
  NWT_ASSERT(Yd.size() == ny && Yd.hasContiguousData(), "rhs: YDot of the wrong size or not contiguous");
  ydot.resize(ny);
  const double* Ydp = &Yd[0];
  if (structureOnly) {
    std::copy(Ydp, Ydp + z0_, ydot.data());
    ydot.segment(z0_, nz_).setZero();
    std::copy(Ydp + zEnd, Ydp + ny, ydot.data() + zEnd);
    lastEvalTime_ = NAN;  // Simbody's fluid z is not y's
  } else {
    std::copy(Ydp, Ydp + ny, ydot.data());
    lastEvalTime_ = t;
    lastEvalY_ = y;
  }
}

bem::Profile CoupledSimulation::getProfile() const { return hydro_ ? hydro_->getModel().getProfile() : bem::Profile{}; }

bem::EventList CoupledSimulation::takeEvents() { return hydro_ ? hydro_->updModel().takeEvents() : bem::EventList{}; }

bem::EventList CoupledSimulation::getUnfinishedEvents() const {
  return hydro_ ? hydro_->getModel().getUnfinishedEvents() : bem::EventList{};
}

void CoupledSimulation::setNumThreads(int n) {
  if (hydro_) hydro_->updModel().setNumThreads(n);
  else bem::checkNumThreads(n);
}

bem::SteppingState CoupledSimulation::getSteppingState() const {
  bem::SteppingState s;
  s.kind = getKind();
  if (hydro_) {
    s.segments = hydro_->getModel().getFluidSegments();
    s.model = hydro_->getModel().getMemory();
  }
  s.t = getTime();
  s.steps = steps_;
  s.evaluations = getNumEvaluations();
  s.regrids = regrids_;
  s.y = y_;
  if (m_ > 1) {
    for (int k = 0; k < nhist_; ++k) {
      Eigen::VectorXd h(fh_[k].size() + lh_[k].size());
      h << fh_[k], lh_[k];
      s.history.push_back(h);
    }
  } else if (stepper_.hasCurrent())
    for (int k = 0; k < stepper_.getHistorySize(); ++k) s.history.push_back(stepper_.getHistory(k));
  return s;
}

void CoupledSimulation::setSteppingState(const bem::SteppingState& s) {
  if (s.kind != getKind())
    throw InputError("restart", "the checkpoint's state is of a `" + s.kind + "` run, this is a `coupled` run");
  const std::vector<int> segments = hydro_ ? hydro_->getModel().getFluidSegments() : std::vector<int>{};
  if (s.segments != segments)
    throw InputError("restart", bem::detail::cat("the checkpoint's free surface has segments of [",
                                                 bem::detail::joined(s.segments), "] nodes, this tank [",
                                                 bem::detail::joined(segments), "]"));
  if (!hydro_ && s.model.size() != 0)
    throw InputError("restart", "the checkpoint has a fluid-model memory; give the HydroForce to this simulation");
  if (s.y.size() != y_.size()) {
    throw InputError("restart", "the checkpoint's state has " + std::to_string(s.y.size()) +
                                    " entries, this system has " + std::to_string(y_.size()));
  }
  if (s.history.size() > 4) {
    throw InputError("restart", "the checkpoint's integrator history has " + std::to_string(s.history.size()) +
                                    " entries (at most 4)");
  }
  const int nl = m_ > 1 ? 3 * hydro_->getNumBodies() : 0;
  for (const auto& h : s.history)
    if (h.size() != y_.size() + nl + nl * nl)
      throw InputError("restart", "the checkpoint's integrator history has the wrong size");
  if (hydro_) hydro_->updModel().setMemory(s.model);  // checks it before anything changes
  y_ = s.y;
  steps_ = s.steps;
  regrids_ = s.regrids;
  state_.setTime(s.t);
  SimTK::Vector& Y = state_.updY();
  for (int i = 0; i < y_.size(); ++i) Y[i] = y_(i);
  lastEvalTime_ = NAN;
  stepper_.reset();
  if (m_ > 1) {
    nhist_ = static_cast<int>(s.history.size());
    for (int k = 0; k < nhist_; ++k) {
      fh_[k] = s.history[k].head(y_.size());
      lh_[k] = s.history[k].tail(nl + nl * nl);
    }
    evals_ = s.evaluations;
  } else {
    if (!s.history.empty()) stepper_.setHistory(s.history);
    stepper_.setNumEvaluations(s.evaluations);
  }
  system_.realize(state_, SimTK::Stage::Position);
}

void CoupledSimulation::realizeCurrent() {
  const double t = getTime();
  if (lastEvalTime_ == t && lastEvalY_.size() == y_.size() && lastEvalY_ == y_) return;
  Eigen::VectorXd d;
  if (m_ > 1) {
    Eigen::VectorXd loads;
    fullEval(t, y_, d, loads);
    if (nhist_ == 0) {  // the integrator's first derivative
      fh_[0] = d;
      lh_[0] = loads;
      nhist_ = 1;
    } else {
      --evals_;  // an output evaluation, not the integrator's
    }
    return;
  }
  rhs(t, y_, d);
  stepper_.provideCurrent(d);
}

void CoupledSimulation::step() {
  if (m_ > 1) {
    const double t0 = getTime();
    const Eigen::VectorXd y0 = y_;
    const int nh0 = nhist_;  // the history itself is shifted only after the step's last evaluation
    try {
      stepMultirate();
    } catch (const RunError&) {
      y_ = y0;
      nhist_ = nh0;
      hydro_->clearFrozenLoads(state_);
      Eigen::VectorXd d;
      rhs(t0, y_, d);  // leave the state realised at the last good step
      throw;
    }
    ++steps_;
    remapFluid();  // evaluates the new state when it regrids
    endStep();
    return;
  }
  auto f = [this](double t, const Eigen::VectorXd& y, Eigen::VectorXd& d) { rhs(t, y, d); };
  double t = getTime();
  const double t0 = t;
  const Eigen::VectorXd y0 = y_;
  try {
    stepper_.step(t, y_, f, [this] {
      if (hydro_) hydro_->updModel().offerBoundaryReuse();
    });
  } catch (const RunError&) {
    y_ = y0;
    stepper_.reset();
    Eigen::VectorXd d;
    state_.setTime(t0);
    rhs(t0, y_, d);  // leave the state realised at the last good step
    throw;
  }
  ++steps_;
  remapFluid();
  // Leave the state realised at (t, y): ABM4's last evaluation is there already;
  // after RK4 the evaluation made here is the next step's first stage.
  if (!stepper_.hasCurrent()) {
    Eigen::VectorXd d;
    rhs(t, y_, d);
    stepper_.provideCurrent(d);
  }
  endStep();
}

void CoupledSimulation::endStep() {
  if (hydro_) hydro_->updModel().endStep(getTime(), y_.segment(z0_, nz_));
}

bool CoupledSimulation::remapFluid() {
  if (!hydro_) return false;
  // The bodies at the step's end: the state holds them when the last evaluation was
  // there (ABM4, multirate); after RK4's last stage it is set to (t, y) first.
  const double t = getTime();
  if (!(lastEvalTime_ == t && lastEvalY_.size() == y_.size() && lastEvalY_ == y_)) {
    SimTK::Vector& Y = state_.updY();
    std::copy(y_.data(), y_.data() + y_.size(), &Y[0]);
    system_.realize(state_, SimTK::Stage::Velocity);
    lastEvalTime_ = NAN;
  }
  Eigen::VectorXd z = y_.segment(z0_, nz_);
  HydroModel::FluidCarry carry;
  if (!hydro_->remapFluidState(state_, steps_, z, carry)) return false;
  y_.segment(z0_, nz_) = z;
  SimTK::Vector& Y = state_.updY();
  std::copy(y_.data(), y_.data() + y_.size(), &Y[0]);
  lastEvalTime_ = NAN;
  ++regrids_;
  // The history of the fluid's derivatives goes to the new nodes with them (the
  // structure's and the loads' stay); the derivative at the new state is evaluated.
  auto carryFluid = [&](Eigen::VectorXd& f) { carry(f.segment(z0_, nz_)); };
  if (m_ > 1) {
    if (!carry || nhist_ == 0) {
      nhist_ = 0;
      realizeCurrent();  // f and the loads at the new nodes start the new history
      return true;
    }
    for (int k = 1; k < nhist_; ++k) carryFluid(fh_[k]);
    fullEval(t, y_, fh_[0], lh_[0]);
    return true;
  }
  if (!carry || !stepper_.hasCurrent()) {
    stepper_.reset();
    return true;
  }
  stepper_.carryHistory(carryFluid, t, y_, [this](double ts, const Eigen::VectorXd& y, Eigen::VectorXd& d) {
    rhs(ts, y, d);
  });
  return true;
}

void CoupledSimulation::runTo(double t_end, const Observer& observer) {
  realizeCurrent();
  if (observer && steps_ == 0) observer(state_);
  const long n = std::lround((t_end - getTime()) / stepper_.getStepSize());
  for (long i = 0; i < n; ++i) {
    step();
    if (observer) observer(state_);
  }
}

}  // namespace nwt::coupling
