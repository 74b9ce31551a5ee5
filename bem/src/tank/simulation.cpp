#include "nwt/bem/tank/simulation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/tank/jet_cut.h"
#include "nwt/bem/geometry/regrid.h"

namespace nwt::bem {

TankSimulation::TankSimulation(const Tank& tank) : TankSimulation(tank, tank.initialState(), 0.0) {}

TankSimulation::TankSimulation(const Tank& tank, FreeSurfaceState initial, double t0)
    : tank_(tank), stepper_(tank.getOptions().time.integrator, tank.getOptions().time.dt), t_(t0), breaking_(tank) {
  y_ = initial.pack();
  segments_ = initial.segments;
  ev_[0] = std::make_unique<TankEvaluation>();
  ev_[1] = std::make_unique<TankEvaluation>();
  prevEv_ = std::make_unique<TankEvaluation>();
}

TankSimulation::TankSimulation(const Tank& tank, PrescribedBodies motion, double t0)
    : TankSimulation(tank, [&] {
        std::vector<BodyState> b(tank.getNumBodies());
        Eigen::VectorXd a;
        motion(t0, b, a);
        return tank.initialState(b);
      }(), t0) {
  motion_ = std::move(motion);
}

Profile TankSimulation::getProfile() const {
  Profile p = ev_[0]->solver.getProfile();
  p += ev_[1]->solver.getProfile();  // prevEv_ holds a copy of one of them: not counted
  p.breaking += breaking_.getTime();
  return p;
}

void TankSimulation::setNumThreads(int n) {
  ev_[0]->solver.setNumThreads(n);
  ev_[1]->solver.setNumThreads(n);
}

void TankSimulation::rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) {
  std::vector<BodyState> bodies(tank_.getNumBodies());
  Eigen::VectorXd accel;
  if (motion_) motion_(t, bodies, accel);
  // The corrector's evaluation goes on the predictor's slot (Tank::reevaluate).
  const bool reuse = reuseNext_ && last_ >= 0 && ev_[last_]->t == t;
  reuseNext_ = false;
  const int slot = reuse ? last_ : (last_ == 0 ? 1 : 0);
  ev_[slot]->breaking = breaking_.zones();
  if (reuse) tank_.reevaluate(t, FreeSurfaceState::unpack(y, segments_), bodies, *ev_[slot]);
  else tank_.evaluate(t, FreeSurfaceState::unpack(y, segments_), bodies, *ev_[slot]);
  last_ = slot;
  dydt = ev_[slot]->dstate;
}

const TankEvaluation& TankSimulation::current(bool pressure) {
  stepper_.prepare(t_, y_, [this](double t, const Eigen::VectorXd& y, Eigen::VectorXd& d) { rhs(t, y, d); });
  if (last_ < 0 || std::abs(ev_[last_]->t - t_) > 1e-12 * (1.0 + std::abs(t_))) {
    Eigen::VectorXd d;
    rhs(t_, y_, d);  // the stepper's cache was set from outside (restart)
  }
  TankEvaluation& ev = *ev_[last_];
  if (pressure && !ev.hasPressure) {
    if (tank_.getNumBodies() > 0) {
      std::vector<BodyState> bodies(tank_.getNumBodies());
      Eigen::VectorXd accel = Eigen::VectorXd::Zero(3 * tank_.getNumBodies());
      if (motion_) motion_(ev.t, bodies, accel);
      tank_.calcBodyLoads(ev);
      tank_.calcPressure(ev, &accel);
    } else if (tank_.getOptions().time.dphidt == DphiDtMethod::BackwardDifference && prevValid_)
      tank_.calcPressureBackwardDifference(ev, *prevEv_);
    else
      tank_.calcPressure(ev);
  }
  return ev;
}

