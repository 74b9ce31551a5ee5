// Free-surface regridding (bem/geometry/regrid.h): a smooth surface keeps its shape and Phi to
// spline accuracy, the end nodes stay bit for bit, an already-target grid is left as it
// is, the schedule, and a still tank stays still with a regrid every step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <limits>

#include "nwt/bem/error.h"
#include "nwt/bem/geometry/regrid.h"
#include "nwt/bem/tank/simulation.h"
#include "nwt/bem/tank/tank.h"
#include "tank_test_util.h"

using namespace nwt::bem;

namespace {

// A wave-like surface y = a sin(k x) + a/3 cos(2 k x), Phi = b cos(k x) e^(k y), on
// [0, 3] m with nodes crowded toward x = 0 (x_j = 3 u^1.6, u = j / (n - 1)).
constexpr double kA = 0.05, kK = 2.0 * M_PI / 1.5, kB = 0.1, kLen = 3.0;
double surfY(double x) { return kA * std::sin(kK * x) + kA / 3.0 * std::cos(2.0 * kK * x); }
double surfPhi(double x) { return kB * std::cos(kK * x) * std::exp(kK * surfY(x)); }

FreeSurfaceState wavySurface(int n) {
  FreeSurfaceState s;
  s.x.resize(n);
  s.y.resize(n);
  s.phi.resize(n);
  for (int j = 0; j < n; ++j) {
    const double u = j / (n - 1.0);
    s.x(j) = kLen * std::pow(u, 1.6);
    s.y(j) = surfY(s.x(j));
    s.phi(j) = surfPhi(s.x(j));
  }
  s.segments = {n};
  return s;
}

MeshOptions uniformMesh() {
  MeshOptions m;
  m.free_surface_spacing = 0.05;
  return m;
}

/// Largest distance of the nodes from the exact surface, in y and in Phi.
void exactErrors(const FreeSurfaceState& s, double& ey, double& ephi) {
  ey = ephi = 0.0;
  for (int j = 0; j < s.size(); ++j) {
    ey = std::max(ey, std::abs(s.y(j) - surfY(s.x(j))));
    ephi = std::max(ephi, std::abs(s.phi(j) - surfPhi(s.x(j))));
  }
}

}  // namespace

// The regridded nodes lie on the exact curve to the cubic spline's O(h^4) error: at
// n = 61 (the original knots' spacing up to h = 3 * 1.6 / 60 = 0.08 m) the bound
// 5/384 h^4 max|y|, max|y| = a k^4 (1 + 16/3) = 97.5 1/m^3, is 5.2e-5 m; Phi's
// derivatives are of the same size relative to b (k^4 (1 + k a) b ~ 37 m^2/s / m^4 times
// the e^(k y) modulation), bound 5.2e-5 m^2/s too. Fourth order: the error falls by
// more than 2^3.5 per halving of h once asymptotic, from 241 nodes on (measured: Phi
// 2.2e-5, 1.8e-6, 2.4e-7, 1.8e-8, 1.3e-9 at 61 ... 961 nodes; 121 -> 241 gives only 7.7).
TEST(Regrid, SmoothSurfaceKeepsShapeAndPhiToSplineAccuracy) {
  double ey[5], ep[5];
  const int counts[5] = {61, 121, 241, 481, 961};
  for (int r = 0; r < 5; ++r) {
    FreeSurfaceState s = wavySurface(counts[r]);
    regridSegment(s, 0, uniformMesh());
    exactErrors(s, ey[r], ep[r]);
    // The new spacing is uniform in arc length (no bodies: the uniform law).
    const std::vector<double> S = segmentArcLength(s, 0);
    const double ds = S.back() / (counts[r] - 1);
    for (int j = 0; j + 1 < counts[r]; ++j) EXPECT_NEAR(S[j + 1] - S[j], ds, 1e-3 * ds) << j;
  }
  const double h = 0.08, bound = 5.0 / 384.0 * std::pow(h, 4) * kA * std::pow(kK, 4) * (1.0 + 16.0 / 3.0);
  EXPECT_LT(ey[0], bound);
  EXPECT_LT(ep[0], bound);
  for (int r = 2; r < 4; ++r) {
    EXPECT_GT(ey[r] / ey[r + 1], std::pow(2.0, 3.5)) << r << ": " << ey[r] << " " << ey[r + 1];
    EXPECT_GT(ep[r] / ep[r + 1], std::pow(2.0, 3.5)) << r << ": " << ep[r] << " " << ep[r + 1];
  }
}

