// The waterline under large motions (waterline.h, jet_cut.h): the contact velocity,
// a hull's exact outline, and the after-step treatment of the contacts on small
// hand-made surfaces whose cut areas and energies are computed by hand below.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "nwt/bem/error.h"
#include "nwt/bem/tank/jet_cut.h"
#include "nwt/bem/tank/simulation.h"
#include "nwt/bem/tank/tank.h"
#include "nwt/bem/tank/waterline.h"
#include "tank_test_util.h"

using namespace nwt::bem;
using Vec = Eigen::Vector2d;

namespace {

HullSection square() { return HullSection::polygon({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, 5); }

/// A 2 m tank, 1 m deep, the free surface at 0.02 m spacing (walls 0.04 m, bottom 0.08 m), a box of beam 0.4 m,
/// draft 0.2 m and freeboard 0.2 m at x = 1 m.
struct BoxTank {
  TankOptions o = nwt::bem::testing::stillTankOptions(2.0, 1.0, 0.02);
  std::vector<HullSection> hulls;
  BoxTank() {
    hulls.push_back(HullSection::polygon({{-0.2, -0.2}, {0.2, -0.2}, {0.2, 0.2}, {-0.2, 0.2}}, 9));
  }
};

BodyState at(double x, double y = 0.0) {
  BodyState b;
  b.p_WB = {x, y};
  return b;
}

/// Brute force: the fluid's area [m^2] as the tank measures it (tank.csv's volume: the
/// boundary's splines, BoundaryMesh::area) and its potential energy [J/m].
double meshArea(const Tank& tank, const FreeSurfaceState& s, const std::vector<BodyState>& b, double* pe = nullptr) {
  TankEvaluation ev;
  tank.evaluate(0.0, s, b, ev);
  const TankMeasurements m = tank.calcMeasurements(ev);
  if (pe) *pe = m.potential;
  return m.volume;
}

}  // namespace

// A uniform flow U is the fluid velocity at any contact: both estimates, the 2x2
// system and the wall side's, give U at every wedge angle, blended or not.
TEST(Waterline, ContactVelocityOfAUniformFlowIsTheFlowAtEveryAngle) {
  const Vec U(0.3, -0.7), nw(1.0, 0.0), tw(0.0, 1.0);
  for (double deg : {2.0, 8.0, 12.0, 17.0, 24.0, 45.0, 90.0, 135.0, 172.0}) {
    const double a = deg * M_PI / 180.0;
    const Vec nfs(std::cos(a), std::sin(a));
    const Vec u = calcContactVelocity(nw, tw, U.dot(nw), U.dot(tw), nfs, U.dot(nfs));
    EXPECT_NEAR((u - U).norm(), 0.0, 1e-13) << deg << " deg";
  }
}

// Hand-computable: at a right angle the result is the 2x2 solution, whatever Phi_s of
// the wall says; below the blend's low end it is the wall side's alone.
TEST(Waterline, ContactVelocityIsThe2x2AtRightAnglesAndTheWallsAtThinWedges) {
  const Vec nw(1.0, 0.0), tw(0.0, 1.0);
  const Vec u = calcContactVelocity(nw, tw, 0.3, 5.0, Vec(0.0, 1.0), -0.2);
  EXPECT_EQ(u.x(), 0.3);
  EXPECT_EQ(u.y(), -0.2);
  const double a = 5.0 * M_PI / 180.0;  // sin 5 deg < kContactBlendLow
  const Vec v = calcContactVelocity(nw, tw, 0.3, 5.0, Vec(std::cos(a), std::sin(a)), -0.2);
  EXPECT_NEAR(v.x(), 0.3, 1e-15);
  EXPECT_NEAR(v.y(), 5.0, 1e-15);
  // Continuous at the blend's ends.
  for (double s : {kContactBlendLow, kContactBlendHigh}) {
    const Vec n1(std::sqrt(1 - s * s), s), n2(std::sqrt(1 - (s + 1e-9) * (s + 1e-9)), s + 1e-9);
    const Vec u1 = calcContactVelocity(nw, tw, 0.3, 5.0, n1, -0.2), u2 = calcContactVelocity(nw, tw, 0.3, 5.0, n2, -0.2);
    EXPECT_LT((u1 - u2).norm(), 1e-5) << s;
  }
}

// Hand-computable geometry of the square [-1, 1]^2 (perimeter 8, s = 0 at (-1, -1)).
TEST(Waterline, OutlineOfASquare) {
  const HullOutline O(square());
  EXPECT_DOUBLE_EQ(O.length(), 8.0);
  const HullOutline::Foot f = O.closest({2.0, 0.5});
  EXPECT_DOUBLE_EQ(f.p.x(), 1.0);
  EXPECT_DOUBLE_EQ(f.p.y(), 0.5);
  EXPECT_DOUBLE_EQ(f.s, 3.5);
  EXPECT_DOUBLE_EQ(f.dist, 1.0);
  EXPECT_TRUE(O.inside({0.0, 0.0}));
  EXPECT_FALSE(O.inside({1.5, 0.0}));
  double u, s;
  ASSERT_TRUE(O.firstCrossing({2.0, 0.0}, {0.0, 0.0}, u, s));
  EXPECT_DOUBLE_EQ(u, 0.5);
  EXPECT_DOUBLE_EQ(s, 3.0);
  EXPECT_FALSE(O.firstCrossing({2.0, 0.0}, {3.0, 0.0}, u, s));
  EXPECT_DOUBLE_EQ(O.at(7.0).x(), -1.0);
  EXPECT_DOUBLE_EQ(O.at(7.0).y(), 0.0);
  const auto p = O.path(3.5, 5.0, +1);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[1], Vec(1.0, 1.0));
  EXPECT_EQ(p[2], Vec(0.0, 1.0));
  EXPECT_EQ(O.path(5.0, 3.5, -1).size(), 3u);
  EXPECT_DOUBLE_EQ(O.deckEdge(+1), 4.0);  // (1, 1)
  EXPECT_DOUBLE_EQ(O.deckEdge(-1), 6.0);  // (-1, 1)
  EXPECT_DOUBLE_EQ(O.deckLevel(), 1.0);
  EXPECT_TRUE(O.onDeck(5.0));
  EXPECT_FALSE(O.onDeck(3.9));
  EXPECT_FALSE(O.onDeck(6.5));
  EXPECT_DOUBLE_EQ(O.arcBetween(7.5, 0.5), 1.0);
}

