// The wave report (apps/output/wave_report.h) on synthetic gauge records: a ramped
// incident wave, its reflection from x_R and the paddle's re-reflection, each arriving at
// the group speed, so that the windows and the recovered heights are known by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/output/wave_report.h"

using nwt::app::firstReflectorX;
using nwt::app::gaugeHeight;
using nwt::app::incidentWave;
using cd = std::complex<double>;

namespace {
constexpr double kH = 1.0, kG = 9.81, kF = 1.0, kRamp = 2.0, kA = 0.02;  // depth, g, Hz, s, stroke [m]

nwt::bem::TankOptions flapTank(const std::vector<double>& gauges) {
  nwt::bem::TankOptions o;
  o.tank.length = 9.0;
  o.tank.depth = kH;
  o.wavemaker.type = nwt::bem::WavemakerType::Flap;
  o.wavemaker.frequency = kF;
  o.wavemaker.amplitude = kA;
  o.wavemaker.ramp = kRamp;
  for (double x : gauges) o.gauges.push_back({x, false});
  return o;
}

/// The wavemaker's quintic ramp r(t) (wavemaker.h), 0 before 0 and 1 after kRamp.
double ramp(double t) {
  const double u = std::clamp(t / kRamp, 0.0, 1.0);
  return u * u * u * (10 - 15 * u + 6 * u * u);
}

/// Records every 0.01 s over [0, 20] s at the gauges of `o`: the incident wave AI, its
/// reflection AR from xR and the paddle's re-reflection ARR, eta = Re(sum A r e^{i(wt -+ kx)}).
struct Records {
  std::vector<double> t;
  std::vector<std::vector<double>> eta;
};
Records synthetic(const nwt::bem::TankOptions& o, cd AI, cd AR, cd ARR, double xR) {
  const double w = 2 * M_PI * kF, k = nwt::bem::analytic::waveNumber(w, kH, kG);
  const double cg = nwt::bem::analytic::groupSpeed(w, kH, kG);
  const cd I(0, 1);
  Records r;
  r.eta.resize(o.gauges.size());
  for (int i = 0; i <= 2000; ++i) {
    const double t = 0.01 * i;
    r.t.push_back(t);
    for (size_t g = 0; g < o.gauges.size(); ++g) {
      const double x = o.gauges[g].x;
      const cd z = AI * ramp(t - x / cg) * std::exp(-I * (k * x)) +
                   AR * ramp(t - (2 * xR - x) / cg) * std::exp(I * (k * x)) +
                   ARR * ramp(t - (2 * xR + x) / cg) * std::exp(-I * (k * x));
      r.eta[g].push_back(std::real(z * std::exp(I * (w * t))));
    }
  }
  return r;
}
}  // namespace

// Two gauges at 2 and 3 m in front of a body at x_R = 3.3 m (the catamaran's layout): the
// window starts when the reflection is steady at the nearer gauge, T_r + T + (2 x_R -
// x_min) / cg = 8.908 s (cg = 0.78415 m/s at 1 Hz in 1 m), ends at whole periods before
// the re-reflection reaches it ((2 x_R + x_min) / cg = 10.967 s): 2 periods. Goda &
// Suzuki give back the incident 10 mm and the reflection 6 mm (Kr = 0.6) to round-off,
// though the re-reflection (4 mm) is in the records later. Each gauge alone sees its
// reflection within 2 periods of the steady train: no per-gauge height.
TEST(WaveReport, TwoGaugesSeparateIncidentAndReflectedInTheirSteadyWindow) {
  const auto o = flapTank({2.0, 3.0});
  const cd I(0, 1), AI = 0.01 * std::exp(I * 0.4), AR = 0.006 * std::exp(I * 2.0), ARR = 0.004;
  const Records r = synthetic(o, AI, AR, ARR, 3.3);
  const auto j = incidentWave(o, {"g2", "g3"}, 3.3, r.t, r.eta);
  const double cg = nwt::bem::analytic::groupSpeed(2 * M_PI, kH, kG);
  EXPECT_NEAR(cg, 0.78415, 1e-5);
  EXPECT_EQ(j["method"], "goda_suzuki_1976");
  EXPECT_NEAR(j["window_s"][0].get<double>(), kRamp + 1.0 + (6.6 - 2.0) / cg, 1e-12);
  EXPECT_NEAR(j["window_s"][1].get<double>(), j["window_s"][0].get<double>() + 2.0, 1e-12);
  EXPECT_NEAR(j["height_m"].get<double>(), 0.02, 1e-12);
  EXPECT_NEAR(j["reflected_height_m"].get<double>(), 0.012, 1e-12);
  EXPECT_NEAR(j["reflection_coefficient"].get<double>(), 0.6, 1e-10);
  EXPECT_NEAR(j["reflector_x_m"].get<double>(), 3.3, 0);
  EXPECT_TRUE(j["well_spaced"].get<bool>());
  for (int g = 0; g < 2; ++g) EXPECT_TRUE(gaugeHeight(o, g, 3.3, r.t, r.eta[g])["height_m"].is_null()) << g;
  // the linear target: Biesel's flap H/S at 1 Hz in 1 m, times the stroke 2 A
  const double k = nwt::bem::analytic::waveNumber(2 * M_PI, kH, kG);
  EXPECT_DOUBLE_EQ(j["linear_height_m"].get<double>(), 2 * kA * nwt::bem::analytic::bieselFlap(k, kH, 0.0));
}

