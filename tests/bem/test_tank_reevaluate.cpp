// Tank::reevaluate (the ABM4 corrector's evaluation on the predictor's matrices) and
// calcBoundaryChange.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "nwt/bem/error.h"
#include "nwt/bem/tank/simulation.h"
#include "nwt/bem/tank/tank.h"

using namespace nwt::bem;

namespace {
// A flap tank 4 m long, 0.5 m deep, 0.1 m spacing, a 1 Hz flap ramped over 0.2 s.
TankOptions smallTank() {
  TankOptions o;
  o.tank.length = 4.0;
  o.tank.depth = 0.5;
  o.wavemaker.hinge_height = 0.25;
  o.wavemaker.frequency = 1.0;
  o.wavemaker.amplitude = 0.02;
  o.wavemaker.ramp = 0.2;
  o.mesh.free_surface_spacing = 0.1;
  o.time.dt = 0.01;
  o.time.integrator = Integrator::ABM4;
  o.gauges = {{2.0}};
  return o;
}

// The state after `steps` steps of the tank.
FreeSurfaceState runState(const Tank& tank, int steps) {
  TankSimulation sim(tank);
  for (int i = 0; i < steps; ++i) sim.step();
  return sim.getSurface();
}

// A free-surface node in the middle of segment 0 and the chords of its two elements.
struct MidNode {
  int state, mesh;
  double chordLeft, chordRight;
};
MidNode midNode(const TankEvaluation& ev, const FreeSurfaceState& s) {
  const BoundaryMesh& m = ev.mesh;
  const int j = s.segments[0] / 2, cnt = s.segments[0];
  const int i = m.node(ev.fsPieces[0], cnt - 1 - j);  // the mesh runs the surface backwards
  double left = NAN, right = NAN;
  for (int e = 0; e < m.numElements(); ++e) {
    if (m.element(e).node0 + 1 == i) left = m.element(e).chord;
    if (m.element(e).node0 == i) right = m.element(e).chord;
  }
  return {j, i, left, right};
}
}  // namespace

// Hand-computable: one interior free-surface node moved by d = 1e-6 m vertically
// (nothing else moves) gives d over the shorter of its two elements' chords; a
// boundary with another node count gives infinity.
TEST(BoundaryChange, OneNodeMovedByHand) {
  const Tank tank(smallTank());
  const FreeSurfaceState s = runState(tank, 10);
  TankEvaluation a, b;
  tank.evaluate(0.2, s, a);
  const MidNode n = midNode(a, s);
  ASSERT_TRUE(std::isfinite(n.chordLeft) && std::isfinite(n.chordRight));
  FreeSurfaceState s2 = s;
  const double d = 1e-6;
  s2.y(n.state) += d;
  tank.evaluate(0.2, s2, b);
  EXPECT_EQ(b.mesh.position(n.mesh).y(), a.mesh.position(n.mesh).y() + d);
  const double expected = d / std::min(n.chordLeft, n.chordRight);
  EXPECT_NEAR(calcBoundaryChange(a.mesh, b.mesh), expected, 1e-9 * expected);
  EXPECT_EQ(calcBoundaryChange(a.mesh, a.mesh), 0.0);
  TankOptions o2 = smallTank();
  o2.mesh.free_surface_spacing = 0.2;
  const Tank coarse(o2);
  TankEvaluation c;
  coarse.evaluate(0.0, coarse.initialState(), c);
  EXPECT_EQ(calcBoundaryChange(a.mesh, c.mesh), INFINITY);
}

// Invariant: at the state of the evaluation itself, reevaluate keeps the matrices
// and gives the evaluation's own Phi_n and derivative, bit for bit.
TEST(Tank, ReevaluateAtTheSameStateIsEvaluate) {
  const Tank tank(smallTank());
  const FreeSurfaceState s = runState(tank, 10);
  TankEvaluation a, b;
  tank.evaluate(0.2, s, a);
  tank.evaluate(0.2, s, b);
  EXPECT_TRUE(tank.reevaluate(0.2, s, {}, b));
  EXPECT_EQ(b.solver.getProfile().assemblies, 1);
  EXPECT_EQ(b.solver.getProfile().reuses, 1);
  EXPECT_EQ(b.phin, a.phin);
  EXPECT_EQ(b.dstate, a.dstate);
}

// Fast path against brute force: a state whose nodes moved by about 1e-7 of a chord
// (below the default time.corrector_reuse, 1e-5) is solved on the old matrices;
// its derivative agrees with a fresh evaluation to O(the displacement): within
// 1e-5 of the derivative's largest entry. With time.corrector_reuse = 0 it
// reassembles and is the fresh evaluation bit for bit.
TEST(Tank, ReevaluateOnTheEarlierMatrices) {
  const Tank tank(smallTank());
  const FreeSurfaceState s = runState(tank, 10);
  FreeSurfaceState s2 = s;
  for (int j = 0; j < s2.size(); ++j) {  // a smooth change of y and phi
    s2.y(j) += 1e-8 * std::sin(3.0 * s2.x(j));
    s2.phi(j) *= 1.0 + 1e-6;
  }
  TankEvaluation fresh, pred;
  tank.evaluate(0.2, s2, fresh);
  tank.evaluate(0.2, s, pred);
  ASSERT_LT(calcBoundaryChange(pred.mesh, fresh.mesh), 1e-6);
  EXPECT_TRUE(tank.reevaluate(0.2, s2, {}, pred));
  const double scale = fresh.dstate.cwiseAbs().maxCoeff();
  const double diff = (pred.dstate - fresh.dstate).cwiseAbs().maxCoeff();
  EXPECT_GT(diff, 0.0);  // not the fresh solve
  EXPECT_LT(diff, 1e-5 * scale);
  TankOptions off = smallTank();
  off.time.corrector_reuse = 0.0;
  const Tank tank0(off);
  TankEvaluation pred0;
  tank0.evaluate(0.2, s, pred0);
  EXPECT_FALSE(tank0.reevaluate(0.2, s2, {}, pred0));
  EXPECT_EQ(pred0.dstate, fresh.dstate);
  EXPECT_EQ(pred0.solver.getProfile().reuses, 0);
}

