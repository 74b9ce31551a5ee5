// Bodies in the BEM tank: hydrostatics, the infinite-frequency added mass of a
// half-immersed circle, and the decomposition dPhi/dt = phit0 + sum a_j psi_j.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "nwt/bem/error.h"
#include "nwt/bem/tank/simulation.h"
#include "nwt/bem/tank/tank.h"
#include "tank_test_util.h"

using namespace nwt::bem;

namespace {
TankOptions stillTank(double L, double h, double dx) { return nwt::bem::testing::stillTankOptions(L, h, dx); }
HullSection box(double B, double D, int nodes) {
  // body frame at the centre of the waterline; draft D below, freeboard D above
  return HullSection::polygon({{-B / 2, -D}, {B / 2, -D}, {B / 2, D}, {-B / 2, D}}, nodes);
}
}  // namespace

// Hand-computable: a box of beam B at draft D in still water feels the buoyancy
// rho g B D (Archimedes), no sway force and no moment about its centre line.
TEST(Bodies, BoxBuoyancyIsArchimedes) {
  const double B = 0.4, D = 0.1, rho = 1000.0, g = 9.81;
  const Tank tank(stillTank(4.0, 1.0, 0.05), {box(B, D, 9)});
  BodyState b;
  b.p_WB = {2.0, 0.0};
  const FreeSurfaceState s = tank.initialState({b});
  ASSERT_EQ(s.numSegments(), 2);
  TankEvaluation ev;
  tank.evaluate(0.0, s, {b}, ev);
  const BodyLoads& L = tank.calcBodyLoads(ev);
  EXPECT_NEAR(L.F0(1), rho * g * B * D, 1e-9 * rho * g * B * D);
  EXPECT_NEAR(L.F0(0), 0.0, 1e-9);
  EXPECT_NEAR(L.F0(2), 0.0, 1e-9);
  for (int j = 0; j < s.size(); ++j) EXPECT_EQ(ev.dstate(j), 0.0);  // still water stays still
}

// Validation: with Phi = 0 on the free surface (the impulsive, infinite-frequency
// limit), the heave added mass of a half-immersed circle of radius a is
// rho pi a^2 / 2 (odd reflection of a circle translating in unbounded fluid;
// Ursell 1949, quoted with the reference table in shared/reference). Tank 40 a
// long and 10 a deep: walls and bottom change it by O((a/h)^2) ~ 1%; tolerance 2%.
// The discrete added-mass matrix must also be symmetric (reciprocity) to 1%.
TEST(Bodies, HalfCircleInfiniteFrequencyHeaveAddedMass) {
  const double a = 0.1, rho = 1000.0;
  const Tank tank(stillTank(40 * a, 10 * a, 0.02), {HullSection::circle(a, 33)});
  BodyState b;
  b.p_WB = {20 * a, 0.0};
  const FreeSurfaceState s = tank.initialState({b});
  TankEvaluation ev;
  tank.evaluate(0.0, s, {b}, ev);
  const BodyLoads& L = tank.calcBodyLoads(ev);
  const double a33 = rho * M_PI * a * a / 2.0;
  RecordProperty("a33_ratio", std::to_string(L.Ma(1, 1) / a33));
  EXPECT_NEAR(L.Ma(1, 1) / a33, 1.0, 0.02);
  EXPECT_NEAR(L.F0(1), rho * 9.81 * M_PI * a * a / 2.0, 1e-4 * rho * 9.81 * M_PI * a * a / 2.0);
  EXPECT_NEAR(L.Ma(0, 1), L.Ma(1, 0), 0.01 * L.Ma(1, 1));
  EXPECT_GT(L.Ma(0, 0), 0.0);
}

