// Invariants and validation of the wave tank against closed-form results.
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/analytic/harmonic_fit.h"
#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/analytic/solitary_wave.h"
#include "nwt/bem/analytic/standing_wave.h"
#include "nwt/bem/error.h"
#include "tank_test_util.h"

using nwt::bem::testing::crest;
using nwt::bem::testing::solitaryTank;

using namespace nwt::bem;
using nwt::bem::testing::runTank;

namespace {
constexpr double kG = 9.81;

// A small-amplitude tank for the transfer-function tests: depth h, gauge 2.5 h + lambda/2
// from the wavemaker, an absorbing beach of 2 wavelengths behind 2 more wavelengths.
TankOptions linearTank(WavemakerType type, double kh, double hingeFraction) {
  TankOptions o;
  const double h = 0.5, k = kh / h, omega = std::sqrt(kG * k * std::tanh(kh));
  const double lambda = 2.0 * M_PI / k, T = 2.0 * M_PI / omega;
  o.tank.depth = h;
  o.wavemaker.type = type;
  o.wavemaker.hinge_height = hingeFraction * h;
  o.wavemaker.frequency = 1.0 / T;
  // stroke for a wave steepness H k / 2 = 0.005 by the linear transfer function
  const double H = 0.01 / k;
  const double hs = type == WavemakerType::Piston ? analytic::bieselPiston(k, h)
                                                  : analytic::bieselFlap(k, h, o.wavemaker.hinge_height);
  o.wavemaker.amplitude = H / hs / 2.0;
  o.wavemaker.ramp = 2.0 * T;
  const double xg = 2.5 * h + 0.5 * lambda;
  o.gauges = {{xg}};
  o.beach = {true, 2.0 * lambda, 1.0};
  o.tank.length = xg + 2.0 * lambda + o.beach.length;
  o.mesh.free_surface_spacing = lambda / 24.0;
  o.mesh.wall_spacing = std::min(h / 8.0, lambda / 24.0);
  o.mesh.bottom_spacing = std::max(h / 4.0, lambda / 16.0);
  o.time.dt = T / 40.0;
  return o;
}

double measuredHeightRatio(const TankOptions& o) {
  const double omega = 2.0 * M_PI * o.wavemaker.frequency, T = 1.0 / o.wavemaker.frequency;
  const double cg = analytic::groupSpeed(omega, o.tank.depth, kG);
  // Six periods of the steady wave at the gauge.
  const double t0 = o.wavemaker.ramp + o.gauges[0].x / cg + T, t1 = o.wavemaker.ramp + o.gauges[0].x / cg + 6.0 * T;
  const auto r = runTank(o, t1);
  const auto fit = analytic::fitFirstHarmonic(r.t, r.eta[0], omega, t0, t1);
  const double k = analytic::waveNumber(omega, o.tank.depth, kG);
  return 2.0 * fit.amplitude / (0.01 / k);  // measured H over the linear target H
}
}  // namespace

// Invariant: a still tank stays exactly still (Phi = 0, eta = 0 solve to zero).
TEST(Tank, StillTankStaysStill) {
  TankOptions o;
  o.tank.length = 3.0;
  o.wavemaker.hinge_height = 0.3;
  o.wavemaker.amplitude = 0.0;
  o.mesh.free_surface_spacing = 0.1;
  o.time.dt = 0.02;
  o.gauges = {{1.5}};
  const auto r = runTank(o, 2.0, 10);
  for (double e : r.eta[0]) EXPECT_LT(std::abs(e), 1e-12);
  for (double E : r.energy) EXPECT_LT(std::abs(E), 1e-9);
}

