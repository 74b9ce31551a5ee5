// Forced heave radiation of a half-immersed circular cylinder: added mass and
// damping from the force record against Ursell (1949).
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/analytic/harmonic_fit.h"
#include "nwt/bem/tank/simulation.h"
#include "tank_test_util.h"

using namespace nwt::bem;

namespace {
constexpr double kG = 9.81, kRho = 1000.0;

struct Radiation {
  double Ca, Cb;  // a33 / (rho S), b33 / (rho S omega), S = pi a^2 / 2
};

// Heave of amplitude A = a/20 at K a = omega^2 a / g, in deep water (h >= lambda/2),
// absorbing beaches of 1.5 wavelengths at both ends, 2 wavelengths of free
// surface on each side of the body; 24 nodes per wavelength, 40 steps a period.
Radiation forcedHeave(double Ka) {
  const double a = 0.1, omega = std::sqrt(Ka * kG / a), T = 2.0 * M_PI / omega;
  const double lambda = 2.0 * M_PI * kG / (omega * omega), A = a / 20.0;
  TankOptions o;
  o.tank.depth = std::max(0.6 * lambda, 6.0 * a);
  o.beach = {true, 1.5 * lambda, 1.0, 1.5 * lambda};
  const double xc = o.beach.left_length + 2.0 * lambda + a;
  o.tank.length = 2.0 * xc;
  o.wavemaker.type = WavemakerType::None;
  o.wavemaker.frequency = 1.0 / T;  // sets the beach damping
  o.mesh.free_surface_spacing = std::min(lambda / 24.0, a / 4.0);
  o.mesh.wall_spacing = o.tank.depth / 8.0;
  o.mesh.bottom_spacing = std::max(lambda / 8.0, o.tank.depth / 8.0);
  o.time.dt = T / 40.0;
  const double ramp = 2.0 * T;
  const Tank tank(o, {HullSection::circle(a, 25)});
  auto motion = [=](double t, std::vector<BodyState>& b, Eigen::VectorXd& acc) {
    // y = A S(t/ramp) sin(omega t), S the quintic smoothstep
    const nwt::bem::testing::RampedSine y = nwt::bem::testing::rampedSine(t, ramp, omega);
    b.assign(1, BodyState{});
    b[0].p_WB = {xc, A * y.x};
    b[0].v_WB = {0.0, A * y.v};
    acc = Eigen::Vector3d(0.0, A * y.a, 0.0);
  };
  TankSimulation sim(tank, motion);
  std::vector<double> t, f;
  const long n = std::lround(8.0 * T / o.time.dt);
  for (long i = 0; i <= n; ++i) {
    if (i > 0) sim.step();
    const TankMeasurements m = tank.calcMeasurements(sim.current(true));
    t.push_back(sim.getTime());
    f.push_back(m.bodyLoads[0](1));
  }
  // F = F_static - C y - a33 y'' - b33 y' with y = A sin(omega t):
  // the sin part is (a33 omega^2 - C) A, the cos part -b33 omega A.
  const auto fit = analytic::fitFirstHarmonic(t, f, omega, ramp + 2.0 * T, 8.0 * T);
  const double fc = fit.amplitude * std::cos(fit.phase), fs = fit.amplitude * std::sin(fit.phase);
  const double C = kRho * kG * 2.0 * a, S = M_PI * a * a / 2.0;
  const double a33 = (fs / A + C) / (omega * omega), b33 = -fc / (omega * A);
  return {a33 / (kRho * S), b33 / (kRho * S * omega)};
}
}  // namespace

// Validation (floating-body issue, 3): added mass and damping within 5% of
// Ursell (1949) for K a from 0.3 to 2 (table values recomputed by the multipole
// method, shared/reference/ursell-heave-circle.txt).
class ForcedHeave : public ::testing::TestWithParam<std::tuple<double, double, double>> {};
TEST_P(ForcedHeave, MatchesUrsell) {
  const auto [Ka, Ca, Cb] = GetParam();
  const Radiation r = forcedHeave(Ka);
  RecordProperty("Ca", std::to_string(r.Ca));
  RecordProperty("Cb", std::to_string(r.Cb));
  EXPECT_NEAR(r.Ca / Ca, 1.0, 0.05) << "Ka " << Ka;
  EXPECT_NEAR(r.Cb / Cb, 1.0, 0.05) << "Ka " << Ka;
}
INSTANTIATE_TEST_SUITE_P(Ursell1949, ForcedHeave,
                         ::testing::Values(std::make_tuple(0.3, 0.8000, 1.1340), std::make_tuple(0.5, 0.6446, 0.8115),
                                           std::make_tuple(1.0, 0.6050, 0.3963), std::make_tuple(2.0, 0.7266, 0.1208)));

// The seed's backward-differenced hull pressure against the exact decomposition,
// for a cylinder in prescribed heave: the heave forces differ by the first-order
// error of the difference, about (w dt / 2) of the dynamic force, which halves
// with the step.
TEST(ForcedHeaveBackwardDifference, ConvergesToTheExactLoadAtFirstOrder) {
  const double a = 0.1, Ka = 1.0, omega = std::sqrt(Ka * kG / a), T = 2.0 * M_PI / omega, A = a / 20.0;
  double diff[2], dyn = 0.0;
  for (int r = 0; r < 2; ++r) {
    TankOptions o;
    o.tank.depth = 1.0;
    o.tank.length = 3.0;
    o.beach = {true, 0.8, 1.0, 0.8};
    o.wavemaker.type = WavemakerType::None;
    o.wavemaker.frequency = 1.0 / T;
    o.mesh.free_surface_spacing = 0.025;
    o.mesh.wall_spacing = 0.1;
    o.mesh.bottom_spacing = 0.2;
    o.time.dt = T / (40.0 * (r + 1));
    const Tank tank(o, {HullSection::circle(a, 25)});
    auto motion = [=](double t, std::vector<BodyState>& b, Eigen::VectorXd& acc) {
      b.assign(1, BodyState{});  // no ramp: it starts impulsively, the sine is smooth
      b[0].p_WB = {1.5, A * std::sin(omega * t)};
      b[0].v_WB = {0.0, A * omega * std::cos(omega * t)};
      acc = Eigen::Vector3d(0.0, -A * omega * omega * std::sin(omega * t), 0.0);
    };
    TankSimulation sim(tank, motion);
    BodySurfacePhi prev = tank.recordBodyPhi(sim.current(false));
    diff[r] = 0.0;
    const long n = std::lround(1.5 * T / o.time.dt);
    for (long i = 1; i <= n; ++i) {
      sim.step();
      TankEvaluation ev = sim.current(true);  // exact pressure for the prescribed acceleration
      const double exact = tank.calcMeasurements(ev).bodyLoads[0](1);
      const BodySurfacePhi now = tank.recordBodyPhi(ev);
      const double bd = tank.calcBodyLoadsBackwardDifference(ev, prev).F0(1);
      prev = now;
      const double hydrostatic = kRho * kG * M_PI * a * a / 2.0;
      dyn = std::max(dyn, std::abs(exact - hydrostatic));
      if (sim.getTime() > 0.5 * T) diff[r] = std::max(diff[r], std::abs(bd - exact));
    }
  }
  RecordProperty("bd_diff_rel_T40", std::to_string(diff[0] / dyn));
  RecordProperty("bd_diff_rel_T80", std::to_string(diff[1] / dyn));
  EXPECT_LT(diff[0] / dyn, 1.5 * omega * (T / 40.0) / 2.0);
  EXPECT_NEAR(diff[0] / diff[1], 2.0, 0.5);
}
