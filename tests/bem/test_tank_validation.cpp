// Long validation runs of the wave tank (ctest label "validation"; figures in
// docs/validation.md).
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/analytic/harmonic_fit.h"
#include "nwt/bem/analytic/linear_waves.h"
#include "tank_test_util.h"

using namespace nwt::bem;
using nwt::bem::testing::runTank;
using nwt::bem::testing::solitaryTank;

namespace {
constexpr double kG = 9.81;
}

// Validation (long): run-up of the same solitary wave on the far wall against
// the third-order result R/h = 2e + e^2/2 + 3e^3/4 (Su & Mirie 1980), within 1%.
TEST(TankValidation, SolitaryRunUpOnWall) {
  TankOptions o = solitaryTank();
  o.gauges = {{40.0}};
  const auto r = runTank(o, 9.0);
  const double R = *std::max_element(r.eta[0].begin(), r.eta[0].end());
  const double e = 0.2, Rth = 2 * e + e * e / 2 + 0.75 * e * e * e;
  RecordProperty("runup_over_h", std::to_string(R));
  EXPECT_NEAR(R / Rth, 1.0, 0.01) << "R/h = " << R;
}

// Validation (long): the seed's tank. Wave trains at 0.6, 0.8, 1.0 and 1.2 Hz in
// 1 m of water, asked for 50 mm, have wavelengths within 2% of the linear
// dispersion relation (from the phase lag between two gauges 1.5 wavelengths
// apart) and heights within 10% of 50 mm (at ka up to 0.15 the nonlinear
// transfer differs from Biesel's by a few per cent).
class SeedTank : public ::testing::TestWithParam<double> {};
TEST_P(SeedTank, WavelengthAndHeight) {
  const double f = GetParam(), h = 1.0, omega = 2.0 * M_PI * f;
  const double k = analytic::waveNumber(omega, h, kG), lambda = 2.0 * M_PI / k, T = 1.0 / f;
  TankOptions o;
  o.tank.depth = h;
  o.wavemaker.frequency = f;
  o.wavemaker.amplitude = 0.05 / analytic::bieselFlap(k, h, 0.0) / 2.0;
  o.wavemaker.ramp = 2.0 * T;
  const double x1 = 3.0, x2 = x1 + 1.5 * lambda;
  o.gauges = {{x1}, {x2}};
  o.beach = {true, 2.0 * lambda, 1.0};
  o.tank.length = x2 + lambda + o.beach.length;
  o.mesh.free_surface_spacing = lambda / 24.0;
  o.mesh.wall_spacing = 0.08;
  o.mesh.bottom_spacing = std::max(0.25, lambda / 12.0);
  o.time.dt = T / 40.0;
  o.time.integrator = Integrator::ABM4;
  const double cg = analytic::groupSpeed(omega, h, kG);
  const double end = o.wavemaker.ramp + x2 / cg + 6.0 * T;
  const auto r = runTank(o, end);
  const double t0 = o.wavemaker.ramp + x2 / cg + T;
  const auto f1 = analytic::fitFirstHarmonic(r.t, r.eta[0], omega, t0, end);
  const auto f2 = analytic::fitFirstHarmonic(r.t, r.eta[1], omega, t0, end);
  // eta ~ cos(omega t - phase): phase grows with k x. Unwrap near the linear lag.
  double dphi = f2.phase - f1.phase;
  const double lin = k * (x2 - x1);
  dphi += 2.0 * M_PI * std::round((lin - dphi) / (2.0 * M_PI));
  const double kMeasured = dphi / (x2 - x1);
  RecordProperty("wavelength_rel_error", std::to_string(k / kMeasured - 1.0));
  RecordProperty("height_m", std::to_string(2.0 * f1.amplitude));
  EXPECT_NEAR(k / kMeasured, 1.0, 0.02) << "f = " << f;
  EXPECT_NEAR(2.0 * f1.amplitude / 0.05, 1.0, 0.10) << "f = " << f;
}
INSTANTIATE_TEST_SUITE_P(Frequencies, SeedTank, ::testing::Values(0.6, 0.8, 1.0, 1.2));
