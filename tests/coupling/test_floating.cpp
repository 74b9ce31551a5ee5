// Floating bodies: the BEM tank coupled to Simbody through HydroForce.
#include <gtest/gtest.h>

#include <cmath>

#include "floating_util.h"
#include "nwt/bem/analytic/ursell_heave.h"
#include "nwt/bem/error.h"
#include "nwt/bodies/beam_builder.h"

using namespace nwt;
using nwt::testing::FloatingModel;
using nwt::testing::HullSpec;

namespace {
constexpr double kRho = 1000.0, kG = 9.81;

bem::TankOptions stillTank(double L, double h, double dx, double dt) {
  bem::TankOptions o;
  o.tank.length = L;
  o.tank.depth = h;
  o.wavemaker.type = bem::WavemakerType::None;
  o.mesh.free_surface_spacing = dx;
  o.mesh.wall_spacing = 2 * dx;
  o.mesh.bottom_spacing = 4 * dx;
  o.time.dt = dt;
  o.time.integrator = bem::Integrator::ABM4;
  return o;
}

// A box of beam B, draft D at equilibrium (mass rho B D), 2 D high, its body
// frame at the centre of the still waterline, the centre of mass there too.
HullSpec box(double B, double D, double x) {
  HullSpec s;
  s.section = bem::HullSection::polygon({{-B / 2, -D}, {B / 2, -D}, {B / 2, D}, {-B / 2, D}}, 9);
  s.mass = kRho * B * D;
  s.inertia = s.mass * (B * B + 4 * D * D) / 12.0;
  s.p_WB = {x, 0.0};
  return s;
}
}  // namespace

// Invariant (floating-body issue, validation 1): a box released at its
// equilibrium draft D = m / (rho B) in a still tank stays still: drift < 1e-6 m
// over 20 s.
TEST(Floating, BoxAtEquilibriumStaysStill) {
  FloatingModel M(stillTank(3.0, 1.0, 0.05, 0.02), {box(0.4, 0.1, 1.5)});
  coupling::CoupledSimulation sim(M.system, M.state, 0.02, bem::Integrator::ABM4);
  double drift = 0.0;
  sim.runTo(20.0, [&](const SimTK::State& s) {
    const SimTK::Vec3 p = M.hulls[0].getBodyOriginLocation(s);
    drift = std::max({drift, std::abs(p[0] - 1.5), std::abs(p[1])});
  });
  RecordProperty("drift_m", ::testing::PrintToString(drift));
  EXPECT_LT(drift, 1e-6);
  EXPECT_EQ(sim.getNumSteps(), 1000);
}

// Validation 1b: a box released 10% of its draft above equilibrium heaves about
// the equilibrium draft, its motion decaying by radiation (absorbing beaches at
// both ends, tuned to its heave period of about 0.8 s, keep reflections away).
TEST(Floating, BoxOffEquilibriumOscillatesAboutItsDraft) {
  const double D = 0.1;
  bem::TankOptions o = stillTank(5.0, 1.0, 0.04, 0.01);
  o.beach = {true, 1.5, 1.0, 1.5};
  o.wavemaker.frequency = 1.25;  // [Hz] sets the beach damping
  HullSpec s = box(0.4, D, 2.5);
  s.p_WB[1] = 0.1 * D;  // lifted (the free surface is cut at this pose)
  FloatingModel M(o, {s});
  coupling::CoupledSimulation sim(M.system, M.state, 0.01, bem::Integrator::ABM4);
  std::vector<double> y;
  sim.runTo(4.0, [&](const SimTK::State& s) { y.push_back(M.hulls[0].getBodyOriginLocation(s)[1]); });
  const double ymin = *std::min_element(y.begin(), y.end());
  double mean = 0.0;
  for (size_t i = y.size() / 2; i < y.size(); ++i) mean += y[i] / (y.size() - y.size() / 2);
  EXPECT_LT(ymin, -0.02 * D);                 // it passes through equilibrium
  EXPECT_LT(std::abs(mean), 0.01 * D);        // and oscillates about it
  EXPECT_LT(std::abs(y.back()), 0.05 * D);    // radiation damps it
}

