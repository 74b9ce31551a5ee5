// Breaking crests (bem/breaking.h): the crest kinematics by hand and against the crest
// tracked from step to step, the eddy-viscosity terms against Lamb's viscous decay,
// their energy bookkeeping against the tank's energy, the onset, stop and restart.
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/analytic/standing_wave.h"
#include "nwt/bem/breaking.h"
#include "nwt/bem/error.h"
#include "nwt/bem/simulation.h"

using namespace nwt::bem;

namespace {

constexpr double kG = 9.81;

/// A closed tank (no wavemaker) of length L [m], depth h [m], free-surface spacing dx [m].
TankOptions closedTank(double L, double h, double dx, double dt) {
  TankOptions o;
  o.tank.length = L;
  o.tank.depth = h;
  o.wavemaker.type = WavemakerType::None;
  o.mesh.free_surface_spacing = dx;
  o.mesh.wall_spacing = std::min(0.1, h / 8.0);
  o.mesh.bottom_spacing = 2.0 * dx;
  o.time.dt = dt;
  return o;
}

/// The deep-water linear progressive wave eta = a cos k(x - xc), Phi = (g a / omega)
/// e^{k y} sin k(x - xc) put on the nodes of the still surface of `tank` (x unchanged,
/// y = eta, phi from the field at that y): a state whose crest at xc has, by hand,
///   u = a omega e^{ka}, v_s' = a omega k e^{ka}, eta_xx = -a k^2,
///   c = u - v_s' / eta_xx = e^{ka} omega (a + 1/k),   B = u / c = ka / (1 + ka).
FreeSurfaceState linearWaveState(const Tank& tank, double a, double k, double xc) {
  FreeSurfaceState s = tank.initialState();
  const double omega = std::sqrt(kG * k);
  for (int j = 0; j < s.size(); ++j) {
    const double th = k * (s.x(j) - xc);
    s.y(j) = a * std::cos(th);
    s.phi(j) = kG * a / omega * std::exp(k * s.y(j)) * std::sin(th);
  }
  return s;
}

}  // namespace

// Hand-computable: the crest point, its particle velocity and its speed c = u - v_s'/eta_xx
// of the state above, in a deep tank (kh = 4 pi: the field's flux through the bottom is
// e^{-kh} = 3.5e-6 of its surface value) with the walls where the field's horizontal
// velocity is zero (x - xc = -13/4 and 11/4 wavelengths), so that the field is the BEM's
// solution. Tolerance: 2e-4 relative (the BEM's error at 50 nodes a wavelength), far
// below B's own ka/(1+ka).
TEST(Breaking, CrestKinematicsOfALinearWaveByHand) {
  const double lambda = 1.0, k = 2.0 * M_PI / lambda, L = 6.0 * lambda, xc = 3.25;
  const Tank tank(closedTank(L, 2.0, lambda / 50.0, 0.01));
  for (const double ka : {0.02, 0.05, 0.1}) {
    const double a = ka / k, omega = std::sqrt(kG * k);
    const FreeSurfaceState s = linearWaveState(tank, a, k, xc);
    TankEvaluation ev;
    tank.evaluate(0.0, s, ev);
    const std::vector<Crest> crests = findCrests(tank, s, ev);
    const Crest* mid = nullptr;
    for (const Crest& c : crests)
      if (std::abs(c.x - xc) < 0.25 * lambda) mid = &c;
    ASSERT_NE(mid, nullptr) << "ka = " << ka;
    EXPECT_NEAR(mid->x, xc, 1e-4 * lambda);
    EXPECT_NEAR(mid->eta, a, 1e-4 * a);
    EXPECT_NEAR(mid->etaxx, -a * k * k, 1e-3 * a * k * k);
    const double u = a * omega * std::exp(ka), c = std::exp(ka) * omega * (a + 1.0 / k);
    EXPECT_NEAR(mid->u, u, 2e-4 * u) << "ka = " << ka;
    EXPECT_NEAR(mid->c, c, 2e-4 * c) << "ka = " << ka;
    EXPECT_NEAR(mid->B, ka / (1.0 + ka), 2e-4 * ka) << "ka = " << ka;
    // the troughs are nodes, here half a spacing off the true trough: eta there is
    // a cos(pi / 50) (0.2% of a above the trough)
    EXPECT_NEAR(mid->length, lambda, 2.0 * lambda / 50.0);
    EXPECT_NEAR(mid->height, 2.0 * a, 2.5e-3 * a);
    RecordProperty("B_ka" + std::to_string(ka), std::to_string(mid->B));
  }
}