TEST(Waterline, OutlineOfACircle) {
  const HullOutline O(HullSection::circle(2.0, 9, {1.0, 0.0}));
  const HullOutline::Foot f = O.closest({4.0, 0.0});
  EXPECT_DOUBLE_EQ(f.p.x(), 3.0);
  EXPECT_DOUBLE_EQ(f.s, 0.0);
  EXPECT_DOUBLE_EQ(f.dist, 1.0);
  EXPECT_TRUE(O.inside({1.0, 1.0}));
  double u, s;
  ASSERT_TRUE(O.firstCrossing({4.0, 0.0}, {1.0, 0.0}, u, s));
  EXPECT_NEAR(u, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR((O.at(M_PI) - Vec(1.0, 2.0)).norm(), 0.0, 1e-15);  // s = pi: angle pi/2, the top
  EXPECT_DOUBLE_EQ(O.deckEdge(+1), M_PI);
  EXPECT_FALSE(O.onDeck(M_PI));
}

// Still water meets the box at right angles on the outline: nothing to do, the state
// stays bit for bit.
TEST(Waterline, StillWaterIsLeftAlone) {
  const BoxTank bt;
  const Tank tank(bt.o, bt.hulls);
  FreeSurfaceState s = tank.initialState({at(1.0)});
  const FreeSurfaceState s0 = s;
  EventList ev;
  EXPECT_EQ(treatWaterlines(tank, 0.0, s, {at(1.0)}, ev), 0);
  EXPECT_TRUE(ev.empty());
  EXPECT_EQ(s.x, s0.x);
  EXPECT_EQ(s.y, s0.y);
  EXPECT_EQ(s.phi, s0.phi);
}

// A film 4.5-5.5 mm thick running 0.12 m up the right face (the waterline spacing is
// 0.02 m): cut at the first node thicker than 0.02 m, (1.25, 0), normal to the face, to
// (1.2, 0). The event's volume and energy are the change of the tank's measured volume
// and potential energy (brute force: two evaluations). By hand, the polygon of the nodes
// cut has 0.0012 m^2 (strips of y 0.03 m high, the film's width 0.05, 0.0055, 0.005,
// 0.0045, 0 m at y = 0 .. 0.12 m: 0.03 (0.05275 + 0.00525 + 0.00475 + 0.00225)); the
// boundary's spline through the film's four nodes bulges less, 0.0009 m^2.
TEST(Waterline, ThinRunUpJetIsCutWithItsAreaAndEnergy) {
  const BoxTank bt;
  const Tank tank(bt.o, bt.hulls);
  FreeSurfaceState s = tank.initialState({at(1.0)});
  const int o = s.segmentStart(1), n = s.segments[1];
  const double film[5][2] = {{1.2, 0.12}, {1.2045, 0.09}, {1.205, 0.06}, {1.2055, 0.03}, {1.25, 0.0}};
  for (int j = 0; j < 5; ++j) s.x(o + j) = film[j][0], s.y(o + j) = film[j][1], s.phi(o + j) = 0.01 * j;
  const FreeSurfaceState before = s;
  EventList ev;
  EXPECT_EQ(treatWaterlines(tank, 2.5, s, {at(1.0)}, ev), 1);
  ASSERT_EQ(ev.size(), 1u);
  double pe0, pe1;
  const double dV = meshArea(tank, before, {at(1.0)}, &pe0) - meshArea(tank, s, {at(1.0)}, &pe1);
  EXPECT_NEAR(ev[0].volume, dV, 1e-14);
  EXPECT_NEAR(ev[0].energy, pe0 - pe1, 1e-10);
  EXPECT_GT(ev[0].volume, 0.7 * 0.0012);
  EXPECT_LT(ev[0].volume, 0.0012);
  EXPECT_EQ(ev[0].kind, EventKind::JetCut);
  EXPECT_EQ(ev[0].body, 0);
  EXPECT_EQ(ev[0].side, +1);
  EXPECT_EQ(ev[0].t, 2.5);
  EXPECT_DOUBLE_EQ(ev[0].runup, 0.12);
  EXPECT_NEAR(ev[0].x, 1.2, 1e-15);
  // The node count is kept, the new contact on the face at the cut, with the cut node's Phi.
  ASSERT_EQ(s.segments, before.segments);
  EXPECT_NEAR(s.x(o), 1.2, 1e-15);
  EXPECT_NEAR(s.y(o), 0.0, 1e-15);
  EXPECT_EQ(s.phi(o), 0.04);
  for (int j = o + 1; j < o + n; ++j) EXPECT_GT(s.x(j), s.x(j - 1));
  // 4 nodes dropped, 1 added: d = 3; new are the contact, the cut node and the K + d - 1 = 9
  // nodes spread after it (K = 7): 11; the others bit for bit.
  for (int j = o + 11; j < s.size(); ++j) EXPECT_EQ(s.x(j), before.x(j)) << j;
  EXPECT_NE(s.x(o + 10), before.x(o + 10));
  for (int j = 0; j < o; ++j) EXPECT_EQ(s.y(j), before.y(j)) << j;
}

// The left contact 2 cm above the left deck edge (0.8, 0.2), on the face's extension:
// the water goes over the edge. The contact goes onto the deck h / 4 = 5 mm inboard, the
// old contact becomes the next node, nothing is cut (an Overtopping event whose area
// change is the fluid let onto the deck, negative).
TEST(Waterline, WaterPastTheDeckEdgeGoesOntoTheDeck) {
  const BoxTank bt;
  const Tank tank(bt.o, bt.hulls);
  FreeSurfaceState s = tank.initialState({at(1.0)});
  const int e = s.segmentStart(0) + s.segments[0] - 1;  // the left contact: segment 0's last node
  s.y(e) = 0.22;
  for (int j = 1; j < 12; ++j) s.y(e - j) = 0.22 - 0.015 * j;  // a straight surface, 37 deg
  const FreeSurfaceState before = s;
  EventList ev;
  EXPECT_EQ(treatWaterlines(tank, 1.0, s, {at(1.0)}, ev), 1);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, EventKind::Overtopping);
  EXPECT_EQ(ev[0].side, -1);
  EXPECT_NEAR(ev[0].volume, meshArea(tank, before, {at(1.0)}) - meshArea(tank, s, {at(1.0)}), 1e-14);
  // Nothing is cut: the fluid gains about the quadrilateral edge, new contact, old contact,
  // next node: (0.8, 0.2), (0.805, 0.2), (0.8, 0.22), (0.78, 0.205), 0.00005 + 0.0002 m^2.
  EXPECT_LT(ev[0].volume, 0.0);
  EXPECT_GT(ev[0].volume, -0.0004);
  EXPECT_DOUBLE_EQ(ev[0].runup, 0.22);
  EXPECT_NEAR(s.x(e), 0.805, 1e-15);
  EXPECT_NEAR(s.y(e), 0.2, 1e-15);
  EXPECT_EQ(s.segments, before.segments);
  for (int j = 1; j < s.segments[0]; ++j) EXPECT_GT(s.x(j), s.x(j - 1));

  // With green_water: stop the same surface stops the run, naming the event.
  BoxTank stop;
  stop.hulls[0].green_water = HullSection::GreenWater::Stop;
  stop.hulls[0].name = "hull1";
  const Tank tank2(stop.o, stop.hulls);
  FreeSurfaceState s2 = before;
  try {
    treatWaterlines(tank2, 1.0, s2, {at(1.0)}, ev);
    FAIL() << "no RunError";
  } catch (const nwt::RunError& err) {
    EXPECT_NE(std::string(err.what()).find("water over hull1's deck at t = 1 s"), std::string::npos) << err.what();
    EXPECT_EQ(err.time(), 1.0);
  }
}