TEST(Regrid, EndNodesAndCountStayBitForBit) {
  FreeSurfaceState s = wavySurface(61);
  const FreeSurfaceState before = s;
  regridSegment(s, 0, uniformMesh());
  ASSERT_EQ(s.size(), before.size());
  for (int j : {0, 60}) {
    EXPECT_EQ(s.x(j), before.x(j));
    EXPECT_EQ(s.y(j), before.y(j));
    EXPECT_EQ(s.phi(j), before.phi(j));
  }
  // the crowded start was spread: the first interior node moved right
  EXPECT_GT(s.x(1), before.x(1) + 0.01);
}

// A uniform grid on a flat surface, and the graded initial layout of a tank with a body
// (mesh.body_spacing), are already the target: a regrid moves no node by more than
// roundoff (1e-12 m), and their drift is 1.
TEST(Regrid, IdempotentOnTheTargetGrid) {
  FreeSurfaceState s;
  const int n = 41;
  s.x = Eigen::VectorXd::LinSpaced(n, 0.0, 2.0);
  s.y.setZero(n);
  s.phi = s.x.array().square();
  s.segments = {n};
  FreeSurfaceState r = s;
  regridSegment(r, 0, uniformMesh());
  EXPECT_LT((r.x - s.x).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.y - s.y).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((r.phi - s.phi).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(spacingDrift(s, 0, uniformMesh()), 1.0, 1e-9);

  TankOptions o;
  o.tank.length = 6.0;
  o.mesh.free_surface_spacing = 0.1;
  o.mesh.body_spacing = 0.02;
  o.mesh.body_transition = 0.5;
  o.wavemaker.type = WavemakerType::None;
  HullSection box;
  box.shape = HullSection::Shape::Polygon;
  box.vertices_B = {{0.3, -0.2}, {0.3, 0.1}, {-0.3, 0.1}, {-0.3, -0.2}};
  const Tank tank(o, {box});
  BodyState b;
  b.p_WB = {3.0, 0.0};
  const FreeSurfaceState init = tank.initialState({b});
  ASSERT_EQ(init.numSegments(), 2);
  FreeSurfaceState g = init;
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(spacingDrift(init, k, o.mesh), 1.0, 1e-9) << k;
    regridSegment(g, k, o.mesh);
  }
  EXPECT_LT((g.x - init.x).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(g.y.cwiseAbs().maxCoeff(), 0.0);
}

// regrid_every alone: every n-th step, all segments; with regrid_ratio: only the segments
// that drifted beyond it; both 0: never.
TEST(Regrid, Schedule) {
  MeshOptions m = uniformMesh();
  FreeSurfaceState s = wavySurface(61);  // drift of the crowded layout: ~ 10
  const double drift = spacingDrift(s, 0, m);
  EXPECT_GT(drift, 3.0);
  FreeSurfaceState t = s;
  EXPECT_EQ(regridIfDue(7, t, m), 0);  // off
  m.regrid_every = 3;
  EXPECT_EQ(regridIfDue(7, t, m), 0);
  EXPECT_EQ(t.x, s.x);
  EXPECT_EQ(regridIfDue(9, t, m), 1);
  EXPECT_LT(spacingDrift(t, 0, m), 1.01);
  m.regrid_every = 0;
  m.regrid_ratio = drift * 1.01;  // every step, but this drift is below the ratio
  t = s;
  EXPECT_EQ(regridIfDue(5, t, m), 0);
  m.regrid_ratio = 0.99 * drift;
  EXPECT_EQ(regridIfDue(5, t, m), 1);
  // a tangled surface is left for Tank::evaluate to report
  t = s;
  t.x(10) = t.x(9) - 1e-3;
  EXPECT_EQ(regridIfDue(5, t, m), 0);
}

TEST(Regrid, BadKeysThrowInputError) {
  TankOptions o;
  o.mesh.regrid_every = -1;
  EXPECT_THROW(Tank{o}, nwt::InputError);
  o.mesh.regrid_every = 0;
  for (double r : {-1.0, 0.5, 1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    o.mesh.regrid_ratio = r;
    try {
      Tank t(o);
      ADD_FAILURE() << r;
    } catch (const nwt::InputError& e) {
      EXPECT_EQ(e.key(), "mesh.regrid_ratio");
    }
  }
}

// A still flap tank with a floating box held at rest and a regrid after every ABM4
// step: the surface stays flat and its nodes where they were (1e-12), and each regrid
// restarts the multistep history: every step is then an RK4 start-up step (the
// evaluation at the start, which is RK4's first stage, 3 more stages and the one at the
// end: 5 instead of ABM4's 2).
TEST(Regrid, StillTankStaysStill) {
  TankOptions o;
  o.tank.length = 4.0;
  o.mesh.free_surface_spacing = 0.1;
  o.mesh.body_spacing = 0.04;
  o.mesh.wall_spacing = 0.1;
  o.mesh.bottom_spacing = 0.2;
  o.wavemaker.amplitude = 0.0;
  o.time.integrator = Integrator::ABM4;
  o.mesh.regrid_every = 1;
  const Tank tank(o, {nwt::bem::testing::boxHull()});
  TankSimulation sim(tank, nwt::bem::testing::heldAt(2.0));
  const FreeSurfaceState s0 = sim.getSurface();
  for (int i = 0; i < 5; ++i) sim.step();
  const FreeSurfaceState s = sim.getSurface();
  EXPECT_EQ(sim.getNumRegrids(), 5);
  EXPECT_LT((s.x - s0.x).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(s.y.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(s.phi.cwiseAbs().maxCoeff(), 1e-12);
  // The history goes on through each regrid (one evaluation at the new nodes, not a new
  // start-up): steps 1-3 are the RK4 start-up (1 + 4, 4, 4 evaluations), 4-5 ABM4 (2
  // each), plus one after each of the 5 regrids: 22.
  EXPECT_EQ(sim.getNumEvaluations(), 5 + 4 + 4 + 2 + 2 + 5);
}

// The history carried through a regrid (RegridMap::apply): per-node values that are a
// smooth function of the position, G(x) = cos(3 x) (and 2 G, 3 G in the y and phi
// thirds), become G at the new nodes to the spline's O(h^4) (the same bound as the
// surface's own, 5.2e-5 at 61 nodes: 5/384 h^4 max|G^(4)| = 5/384 0.08^4 81 = 4.3e-5);
// the ends stay bit for bit, and a map of no segment changes nothing.
TEST(Regrid, MapCarriesPerNodeValuesToTheNewNodes) {
  FreeSurfaceState s = wavySurface(61);
  const FreeSurfaceState before = s;
  MeshOptions m = uniformMesh();
  m.regrid_every = 1;
  RegridMap map;
  ASSERT_EQ(regridIfDue(1, s, m, &map), 1);
  ASSERT_EQ(map.segments.size(), 1u);
  const int n = s.size();
  Eigen::VectorXd v(3 * n);
  for (int j = 0; j < n; ++j)
    for (int part = 0; part < 3; ++part) v(part * n + j) = (part + 1) * std::cos(3.0 * before.x(j));
  const Eigen::VectorXd old = v;
  map.apply(v);
  double worst = 0.0;
  for (int j = 0; j < n; ++j)
    for (int part = 0; part < 3; ++part)
      worst = std::max(worst, std::abs(v(part * n + j) - (part + 1) * std::cos(3.0 * s.x(j))) / (part + 1));
  EXPECT_LT(worst, 5.0 / 384.0 * std::pow(0.08, 4) * 81.0);
  for (int part = 0; part < 3; ++part) {
    EXPECT_EQ(v(part * n), old(part * n));
    EXPECT_EQ(v(part * n + n - 1), old(part * n + n - 1));
  }
  EXPECT_GT((v - old).cwiseAbs().maxCoeff(), 0.01);  // the crowded start moved
  const RegridMap none{{}, n};
  Eigen::VectorXd w = old;
  none.apply(w);
  EXPECT_EQ(w, old);
}

// A surface that runs almost straight up at its end (a jet up a hull's side, as in the
// long irregular catamaran run): its nodes are in order, but the spline x(c) through the
// near-vertical part bends back, so regridded nodes would come out of order. regridIfDue
// then keeps that segment as it was (the run goes on, or stops at the next evaluation
// with the place), and never leaves crossed nodes behind.
TEST(Regrid, FoldingSurfaceIsNotRegriddedIntoCrossedNodes) {
  FreeSurfaceState s;
  const int n = 40;
  s.x.resize(n);
  s.y.resize(n);
  s.phi.resize(n);
  for (int j = 0; j < n; ++j) {  // flat to x = 1 m, then 0.2 m up within 6 mm
    const bool wall = j >= n - 6;
    s.x(j) = wall ? 1.0 + 1e-3 * (j - (n - 7)) : 1.0 * j / (n - 7);
    s.y(j) = wall ? 0.04 * (j - (n - 7)) : 0.0;
    s.phi(j) = 0.01 * j;
  }
  s.segments = {n};
  MeshOptions m = uniformMesh();
  m.regrid_every = 1;
  FreeSurfaceState plain = s;
  regridSegment(plain, 0, m);
  bool crossed = false;
  for (int j = 1; j < n; ++j) crossed = crossed || !(plain.x(j) > plain.x(j - 1));
  ASSERT_TRUE(crossed) << "the case must fold under a plain regrid";
  FreeSurfaceState t = s;
  EXPECT_EQ(regridIfDue(1, t, m), 0);
  EXPECT_EQ(t.x, s.x);
  EXPECT_EQ(t.y, s.y);
  EXPECT_EQ(t.phi, s.phi);
}

// A regridded ABM4 run keeps its history (the nodes' velocities carried to the new nodes,
// f evaluated at the new state): a 6 m flap tank, 0.9 Hz, a 10 mm stroke, 4 s at
// dt = 0.025 s, every segment regridded every 5 steps, against the same run without
// regrids: the surface elevation at x = 3 m differs by the regrids' interpolation error,
// which falls as h^4 (more than 8 times from 0.1 m to 0.05 m; a history left on the old
// nodes would fall as h, a fresh start-up not at all). Each regrid costs one evaluation:
// 160 steps of ABM4 take 1 + 3 x 4 (start-up) + 157 x 2 + 32 = 359.
TEST(Regrid, AbmRunKeepsItsHistoryThroughRegrids) {
  auto run = [](double h, int every, long& evals, long& regrids) {
    TankOptions o;
    o.tank.length = 6.0;
    o.mesh.free_surface_spacing = h;
    o.mesh.wall_spacing = 0.1;
    o.mesh.bottom_spacing = 0.3;
    o.mesh.regrid_every = every;
    o.wavemaker.frequency = 0.9;
    o.wavemaker.amplitude = 0.01;
    o.wavemaker.ramp = 2.0;
    o.time.integrator = Integrator::ABM4;
    o.time.dt = 0.025;
    const Tank tank(o);
    TankSimulation sim(tank);
    std::vector<double> eta;
    for (int i = 0; i < 160; ++i) {
      sim.step();
      eta.push_back(tank.calcElevation(sim.getSurface(), 3.0));
    }
    evals = sim.getNumEvaluations();
    regrids = sim.getNumRegrids();
    return eta;
  };
  double err[2];
  for (int r = 0; r < 2; ++r) {
    const double h = r == 0 ? 0.1 : 0.05;
    long e0, r0, e1, r1;
    const std::vector<double> ref = run(h, 0, e0, r0), got = run(h, 5, e1, r1);
    EXPECT_EQ(r0, 0);
    EXPECT_EQ(r1, 32);
    EXPECT_EQ(e0, 1 + 3 * 4 + 157 * 2);
    EXPECT_EQ(e1, e0 + r1);
    double lo = 0, hi = 0, worst = 0;
    for (size_t i = 0; i < ref.size(); ++i) {
      lo = std::min(lo, ref[i]), hi = std::max(hi, ref[i]);
      worst = std::max(worst, std::abs(got[i] - ref[i]));
    }
    err[r] = worst / (hi - lo);
    std::printf("h = %.2f m: regridded against unregridded %.3g of the range %.3g m\n", h, err[r], hi - lo);
  }
  EXPECT_GT(err[0] / err[1], 8.0);
}
