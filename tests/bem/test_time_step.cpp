// time.dt: auto (bem/tank/time_step.h): the integrators on y' = i omega y by hand and by
// stepping TimeStepper itself, and the step chosen from the three limits.
#include "nwt/bem/tank/time_step.h"

#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bem/tank/tank_options.h"
#include "nwt/bem/tank/time_stepper.h"

using namespace nwt::bem;

namespace {
constexpr double kPi = 3.14159265358979323846;

// The phase error per period measured by stepping y1' = w y2, y2' = -w y1 (w = 1)
// with TimeStepper for n steps of x, against the exact rotation.
double steppedPhaseErrorPerPeriod(Integrator method, double x, int n) {
  TimeStepper stepper(method, x);
  Eigen::VectorXd y(2);
  y << 1.0, 0.0;
  double t = 0.0;
  auto f = [](double, const Eigen::VectorXd& v, Eigen::VectorXd& d) {
    d.resize(2);
    d << v(1), -v(0);
  };
  for (int k = 0; k < n; ++k) stepper.step(t, y, f);
  // y = (cos phi, -sin phi) with phi the numerical phase; the exact one is t.
  const double phi = std::atan2(-y(1), y(0));
  const double lag = std::remainder(t - phi, 2.0 * kPi);
  return std::abs(lag) / (t / (2.0 * kPi));
}
}  // namespace

// Hand: RK4's amplification is the Taylor polynomial of e^{ix}; |R(ix)|^2 =
// 1 - x^6/72 + x^8/576 equals 1 at x^2 = 8 (its imaginary-axis limit, 2 sqrt 2).
TEST(TimeStep, Rk4AmplificationByHand) {
  const double x = 0.7;
  const std::complex<double> R = calcOscillatorAmplification(Integrator::RK4, x);
  EXPECT_NEAR(R.real(), 1 - x * x / 2 + std::pow(x, 4) / 24, 1e-15);
  EXPECT_NEAR(R.imag(), x - std::pow(x, 3) / 6, 1e-15);
  EXPECT_NEAR(calcOscillatorGrowth(Integrator::RK4, 2 * std::sqrt(2.0)), 1.0, 1e-14);
  EXPECT_LT(calcOscillatorGrowth(Integrator::RK4, getOscillatorStepBound(Integrator::RK4)), 1.0);
}

// Hand: to leading order the phase error per period is 2 pi |C| x^4, C the local
// error constant (RK4 1/120; ABM4 PECE -19/720, AM4's). The next term is relative
// O(x^2): for ABM4 0.4 % at x = 0.02, 0.03 % at x = 0.005.
TEST(TimeStep, PhaseErrorLeadingTermByHand) {
  const double x = 0.005;
  EXPECT_NEAR(calcPhaseErrorPerPeriod(Integrator::RK4, x) / (2 * kPi / 120 * std::pow(x, 4)), 1.0, 1e-3);
  EXPECT_NEAR(calcPhaseErrorPerPeriod(Integrator::ABM4, x) / (2 * kPi * 19.0 / 720 * std::pow(x, 4)), 1.0, 1e-3);
  EXPECT_EQ(calcPhaseErrorPerPeriod(Integrator::ABM4, 0.0), 0.0);
  EXPECT_THROW(calcPhaseErrorPerPeriod(Integrator::ABM4, -1.0), std::invalid_argument);
}

// Fast path against brute force: the root's phase error against TimeStepper's own
// steps over about 100 periods (3 RK4 start-up steps of ABM4 add an O(x^5) offset:
// 1 % at most here).
TEST(TimeStep, PhaseErrorMatchesTheStepper) {
  for (Integrator m : {Integrator::RK4, Integrator::ABM4})
    for (double x : {0.2, 0.4}) {
      const int n = static_cast<int>(std::lround(100 * 2 * kPi / x));
      const double stepped = steppedPhaseErrorPerPeriod(m, x, n), root = calcPhaseErrorPerPeriod(m, x);
      EXPECT_NEAR(stepped / root, 1.0, 0.01) << "x = " << x << (m == Integrator::RK4 ? " rk4" : " abm4");
    }
}

// ABM4 PECE's growth on the imaginary axis: weak below 0.9 (at most 0.7 % a step),
// a parasitic root beyond 1 takes over (1.12 at x = 1). The bound 0.8 is below the jump.
TEST(TimeStep, Abm4GrowthJumpsBeyondItsBound) {
  EXPECT_LT(calcOscillatorGrowth(Integrator::ABM4, 0.8), 1.01);
  EXPECT_LT(calcOscillatorGrowth(Integrator::ABM4, 0.9), 1.01);
  EXPECT_GT(calcOscillatorGrowth(Integrator::ABM4, 1.0), 1.1);
  EXPECT_EQ(getOscillatorStepBound(Integrator::ABM4), 0.8);
}