// A layer 5 cm thick that ran 0.25 m onto the deck from its left edge, more than half the
// deck's 0.4 m: cut at its first node outboard of the edge, (0.78, 0.2), back to the edge.
// The layer cut (y from the deck): (0.05, 0), (-0.02, 0.05) .. (-0.18, 0.05), (-0.22, 0),
// a trapezoid of (0.16 + 0.27) / 2 x 0.05 = 0.01075 m^2.
TEST(Waterline, LayerOnTheDeckIsCutBeforeItCrossesIt) {
  const BoxTank bt;
  const Tank tank(bt.o, bt.hulls);
  FreeSurfaceState s = tank.initialState({at(1.0)});
  const int e = s.segmentStart(0) + s.segments[0] - 1;
  const double pts[5][2] = {{1.05, 0.2}, {0.98, 0.25}, {0.9, 0.25}, {0.82, 0.25}, {0.78, 0.2}};
  for (int j = 0; j < 5; ++j) s.x(e - j) = pts[j][0], s.y(e - j) = pts[j][1];
  for (int j = 5; j < 16; ++j) s.y(e - j) = 0.2;  // level with the deck beyond (so the nodes spread on a line)
  const FreeSurfaceState before = s;
  EventList ev;
  EXPECT_EQ(treatWaterlines(tank, 1.0, s, {at(1.0)}, ev), 1);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, EventKind::Overtopping);
  EXPECT_NEAR(ev[0].volume, meshArea(tank, before, {at(1.0)}) - meshArea(tank, s, {at(1.0)}), 1e-14);
  EXPECT_NEAR(s.x(e), 0.8, 1e-15);
  EXPECT_NEAR(s.y(e), 0.2, 1e-15);
  for (int j = 1; j < s.segments[0]; ++j) EXPECT_GT(s.x(j), s.x(j - 1));
}