namespace {
// A circular cylinder of radius a whose centre starts at `yc` above the still
// water, in 10 a of water with beaches at both ends.
struct DecayRun {
  std::vector<double> tau, y;  // t sqrt(g/a), centre height [m]
  bool failed = false;
  std::string error;
};
// Runs M with ABM4 to t_end, recording time * timeScale and the first hull's height.
DecayRun runHeave(FloatingModel& M, coupling::TankHydro::Coupling coupling, double dt, double tEnd,
                  double timeScale) {
  M.hydro->setCoupling(coupling);
  coupling::CoupledSimulation sim(M.system, M.state, dt, bem::Integrator::ABM4);
  DecayRun r;
  try {
    sim.runTo(tEnd, [&](const SimTK::State& st) {
      r.tau.push_back(st.getTime() * timeScale);
      r.y.push_back(M.hulls[0].getBodyOriginLocation(st)[1]);
    });
  } catch (const RunError& e) {
    r.failed = true;
    r.error = e.what();
  }
  return r;
}

DecayRun heaveDecay(double a, double yc, double mass, double tauEnd,
                    coupling::TankHydro::Coupling coupling = coupling::TankHydro::Coupling::Exact) {
  const double Tn = 6.94 * std::sqrt(a / kG);  // the damped period (Cummins) [s]
  bem::TankOptions o = stillTank(40 * a, 10 * a, a / 8, Tn / 50);
  o.beach = {true, 12 * a, 1.0, 12 * a};
  o.wavemaker.frequency = 1.0 / Tn;
  HullSpec s;
  s.section = bem::HullSection::circle(a, 25);
  s.mass = mass;
  s.inertia = mass * a * a / 2;
  s.p_WB = {20 * a, yc};
  FloatingModel M(o, {s});
  const double scale = std::sqrt(kG / a);
  return runHeave(M, coupling, o.time.dt, tauEnd / scale, scale);
}
}  // namespace

// Validation (floating-body issue, 2): free heave decay of a half-immersed circle
// released 0.05 a above equilibrium (Maskell & Ursell 1970) against the linear
// decay curve of the Cummins equation with Ursell's (1949) damping
// (bem/analytic/ursell_heave.h). The period and the first three extrema agree
// within 5% in nondimensional time tau = t sqrt(g/a) (extrema values within
// 5% of the release height).
TEST(Floating, HeaveDecayMatchesCummins) {
  const double a = 0.1, lift = 0.05 * a, m = kRho * M_PI * a * a / 2;
  const DecayRun r = heaveDecay(a, lift, m, 12.0);
  ASSERT_FALSE(r.failed);
  const auto ref = bem::analytic::cumminsHeaveDecay(a, 1.0, kRho, kG, 12.0 * std::sqrt(a / kG), 0.005 * std::sqrt(a / kG));
  const auto refExt = bem::analytic::extrema(ref);
  bem::analytic::DecayCurve mine;
  for (size_t i = 0; i < r.tau.size(); ++i) {
    mine.t.push_back(r.tau[i] * std::sqrt(a / kG));
    mine.x.push_back(r.y[i] / lift);
  }
  const auto ext = bem::analytic::extrema(mine);
  ASSERT_GE(ext.size(), 3u);
  ASSERT_GE(refExt.size(), 3u);
  const double s = std::sqrt(kG / a);
  for (int k = 0; k < 3; ++k) {
    RecordProperty("extremum" + std::to_string(k + 1) + "_tau", std::to_string(ext[k].first * s));
    RecordProperty("extremum" + std::to_string(k + 1) + "_x", std::to_string(ext[k].second));
    EXPECT_NEAR(ext[k].first / refExt[k].first, 1.0, 0.05) << "extremum " << k;
    EXPECT_NEAR(ext[k].second, refExt[k].second, 0.05) << "extremum " << k;
  }
  const double T = bem::analytic::dampedPeriod(mine), Tref = bem::analytic::dampedPeriod(ref);
  RecordProperty("period_tau", std::to_string(T * s));
  EXPECT_NEAR(T / Tref, 1.0, 0.05);
}

namespace {
// Heave of a box pontoon released `lift` above its equilibrium draft, in a tank with
// beaches at both ends; returns the heave record (or the failure).
DecayRun pontoonHeave(double B, double D, double mass, double lift, double tEnd,
                      coupling::TankHydro::Coupling coupling) {
  bem::TankOptions o = stillTank(4.0, 1.0, 0.025, 0.01);
  o.beach = {true, 1.2, 1.0, 1.2};
  o.wavemaker.frequency = 1.2;  // [Hz] near the pontoon's heave frequency: beach damping
  HullSpec s = box(B, D, 2.0);
  s.mass = mass;
  s.p_WB = {2.0, lift};
  FloatingModel M(o, {s});
  return runHeave(M, coupling, o.time.dt, tEnd, 1.0);
}
}  // namespace