// Hand: dx = 0.02 m, g = 9.81: omega_N = sqrt(9.81 pi / 0.02) = 39.254 rad/s, the
// stability limit 0.8 / 39.254 = 0.020380 s; at 1 Hz the accuracy limit is longer
// (0.027 s), so dt = 0.0203 s, the stability limit to three digits. The Courant-type
// time 0.02 / 1.5 = 0.013333 s is reported but does not limit the step.
TEST(TimeStep, AutoStepByHand) {
  AutoTimeStepInputs in;
  in.method = Integrator::ABM4;
  in.gravity = 9.81;
  in.dx_min = 0.02;
  in.f_top = 1.0;
  in.phase_error = 1e-4;
  in.wave_speed = 1.5;
  const AutoTimeStep a = calcAutoTimeStep(in);
  EXPECT_NEAR(a.omega_nyquist, std::sqrt(9.81 * kPi / 0.02), 1e-12);
  EXPECT_NEAR(a.dt_stability, 0.8 / std::sqrt(9.81 * kPi / 0.02), 1e-15);
  EXPECT_NEAR(a.dt_courant, 0.02 / 1.5, 1e-15);
  EXPECT_GT(a.dt_accuracy, a.dt_stability);
  EXPECT_EQ(a.dt, 0.0203);  // the double of the decimal, as the resolved file writes it
  // The accuracy limit meets its tolerance, and a step 1 % longer does not.
  const double x = 2 * kPi * in.f_top * a.dt_accuracy;
  EXPECT_NEAR(calcPhaseErrorPerPeriod(Integrator::ABM4, x), 1e-4, 1e-9);
  EXPECT_GT(calcPhaseErrorPerPeriod(Integrator::ABM4, 1.01 * x), 1e-4);
  // At 2 Hz the accuracy limit halves and is the lesser: dt is it to three digits.
  in.f_top = 2.0;
  const AutoTimeStep b = calcAutoTimeStep(in);
  EXPECT_NEAR(b.dt_accuracy, a.dt_accuracy / 2, 1e-9);
  EXPECT_LE(b.dt, b.dt_accuracy);
  EXPECT_GT(b.dt + 1e-4 * (1 + 1e-9), b.dt_accuracy);
  EXPECT_EQ(b.dt, std::floor(b.dt_accuracy * 1e4) / 1e4);
  // No frequency: stability alone; a coarse mesh (dx = 2 m, 0.204 s) and a fine one (0.2 mm).
  in.f_top = 0.0;
  EXPECT_EQ(calcAutoTimeStep(in).dt, 0.0203);
  in.dx_min = 2.0;
  EXPECT_EQ(calcAutoTimeStep(in).dt, 0.203);
  in.dx_min = 0.0002;
  EXPECT_EQ(calcAutoTimeStep(in).dt, 0.00203);
}

// The mesh waves' growth (calcMeshWaveGrowthRate): RK4 damps every one (rate <= 0);
// ABM4 without smoothing grows fastest at the two-node wave, ln g(x_N) (up to x_N = 0.8,
// where g peaks); the smoothing every 20 steps removes it and leaves under 1e-5 a step
// at x_N = 0.75 (the longer mesh waves, about 30 nodes a wavelength), every 10 steps less.
TEST(TimeStep, MeshWaveGrowthRate) {
  for (double x : {0.3, 1.0, 2.0}) EXPECT_LE(calcMeshWaveGrowthRate(Integrator::RK4, x, 0), 0.0) << x;
  for (double x : {0.3, 0.5, 0.75})
    EXPECT_NEAR(calcMeshWaveGrowthRate(Integrator::ABM4, x, 0), std::log(calcOscillatorGrowth(Integrator::ABM4, x)),
                1e-15)
        << x;
  const double r20 = calcMeshWaveGrowthRate(Integrator::ABM4, 0.75, 20);
  const double r10 = calcMeshWaveGrowthRate(Integrator::ABM4, 0.75, 10);
  EXPECT_LT(r20, 1e-5);
  EXPECT_LT(r10, r20);
  EXPECT_GT(calcMeshWaveGrowthRate(Integrator::ABM4, 0.75, 0), 300 * r20);
}