// Two nodes next to the right contact inside a flared hull (its sides lean out, the
// right face x = 0.2 + 0.25 y in its frame): the contact moves to the crossing of the
// segment from the next node outside, (1.26, 0), to the last one inside, (1.207, 0.035),
// with the face, the nodes inside are gone, and the event's volume is the change of the
// tank's measured volume (brute force).
TEST(Waterline, NodesInsideTheHullAreDroppedAtTheCrossing) {
  BoxTank bt;
  bt.hulls[0] = HullSection::polygon({{-0.15, -0.2}, {0.15, -0.2}, {0.25, 0.2}, {-0.25, 0.2}}, 9);
  const Tank tank(bt.o, bt.hulls);
  FreeSurfaceState s = tank.initialState({at(1.0)});
  const int o = s.segmentStart(1);
  ASSERT_NEAR(s.x(o + 3), 1.26, 1e-12);
  s.x(o + 1) = 1.205, s.y(o + 1) = 0.03;   // the face at 1.2075
  s.x(o + 2) = 1.207, s.y(o + 2) = 0.035;  // the face at 1.20875
  s.x(o + 3) = 1.26;  // exactly
  const FreeSurfaceState before = s;
  EventList ev;
  EXPECT_EQ(treatWaterlines(tank, 0.5, s, {at(1.0)}, ev), 1);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, EventKind::WaterlineRepair);
  // The crossing: (1.26 - 0.053 u, 0.035 u) on x = 1.2 + 0.25 y: u = 0.06 / 0.06175.
  const double u = 0.06 / (0.053 + 0.25 * 0.035);
  EXPECT_NEAR(s.x(o), 1.26 - 0.053 * u, 1e-15);
  EXPECT_NEAR(s.y(o), 0.035 * u, 1e-15);
  EXPECT_NEAR(ev[0].volume, meshArea(tank, before, {at(1.0)}) - meshArea(tank, s, {at(1.0)}), 1e-14);
  const HullOutline O(bt.hulls[0]);
  for (int j = o + 1; j < o + s.segments[1]; ++j) EXPECT_FALSE(O.inside(at(1.0).toBody({s.x(j), s.y(j)}))) << j;
}