// The tank's Driver: a stepping state saved mid-run and restored into a fresh
// simulation continues bit for bit (ABM4 history included); a state of another kind,
// or with a model memory the tank alone does not have, is rejected.
TEST(Tank, DriverSteppingStateRestartsBitForBit) {
  TankOptions o = linearTank(WavemakerType::Flap, 1.0, 0.5);
  o.time.integrator = Integrator::ABM4;
  o.wavemaker.ramp = 0.2;  // waves from the first step
  const Tank tank(o);
  TankSimulation a(tank), b(tank);
  Driver& da = a;
  Driver& db = b;
  for (int i = 0; i < 8; ++i) da.step();
  const SteppingState mid = da.getSteppingState();
  EXPECT_EQ(mid.kind, "tank");
  EXPECT_EQ(mid.history.size(), 4u);
  db.setSteppingState(mid);
  for (int i = 0; i < 8; ++i) {
    da.step();
    db.step();
  }
  EXPECT_EQ(db.getNumSteps(), 16);
  EXPECT_EQ(db.getNumEvaluations(), da.getNumEvaluations());
  EXPECT_EQ(db.getTime(), da.getTime());
  EXPECT_EQ(b.getSurface().pack(), a.getSurface().pack());
  SteppingState other = mid;
  other.kind = "coupled";
  EXPECT_THROW(db.setSteppingState(other), nwt::InputError);
  other = mid;
  other.model = Eigen::VectorXd::Ones(2);
  EXPECT_THROW(db.setSteppingState(other), nwt::InputError);
}

// Invariant: fluid volume conserved to 1e-5 (relative) over 20 wave periods with
// the flap running, in a closed tank (wave-tank issue, validation 3).
TEST(Tank, VolumeConservedOver20Periods) {
  TankOptions o;
  o.tank.length = 4.0;
  o.tank.depth = 0.5;
  o.wavemaker.frequency = 1.2;
  o.wavemaker.amplitude = 0.01;
  o.wavemaker.ramp = 1.0;
  o.mesh.free_surface_spacing = 0.05;
  o.mesh.wall_spacing = 0.05;
  o.mesh.bottom_spacing = 0.1;
  o.time.dt = 1.0 / 1.2 / 40.0;
  o.time.integrator = Integrator::ABM4;
  const auto r = runTank(o, 20.0 / 1.2, 10);
  double maxErr = 0.0;
  for (double v : r.volume) maxErr = std::max(maxErr, std::abs(v - r.volume[0]) / r.volume[0]);
  EXPECT_LT(maxErr, 1e-5);
  EXPECT_GT(*std::max_element(r.energy.begin(), r.energy.end()), 1.0);  // waves were made [J/m]
}

// Invariant: in a closed tank, energy equals the wavemaker's work while it runs,
// and drifts by less than 0.1% once it has stopped (wave-tank issue, validation 3).
TEST(Tank, EnergyConservedAfterTheFlapStops) {
  TankOptions o;
  o.tank.length = 3.0;
  o.tank.depth = 0.5;
  o.wavemaker.frequency = 1.2;
  o.wavemaker.amplitude = 0.01;
  o.wavemaker.ramp = 0.8;
  o.wavemaker.stop = 3.0;
  o.mesh.free_surface_spacing = 0.04;
  o.mesh.wall_spacing = 0.04;
  o.mesh.bottom_spacing = 0.1;
  o.time.dt = 1.0 / 1.2 / 40.0;
  const auto r = runTank(o, 12.0, 5);
  double Estop = NAN, drift = 0.0, balance = 0.0, Emax = 0.0;
  for (size_t i = 0; i < r.t.size(); ++i) {
    Emax = std::max(Emax, r.energy[i]);
    balance = std::max(balance, std::abs(r.energy[i] - r.work[i]));
    if (r.t[i] >= o.wavemaker.stop + o.wavemaker.ramp - 1e-9) {
      if (std::isnan(Estop)) Estop = r.energy[i];
      drift = std::max(drift, std::abs(r.energy[i] - Estop) / Estop);
    }
  }
  EXPECT_GT(Emax, 0.5);
  EXPECT_LT(drift, 1e-3);
  // The work integral is a trapezoid over the steps: 1% of the peak energy.
  EXPECT_LT(balance / Emax, 1e-2);
}