// The growth limit: the catamaran_irregular mesh (dx = 0.02 m) over 600 s without
// smoothing allows dt_growth with (600 / dt) ln g(omega_N dt) = 3 (0.0062 s, where the
// 0.005 s the file ran grew e^1.0 and 0.01 s tangled at 158 s); with the smoothing every
// 20 steps no growth limit below the stability bound.
TEST(TimeStep, AutoStepGrowthLimit) {
  AutoTimeStepInputs in;
  in.dx_min = 0.02;
  in.f_top = 1.4285714285714286;
  in.duration = 600.0;
  const AutoTimeStep a = calcAutoTimeStep(in);
  const double x = a.omega_nyquist * a.dt_growth;
  EXPECT_NEAR(600.0 / a.dt_growth * std::log(calcOscillatorGrowth(Integrator::ABM4, x)), kMeshWaveGrowthLog, 1e-4);
  EXPECT_NEAR(a.dt_growth, 0.0062, 1e-4);
  EXPECT_EQ(a.dt, std::floor(a.dt_growth * 1e5) / 1e5);
  EXPECT_LT(600.0 / 0.005 * std::log(calcOscillatorGrowth(Integrator::ABM4, a.omega_nyquist * 0.005)), 1.1);
  in.smoothing_every = 20;
  const AutoTimeStep b = calcAutoTimeStep(in);
  EXPECT_TRUE(std::isinf(b.dt_growth));
  EXPECT_EQ(b.dt, 0.019);  // the accuracy limit at f_max, 0.01907 s
  in.method = Integrator::RK4;
  in.smoothing_every = 0;
  EXPECT_TRUE(std::isinf(calcAutoTimeStep(in).dt_growth));
}

// The wider filters (mesh.smoothing_points) leave more of ABM4's growth of the mesh waves
// between the two-node wave and the long ones: data/catamaran_irregular.yaml's 600 s with
// smoothing every 20 gets 0.019 s with 5 points, 0.0151 s with 9 (the growth limit: the
// run's growth e^3 to the bisection's 1e-6). With the 5-point filter kept at the hulls'
// fine spacing (dx_wide, mesh.smoothing_contact_nodes) the limit is the worse of the 5-point
// filter at dx_min and the 9-point one at dx_wide: dx_wide = dx_min gives the 9-point
// filter's own limit (its rate is the larger at every spacing), and 14 contact nodes
// (dx_wide = 0.0376 m, MeshOptions::spacingAtNodes(7)) give 0.019 s back.
TEST(TimeStep, AutoStepGrowthLimitOfWiderFilters) {
  AutoTimeStepInputs in;
  in.dx_min = 0.02;
  in.f_top = 1.4285714285714286;
  in.duration = 600.0;
  in.smoothing_every = 20;
  in.smoothing_points = 9;
  const AutoTimeStep a = calcAutoTimeStep(in);
  EXPECT_EQ(a.dt, 0.0151);
  const double rate = calcMeshWaveGrowthRate(Integrator::ABM4, a.omega_nyquist * a.dt_growth, 20, 9);
  EXPECT_NEAR(600.0 / a.dt_growth * rate, kMeshWaveGrowthLog, 1e-4);
  EXPECT_GT(rate, calcMeshWaveGrowthRate(Integrator::ABM4, a.omega_nyquist * a.dt_growth, 20, 5));
  in.dx_wide = in.dx_min;
  EXPECT_EQ(calcAutoTimeStep(in).dt_growth, a.dt_growth);
  MeshOptions m;
  m.free_surface_spacing = 0.065;
  m.body_spacing = 0.02;
  m.body_transition = 0.5;
  in.dx_wide = m.spacingAtNodes(7.0);
  EXPECT_NEAR(in.dx_wide, 0.02 * std::exp(7.0 * 0.045 / 0.5), 1e-15);
  EXPECT_EQ(calcAutoTimeStep(in).dt, 0.019);
  EXPECT_EQ(m.spacingAtNodes(40.0), 0.065);  // at most free_surface_spacing
}

TEST(TimeStep, AutoStepBadInputs) {
  AutoTimeStepInputs in;
  in.dx_min = 0.02;
  in.phase_error = 0.0;
  try {
    calcAutoTimeStep(in);
    FAIL() << "no throw";
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), "time.dt_phase_error");
    EXPECT_NE(std::string(e.what()).find("0 rad"), std::string::npos) << e.what();
  }
  in.phase_error = 1e-4;
  in.dx_min = 0.0;
  EXPECT_THROW(calcAutoTimeStep(in), nwt::InputError);
}

// Hand: a focused group's top frequency is its band edge, whatever its hs: the group's
// height is wavemaker.crest, and its spectrum's hs may be 0 (focusedComponents); the
// default edge is 3 fp (componentBand). Before, `time.dt: auto` threw "wavemaker.hs = 0 m".
TEST(TimeStep, FocusedGroupTopFrequencyNeedsNoHs) {
  WavemakerOptions w;
  w.signal = WaveSignal::Focused;
  w.amplitude = 0.0;
  w.crest = 0.01;
  w.spectrum.type = SpectrumType::Jonswap;
  w.spectrum.hs = 0.0;
  w.spectrum.tp = 1.4;
  w.components = 200;
  EXPECT_DOUBLE_EQ(calcTopWaveFrequency(w), 3.0 / 1.4);
  w.f_max = 2.0;
  EXPECT_DOUBLE_EQ(calcTopWaveFrequency(w), 2.0);
  w.signal = WaveSignal::Irregular;  // an irregular sea needs its hs
  EXPECT_THROW(calcTopWaveFrequency(w), nwt::InputError);
}