// Fast path against brute force: the pressure from phit0 + psi a equals the
// pressure of one dPhi/dt solve with the body's acceleration put into Phi_tn.
TEST(Bodies, ModeDecompositionMatchesDirectSolve) {
  TankOptions o = stillTank(3.0, 0.8, 0.05);
  o.solver.body_loads = BodyLoadsMethod::PressureIntegral;  // calcMeasurements() integrates the pressure
  const Tank tank(o, {box(0.4, 0.1, 7), HullSection::circle(0.1, 17)});
  std::vector<BodyState> b(2);
  b[0].p_WB = {1.0, 0.0};
  b[1].p_WB = {2.0, 0.0};
  FreeSurfaceState s = tank.initialState(b);
  for (int j = 0; j < s.size(); ++j) s.phi(j) = 0.01 * std::sin(2.0 * s.x(j));  // some flow
  b[0].v_WB = {0.1, -0.05};
  b[0].omega = 0.2;
  b[1].v_WB = {-0.02, 0.08};
  b[1].omega = -0.3;
  TankEvaluation ev;
  tank.evaluate(0.0, s, b, ev);
  Eigen::VectorXd acc(6);
  acc << 0.3, -0.2, 0.5, 0.1, 0.4, -0.6;
  tank.calcBodyLoads(ev);
  tank.calcPressure(ev, &acc);
  const Eigen::VectorXd pModes = ev.pressure;
  // Direct: one solve with the full body-point acceleration in Phi_tn.
  const auto& m = ev.mesh;
  Eigen::VectorXd phis, phiss;
  m.tangentialDerivatives(ev.phi, &phis, &phiss);
  Eigen::VectorXd phit = Eigen::VectorXd::Zero(m.numNodes()), phitn = Eigen::VectorXd::Zero(m.numNodes());
  for (int i = 0; i < m.numNodes(); ++i) {
    const Eigen::Vector2d& p = m.position(i);
    const Eigen::Vector2d u = phis(i) * m.tangent(i) + ev.phin(i) * m.normal(i);
    if (m.dirichlet(i)) {
      phit(i) = -9.81 * p.y() - 0.5 * u.squaredNorm();
      continue;
    }
    const Piece& P = m.piece(m.pieceOf(i));
    if (P.kind != PieceKind::Body) continue;
    const BodyState& B = b[P.tag];
    const Eigen::Vector2d d = p - B.p_WB, V = B.velocityAt(p);
    const Eigen::Vector2d A = acc.segment<2>(3 * P.tag) + acc(3 * P.tag + 2) * Eigen::Vector2d(-d.y(), d.x()) -
                              B.omega * B.omega * d;
    const double Vt = V.dot(m.tangent(i)), Vn = V.dot(m.normal(i)), w = B.omega, k = m.curvature(i);
    phitn(i) = A.dot(m.normal(i)) + 2 * w * Vt - w * phis(i) + k * (Vt * Vt - Vt * phis(i) - Vn * Vn) + Vn * phiss(i);
  }
  ev.solver.solve(phit, phitn);
  double maxErr = 0.0, scale = 0.0;
  for (int i = 0; i < m.numNodes(); ++i) {
    if (m.dirichlet(i)) continue;
    const Eigen::Vector2d u = phis(i) * m.tangent(i) + ev.phin(i) * m.normal(i);
    const double p = -1000.0 * (phit(i) + 0.5 * u.squaredNorm() + 9.81 * m.position(i).y());
    maxErr = std::max(maxErr, std::abs(p - pModes(i)));
    scale = std::max(scale, std::abs(p));
  }
  EXPECT_LT(maxErr, 1e-9 * scale);
  // and the loads: F0 - Ma a equals the integrated pressure
  const TankMeasurements meas = tank.calcMeasurements(ev);
  const Eigen::VectorXd F = ev.loads.F0 - ev.loads.Ma * acc;
  for (int k = 0; k < 2; ++k)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(meas.bodyLoads[k](c), F(3 * k + c), 1e-9 * scale);
}