// Brute force: the crest speed from one evaluation, c = u - v_s'/eta_xx, against the
// crest point tracked from step to step (a central difference of findCrests' x over
// 2 dt) in a steep progressive wave (ka = 0.15, the state above set free). Tolerance
// 1e-3 of c: the difference's error (dt^2 x''' / 6) is below 1e-5 here.
TEST(Breaking, CrestSpeedIsTheTrackedCrestsSpeed) {
  const double lambda = 1.0, k = 2.0 * M_PI / lambda, xc = 2.25;
  const Tank tank(closedTank(5.0, 2.0, lambda / 40.0, 0.004));
  TankSimulation sim(tank, linearWaveState(tank, 0.15 / k, k, xc));
  auto midCrest = [&](const FreeSurfaceState& s, const TankEvaluation& ev) {
    Crest best;
    double d = INFINITY;
    for (const Crest& c : findCrests(tank, s, ev))
      if (std::abs(c.x - xc) < d) d = std::abs(c.x - xc), best = c;
    return best;
  };
  for (int i = 0; i < 20; ++i) sim.step();
  const Crest a = midCrest(sim.getSurface(), sim.current());
  sim.step();
  const Crest b = midCrest(sim.getSurface(), sim.current());
  sim.step();
  const Crest c = midCrest(sim.getSurface(), sim.current());
  const double tracked = (c.x - a.x) / (2.0 * tank.getOptions().time.dt);
  RecordProperty("c_formula", std::to_string(b.c));
  RecordProperty("c_tracked", std::to_string(tracked));
  EXPECT_NEAR(b.c, tracked, 1e-3 * std::abs(b.c));
  EXPECT_GT(b.c, 0.9 * std::sqrt(kG / k));  // a crest moving at about the phase speed
}

// Lamb (1932, Hydrodynamics, art. 348): a small wave under Tian et al.'s free-surface
// conditions with a constant nu, eta_t = phi_z + 2 nu eta_xx and phi_t = -g eta -
// 2 nu phi_zz, has both eta and phi of mode k decay as exp(-2 nu k^2 t) (linear theory,
// any depth): a(t) = a0 exp(-2 nu k^2 t), the energy as exp(-4 nu k^2 t)
// (analytic::viscousDecay). A standing wave of mode 2 (k = 2 pi / L, ka = 0.016) in a
// closed 2 m x 1 m tank under nu = 1e-3 m^2/s over the whole surface, 8.8 periods. The
// rates within 2% (a: the wall's maxima, first to last; E: the log fit of the tank's
// energy; the cubic spline's eta_xx at 40 nodes a wavelength is 0.2% off -k^2 eta), and
// the energy the zone's bookkeeping says it removed within 1% of the tank's loss.
TEST(Breaking, ConstantViscosityDecaysAStandingWaveAsLambSays) {
  const double L = 2.0, h = 1.0, k = 2.0 * M_PI / L, a0 = 0.005, nu = 1e-3;
  const double T = 2.0 * M_PI / analytic::linearOmega(k, h, kG);
  TankOptions o = closedTank(L, h, L / 40.0, T / 50.0);
  o.initial = {InitialSurface::StandingWave, a0, 2, 0.0};
  const Tank tank(o);
  TankSimulation sim(tank);
  BreakingZone z;  // everywhere, always
  z.nu = nu;
  sim.updBreaking().addZone(z);
  const TankMeasurements m0 = tank.calcMeasurements(sim.current(true));
  const double E0 = m0.kinetic + m0.potential;
  std::vector<double> t, eta, logE;
  const int n = std::lround(10.0 / o.time.dt);
  for (int i = 0; i <= n; ++i) {
    if (i > 0) sim.step();
    const TankMeasurements m = tank.calcMeasurements(sim.current(true));
    t.push_back(sim.getTime());
    eta.push_back(tank.calcElevation(sim.getSurface(), 0.0));
    logE.push_back(std::log((m.kinetic + m.potential) / E0));
  }
  // the wall's maxima, each refined by a parabola through three samples
  std::vector<double> tm, am;
  for (size_t i = 1; i + 1 < eta.size(); ++i)
    if (eta[i] > eta[i - 1] && eta[i] >= eta[i + 1] && eta[i] > 0.0) {
      const double d = eta[i - 1] - 2.0 * eta[i] + eta[i + 1], s = 0.5 * (eta[i - 1] - eta[i + 1]) / d;
      tm.push_back(t[i] + s * o.time.dt);
      am.push_back(eta[i] - 0.25 * (eta[i - 1] - eta[i + 1]) * s);
    }
  ASSERT_GE(tm.size(), 6u);
  const double rateA = -std::log(am.back() / am.front()) / (tm.back() - tm.front());
  double st = 0, sl = 0, stt = 0, stl = 0;  // least squares log E = c - r t
  for (size_t i = 0; i < t.size(); ++i) st += t[i], sl += logE[i], stt += t[i] * t[i], stl += t[i] * logE[i];
  const double N = double(t.size()), rateE = -(N * stl - st * sl) / (N * stt - st * st);
  const double lamb = 2.0 * nu * k * k;
  RecordProperty("rate_a_over_2nuk2", std::to_string(rateA / lamb));
  RecordProperty("rate_E_over_4nuk2", std::to_string(rateE / (2.0 * lamb)));
  EXPECT_NEAR(rateA / lamb, 1.0, 0.02);
  EXPECT_NEAR(rateE / (2.0 * lamb), 1.0, 0.02);
  EXPECT_NEAR(am.back() / am.front(), analytic::viscousDecay(nu, k, tm.back() - tm.front()), 0.02 * (1.0 - am.back() / am.front()));
  // the bookkeeping: its trapezoid of calcBreakingPower against the tank's own loss to t_n
  const double lost = -std::expm1(logE.back()) * E0;
  sim.step();  // the update() at this step's start books the last interval, to t_n
  const double booked = sim.getBreaking().zones()[0].energy;
  RecordProperty("booked_over_lost", std::to_string(booked / lost));
  EXPECT_NEAR(booked / lost, 1.0, 0.01);
}