// Validation (floating-body issue, 4): a light body, a pontoon of beam 0.4 m
// whose mass is a fifth of its heave added mass (Ma from the BEM with Phi = 0 on
// the surface, at its equilibrium draft), released 10% of its draft above
// equilibrium, runs stably with the exact coupling and settles, while the explicit
// schemes blow up: a lagged added mass, and the seed's backward-differenced pressure.
TEST(Floating, LightBodyExactIsStableExplicitIsNot) {
  const double B = 0.4;
  double D = 0.03, Ma = 0.0;
  for (int it = 0; it < 4; ++it) {  // m = Ma(D) / 5 and D = m / (rho B)
    const bem::Tank tank(stillTank(4.0, 1.0, 0.025, 0.01), {box(B, D, 2.0).section});
    bem::BodyState b;
    b.p_WB = {2.0, 0.0};
    bem::TankEvaluation ev;
    tank.evaluate(0.0, tank.initialState({b}), {b}, ev);
    Ma = tank.calcBodyLoads(ev).Ma(1, 1);
    D = Ma / 5.0 / (kRho * B);
  }
  const double m = kRho * B * D, lift = 0.1 * D;
  RecordProperty("mass_over_added_mass", std::to_string(m / Ma));
  const DecayRun exact = pontoonHeave(B, D, m, lift, 6.0, coupling::TankHydro::Coupling::Exact);
  ASSERT_FALSE(exact.failed) << exact.error;
  double late = 0.0;
  for (size_t i = exact.y.size() / 2; i < exact.y.size(); ++i) late = std::max(late, std::abs(exact.y[i]));
  RecordProperty("exact_late_amplitude_over_lift", std::to_string(late / lift));
  EXPECT_LT(late, 0.3 * lift);  // decays by radiation
  const DecayRun expl = pontoonHeave(B, D, m, lift, 6.0, coupling::TankHydro::Coupling::Explicit);
  double peak = 0.0;
  for (double y : expl.y) peak = std::max(peak, std::abs(y));
  RecordProperty("explicit_failed", expl.failed ? expl.error : "no");
  RecordProperty("explicit_peak_over_lift", std::to_string(peak / lift));
  EXPECT_TRUE(expl.failed || peak > 10.0 * lift);
  // The seed's own explicit scheme (backward-differenced hull pressure) fails too.
  const DecayRun seed = pontoonHeave(B, D, m, lift, 6.0, coupling::TankHydro::Coupling::SeedBackwardDifference);
  double seedPeak = 0.0;
  for (double y : seed.y) seedPeak = std::max(seedPeak, std::abs(y));
  RecordProperty("seed_bd_failed", seed.failed ? seed.error : "no");
  RecordProperty("seed_bd_peak_over_lift", std::to_string(seedPeak / lift));
  EXPECT_TRUE(seed.failed || seedPeak > 10.0 * lift);
}

// Invariant (floating-body issue, 6): a half-immersed circular cylinder released
// 1 cm above equilibrium in a closed tank (no beach, no wavemaker, no damping)
// conserves the total energy of fluid and body within 0.5% of its excess energy
// (over the body at rest in still water) over 20 s. Measured: 0.28% with 49 nodes
// on the wetted arc and 2 cm surface spacing, 0.84% with 33 and 3 cm (it
// converges). A box fails this at the same resolution (17%): the flow around its
// sharp bottom corners is singular and under-resolved by the cubic elements.
TEST(Floating, ClosedTankConservesTotalEnergy) {
  const double a = 0.1;
  HullSpec s;
  s.section = bem::HullSection::circle(a, 49);
  s.mass = kRho * M_PI * a * a / 2;
  s.inertia = s.mass * a * a / 2;
  s.p_WB = {1.0, 0.01};
  FloatingModel M(stillTank(2.0, 0.6, 0.02, 0.01), {s});
  coupling::CoupledSimulation sim(M.system, M.state, 0.01, bem::Integrator::ABM4);
  std::vector<double> E;
  sim.runTo(20.0, [&](const SimTK::State& st) {
    const bem::TankMeasurements m = M.tank->calcMeasurements(M.hydro->getLastEvaluation());
    E.push_back(m.kinetic + m.potential + M.system.calcEnergy(st));
  });
  // The excess energy over the body at rest at equilibrium in still water.
  HullSpec s0 = s;
  s0.p_WB = {1.0, 0.0};
  FloatingModel rest(stillTank(2.0, 0.6, 0.02, 0.01), {s0});
  rest.system.realize(rest.state, SimTK::Stage::Acceleration);
  const bem::TankMeasurements mr = rest.tank->calcMeasurements(rest.hydro->getLastEvaluation());
  const double E0 = E.front() - (mr.kinetic + mr.potential + rest.system.calcEnergy(rest.state));
  double drift = 0.0;
  for (double e : E) drift = std::max(drift, std::abs(e - E.front()));
  RecordProperty("excess_energy_J_per_m", std::to_string(E0));
  RecordProperty("drift_rel", std::to_string(drift / E0));
  EXPECT_GT(E0, 0.09);  // about rho g (2a) y^2 / 2 = 0.098 J/m
  EXPECT_LT(drift / E0, 5e-3);
}