// Three gauges: Mansard & Funke's least squares, the same recovery; an incident gauge
// and a gauge inside the absorbing zone are left out, and so is a gauge behind x_R.
TEST(WaveReport, ThreeGaugesUseMansardFunkeAndSkipIncidentZoneAndBehind) {
  auto o = flapTank({2.3, 2.55, 3.0, 1.0, 0.5, 4.0});
  o.gauges[3].incident = true;
  o.absorber.start = 0.3;
  o.absorber.length = 0.5;  // gauge 4 at 0.5 m is inside
  const cd AI = 0.01, AR = 0.003;
  const Records r = synthetic(o, AI, AR, 0.0, 3.3);
  const auto j = incidentWave(o, {"a", "b", "c", "inc", "zone", "behind"}, 3.3, r.t, r.eta);
  EXPECT_EQ(j["method"], "mansard_funke_1980");
  EXPECT_EQ(j["gauges"], nlohmann::json({"a", "b", "c"}));
  EXPECT_NEAR(j["height_m"].get<double>(), 0.02, 1e-12);
  EXPECT_NEAR(j["reflection_coefficient"].get<double>(), 0.3, 1e-10);
  EXPECT_LT(j["residual"].get<double>(), 1e-10);
  // the zone absorbs what comes back: no re-reflection limit; the window runs to the far
  // wall's return through the body at the farthest gauge, (2 L - 3) / cg = 19.13 s, in whole periods
  const double cg = nwt::bem::analytic::groupSpeed(2 * M_PI, kH, kG), t0 = j["window_s"][0].get<double>();
  EXPECT_NEAR(j["window_s"][1].get<double>(), t0 + std::floor((18.0 - 3.0) / cg - t0), 1e-9);
  EXPECT_DOUBLE_EQ(gaugeHeight(o, 5, 3.3, r.t, r.eta[5])["behind_m"].get<double>(), 3.3);
}

// One gauge, far from the reflector (x_R = 6 m): the report falls back to its height before
// the first reflection, fitted over [T_r + x / cg + T, (2 x_R - x) / cg] = [4.28, 12.03] s,
// which is the incident 20 mm exactly, and says so. Two gauges half a wavelength apart
// (k dx = pi; beyond an absorbing zone, so that their window is long) cannot be
// separated: the same fallback, with the reason.
TEST(WaveReport, OneGaugeOrSingularSpacingFallsBackToTheHeightBeforeTheFirstReflection) {
  const double cg = nwt::bem::analytic::groupSpeed(2 * M_PI, kH, kG), k = nwt::bem::analytic::waveNumber(2 * M_PI, kH, kG);
  const auto o = flapTank({1.0});
  const Records r = synthetic(o, 0.01, 0.005, 0.0, 6.0);
  const auto j = incidentWave(o, {"g1"}, 6.0, r.t, r.eta);
  EXPECT_EQ(j["method"], "before_first_reflection");
  EXPECT_NEAR(j["window_s"][0].get<double>(), kRamp + 1.0 / cg + 1.0, 1e-12);
  EXPECT_NEAR(j["window_s"][1].get<double>(), 11.0 / cg, 1e-12);
  EXPECT_NEAR(j["height_m"].get<double>(), 0.02, 1e-12);
  EXPECT_NE(j["note"].get<std::string>().find("1 gauge(s)"), std::string::npos);
  auto s = flapTank({1.0, 1.0 + M_PI / k});
  s.absorber.start = 0.1;
  s.absorber.length = 0.5;
  const Records rs = synthetic(s, 0.01, 0.005, 0.0, 3.5);
  const auto js = incidentWave(s, {"g1", "g2"}, 3.5, rs.t, rs.eta);
  EXPECT_EQ(js["method"], "before_first_reflection");
  EXPECT_NE(js["note"].get<std::string>().find("half a wavelength"), std::string::npos) << js["note"];
}

// The first reflector: a body, the start of the first bottom slope, the far wall unless a
// beach ends the tank, or nothing.
TEST(WaveReport, FirstReflector) {
  auto o = flapTank({});
  EXPECT_EQ(firstReflectorX(o, INFINITY), 9.0);
  EXPECT_EQ(firstReflectorX(o, 3.3), 3.3);
  o.beach.enabled = true;
  EXPECT_EQ(firstReflectorX(o, INFINITY), INFINITY);
  o.tank.bottom = {{0, 1.0}, {4.0, 1.0}, {6.0, 0.5}, {9.0, 0.5}};
  EXPECT_EQ(firstReflectorX(o, INFINITY), 4.0);
  EXPECT_EQ(firstReflectorX(o, 3.3), 3.3);
  // no moving regular wavemaker: no report
  o.wavemaker.amplitude = 0;
  EXPECT_TRUE(incidentWave(o, {}, INFINITY, {}, {}).is_null());
}