// Fast path against brute force: on a smooth hull (a half-immersed circle, moving
// and rotating under a flow) Green's identity and the integrated pressure of the
// dPhi/dt solve give the same loads at zero acceleration; the identity converges
// faster. Measured (free-surface spacing 0.0125 m): dynamic heave load 0.50681 /
// 0.50691 N/m (green, 33 / 65 nodes), 0.49903 (pressure, 65); sway -0.16797 against
// -0.17145, and -0.16867 with 33 nodes. Tolerances, of the load's magnitude: 3 %
// between the methods, 0.25 % between 33 and 65 nodes (measured 0.13 %).
TEST(Bodies, GreenIdentityAndPressureAgreeOnACircle) {
  auto dynamicLoad = [](int nodes, BodyLoadsMethod method) {
    TankOptions o = stillTank(3.0, 0.8, 0.0125);
    o.mesh.wall_spacing = 0.1;
    o.mesh.bottom_spacing = 0.2;
    o.solver.body_loads = method;
    const Tank tank(o, {HullSection::circle(0.1, nodes)});
    BodyState b;
    b.p_WB = {2.0, 0.0};
    FreeSurfaceState s = tank.initialState({b});
    for (int j = 0; j < s.size(); ++j) s.phi(j) = 0.01 * std::sin(2.0 * s.x(j));
    b.v_WB = {-0.02, 0.08};
    b.omega = -0.3;
    TankEvaluation ev;
    tank.evaluate(0.0, s, {b}, ev);
    Eigen::Vector3d F = tank.calcBodyLoads(ev).F0;
    F(1) -= 1000.0 * 9.81 * M_PI * 0.1 * 0.1 / 2.0;  // buoyancy
    return F;
  };
  const Eigen::Vector3d g33 = dynamicLoad(33, BodyLoadsMethod::GreenIdentity);
  const Eigen::Vector3d g65 = dynamicLoad(65, BodyLoadsMethod::GreenIdentity);
  const Eigen::Vector3d p65 = dynamicLoad(65, BodyLoadsMethod::PressureIntegral);
  RecordProperty("green65_heave", std::to_string(g65(1)));
  RecordProperty("pressure65_heave", std::to_string(p65(1)));
  const double scale = g65.head<2>().norm();
  EXPECT_GT(scale, 0.3);  // a load to compare
  for (int c = 0; c < 2; ++c) {
    EXPECT_NEAR(p65(c), g65(c), 0.03 * scale) << "mode " << c;
    EXPECT_NEAR(g33(c), g65(c), 2.5e-3 * scale) << "mode " << c;
  }
  EXPECT_NEAR(g65(2), 0.0, 1e-6 * scale * 0.1);  // no moment about the centre of a circle [N m/m]
}

TEST(Bodies, BadPlacementsAreInputErrors) {
  const Tank tank(stillTank(3.0, 0.8, 0.05), {box(0.4, 0.1, 7), box(0.4, 0.1, 7)});
  std::vector<BodyState> b(2);
  b[0].p_WB = {1.0, 0.0};
  b[1].p_WB = {1.2, 0.0};  // overlaps the first
  EXPECT_THROW(tank.initialState(b), nwt::InputError);
  b[1].p_WB = {2.0, 0.5};  // out of the water
  EXPECT_THROW(tank.initialState(b), nwt::InputError);
  // ... named by its hull's name, with what to do (issue 18)
  HullSection hull2 = box(0.4, 0.1, 7);
  hull2.name = "hull2";
  try {
    Tank(stillTank(3.0, 0.8, 0.05), {box(0.4, 0.1, 7), hull2}).initialState(b);
    ADD_FAILURE() << "no throw";
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), "bodies.1");
    EXPECT_STREQ(e.what(), "body `hull2` must pierce the still water surface exactly twice (found 0 crossings of "
                           "y = 0): lower it, or check its vertices");
  }
  b[1].p_WB = {2.0, -0.75};  // through the bottom
  EXPECT_THROW(tank.initialState(b), nwt::InputError);
  EXPECT_THROW(HullSection::polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, 5), nwt::InputError);  // self-intersecting
}