// Issue 18: a C++ model whose beam was built without BeamEnds is still checked, by
// HydroForce with a TankHydro model: a beam start 0.4 m above hull 1's deck (0.15 m
// allowed, a quarter of the 0.6 m box), or hull 2 welded 0.5 m beyond the beam's end,
// throws InputError naming the hull; on the decks it passes. A lone mass welded 1 m
// above hull 1 (a weld's frame is arbitrary: a ballast, a rigid beam as one bar) passes.
TEST(Floating, HydroForceChecksWhereBodiesAreJoinedToHulls) {
  auto attempt = [](const SimTK::Vec2& p_A, const SimTK::Vec3& p_EB, bool ballast = false) {
    bem::TankOptions o = stillTank(12.0, 1.0, 0.1, 0.01);
    bem::HullSection h1 = bem::HullSection::polygon({{-0.3, -0.4}, {0.3, -0.4}, {0.3, 0.2}, {-0.3, 0.2}}, 9), h2 = h1;
    h1.name = "hull1";
    h2.name = "hull2";
    const bem::Tank tank(o, {h1, h2});
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    auto hull1 = bodies::addFreeHull(matter, 237.3, 20.0, {0, 0}, {5.3, 0.0});
    const SimTK::MassProperties m2 = bodies::planarMassProperties(237.3, 20.0, {0, 0});
    const SimTK::Transform X_EB(p_EB);
    const bodies::Beam beam = bodies::addBeam(matter, forces, hull1, p_A, 0.0, {}, &m2, &X_EB);
    if (ballast) {
      SimTK::MobilizedBody::Weld(hull1, SimTK::Transform(SimTK::Vec3(0, 1.0, 0)),
                                 SimTK::Body::Rigid(bodies::planarMassProperties(5.0, 0.1, {0, 0})),
                                 SimTK::Transform());
    }
    bem::BodyState b1, b2;
    b1.p_WB = {5.3, 0.0};
    b2.p_WB = {5.3 + p_A[0] + 1.4 + p_EB[0], 0.0};
    coupling::TankHydro hydro(tank, {b1, b2});
    try {
      coupling::HydroForce force(system, hydro, {hull1, beam.endBody});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(attempt({0.3, 0.2}, {0.3, -0.2, 0}), "");
  EXPECT_EQ(attempt({0.3, 0.2}, {0.3, -0.2, 0}, true), "");
  EXPECT_NE(attempt({0.3, 0.6}, {0.3, -0.2, 0}).find("[0.3, 0.6] m is 0.4 m outside the section of body `hull1`"),
            std::string::npos)
      << attempt({0.3, 0.6}, {0.3, -0.2, 0});
  EXPECT_NE(attempt({0.3, 0.2}, {0.8, -0.2, 0}).find("[-0.8, 0.2] m is 0.5 m outside the section of body `hull2`"),
            std::string::npos)
      << attempt({0.3, 0.2}, {0.8, -0.2, 0});
}

namespace {
// Y of a heaving box (released 1 cm high) after `steps` steps of 0.01 s with
// `coupling`, continued from `from` when given (restored into this fresh model).
std::vector<double> pontoonY(coupling::TankHydro::Coupling coupling, int steps, bem::SteppingState* save = nullptr,
                             const bem::SteppingState* from = nullptr, const bem::BreakingZone* zone = nullptr) {
  HullSpec s = box(0.2, 0.2, 2.0);  // its mass above its heave added mass: the lagging schemes run
  s.p_WB = {2.0, 0.01};
  FloatingModel M(stillTank(4.0, 1.0, 0.05, 0.01), {s});
  M.hydro->setCoupling(coupling);
  if (zone && !from) M.hydro->updBreaking().addZone(*zone);
  coupling::CoupledSimulation sim(M.system, M.state, 0.01, bem::Integrator::ABM4, *M.force, 1);
  if (from) sim.setSteppingState(*from);
  for (int i = 0; i < steps; ++i) sim.step();
  if (save) *save = sim.getSteppingState();
  const SimTK::Vector& Y = sim.getState().getY();
  return {&Y[0], &Y[0] + Y.size()};
}
}  // namespace

// The lagging comparison couplings keep a memory between evaluations (the previous
// accelerations; the seed's hull Phi history). It is part of the stepping state: a
// run restored from a checkpoint continues bit for bit, and without the memory it
// does not.
TEST(Floating, LaggingCouplingsRestartBitForBit) {
  for (auto c : {coupling::TankHydro::Coupling::Explicit, coupling::TankHydro::Coupling::SeedBackwardDifference}) {
    bem::SteppingState mid;
    pontoonY(c, 6, &mid);
    ASSERT_GT(mid.model.size(), 1);
    EXPECT_EQ(mid.kind, "coupled");
    EXPECT_EQ(mid.segments.size(), 2u);
    const std::vector<double> whole = pontoonY(c, 12);
    EXPECT_EQ(pontoonY(c, 6, nullptr, &mid), whole);
    bem::SteppingState forgot = mid;
    forgot.model.resize(0);
    EXPECT_NE(pontoonY(c, 6, nullptr, &forgot), whole);
    bem::SteppingState bad = mid;
    bad.model.conservativeResize(bad.model.size() - 1);
    EXPECT_THROW(pontoonY(c, 0, nullptr, &bad), InputError);
  }
  bem::SteppingState exact;
  pontoonY(coupling::TankHydro::Coupling::Exact, 2, &exact);
  EXPECT_EQ(exact.model.size(), 0);  // the exact coupling keeps none
}

// A breaking zone open in a coupled run (bem/breaking.h: here an eddy viscosity of
// 1e-3 m^2/s over x = 0.5-1.5 m beside the box, for the whole run) is part of TankHydro's
// memory after the coupling's own ([3, ...] after [1, a] with Explicit; alone with Exact):
// restored, the run continues bit for bit; without it, it does not.
TEST(Floating, BreakingZonesRestartBitForBit) {
  bem::BreakingZone z;
  z.x0 = 0.5;
  z.x1 = 1.5;
  z.taper = 0.2;
  z.nu = 1e-3;
  for (auto c : {coupling::TankHydro::Coupling::Exact, coupling::TankHydro::Coupling::Explicit}) {
    bem::SteppingState mid;
    pontoonY(c, 6, &mid, nullptr, &z);
    const Eigen::Index n = mid.model.size(), nz = 2 + bem::BreakingTracker::kZoneValues;
    ASSERT_GE(n, nz);
    EXPECT_EQ(mid.model(n - nz), bem::BreakingTracker::kTag);
    EXPECT_EQ(mid.model(n - nz + 1), 1.0);  // one zone
    const std::vector<double> whole = pontoonY(c, 12, nullptr, nullptr, &z);
    EXPECT_EQ(pontoonY(c, 6, nullptr, &mid), whole);
    EXPECT_NE(pontoonY(c, 12), whole);  // the zone damps
    bem::SteppingState forgot = mid;
    forgot.model.conservativeResize(n - nz);
    EXPECT_NE(pontoonY(c, 6, nullptr, &forgot), whole);
    bem::SteppingState bad = mid;
    bad.model.conservativeResize(n - 1);
    EXPECT_THROW(pontoonY(c, 0, nullptr, &bad), InputError);
  }
}

// The profile and the thread count are the model's solver's, not the process's: a
// coupled run counts one BEM assembly per model evaluation of its HydroForce (hand
// count: each evaluation lays and assembles the boundary once), and a second model
// in the same process keeps its own counts.
TEST(Floating, ProfileIsTheModelsSolver) {
  HullSpec s = box(0.2, 0.2, 2.0);
  s.p_WB = {2.0, 0.01};
  FloatingModel M(stillTank(4.0, 1.0, 0.05, 0.01), {s}), other(stillTank(4.0, 1.0, 0.05, 0.01), {s});
  const long before = other.hydro->getProfile().assemblies;
  coupling::CoupledSimulation sim(M.system, M.state, 0.01, bem::Integrator::ABM4, *M.force, 1);
  sim.setNumThreads(2);
  sim.step();
  sim.step();
  EXPECT_GT(sim.getProfile().assemblies, 0);
  EXPECT_EQ(sim.getProfile().assemblies, M.force->getNumEvaluations());
  EXPECT_EQ(sim.getProfile().assemblies, M.hydro->getProfile().assemblies);
  EXPECT_EQ(other.hydro->getProfile().assemblies, before);
  EXPECT_THROW(sim.setNumThreads(0), InputError);
  coupling::CoupledSimulation plain(other.system, other.state, 0.01, bem::Integrator::ABM4);  // no HydroForce given
  EXPECT_EQ(plain.getProfile().assemblies, 0);
}