// The real-axis stability bound of RK4, 2.7853 (the root of |1 - x + x^2/2 - x^3/6 +
// x^4/24| = 1); ABM4 PECE's is smaller.
TEST(Breaking, DiffusionStepBounds) {
  EXPECT_NEAR(getDiffusionStepBound(Integrator::RK4), 2.785293, 1e-5);
  const double abm = getDiffusionStepBound(Integrator::ABM4);
  RecordProperty("abm4_bound", std::to_string(abm));
  EXPECT_GT(abm, 0.5);
  EXPECT_LT(abm, getDiffusionStepBound(Integrator::RK4));
}

namespace {

/// A progressive state like CrestSpeedIsTheTrackedCrestsSpeed's (lambda = 0.5 m, ka = 0.2,
/// its crests' B about 0.17, 20 nodes a wavelength) in a tank whose breaking threshold is
/// lowered to 0.12, so that its crests "break" from the first step: the machinery's test
/// case, not a physical breaker.
TankOptions lowThresholdTank(BreakingMode mode) {
  TankOptions o = closedTank(2.5, 1.0, 0.5 / 20.0, 0.008);
  o.breaking.threshold = 0.12;
  o.breaking.mode = mode;
  return o;
}
FreeSurfaceState lowThresholdState(const Tank& tank) {
  const double k = 2.0 * M_PI / 0.5;
  return linearWaveState(tank, 0.2 / k, k, 1.125);  // the walls where u = 0
}

/// The RunError of the first step of `sim` (fails the test when there is none).
nwt::RunError firstStepError(TankSimulation& sim) {
  try {
    sim.step();
  } catch (const nwt::RunError& e) {
    return e;
  }
  ADD_FAILURE() << "no RunError";
  return nwt::RunError(NAN, "none");
}

}  // namespace