namespace {
// A box (beam 0.4 m, draft 0.1 m: two 270-degree bilge corners in the fluid) forced
// in sway, heave and roll at 1 Hz in a closed 4 m x 1 m tank (quintic ramp of 1 s;
// free-surface spacing 0.025 m),
// RK4 at dt = 0.01 s for 2.5 s. Returns max_t |E(t) - E(0) - W(t)| / max_t |E(t) - E(0)|
// with E the fluid's energy (TankMeasurements) and W = -int F . (v, omega) dt the
// work the box did on the fluid, F its loads (TankMeasurements::bodyLoads): zero for
// exact loads, whatever the mesh.
double forcedBoxEnergyError(int nodes, BodyLoadsMethod method, double dt = 0.01) {
  TankOptions o = stillTank(4.0, 1.0, 0.025);
  o.mesh.wall_spacing = 0.1;
  o.mesh.bottom_spacing = 0.2;
  o.solver.body_loads = method;
  o.time.dt = dt;
  const Tank tank(o, {box(0.4, 0.1, nodes)});
  const double w = 2.0 * M_PI, ramp = 1.0;
  const Eigen::Vector3d amp(0.01, 0.006, 0.03);  // [m, m, rad]
  auto motion = [=](double t, std::vector<BodyState>& b, Eigen::VectorXd& acc) {
    const nwt::bem::testing::RampedSine r = nwt::bem::testing::rampedSine(t, ramp, w);
    const Eigen::Vector3d q = amp * r.x, v = amp * r.v, a = amp * r.a;
    b.assign(1, BodyState{});
    b[0].p_WB = {2.0 + q(0), q(1)};
    b[0].theta = q(2);
    b[0].v_WB = {v(0), v(1)};
    b[0].omega = v(2);
    acc = a;
  };
  TankSimulation sim(tank, motion);
  double E0 = 0, W = 0, Pprev = 0, errMax = 0, Emax = 0;
  const int steps = static_cast<int>(std::lround(2.5 / dt));
  for (int i = 0; i <= steps; ++i) {
    if (i > 0) sim.step();
    const TankEvaluation& ev = sim.current(true);
    const TankMeasurements m = tank.calcMeasurements(ev);
    const BodyState& b = ev.bodies[0];
    const double P = -(m.bodyLoads[0](0) * b.v_WB.x() + m.bodyLoads[0](1) * b.v_WB.y() + m.bodyLoads[0](2) * b.omega);
    const double E = m.kinetic + m.potential;
    if (i == 0) E0 = E;
    else W += 0.5 * (P + Pprev) * o.time.dt;  // trapezoid
    Pprev = P;
    errMax = std::max(errMax, std::abs(E - E0 - W));
    Emax = std::max(Emax, std::abs(E - E0));
  }
  return errMax / Emax;
}
}  // namespace

// Invariant: the work the forced box does on the fluid equals the fluid's energy
// gain. With the Green-identity loads (corner singularities represented) the balance
// closes to the free surface's discretisation error at any hull mesh; with the
// integrated pressure of the dPhi/dt solve (whose body condition V_n Phi_ss is not
// integrable at the 270-degree corners) it is 20 times worse and degrades with
// refinement (docs/coupling.md, measured figures in docs/validation.md).
TEST(Bodies, GreenIdentityLoadsCloseTheEnergyBalanceAtSharpCorners) {
  const double g9 = forcedBoxEnergyError(9, BodyLoadsMethod::GreenIdentity);
  const double g17 = forcedBoxEnergyError(17, BodyLoadsMethod::GreenIdentity);
  const double p9 = forcedBoxEnergyError(9, BodyLoadsMethod::PressureIntegral);
  const double p17 = forcedBoxEnergyError(17, BodyLoadsMethod::PressureIntegral);
  RecordProperty("green_9", std::to_string(g9));
  RecordProperty("green_17", std::to_string(g17));
  RecordProperty("pressure_9", std::to_string(p9));
  RecordProperty("pressure_17", std::to_string(p17));
  // Measured (free-surface spacing 0.025 m, dt = 0.01 s): green 4.44e-4 / 6.26e-4
  // (6.92e-4 with 33 nodes; 6.27e-4 with 17 nodes at dt / 2), pressure 1.01e-2 /
  // 1.29e-2 with 9 / 17 nodes per hull segment. What is left of the green error is
  // the free surface's: 2.2e-3 with a spacing of 0.05 m.
  EXPECT_LT(g9, 1e-3);
  EXPECT_LT(g17, 1e-3);
  EXPECT_LT(g9, 0.1 * p9);
  EXPECT_LT(g17, 0.1 * p17);
  EXPECT_GT(p17, p9);  // the pressure integral moves away as the corners are resolved
}