// Validation: Biesel's linear wavemaker transfer function (Dean & Dalrymple 1991,
// sec. 6.2; the hinged flap formula of the wave-tank issue) within 3% at
// kh = 0.5, 1 and 2 for a bottom-hinged flap, a flap hinged at 0.4 h and a piston.
class Biesel : public ::testing::TestWithParam<std::tuple<int, double>> {};
TEST_P(Biesel, HeightMatchesTransferFunction) {
  const auto [type, kh] = GetParam();
  const WavemakerType t = type == 2 ? WavemakerType::Piston : WavemakerType::Flap;
  const double ratio = measuredHeightRatio(linearTank(t, kh, type == 1 ? 0.4 : 0.0));
  RecordProperty("height_ratio", std::to_string(ratio));
  EXPECT_NEAR(ratio, 1.0, 0.03) << "type " << type << " kh " << kh;
}
INSTANTIATE_TEST_SUITE_P(Wavemakers, Biesel,
                         ::testing::Combine(::testing::Values(0, 1, 2), ::testing::Values(0.5, 1.0, 2.0)));

// Validation: the period of a nonlinear standing wave (Tadjbakhsh & Keller 1960)
// at ka = 0.1, kh = 2, to 0.2%, started from their third-order surface with Phi = 0.
// The test also requires the error to be smaller than half the nonlinear shift, so
// the shift itself is resolved.
TEST(Tank, StandingWavePeriodMatchesTadjbakhshKeller) {
  const double h = 0.5, k = 2.0 / h, a = 0.1 / k, L = M_PI / k;
  const auto tk = analytic::tadjbakhshKeller(a, k, h, kG);
  TankOptions o;
  o.tank.length = L;
  o.tank.depth = h;
  o.wavemaker.type = WavemakerType::None;
  o.initial = {InitialSurface::StandingWave, a, 1, 0.0};
  o.mesh.free_surface_spacing = L / 40.0;
  o.mesh.wall_spacing = h / 16.0;
  o.mesh.bottom_spacing = L / 20.0;
  o.time.dt = tk.period() / 100.0;
  o.gauges = {{0.0}};
  const auto r = runTank(o, 3.2 * tk.period());
  // Maxima of eta at the wall, located by a parabola through three samples.
  std::vector<double> tmax;
  const auto& e = r.eta[0];
  for (size_t i = 1; i + 1 < e.size(); ++i)
    if (e[i] > e[i - 1] && e[i] >= e[i + 1] && e[i] > 0.0) {
      const double den = e[i - 1] - 2.0 * e[i] + e[i + 1];
      tmax.push_back(r.t[i] + 0.5 * o.time.dt * (e[i - 1] - e[i + 1]) / den);
    }
  ASSERT_GE(tmax.size(), 3u);
  const double T = (tmax.back() - tmax.front()) / (tmax.size() - 1.0) * 1.0;
  const double shift = std::abs(tk.period() - 2.0 * M_PI / tk.omega0);
  RecordProperty("period_error_rel", std::to_string((T - tk.period()) / tk.period()));
  EXPECT_NEAR(T / tk.period(), 1.0, 2e-3);
  EXPECT_LT(std::abs(T - tk.period()), 0.5 * shift);
}

