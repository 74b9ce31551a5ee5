#include "nwt/coupling/tank_hydro.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bem/regrid.h"

namespace nwt::coupling {

TankHydro::TankHydro(const bem::Tank& tank, const std::vector<bem::BodyState>& initialBodies)
    : tank_(tank), initial_(tank.initialState(initialBodies)) {}

TankHydro::TankHydro(const bem::Tank& tank, bem::FreeSurfaceState initial)
    : tank_(tank), initial_(std::move(initial)) {
  NWT_ASSERT(initial_.numSegments() == tank.numBodies() + 1, "one free-surface segment more than bodies");
}

void TankHydro::evaluate(double t, const Eigen::VectorXd& z, const std::vector<bem::BodyState>& bodies,
                         Eigen::VectorXd& zdot, bem::BodyLoads& loads) {
  tank_.evaluate(t, surface(z), bodies, ev_);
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
    accel_.setZero(3 * numBodies());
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
  accel_.setZero(3 * numBodies());
}

void TankHydro::setAccelerations(const Eigen::VectorXd& a) {
  accel_ = a;
  accelPrev_ = a;
  ev_.hasPressure = false;
}

bool TankHydro::remapFluidState(long step, Eigen::VectorXd& z) {
  const bem::MeshOptions& mesh = tank_.options().mesh;
  if (!bem::regridEnabled(mesh)) return false;
  bem::FreeSurfaceState s = surface(z);
  if (bem::regridIfDue(step, s, mesh) == 0) return false;
  z = s.pack();
  return true;
}

const bem::TankEvaluation& TankHydro::lastEvaluation() {
  if (!ev_.hasPressure && ev_.hasBodyLoads) tank_.calcPressure(ev_, &accel_);
  return ev_;
}

}  // namespace nwt::coupling