// Hand-computable: the graded node fractions of HullSection::nodeFraction.
TEST(Bodies, NodeFractionGradesTowardVertices) {
  HullSection h = box(0.4, 0.1, 5);
  for (int j = 0; j < 5; ++j) EXPECT_DOUBLE_EQ(h.nodeFraction(j, 5, true, true), j / 4.0);  // q = 1: uniform
  h.node_grading = 2.0;
  // between two vertices: u^2 / (u^2 + (1 - u)^2) at u = 1/4, 1/2, 3/4
  EXPECT_DOUBLE_EQ(h.nodeFraction(0, 5, true, true), 0.0);
  EXPECT_DOUBLE_EQ(h.nodeFraction(1, 5, true, true), 0.1);
  EXPECT_DOUBLE_EQ(h.nodeFraction(2, 5, true, true), 0.5);
  EXPECT_DOUBLE_EQ(h.nodeFraction(3, 5, true, true), 0.9);
  EXPECT_DOUBLE_EQ(h.nodeFraction(4, 5, true, true), 1.0);
  // from a vertex to a waterline point: u^2; the other way: 1 - (1 - u)^2
  EXPECT_DOUBLE_EQ(h.nodeFraction(1, 5, true, false), 0.0625);
  EXPECT_DOUBLE_EQ(h.nodeFraction(3, 5, false, true), 1.0 - 0.0625);
  EXPECT_DOUBLE_EQ(h.nodeFraction(2, 5, false, false), 0.5);
  h.node_grading = 0.5;  // below 1: refused by Tank
  EXPECT_THROW(Tank(stillTank(4.0, 1.0, 0.05), {h}), nwt::InputError);
  HullSection c = HullSection::circle(0.1, 9);
  c.node_grading = 1.5;  // a circle's arc nodes are uniform
  EXPECT_THROW(Tank(stillTank(4.0, 1.0, 0.05), {c}), nwt::InputError);
}

namespace {
// Infinite-frequency added mass [Ma00, Ma11, Ma22] of one hull of the seed's
// catamaran section (data/catamaran.yaml: 271-degree bilges, a 203-degree keel) at
// rest in a 4 m x 1 m tank, with `nodes` a segment and node grading q; also checks
// that the first node after the keel sits at nodeFraction(1) of its segment.
Eigen::Vector3d seedHullAddedMass(int nodes, double q) {
  HullSection h = HullSection::polygon(
      {{0.0, -0.492}, {0.3, -0.432}, {0.225, -0.1}, {0.225, 0.2}, {-0.225, 0.2}, {-0.225, -0.1}, {-0.3, -0.432}},
      nodes);
  h.node_grading = q;
  const Tank tank(stillTank(4.0, 1.0, 0.05), {h});
  BodyState b;
  b.p_WB = {2.0, 0.0};
  TankEvaluation ev;
  tank.evaluate(0.0, tank.initialState({b}), {b}, ev);
  const BodyLoads& L = tank.calcBodyLoads(ev);
  for (int k = 0; k < ev.mesh.numPieces(); ++k) {
    const Eigen::Vector2d p0 = ev.mesh.position(ev.mesh.node(k, 0));
    if (ev.mesh.piece(k).kind != PieceKind::Body || (p0 - Eigen::Vector2d(2.0, -0.492)).norm() > 1e-12) continue;
    const Eigen::Vector2d p1 = ev.mesh.position(ev.mesh.node(k, 1)),
                          pe = ev.mesh.position(ev.mesh.node(k, nodes - 1));
    EXPECT_NEAR((p1 - p0).norm() / (pe - p0).norm(), h.nodeFraction(1, nodes, true, true), 1e-12);
  }
  return {L.Ma(0, 0), L.Ma(1, 1), L.Ma(2, 2)};
}
}  // namespace