// Validation: a solitary wave of H/h = 0.2 (third-order initial condition of
// Grimshaw 1971 / Fenton 1972) keeps its height and speed within 1% over 10
// depths of travel (wave-tank issue, validation 5). Speed reference: the
// third-order celerity c^2/(gh) = 1 + e - e^2/20 - 3e^3/70 (Fenton 1972).
TEST(Tank, SolitaryWaveKeepsHeightAndSpeed) {
  const TankOptions o = solitaryTank();
  const Tank tank(o);
  TankSimulation sim(tank);
  sim.runTo(0.4);
  const auto [xa, ha] = crest(sim.getSurface());
  const double ta = sim.getTime();
  const double c = analytic::SolitaryWave(0.2, 1.0, kG).celerity();
  sim.runTo(ta + 10.0 / c);
  const auto [xb, hb] = crest(sim.getSurface());
  const double speed = (xb - xa) / (sim.getTime() - ta);
  RecordProperty("height_a", std::to_string(ha));
  RecordProperty("height_b", std::to_string(hb));
  RecordProperty("speed_rel_error", std::to_string(speed / c - 1.0));
  EXPECT_GT(xb - xa, 9.5);
  EXPECT_NEAR(ha / 0.2, 1.0, 0.01);
  EXPECT_NEAR(hb / 0.2, 1.0, 0.01);
  EXPECT_NEAR(speed / c, 1.0, 0.01);
}


namespace {
// Horizontal wavemaker force [N/m] every step of a short flap run.
std::vector<double> flapForce(DphiDtMethod method, double dt) {
  TankOptions o;
  o.tank.length = 3.0;
  o.tank.depth = 0.5;
  o.wavemaker.frequency = 1.2;
  o.wavemaker.amplitude = 0.01;
  o.wavemaker.ramp = 0.8;
  o.mesh.free_surface_spacing = 0.05;
  o.mesh.wall_spacing = 0.05;
  o.mesh.bottom_spacing = 0.1;
  o.time.dt = dt;
  o.time.dphidt = method;
  const Tank tank(o);
  TankSimulation sim(tank);
  std::vector<double> f;
  const long n = std::lround(2.5 / dt), every = std::lround(0.05 / dt);
  for (long i = 0; i <= n; ++i) {
    if (i > 0) sim.step();
    if (i % every == 0) f.push_back(tank.calcMeasurements(sim.current(true)).wavemakerForce.x());
  }
  return f;
}
}  // namespace

// The seed's backward-differenced dPhi/dt against the dPhi/dt boundary-value
// problem: the wavemaker force of the two differs by the first-order error of the
// difference, which halves with the step, while the BVP force itself hardly
// changes with the step.
TEST(Tank, BackwardDifferencePressureConvergesToTheBvp) {
  const double hydro = 1000.0 * kG * 0.5 * 0.5 / 2.0;  // rho g h^2 / 2 [N/m]
  double diff[2], dyn = 0.0, bvpShift = 0.0;
  const double dts[2] = {0.025, 0.0125};
  std::vector<double> bvp[2];
  for (int k = 0; k < 2; ++k) {
    bvp[k] = flapForce(DphiDtMethod::BoundaryValueProblem, dts[k]);
    const auto bd = flapForce(DphiDtMethod::BackwardDifference, dts[k]);
    diff[k] = 0.0;
    for (size_t i = 1; i < bd.size(); ++i) {
      diff[k] = std::max(diff[k], std::abs(bd[i] - bvp[k][i]));
      dyn = std::max(dyn, std::abs(bvp[k][i] + hydro));
    }
  }
  for (size_t i = 0; i < bvp[0].size(); ++i) bvpShift = std::max(bvpShift, std::abs(bvp[0][i] - bvp[1][i]));
  RecordProperty("bd_diff_rel_dt0025", std::to_string(diff[0] / dyn));
  RecordProperty("bd_diff_rel_dt00125", std::to_string(diff[1] / dyn));
  EXPECT_GT(dyn, 10.0);
  // A backward difference of a harmonic of frequency w errs by about (w dt / 2) of
  // its amplitude; allow 1.5 times that (measured: 0.117 and 0.058 of the dynamic force).
  const double w = 2.0 * M_PI * 1.2;
  EXPECT_LT(diff[0] / dyn, 1.5 * w * dts[0] / 2.0);
  EXPECT_NEAR(diff[0] / diff[1], 2.0, 0.5);
  EXPECT_LT(bvpShift, 0.2 * diff[1]);
}
