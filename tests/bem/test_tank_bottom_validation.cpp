// Validation of the bottom profile (issue 16): linear shoaling over a gentle slope
// against the energy-flux shoaling coefficient, and the reflection that the
// absorbing zone leaves over a sloping beach (Mansard & Funke 1980). LABELS validation.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "nwt/bem/analytic/harmonic_fit.h"
#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/analytic/shoaling.h"
#include "nwt/scenario/scenario.h"
#include "tank_test_util.h"

using namespace nwt::bem;
using nwt::bem::testing::runTank;

namespace {
constexpr double kG = 9.81;

/// Complex first-harmonic amplitude Z [m] (eta = Re(Z e^{i omega t})) of gauge g of
/// `r` over [t0, t1] [s].
std::complex<double> amplitude(const nwt::bem::testing::Record& r, int g, double omega, double t0, double t1) {
  const auto fit = analytic::fitFirstHarmonic(r.t, r.eta[g], omega, t0, t1);
  return std::polar(fit.amplitude, -fit.phase);  // a cos(w t - phase)
}

/// Incident-wave amplitude [m] and reflection coefficient [-] of gauges g0.. g0+n-1 of
/// `r` on the depth h [m] (Mansard & Funke 1980, least squares).
analytic::WaveSeparation separate(const nwt::bem::testing::Record& r, const TankOptions& o, int g0, int n, double h,
                                  double t0, double t1) {
  const double omega = 2 * M_PI * o.wavemaker.frequency, k = analytic::waveNumber(omega, h, kG);
  std::vector<double> x;
  std::vector<std::complex<double>> Z;
  for (int g = g0; g < g0 + n; ++g) {
    x.push_back(o.gauges[g].x);
    Z.push_back(amplitude(r, g, omega, t0, t1));
  }
  return analytic::separateReflection(k, x, Z);
}
}  // namespace

// Linear shoaling: a 1 mm piston wave of T = 3.16 s runs from 0.8 m (kh = 0.60) up a
// 1:30 slope to 0.2 m (kh = 0.29, a factor 2.1) and into an absorbing zone. The
// incident amplitudes, separated from 3 gauges on each flat (Mansard & Funke), have
// the ratio Ks = sqrt(cg(0.8 m) / cg(0.2 m)) of linear energy-flux conservation
// (Dean & Dalrymple 1991, sec. 4.6) within 3% (issue 16). Green's law, (h0/h)^(1/4),
// is printed for comparison (it assumes kh << 1).
TEST(TankBottomValidation, LinearShoalingFollowsTheEnergyFlux) {
  const double h0 = 0.8, h1 = 0.2, omega = 1.988, T = 2 * M_PI / omega;
  const double k0 = analytic::waveNumber(omega, h0, kG), k1 = analytic::waveNumber(omega, h1, kG);
  TankOptions o;
  o.tank.length = 42.0;
  o.tank.depth = h0;
  o.tank.bottom = {{0, h0}, {10, h0}, {28, h1}, {42, h1}};
  o.wavemaker.type = WavemakerType::Piston;
  o.wavemaker.frequency = 1.0 / T;
  o.wavemaker.amplitude = 0.002 / analytic::bieselPiston(k0, h0) / 2.0;  // H = 2 mm
  o.wavemaker.ramp = 2 * T;
  o.beach = {true, 9.0, 1.0};  // from x = 33 m, 2 wavelengths (4.4 m) of the shallow part
  o.mesh.free_surface_spacing = 0.1;
  o.mesh.wall_spacing = 0.1;
  o.mesh.bottom_spacing = 0.15;
  o.time.dt = T / 90;  // Courant number c dt / dx = 0.93
  o.time.integrator = Integrator::ABM4;
  o.gauges = {{3.0}, {4.2}, {5.5}, {29.0}, {29.8}, {30.9}};  // 3 on the deep flat, 3 on the shallow one
  const double end = 43.0;
  const auto r = runTank(o, end, 2);
  const double t0 = end - 5 * T, t1 = end;
  const auto deep = separate(r, o, 0, 3, h0, t0, t1), shallow = separate(r, o, 3, 3, h1, t0, t1);
  const double ratio = std::abs(shallow.incident) / std::abs(deep.incident);
  const double Ks = analytic::shoalingCoefficient(omega, h0, h1, kG);
  std::printf("kh %.3f -> %.3f; incident %.4f mm -> %.4f mm; Kr %.3f (deep), %.3f (shallow)\n"
              "ratio %.4f, Ks (energy flux) %.4f, Green's law %.4f, error %.2f%%\n",
              k0 * h0, k1 * h1, 1e3 * std::abs(deep.incident), 1e3 * std::abs(shallow.incident), deep.reflection,
              shallow.reflection, ratio, Ks, analytic::greenLaw(h0, h1), 100 * (ratio / Ks - 1));
  EXPECT_GT(k0 * h0 / (k1 * h1), 2.0);
  EXPECT_NEAR(ratio / Ks, 1.0, 0.03);
}

// The sloping beach of data/sloping_beach.yaml: the reflection coefficient that the
// absorbing zone over the rising bottom leaves, separated from the 3 gauges on the
// flat part (Mansard & Funke 1980), next to the same tank with a flat bottom. The
// issue asks for the figure (docs/validation.md); the check here: a beach of two
// wavelengths leaves less than 5% reflection, with the slope and without.
TEST(TankBottomValidation, SlopingBeachReflection) {
  const auto s = nwt::app::loadScenario(std::string(NWT_SOURCE_DIR) + "/data/sloping_beach.yaml");
  const TankOptions slope = s.tank;
  TankOptions flat = s.tank;
  flat.tank.bottom.clear();
  const double T = 1.0 / slope.wavemaker.frequency, h = slope.tank.depth;
  for (const TankOptions* o : {&slope, static_cast<const TankOptions*>(&flat)}) {
    const auto r = runTank(*o, s.run.end, 1);
    const auto sep = separate(r, *o, 0, 3, h, s.run.end - 5 * T, s.run.end);
    std::printf("%s: incident %.3f mm, reflected %.3f mm, Kr = %.4f\n", o == &flat ? "flat bottom" : "sloping beach",
                1e3 * std::abs(sep.incident), 1e3 * std::abs(sep.reflected), sep.reflection);
    EXPECT_LT(sep.reflection, 0.05);
  }
}