// Convergence: node grading toward the hull vertices (HullSection::node_grading)
// resolves the corner singularity r^(pi/beta - 1) of the velocity, so the added mass
// converges with far fewer nodes. Reference: 49 graded nodes a segment. Measured:
// uniform 9 nodes are 0.27 / 0.71 / 1.63 % off in sway / heave / roll, graded (q = 1.5)
// 9 nodes 0.02 / 0.06 / 0.11 %; tolerances 0.25 % (graded) and > 1 % (uniform, worst mode).
TEST(Bodies, GradedHullNodesConvergeTheAddedMass) {
  const Eigen::Vector3d ref = seedHullAddedMass(49, 1.5), graded = seedHullAddedMass(9, 1.5),
                        uniform = seedHullAddedMass(9, 1.0);
  double worstUniform = 0.0;
  for (int i = 0; i < 3; ++i) {
    RecordProperty("mode" + std::to_string(i), std::to_string(graded(i) / ref(i) - 1.0) + " " +
                                                   std::to_string(uniform(i) / ref(i) - 1.0));
    std::printf("mode %d: Ma %.5f (49 graded), graded 9: %+.3f %%, uniform 9: %+.3f %%\n", i, ref(i),
                100 * (graded(i) / ref(i) - 1.0), 100 * (uniform(i) / ref(i) - 1.0));
    EXPECT_NEAR(graded(i) / ref(i), 1.0, 2.5e-3) << "mode " << i;
    worstUniform = std::max(worstUniform, std::abs(uniform(i) / ref(i) - 1.0));
  }
  EXPECT_GT(worstUniform, 1e-2);  // the uniform mesh is measurably worse
}