// Fast path against brute force over a run: ABM4 with the corrector on the
// predictor's matrices (the default) against assembling every evaluation, 3 s of
// the small tank (dt = T / 100). What the reuse changes at the gauge is at most a
// tenth of what halving the step changes (the step's own error), and it saves an
// assembly on at least a third of the steps.
TEST(Tank, CorrectorReuseAgreesWithFullEvaluations) {
  TankOptions on = smallTank(), off = smallTank(), fine = smallTank();
  off.time.corrector_reuse = 0.0;
  fine.time.corrector_reuse = 0.0;
  fine.time.dt = 0.5 * on.time.dt;
  const Tank ta(on), tb(off), tc(fine);
  TankSimulation a(ta), b(tb), c(tc);
  double reuseError = 0.0, stepError = 0.0, height = 0.0;
  const int steps = 300;
  for (int i = 0; i < steps; ++i) {
    a.step();
    b.step();
    c.step();
    c.step();
    const double ea = ta.calcElevation(a.getSurface(), 2.0), eb = tb.calcElevation(b.getSurface(), 2.0),
                 ec = tc.calcElevation(c.getSurface(), 2.0);
    reuseError = std::max(reuseError, std::abs(ea - eb));
    stepError = std::max(stepError, std::abs(eb - ec));
    height = std::max(height, 2.0 * std::abs(eb));
  }
  EXPECT_GT(height, 0.01);
  EXPECT_GT(reuseError, 0.0);
  EXPECT_LT(reuseError, 0.1 * stepError);
  const Profile pa = a.getProfile(), pb = b.getProfile();
  EXPECT_EQ(pb.reuses, 0);
  EXPECT_EQ(pa.assemblies + pa.reuses, pb.assemblies);
  EXPECT_GT(pa.reuses, steps / 3);
  RecordProperty("reuses", std::to_string(pa.reuses));
  std::printf("reuses %ld of %d steps; gauge: reuse %.3g m, dt/2 %.3g m, height %.3g m\n", pa.reuses, steps,
              reuseError, stepError, height);
}

// Bad input: time.corrector_reuse outside [0, 1e-3].
TEST(Tank, CorrectorReuseOutOfRange) {
  TankOptions o = smallTank();
  o.time.corrector_reuse = 0.01;
  try {
    Tank t(o);
    FAIL() << "no throw";
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), "time.corrector_reuse");
    EXPECT_NE(std::string(e.what()).find("0.01"), std::string::npos);
  }
  o.time.corrector_reuse = -1e-6;
  EXPECT_THROW(Tank{o}, nwt::InputError);
}

// The hulls of the new boundary are at the new poses: a box hull heaved by 1e-7 m
// and given a heave velocity of 0.01 m/s (the free surface as it was). With
// time.corrector_reuse = 0 reevaluate is evaluate bit for bit, loads included; with
// the default it keeps the matrices and its loads agree with evaluate's within 1e-6
// of the buoyancy.
TEST(Tank, ReevaluateMovesTheHulls) {
  TankOptions o;
  o.tank.length = 4.0;
  o.tank.depth = 1.0;
  o.wavemaker.type = WavemakerType::None;
  o.mesh.free_surface_spacing = 0.05;
  o.mesh.wall_spacing = 0.1;
  o.mesh.bottom_spacing = 0.2;
  const HullSection box = HullSection::polygon({{-0.2, -0.1}, {0.2, -0.1}, {0.2, 0.1}, {-0.2, 0.1}}, 9);
  BodyState b;
  b.p_WB = {2.0, 0.0};
  BodyState b2 = b;
  b2.p_WB.y() += 1e-7;
  b2.v_WB.y() = 0.01;
  for (double reuse : {0.0, 1e-5}) {
    o.time.corrector_reuse = reuse;
    const Tank tank(o, {box});
    const FreeSurfaceState s = tank.initialState({b});
    TankEvaluation fresh, pred;
    tank.evaluate(0.0, s, {b2}, fresh);
    tank.evaluate(0.0, s, {b}, pred);
    EXPECT_EQ(tank.reevaluate(0.0, s, {b2}, pred), reuse > 0.0);
    for (int i = 0; i < fresh.mesh.numNodes(); ++i) ASSERT_EQ(pred.mesh.position(i), fresh.mesh.position(i)) << i;
    const BodyLoads Lf = tank.calcBodyLoads(fresh), Lp = tank.calcBodyLoads(pred);
    if (reuse == 0.0) {
      EXPECT_EQ(pred.dstate, fresh.dstate);
      EXPECT_EQ(Lp.F0, Lf.F0);
    } else {
      EXPECT_NE(pred.dstate, fresh.dstate);
      EXPECT_LT((Lp.F0 - Lf.F0).cwiseAbs().maxCoeff(), 1e-6 * std::abs(Lf.F0(1)));
    }
  }
}