// waves.breaking: stop: the first step finds the crest and stops before it, with
// RunError at the crest's x naming B; its event is there; the state is the start's.
TEST(Breaking, StopModeStopsAtTheCrestWithItsEvent) {
  const Tank tank(lowThresholdTank(BreakingMode::Stop));
  TankSimulation sim(tank, lowThresholdState(tank));
  const nwt::RunError e = firstStepError(sim);
  EXPECT_NE(std::string(e.what()).find("a crest breaks at x = "), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("(B = u/c = "), std::string::npos) << e.what();
  EXPECT_EQ(e.time(), 0.0);
  EXPECT_TRUE(std::isfinite(e.x()));
  EXPECT_EQ(sim.getNumSteps(), 0);
  const EventList ev = sim.takeEvents();
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, EventKind::Breaking);
  EXPECT_EQ(ev[0].t, 0.0);
  EXPECT_TRUE(sim.getBreaking().zones().empty());
}

// waves.breaking: model: each crest over the threshold opens one zone (Tian et al.'s scales
// from the crest); a crest inside an open zone opens no other; a zone that ends gives one event with the energy its bookkeeping removed; and
// the stepping state saved while zones are open (BreakingTracker::pack in `model`)
// continues bit for bit in a fresh simulation, events included.
TEST(Breaking, ZonesEndInEventsAndRestartBitForBit) {
  const Tank tank(lowThresholdTank(BreakingMode::Model));
  const FreeSurfaceState s0 = lowThresholdState(tank);
  TankSimulation a(tank, s0), b(tank, s0);
  a.step();
  const size_t opened = a.getBreaking().zones().size();
  ASSERT_GE(opened, 1u);
  for (const BreakingZone& z : a.getBreaking().zones()) {
    EXPECT_EQ(z.t0, 0.0);
    // nu = alpha H_b L_b / T_b with L_b = |c| T_b, int w dx = L_b (unclipped), int w dt = T_b
    EXPECT_NEAR(z.nu, 0.02 * z.height * std::abs(z.c), 1e-15);
    EXPECT_NEAR(z.x1 - z.x0 + z.taper, std::abs(z.c) * z.period, 1e-12);
    EXPECT_EQ(z.t1 - z.ramp, z.period);
  }
  for (int i = 0; i < 10; ++i) a.step();
  const std::vector<BreakingZone>& zs = a.getBreaking().zones();  // no crest of an open zone opens another
  for (size_t i = 0; i < zs.size(); ++i)
    for (size_t j = i + 1; j < zs.size(); ++j)
      EXPECT_FALSE(zs[j].x_crest >= zs[i].lowest() && zs[j].x_crest <= zs[i].highest()) << i << " " << j;
  const SteppingState mid = a.getSteppingState();
  ASSERT_GT(mid.model.size(), 0);
  EXPECT_EQ(mid.model(0), BreakingTracker::kTag);
  b.setSteppingState(mid);
  EventList ea, eb;
  const int n = std::lround(0.8 / tank.getOptions().time.dt);  // past the zones' ends (T_b about 0.6 s)
  for (int i = 0; i < n; ++i) {
    a.step();
    b.step();
    for (const Event& e : a.takeEvents()) ea.push_back(e);
    for (const Event& e : b.takeEvents()) eb.push_back(e);
  }
  EXPECT_EQ(b.getSurface().pack(), a.getSurface().pack());
  ASSERT_EQ(ea.size(), eb.size());
  ASSERT_GE(ea.size(), opened);
  for (size_t i = 0; i < ea.size(); ++i) {
    EXPECT_EQ(ea[i].t, eb[i].t);
    EXPECT_EQ(ea[i].x, eb[i].x);
    EXPECT_EQ(ea[i].energy, eb[i].energy);
    EXPECT_GT(ea[i].energy, 0.0);
  }
  SteppingState bad = mid;
  bad.model(1) += 1.0;  // one zone more than its values
  EXPECT_THROW(b.setSteppingState(bad), nwt::InputError);
}

// A zone whose eddy viscosity the step cannot carry stops the run at its onset, naming
// the step it needs (alpha = 50: nu 2500 times Tian et al.'s).
TEST(Breaking, UnstableViscosityStopsNamingTheStep) {
  TankOptions o = lowThresholdTank(BreakingMode::Model);
  o.breaking.alpha = 50.0;
  const Tank tank(o);
  TankSimulation sim(tank, lowThresholdState(tank));
  const nwt::RunError e = firstStepError(sim);
  EXPECT_NE(std::string(e.what()).find("it needs time.dt <= "), std::string::npos) << e.what();
}