// Hand-computable: with mesh.body_spacing the initial free-surface nodes next to a
// body sit body_spacing apart, the spacing grows linearly, h = db + (d0 - db) d / l
// at distance d from the waterline point, and is d0 beyond body_transition l; the
// walls' ends are not refined. Invariant: the still tank stays still (zero state
// derivative) and the buoyancy is Archimedes' on the refined mesh too.
TEST(Bodies, FreeSurfaceNodesRefineTowardTheBodies) {
  TankOptions o = stillTank(4.0, 1.0, 0.05);
  o.mesh.body_spacing = 0.01;
  o.mesh.body_transition = 0.4;
  const double B = 0.4, D = 0.1, d0 = 0.05, db = 0.01, l = 0.4;
  const Tank tank(o, {box(B, D, 9)});
  BodyState b;
  b.p_WB = {2.0, 0.0};
  const FreeSurfaceState s = tank.initialState({b});
  ASSERT_EQ(s.numSegments(), 2);
  // segment 0: wall at x = 0 to the box at x = 1.8; segment 1: box at 2.2 to the wall at 4
  const int n0 = s.segments[0];
  EXPECT_DOUBLE_EQ(s.x(n0 - 1), 1.8);
  EXPECT_DOUBLE_EQ(s.x(n0), 2.2);
  auto spacingAt = [&](double d) { return db + (d0 - db) * std::min(d / l, 1.0); };
  for (int j = 1; j < s.size(); ++j) {
    if (j == n0) continue;  // across the box
    const double h = s.x(j) - s.x(j - 1), xm = 0.5 * (s.x(j) + s.x(j - 1));
    const double d = j < n0 ? 1.8 - xm : xm - 2.2;
    // the node count is rounded up, so the spacing is a little below h(d)
    EXPECT_LE(h, spacingAt(d) * 1.0001) << "x = " << xm;
    EXPECT_GT(h, spacingAt(d) * 0.97) << "x = " << xm;
  }
  EXPECT_NEAR(s.x(n0 - 1) - s.x(n0 - 2), db, 0.03 * db);
  EXPECT_NEAR(s.x(1) - s.x(0), d0, 0.03 * d0);  // the wall end is not refined
  // ceil(int dx / h) + 1 nodes on each segment: 1.4 m at d0 plus the transition zone
  const double transitionNodes = l / (d0 - db) * std::log(d0 / db);
  EXPECT_EQ(n0, static_cast<int>(std::ceil((1.8 - l) / d0 + transitionNodes - 1e-9)) + 1);
  TankEvaluation ev;
  tank.evaluate(0.0, s, {b}, ev);
  const BodyLoads& L = tank.calcBodyLoads(ev);
  EXPECT_NEAR(L.F0(1), 1000.0 * 9.81 * B * D, 1e-9 * 1000.0 * 9.81 * B * D);
  for (int j = 0; j < s.size(); ++j) EXPECT_EQ(ev.dstate(j), 0.0);
  // bad values are InputErrors
  o.mesh.body_spacing = 0.06;  // above free_surface_spacing
  EXPECT_THROW(Tank(o, {box(B, D, 9)}), nwt::InputError);
  o.mesh.body_spacing = 0.01;
  o.mesh.body_transition = 0.0;
  EXPECT_THROW(Tank(o, {box(B, D, 9)}), nwt::InputError);
}

// Issue 18: the distance of a point outside a section (beams' end points, hand values)
// and the attachment rule: a quarter of the section's size, named in the message.
TEST(Bodies, DistanceOutsideTheSectionAndAttachment) {
  HullSection sq = HullSection::polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 5);
  EXPECT_EQ(sq.distanceOutside({0.5, 0.5}), 0.0);            // inside
  EXPECT_EQ(sq.distanceOutside({1.0, 0.5}), 0.0);            // on an edge
  EXPECT_NEAR(sq.distanceOutside({2.0, 0.5}), 1.0, 1e-15);   // beside
  EXPECT_NEAR(sq.distanceOutside({1.3, 1.4}), 0.5, 1e-15);   // off a corner: a 0.3-0.4-0.5 triangle
  EXPECT_EQ(sq.attachmentTolerance(), 0.25);
  // concave (an L): the notch is outside
  const HullSection ell = HullSection::polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 5);
  EXPECT_NEAR(ell.distanceOutside({1.5, 1.5}), 0.5, 1e-15);
  EXPECT_EQ(ell.distanceOutside({0.5, 1.5}), 0.0);
  const HullSection c = HullSection::circle(0.5, 9, {3, 0});
  EXPECT_EQ(c.distanceOutside({3.2, 0.1}), 0.0);
  EXPECT_NEAR(c.distanceOutside({3, 1.5}), 1.0, 1e-15);
  EXPECT_EQ(c.attachmentTolerance(), 0.25);
  sq.requireAttachment({1.2, 0.5}, "a point", "k", "body A");  // 0.2 m <= 0.25 m: accepted
  sq.name = "hull2";
  try {
    sq.requireAttachment({1.0, 1.5}, "beam `b`: its end", "beam.X_endB", "body B");
    ADD_FAILURE() << "no throw";
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), "beam.X_endB");
    EXPECT_STREQ(e.what(), "beam `b`: its end = [1, 1.5] m is 0.5 m outside the section of body `hull2` (in its frame; "
                           "at most 0.25 m, a quarter of its size): move it onto the hull");
  }
  EXPECT_EQ(sq.label(3), "body `hull2`");
  sq.name.clear();
  EXPECT_EQ(sq.label(3), "body 3");
}
