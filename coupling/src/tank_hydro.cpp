#include "nwt/coupling/tank_hydro.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/tank/jet_cut.h"
#include "nwt/bem/geometry/regrid.h"

namespace nwt::coupling {

TankHydro::TankHydro(const bem::Tank& tank, const std::vector<bem::BodyState>& initialBodies)
    : tank_(tank), initial_(tank.initialState(initialBodies)), breaking_(tank) {}

TankHydro::TankHydro(const bem::Tank& tank, bem::FreeSurfaceState initial)
    : tank_(tank), initial_(std::move(initial)), breaking_(tank) {
  NWT_ASSERT(initial_.numSegments() == tank.getNumBodies() + 1, "one free-surface segment more than bodies");
}

void TankHydro::evaluate(double t, const Eigen::VectorXd& z, const std::vector<bem::BodyState>& bodies,
                         Eigen::VectorXd& zdot, bem::BodyLoads& loads) {
  const bool reuse = reuse_ && coupling_ == Coupling::Exact && ev_.t == t && !ev_.segments.empty();
  reuse_ = false;
  ev_.breaking = breaking_.zones();
  if (reuse) tank_.reevaluate(t, calcSurface(z), bodies, ev_);
  else tank_.evaluate(t, calcSurface(z), bodies, ev_);
  if (coupling_ == Coupling::SeedBackwardDifference) {
    // Difference against the latest evaluation at an earlier time (RK stages share times).
    const bem::BodySurfacePhi* prev = nullptr;
    for (const auto& h : history_)
      if (h.t < t - 1e-12 && (!prev || h.t > prev->t)) prev = &h;
    if (prev) {
      loads = tank_.calcBodyLoadsBackwardDifference(ev_, *prev);
    } else {  // the first evaluation: Phi_t from its BVP at zero body acceleration
      loads = tank_.calcBodyLoads(ev_);
      loads.Ma.setZero();
    }
    bem::BodySurfacePhi rec = tank_.recordBodyPhi(ev_);
    auto same = std::find_if(history_.begin(), history_.end(), [&](const auto& h) { return std::abs(h.t - t) < 1e-12; });
    if (same != history_.end()) *same = std::move(rec);
    else history_.push_back(std::move(rec));
    std::sort(history_.begin(), history_.end(), [](const auto& x, const auto& y) { return x.t > y.t; });
    if (history_.size() > 2) history_.resize(2);
    zdot = ev_.dstate;
    accel_.setZero(3 * getNumBodies());
    return;
  }
  loads = tank_.calcBodyLoads(ev_);
  // Green's reciprocity makes the exact added-mass matrix symmetric; the discrete one
  // is symmetric only to the discretisation error (tests/bem/test_bodies.cpp). Its
  // symmetric part keeps M + J^T Ma J symmetric positive definite for HydroForce.
  const Eigen::MatrixXd sym = 0.5 * (loads.Ma + loads.Ma.transpose());
  loads.Ma = sym;
  zdot = ev_.dstate;
  if (coupling_ == Coupling::Explicit) {
    if (accelPrev_.size() != loads.F0.size()) accelPrev_.setZero(loads.F0.size());
    loads.F0 -= loads.Ma * accelPrev_;
    loads.Ma.setZero();
  }
  accel_.setZero(3 * getNumBodies());
}

void TankHydro::setAccelerations(const Eigen::VectorXd& a) {
  accel_ = a;
  accelPrev_ = a;
  ev_.hasPressure = false;
}

void TankHydro::endStep(double t, const Eigen::VectorXd& z) {
  NWT_ASSERT(ev_.t == t && !ev_.segments.empty(), "TankHydro::endStep: the last evaluation is not at the step's end");
  breaking_.update(t, calcSurface(z), ev_, events_);
}

bool TankHydro::remapFluidState(long step, Eigen::VectorXd& z, FluidCarry& carry) {
  const bem::MeshOptions& mesh = tank_.getOptions().mesh;
  const bool smooth = mesh.smoothing_every > 0 && step % mesh.smoothing_every == 0;
  if (!smooth && !bem::regridEnabled(mesh)) return false;
  bem::FreeSurfaceState s = calcSurface(z);
  const bem::SurfaceFilter filter = mesh.smoothingFilter();
  if (smooth) bem::Tank::smooth(s, filter);  // mesh.smoothing_every, as TankSimulation does
  bem::RegridMap map;
  const bool regridded = bem::regridEnabled(mesh) && bem::regridIfDue(step, s, mesh, &map) > 0;
  if (!smooth && !regridded) return false;
  z = s.pack();
  const std::vector<int> segments = s.segments;
  carry = [map = std::move(map), smooth, segments, filter](Eigen::Ref<Eigen::VectorXd> v) {
    if (smooth) bem::Tank::smoothPacked(v, segments, filter);
    map.apply(v);  // none when the surface was not regridded
  };
  return true;
}

bool TankHydro::remapFluidState(long step, double t, Eigen::VectorXd& z, const std::vector<bem::BodyState>& bodies,
                                FluidCarry& carry) {
  bem::FreeSurfaceState s = calcSurface(z);
  if (bem::treatWaterlines(tank_, t, s, bodies, events_) == 0) return remapFluidState(step, z, carry);
  z = s.pack();
  remapFluidState(step, z, carry);
  carry = nullptr;  // the history restarts: it is of the nodes before the cut
  return true;
}

Eigen::VectorXd TankHydro::getMemory() const {
  std::vector<double> m;
  if (coupling_ == Coupling::Explicit && accelPrev_.size() > 0) {
    m.push_back(1);
    m.insert(m.end(), accelPrev_.data(), accelPrev_.data() + accelPrev_.size());
  } else if (coupling_ == Coupling::SeedBackwardDifference && !history_.empty()) {
    m.insert(m.end(), {2.0, double(history_.size())});
    for (const bem::BodySurfacePhi& h : history_) {
      m.insert(m.end(), {h.t, double(h.s_phi.size())});
      for (const auto& body : h.s_phi) {
        m.push_back(double(body.size()));
        for (const auto& [sk, phi] : body) m.insert(m.end(), {sk, phi});
      }
    }
  }
  const Eigen::VectorXd b = breaking_.pack();  // [3, ...] or nothing
  m.insert(m.end(), b.data(), b.data() + b.size());
  return Eigen::Map<const Eigen::VectorXd>(m.data(), Eigen::Index(m.size()));
}

void TankHydro::setMemory(const Eigen::VectorXd& memory) {
  const Eigen::Index n = memory.size();
  Eigen::Index i = 0;
  auto bad = [&](const char* why) {
    return InputError("restart", bem::detail::cat("the checkpoint's fluid-model memory (", n, " values) ", why));
  };
  auto next = [&] {  // the next value
    if (i >= n) throw bad("ends early");
    return memory[i++];
  };
  auto count = [&] {  // the next value as a count
    const double c = next();
    if (!(c >= 0 && c <= double(n) && c == std::floor(c))) throw bad("holds a bad count");
    return static_cast<int>(c);
  };
  std::vector<bem::BodySurfacePhi> history;
  Eigen::VectorXd accelPrev;
  const int n3 = 3 * getNumBodies();
  if (n > 0 && memory[0] != bem::BreakingTracker::kTag) {  // the coupling's block first
    const int tag = count();
    if (tag == 1 && coupling_ == Coupling::Explicit && n >= 1 + n3) {
      accelPrev = memory.segment(1, n3);
      i = 1 + n3;
    } else if (tag == 2 && coupling_ == Coupling::SeedBackwardDifference) {
      for (int r = count(); r > 0; --r) {
        bem::BodySurfacePhi h;
        h.t = next();
        h.s_phi.resize(count());
        for (auto& body : h.s_phi)
          for (int k = count(); k > 0; --k) {
            const double sk = next();
            body.emplace_back(sk, next());
          }
        history.push_back(std::move(h));
      }
    } else {
      throw bad("is of another coupling or number of bodies");
    }
  }
  bem::BreakingTracker breaking(tank_);  // then the breaking zones, to the end
  if (i < n) {
    if (memory[i] != bem::BreakingTracker::kTag) throw bad("has values left over");
    breaking.unpack(memory.tail(n - i));
  }
  accelPrev_ = std::move(accelPrev);
  history_ = std::move(history);
  breaking_ = breaking;
}

const bem::TankEvaluation& TankHydro::getLastEvaluation() {
  if (!ev_.hasPressure && ev_.hasBodyLoads) tank_.calcPressure(ev_, &accel_);
  return ev_;
}

}  // namespace nwt::coupling