// A contact that drifted off the face: up to kContactDrift waterline spacings it is left
// alone, beyond it goes back onto the outline (no event: nothing is cut).
TEST(Waterline, DriftedContactGoesBackOnTheOutline) {
  const BoxTank bt;
  const Tank tank(bt.o, bt.hulls);
  FreeSurfaceState s = tank.initialState({at(1.0)});
  const int o = s.segmentStart(1);
  EventList ev;
  s.x(o) = 1.2 + 0.5 * kContactDrift * 0.02;
  EXPECT_EQ(treatWaterlines(tank, 0.0, s, {at(1.0)}, ev), 0);
  s.x(o) = 1.2 + 10.0 * kContactDrift * 0.02;
  s.y(o) = 0.001;
  EXPECT_EQ(treatWaterlines(tank, 0.0, s, {at(1.0)}, ev), 1);
  EXPECT_TRUE(ev.empty());
  EXPECT_NEAR(s.x(o), 1.2, 1e-15);
  EXPECT_NEAR(s.y(o), 0.001, 1e-15);
}

// Both contacts on the box's bottom edge (a hull nearly out of the water): the wetted
// hull is the one piece between them, not an error.
TEST(Waterline, BothContactsOnOneEdgeWetThePieceBetweenThem) {
  const BoxTank bt;
  const Tank tank(bt.o, bt.hulls);
  const BodyState b = at(1.0, 0.15);  // the bottom at y = -0.05
  FreeSurfaceState s = tank.initialState({b});
  const int l = s.segmentStart(0) + s.segments[0] - 1, r = s.segmentStart(1);
  s.x(l) = 0.9, s.y(l) = -0.05;
  s.x(l - 1) = 0.79, s.y(l - 1) = -0.06;  // the surface passes under the box's corners
  s.x(r) = 1.1, s.y(r) = -0.05;
  s.x(r + 1) = 1.21, s.y(r + 1) = -0.06;
  TankEvaluation ev;
  ASSERT_NO_THROW(tank.evaluate(0.0, s, {b}, ev));
  int bodyPieces = 0, piece = -1;
  for (int k = 0; k < ev.mesh.numPieces(); ++k)
    if (ev.mesh.piece(k).kind == PieceKind::Body) ++bodyPieces, piece = k;
  ASSERT_EQ(bodyPieces, 1);
  EXPECT_NEAR((ev.mesh.position(ev.mesh.node(piece, 0)) - Vec(1.1, -0.05)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((ev.mesh.position(ev.mesh.node(piece, ev.mesh.pieceSize(piece) - 1)) - Vec(0.9, -0.05)).norm(), 0.0,
              1e-15);
}

// The box rolled 15 degrees back and forth at its natural roll frequency, 0.808 Hz
// (data/box_forced_roll.yaml), for 2.5 s (prescribed) in a closed 6 m tank (the waves it
// radiates are back at 3.1 s; no beach, whose damping does not keep the volume): it runs, with
// the waterlines treated after every step, and keeps its volume (what a cut removed
// counted back in).
TEST(Waterline, BoxRolledFifteenDegreesRunsAndKeepsItsVolume) {
  BoxTank bt;
  bt.o.tank.length = 6.0;
  bt.o.mesh.free_surface_spacing = 0.06;
  bt.o.mesh.body_spacing = 0.02;
  bt.o.time.dt = 0.01;
  bt.o.time.integrator = Integrator::ABM4;
  const Tank tank(bt.o, bt.hulls);
  const double A = 15.0 * M_PI / 180.0, w = 2.0 * M_PI * 0.808;
  PrescribedBodies motion = [&](double t, std::vector<BodyState>& b, Eigen::VectorXd& acc) {
    const nwt::bem::testing::RampedSine r = nwt::bem::testing::rampedSine(t, 0.5, w);
    b.assign(1, at(3.0));
    b[0].theta = A * r.x;
    b[0].omega = A * r.v;
    acc = Eigen::Vector3d(0.0, 0.0, A * r.a);
  };
  TankSimulation sim(tank, motion);
  const double V0 = tank.calcMeasurements(sim.current()).volume;
  double removed = 0.0;
  for (int i = 0; i < 250; ++i) {
    ASSERT_NO_THROW(sim.step()) << "step " << i;
    for (const Event& e : sim.takeEvents()) removed += e.volume;
  }
  const double V = tank.calcMeasurements(sim.current()).volume;
  EXPECT_NEAR((V + removed - V0) / V0, 0.0, 1e-5);
}
