// The waterline at a hull's edges and folds (issue 30, section 5, the survival table): a
// contact next to a vertex is at the vertex, a contact at its deck edge is held there
// while the water rises and goes over the edge when the surface beside it is above the
// deck, a layer over the deck edge is cut at 45 deg with the layer's Phi, and a surface
// folded over its contact along the face is let through the step and cut after it. Small
// hand-made surfaces on the box of test_waterline.cpp; the areas are the tank's own
// measured volume before and after (brute force, two evaluations).
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bem/tank/jet_cut.h"
#include "nwt/bem/tank/tank.h"
#include "nwt/bem/tank/waterline.h"
#include "tank_test_util.h"

using namespace nwt::bem;
using Vec = Eigen::Vector2d;

namespace {

/// A 2 m tank, 1 m deep, spacing 0.02 m (the waterline spacing h), a box of beam 0.4 m,
/// draft 0.2 m and freeboard 0.2 m at x = 1 m: its left deck edge at (0.8, 0.2).
struct BoxTank {
  TankOptions o = nwt::bem::testing::stillTankOptions(2.0, 1.0, 0.02);
  std::vector<HullSection> hulls{HullSection::polygon({{-0.2, -0.2}, {0.2, -0.2}, {0.2, 0.2}, {-0.2, 0.2}}, 9)};
};

BodyState at(double x) {
  BodyState b;
  b.p_WB = {x, 0.0};
  return b;
}

double meshArea(const Tank& tank, const FreeSurfaceState& s) {
  TankEvaluation ev;
  tank.evaluate(0.0, s, {at(1.0)}, ev);
  return tank.calcMeasurements(ev).volume;
}

/// The surface rising at 37 deg to the left contact e, which is put at p.
FreeSurfaceState risingTo(const Tank& tank, const Vec& p, int& e) {
  FreeSurfaceState s = tank.initialState({at(1.0)});
  e = s.segmentStart(0) + s.segments[0] - 1;
  for (int j = 1; j < 13; ++j) s.y(e - j) = 0.2 - 0.015 * j;
  s.x(e) = p.x(), s.y(e) = p.y();
  return s;
}

/// treatWaterlines on s at the left contact e: one event of `kind`, the new contact at
/// `contact`, the next node `next` exactly, the event's volume the change of the tank's
/// measured area. Returns the event.
Event expectOneCut(const Tank& tank, FreeSurfaceState& s, int e, EventKind kind, const Vec& contact, const Vec& next) {
  const FreeSurfaceState before = s;
  EventList ev;
  EXPECT_EQ(treatWaterlines(tank, 1.0, s, {at(1.0)}, ev), 1);
  if (ev.size() != 1u) {
    ADD_FAILURE() << ev.size() << " events";
    return Event{};
  }
  EXPECT_EQ(ev[0].kind, kind);
  EXPECT_NEAR(s.x(e), contact.x(), 1e-15);
  EXPECT_NEAR(s.y(e), contact.y(), 1e-15);
  EXPECT_EQ(s.x(e - 1), next.x());
  EXPECT_EQ(s.y(e - 1), next.y());
  EXPECT_NEAR(ev[0].volume, meshArea(tank, before) - meshArea(tank, s), 1e-14);
  for (int j = 1; j < s.segments[0]; ++j) EXPECT_GT(s.x(j), s.x(j - 1));
  return ev[0];
}

}  // namespace

// The contact 1 mm onto the deck from its edge (under kVertexSnap h = 2.5 mm): the
// boundary's waterline point is the edge itself, no hull piece of 1 mm. At 4 mm it is
// where the contact is (its closest point).
TEST(WaterlineEdges, ContactNextToAVertexIsAtTheVertex) {
  const BoxTank bt;
  const Tank tank(bt.o, bt.hulls);
  for (double d : {0.001, 0.004}) {
    int e;
    const FreeSurfaceState s = risingTo(tank, {0.8 + d, 0.2001}, e);
    TankEvaluation ev;
    tank.evaluate(0.0, s, {at(1.0)}, ev);
    const Vec p = ev.mesh.position(ev.mesh.node(ev.fsPieces[0], 0));  // the piece runs right to left
    const Vec want = d < kVertexSnap * 0.02 ? Vec(0.8, 0.2) : Vec(0.8 + d, 0.2);
    EXPECT_NEAR((p - want).norm(), 0.0, 1e-15) << d;
  }
}