void TankSimulation::step() {
  const Eigen::VectorXd y0 = y_;
  const double t0 = t_;
  try {
    // The breaking crests of the step's start (the evaluation the step begins with: no
    // evaluation more, and a new zone is zero at its onset, so that evaluation stands).
    // Inside the try: that evaluation may be the one that finds the surface bad.
    breaking_.update(t_, getSurface(), current(false), events_);
    const bool bd = tank_.getOptions().time.dphidt == DphiDtMethod::BackwardDifference;
    if (bd) {  // keep the evaluation at the step's start for the next backward difference
      *prevEv_ = current(false);
      prevValid_ = true;
    }
    stepper_.step(
        t_, y_, [this](double t, const Eigen::VectorXd& y, Eigen::VectorXd& d) { rhs(t, y, d); },
        [this] { reuseNext_ = true; });
  } catch (const RunError&) {
    y_ = y0;
    t_ = t0;
    stepper_.reset();
    last_ = -1;
    throw;
  }
  ++steps_;
  const int every = tank_.getOptions().mesh.smoothing_every;
  if (every > 0 && steps_ % every == 0) {
    FreeSurfaceState s = getSurface();
    const SurfaceFilter filter = tank_.getOptions().mesh.smoothingFilter();
    Tank::smooth(s, filter);
    y_ = s.pack();
    last_ = -1;
    // The filter is linear and fixed: the history's derivatives go through it too, and
    // f is evaluated at the smoothed state (ABM4 goes on without start-up steps).
    stepper_.carryHistory([&](Eigen::VectorXd& f) { Tank::smoothPacked(f, segments_, filter); }, t_, y_,
                          [this](double t, const Eigen::VectorXd& y, Eigen::VectorXd& d) { rhs(t, y, d); });
  }
  for (int i = 0; i < y_.size(); ++i)
    if (!std::isfinite(y_(i))) {
      int n = 0;
      for (int c : segments_) n += c;
      const char* what[] = {"x", "y", "phi", "active absorber state"};
      const std::string msg = "non-finite free-surface " + std::string(what[std::min(i / n, 3)]) + " at node " +
                              std::to_string(i < 3 * n ? i % n : 0);
      const double x = y0(i < 3 * n ? i % n : 0);  // where the node was at the last good step
      y_ = y0;
      t_ = t0;
      throw RunError(t0 + tank_.getOptions().time.dt, x, msg + " (x = " + detail::cat(x) + " m at the last good step)");
    }
  if (motion_ && tank_.getNumBodies() > 0) {  // the waterlines at the step's end (jet_cut.h)
    std::vector<BodyState> bodies(tank_.getNumBodies());
    Eigen::VectorXd accel;
    motion_(t_, bodies, accel);
    FreeSurfaceState s = getSurface();
    if (treatWaterlines(tank_, t_, s, bodies, events_) > 0) {
      y_ = s.pack();
      stepper_.reset();  // as after a regrid
      last_ = -1;
      ++regrids_;
    }
  }
  const MeshOptions& mesh = tank_.getOptions().mesh;
  if (regridEnabled(mesh)) {
    FreeSurfaceState s = getSurface();
    RegridMap map;
    if (regridIfDue(steps_, s, mesh, &map) > 0) {
      y_ = s.pack();
      last_ = -1;
      ++regrids_;
      // The history is of the old nodes: carried to the new ones (RegridMap), with f
      // evaluated at the new state; ABM4 goes on without start-up steps.
      stepper_.carryHistory([&](Eigen::VectorXd& f) { map.apply(f); }, t_, y_,
                            [this](double t, const Eigen::VectorXd& y, Eigen::VectorXd& d) { rhs(t, y, d); });
    }
  }
}

SteppingState TankSimulation::getSteppingState() const {
  SteppingState s;
  s.kind = getKind();
  s.t = t_;
  s.steps = steps_;
  s.evaluations = stepper_.getNumEvaluations();
  s.regrids = regrids_;
  s.y = y_;
  s.segments = segments_;
  if (stepper_.hasCurrent())
    for (int k = 0; k < stepper_.getHistorySize(); ++k) s.history.push_back(stepper_.getHistory(k));
  s.model = breaking_.pack();
  return s;
}

void TankSimulation::setSteppingState(const SteppingState& s) {
  if (s.kind != getKind())
    throw InputError("restart", "the checkpoint's state is of a `" + s.kind + "` run, this is a `tank` run");
  if (s.y.size() != y_.size() || s.segments != segments_) {
    throw InputError("restart", "the checkpoint's free surface has " + std::to_string(s.y.size()) +
                                    " values (3 per node, then the active absorber's states) in segments [" +
                                    detail::joined(s.segments) + "], this tank has " + std::to_string(y_.size()) +
                                    " in [" + detail::joined(segments_) + "]");
  }
  BreakingTracker breaking(tank_);
  breaking.unpack(s.model);  // checks it before anything changes
  stepper_.restore(s.history, s.evaluations, y_.size());
  breaking_ = breaking;
  t_ = s.t;
  steps_ = s.steps;
  regrids_ = s.regrids;
  y_ = s.y;
  last_ = -1;
  prevValid_ = false;
}

void TankSimulation::runTo(double t_end) {
  const double dt = tank_.getOptions().time.dt;
  const long n = std::lround((t_end - t_) / dt);
  for (long i = 0; i < n; ++i) step();
}

}  // namespace nwt::bem