// A vertex on a straight side, (-0.2, 0.05) on the box's left face, is no corner: a contact
// 1 mm above it stays where the state has it (the snap there moved the boundary's contact
// up to h / 8 off the node, and data/bilge_heave_decay.yaml's energy balance from 8.4e-4
// to 2.8e-3 with it). The box's corners are corners; 1 mm from the deck edge still snaps.
TEST(WaterlineEdges, ContactNextToAVertexOnAStraightSideStaysWhereItIs) {
  BoxTank bt;
  bt.hulls[0] = HullSection::polygon({{-0.2, -0.2}, {0.2, -0.2}, {0.2, 0.2}, {-0.2, 0.2}, {-0.2, 0.05}}, 9);
  const Tank tank(bt.o, bt.hulls);
  const std::vector<Vec> v{{-0.2, -0.2}, {0.2, -0.2}, {0.2, 0.2}, {-0.2, 0.2}, {-0.2, 0.05}};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(isPolygonCorner(v, i), i != 4) << i;
  FreeSurfaceState s = tank.initialState({at(1.0)});
  const int e = s.segmentStart(0) + s.segments[0] - 1;
  s.x(e) = 0.8, s.y(e) = 0.051;
  TankEvaluation ev;
  tank.evaluate(0.0, s, {at(1.0)}, ev);
  const Vec p = ev.mesh.position(ev.mesh.node(ev.fsPieces[0], 0));
  EXPECT_NEAR((p - Vec(0.8, 0.051)).norm(), 0.0, 1e-15);
  const HullOutline O(bt.hulls[0]);
  EXPECT_NEAR((O.snapped({-0.2, 0.051}, kVertexSnap * 0.02).p - Vec(-0.2, 0.051)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((O.snapped({-0.199, 0.2}, kVertexSnap * 0.02).p - Vec(-0.2, 0.2)).norm(), 0.0, 1e-15);
}

// A contact at its deck edge with the water rising along the face (Phi = 0.5 y on the
// surface: the flow goes up): held at the edge, Dx/Dt = Dy/Dt = 0 (the box is still) and
// DPhi/Dt = -g y - |u|^2 / 2 with u the fluid's velocity there. With the water falling
// (Phi = -0.5 y) it slides down with the fluid's velocity, DPhi/Dt = -g y + |u|^2 / 2.
TEST(WaterlineEdges, ContactAtTheDeckEdgeIsHeldWhileTheWaterRises) {
  const BoxTank bt;
  const Tank tank(bt.o, bt.hulls);
  const double g = bt.o.fluid.gravity;
  for (double c : {0.5, -0.5}) {
    int e;
    FreeSurfaceState s = risingTo(tank, {0.8, 0.2}, e);
    for (int j = 0; j < s.size(); ++j) s.phi(j) = c * s.y(j);
    TankEvaluation ev;
    tank.evaluate(0.0, s, {at(1.0)}, ev);
    const int n = s.size();
    const Vec u = ev.u_fs.row(e).transpose();
    if (c > 0) {
      EXPECT_GT(u.y(), 0.1);
      EXPECT_EQ(ev.dstate(e), 0.0);
      EXPECT_EQ(ev.dstate(n + e), 0.0);
      EXPECT_NEAR(ev.dstate(2 * n + e), -g * 0.2 - 0.5 * u.squaredNorm(), 1e-12);
    } else {
      EXPECT_LT(u.y(), -0.1);
      EXPECT_EQ(ev.dstate(e), u.x());
      EXPECT_EQ(ev.dstate(n + e), u.y());
      EXPECT_NEAR(ev.dstate(2 * n + e), -g * 0.2 + 0.5 * u.squaredNorm(), 1e-12);
    }
  }
}

// The contact held at the edge, the next node 1 cm above the deck level: the water goes
// over. The contact onto the deck h / 4 = 5 mm inboard, the old one (at the edge) dropped,
// the next node kept; the fluid gains about the triangle edge, (0.805, 0.2), (0.78, 0.21).
TEST(WaterlineEdges, HeldContactGoesOverWhenTheSurfaceBesideItIsAboveTheDeck) {
  const BoxTank bt;
  const Tank tank(bt.o, bt.hulls);
  int e;
  FreeSurfaceState s = risingTo(tank, {0.8, 0.2}, e);
  s.y(e - 1) = 0.21;
  const FreeSurfaceState before = s;
  const Event ev = expectOneCut(tank, s, e, EventKind::Overtopping, {0.805, 0.2}, {0.78, 0.21});
  EXPECT_LT(ev.volume, 0.0);
  EXPECT_GT(ev.volume, -2.0 * 0.5 * 0.025 * 0.01);
  // Below the deck level beside it: nothing.
  FreeSurfaceState low = before;
  low.y(e - 1) = 0.19;
  EventList none;
  EXPECT_EQ(treatWaterlines(tank, 1.0, low, {at(1.0)}, none), 0);
}

// A contact that rose 1.5 mm above the deck, 0.5 mm inboard of the edge (its closest point
// on the deck, within kVertexSnap h of the edge, where the boundary has it at the edge): the
// water goes over, the contact onto the deck, the old one kept as the next node. Before, it
// was put back on the deck 0.5 mm from the edge, where the boundary kept it at the edge.
TEST(WaterlineEdges, ContactRisenJustPastTheEdgeGoesOver) {
  const BoxTank bt;
  const Tank tank(bt.o, bt.hulls);
  int e;
  FreeSurfaceState s = risingTo(tank, {0.8005, 0.2015}, e);
  expectOneCut(tank, s, e, EventKind::Overtopping, {0.805, 0.2}, {0.8005, 0.2015});
}

// A layer run 0.1 m onto the deck from its left edge, 5 to 19 mm thick, then 2.5 cm above
// the deck 1 cm outboard of the edge (J = (0.79, 0.225), 2.7 cm from the edge, thicker than
// h): a film longer than h / sin 30 deg, cut at J. The cut runs at 45 deg from J down to the
// deck, the new contact J's height, 0.025 m, inboard of the edge: (0.825, 0.2); its Phi the
// layer's there, between the nodes over x = 0.84 (Phi 0.03) and 0.82 (0.04): 0.0375.
TEST(WaterlineEdges, LayerOverTheDeckEdgeIsCutAtFortyFiveDegrees) {
  const BoxTank bt;
  const Tank tank(bt.o, bt.hulls);
  FreeSurfaceState s = tank.initialState({at(1.0)});
  const int e = s.segmentStart(0) + s.segments[0] - 1;
  const double pts[13][2] = {{0.90, 0.2},    {0.88, 0.205}, {0.86, 0.21},  {0.84, 0.215}, {0.82, 0.219},
                             {0.79, 0.225},  {0.77, 0.2},   {0.75, 0.17},  {0.73, 0.14},  {0.71, 0.11},
                             {0.69, 0.08},   {0.67, 0.05},  {0.60, 0.01}};
  for (int j = 0; j < 13; ++j) s.x(e - j) = pts[j][0], s.y(e - j) = pts[j][1], s.phi(e - j) = 0.01 * j;
  const Event ev = expectOneCut(tank, s, e, EventKind::Overtopping, {0.825, 0.2}, {0.79, 0.225});
  EXPECT_NEAR(s.phi(e), 0.0375, 1e-15);
  EXPECT_GT(ev.volume, 0.0);
}

// A flared box (its right face x = 0.2 + 0.25 y in B leans over the water): the surface
// folded over the right contact (1.22, 0.08), its next node (1.215, 0.05) 2.5 mm off the
// face but left of the contact. The evaluation lets it through (Tank::isContactFold); the
// treatment cuts at that node, normal to the face: the new contact its closest point of the
// face, with its Phi, and x increases again. The same fold 5 pairs out is a RunError.
TEST(WaterlineEdges, SurfaceFoldedOverItsContactIsLetThroughAndCut) {
  BoxTank bt;
  bt.hulls[0] = HullSection::polygon({{-0.15, -0.2}, {0.15, -0.2}, {0.25, 0.2}, {-0.25, 0.2}}, 9);
  const Tank tank(bt.o, bt.hulls);
  FreeSurfaceState s = tank.initialState({at(1.0)});
  const int o = s.segmentStart(1);
  const double pts[4][2] = {{1.22, 0.08}, {1.215, 0.05}, {1.24, 0.03}, {1.26, 0.015}};
  for (int j = 0; j < 4; ++j) s.x(o + j) = pts[j][0], s.y(o + j) = pts[j][1], s.phi(o + j) = 0.01 * j;
  ASSERT_LT(s.x(o + 3), s.x(o + 4));
  TankEvaluation tev;
  EXPECT_NO_THROW(tank.evaluate(0.0, s, {at(1.0)}, tev));
  const FreeSurfaceState before = s;
  EventList ev;
  EXPECT_EQ(treatWaterlines(tank, 1.0, s, {at(1.0)}, ev), 1);
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(ev[0].kind, EventKind::WaterlineRepair);
  // The foot of (0.215, 0.05) on the face x = 0.2 + 0.25 y (direction (0.25, 1) / |.|).
  const Vec a(0.2, 0.0), t = Vec(0.25, 1.0).normalized(), q(0.215, 0.05);
  const Vec foot = a + (q - a).dot(t) * t;
  EXPECT_NEAR(s.x(o), 1.0 + foot.x(), 1e-15);
  EXPECT_NEAR(s.y(o), foot.y(), 1e-15);
  EXPECT_EQ(s.phi(o), 0.01);
  EXPECT_NEAR(ev[0].volume, meshArea(tank, before) - meshArea(tank, s), 1e-14);
  for (int j = o + 1; j < o + s.segments[1]; ++j) EXPECT_GT(s.x(j), s.x(j - 1)) << j;

  FreeSurfaceState far = tank.initialState({at(1.0)});
  std::swap(far.x(o + 5), far.x(o + 6));
  EXPECT_THROW(tank.evaluate(0.0, far, {at(1.0)}, tev), nwt::RunError);
}

// A contact that reached its deck edge within a step: 1.5 mm below the edge on the face,
// where the boundary has it at the edge (under kVertexSnap h = 2.5 mm), the water rising
// (Phi = 0.5 y). Not held in that step's evaluations: it slides with the fluid's velocity,
// Dx/Dt = u, DPhi/Dt = -g y + |u|^2 / 2 (y the edge's, where the boundary has it). The
// after-step treatment puts it on the edge (no event, no volume: the boundary had it there,
// its Phi and every other node as they were), and from then on it is held. Held from the
// arrival on instead, the hold's DPhi/Dt entered the ABM4 corrector of the step in which the
// contact arrived, which ended short of the edge (survival run Hs 0.11 m, Tp 1.4 s, 217.37 s).
TEST(WaterlineEdges, ContactReachingTheDeckEdgeIsHeldFromTheNextStep) {
  const BoxTank bt;
  const Tank tank(bt.o, bt.hulls);
  const double g = bt.o.fluid.gravity;
  int e;
  FreeSurfaceState s = risingTo(tank, {0.8, 0.2 - 0.0015}, e);
  for (int j = 0; j < s.size(); ++j) s.phi(j) = 0.5 * s.y(j);
  const int n = s.size();
  TankEvaluation ev;
  tank.evaluate(0.0, s, {at(1.0)}, ev);
  const Vec p = ev.mesh.position(ev.mesh.node(ev.fsPieces[0], 0));
  EXPECT_EQ(p, Vec(0.8, 0.2));  // the boundary's waterline point: the edge
  const Vec u = ev.u_fs.row(e).transpose();
  EXPECT_GT(u.y(), 0.1);
  EXPECT_EQ(ev.dstate(e), u.x());
  EXPECT_EQ(ev.dstate(n + e), u.y());
  EXPECT_NEAR(ev.dstate(2 * n + e), -g * 0.2 + 0.5 * u.squaredNorm(), 1e-12);

  const FreeSurfaceState before = s;
  EventList events;
  EXPECT_EQ(treatWaterlines(tank, 1.0, s, {at(1.0)}, events), 1);
  // The boundary had the contact at the edge, the flow at its foot 1.5 mm down the face: the
  // area between them (the snap's, ~ 1/2 1.5 mm x 2 cm) is booked with the move, against the
  // area of the state before as a tank with h / 8 under 1.5 mm has it (the contact at its
  // foot; the same surface nodes, the hull's straight edges).
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, EventKind::WaterlineRepair);
  TankOptions fine = bt.o;
  fine.mesh.body_spacing = 0.008;
  const Tank atFoot(fine, bt.hulls);
  EXPECT_NEAR(events[0].volume, meshArea(atFoot, before) - meshArea(tank, s), 1e-14);
  EXPECT_LT(events[0].volume, -0.5 * 0.5 * 0.0015 * 0.02);  // area gained
  EXPECT_GT(events[0].volume, -2.0 * 0.5 * 0.0015 * 0.02);
  EXPECT_EQ(s.x(e), 0.8);
  EXPECT_EQ(s.y(e), 0.2);
  EXPECT_EQ(s.phi(e), before.phi(e));
  for (int j = 0; j < n; ++j)
    if (j != e) EXPECT_TRUE(s.x(j) == before.x(j) && s.y(j) == before.y(j) && s.phi(j) == before.phi(j)) << j;
  EXPECT_NEAR(meshArea(tank, s), meshArea(tank, before), 1e-15);

  tank.evaluate(0.0, s, {at(1.0)}, ev);
  EXPECT_EQ(ev.dstate(e), 0.0);
  EXPECT_EQ(ev.dstate(n + e), 0.0);
  EventList none;
  EXPECT_EQ(treatWaterlines(tank, 1.0, s, {at(1.0)}, none), 0);  // at the edge: nothing more to do
}
