// A tank with a piecewise-linear bottom profile (tank.bottom, issue 16): the
// still volume and potential by hand, a still tank with a bar stays still, a flat
// profile of collinear points is today's flat tank, and every bad input throws.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "nwt/bem/error.h"
#include "nwt/bem/tank/simulation.h"
#include "nwt/bem/tank/tank.h"

using namespace nwt::bem;

namespace {
constexpr double kRho = 1000.0, kG = 9.81;

// A 6 m tank, 1 m deep at the flap, with a bar rising to 0.5 m depth:
// [[0, 1], [2, 1], [3, 0.5], [4, 0.5], [6, 1]].
TankOptions barTank() {
  TankOptions o;
  o.tank.length = 6.0;
  o.tank.depth = 1.0;
  o.tank.bottom = {{0, 1.0}, {2, 1.0}, {3, 0.5}, {4, 0.5}, {6, 1.0}};
  o.wavemaker.hinge_height = 0.2;
  o.mesh.free_surface_spacing = 0.1;
  o.mesh.wall_spacing = 0.1;
  o.mesh.bottom_spacing = 0.15;
  o.time.dt = 0.05;
  return o;
}

// The InputError's key when building `o` (with `hulls` at `bodies`), "" if none.
std::string errorKey(const TankOptions& o, std::vector<HullSection> hulls = {}, std::vector<BodyState> bodies = {}) {
  try {
    Tank t(o, std::move(hulls));
    t.initialState(bodies);
  } catch (const nwt::InputError& e) {
    return e.key();
  }
  return "";
}
}  // namespace

// Hand-computable: int d dx = 2 + 0.75 + 0.5 + 1.5 = 4.75 m^2 and
// int d^2 dx = 2 + 1.75/3 + 0.25 + 2 * 1.75/3 = 4 m^3, so the still potential is
// -rho g 4 / 2 [J/m]. The mesh's own area and first moment of the still tank agree
// to round-off (the bottom pieces are straight), so calcMeasurements() reads 0 potential.
TEST(TankBottom, StillVolumeAndPotentialOfATrapezoidBar) {
  const Tank tank(barTank());
  EXPECT_NEAR(tank.getStillVolume(), 4.75, 1e-14);
  EXPECT_NEAR(tank.getStillPotential(), -kRho * kG * 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(tank.calcDepth(2.5), 0.75);
  EXPECT_DOUBLE_EQ(tank.calcDepth(5.0), 0.75);
  TankEvaluation ev;
  tank.evaluate(0.0, tank.initialState(), ev);
  const TankMeasurements m = tank.calcMeasurements(ev);
  EXPECT_NEAR(m.volume, 4.75, 1e-12);
  EXPECT_NEAR(m.potential, 0.0, 1e-9);
}

// The mesh: one bottom piece per linear piece (corners at the 3 kinks), node spacing
// at most mesh.bottom_spacing on each, the far wall from the last depth up.
TEST(TankBottom, OnePiecePerLinearPieceWithSpacingUnderTheLimit) {
  const TankOptions o = barTank();
  const Tank tank(o);
  ASSERT_EQ(tank.getBottomCorners().size(), 5u);
  TankEvaluation ev;
  tank.evaluate(0.0, tank.initialState(), ev);
  const BoundaryMesh& m = ev.mesh;
  int bottoms = 0;
  for (int k = 0; k < m.numPieces(); ++k) {
    if (m.piece(k).kind != PieceKind::Bottom) continue;
    const auto& p = m.piece(k).p;
    EXPECT_EQ(p.front(), tank.getBottomCorners()[bottoms]);
    EXPECT_EQ(p.back(), tank.getBottomCorners()[bottoms + 1]);
    for (size_t j = 1; j < p.size(); ++j) EXPECT_LE((p[j] - p[j - 1]).norm(), o.mesh.bottom_spacing + 1e-12);
    ++bottoms;
  }
  EXPECT_EQ(bottoms, 4);
  EXPECT_EQ(m.piece(bottoms).kind, PieceKind::Wall);
  EXPECT_EQ(m.piece(bottoms).p.front(), Eigen::Vector2d(6.0, -1.0));
}

// A flat profile of 3 collinear points has no kink: the same mesh as the flat tank,
// and the same evaluation bit for bit, here of a surface that is not still.
TEST(TankBottom, CollinearPointsAreTheFlatTank) {
  TankOptions flat = barTank();
  flat.tank.bottom.clear();
  TankOptions three = flat;
  three.tank.bottom = {{0, 1.0}, {2.5, 1.0}, {6, 1.0}};
  const Tank a(flat), b(three);
  EXPECT_EQ(b.getBottomCorners().size(), 2u);
  FreeSurfaceState s = a.initialState();
  for (int j = 0; j < s.size(); ++j) {
    s.y(j) = 0.02 * std::cos(M_PI * s.x(j) / 6.0);
    s.phi(j) = 0.01 * std::sin(2.0 * M_PI * s.x(j) / 6.0);
  }
  TankEvaluation ea, eb;
  a.evaluate(0.3, s, ea);
  b.evaluate(0.3, s, eb);
  ASSERT_EQ(ea.mesh.numNodes(), eb.mesh.numNodes());
  EXPECT_EQ((ea.phin - eb.phin).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((ea.dstate - eb.dstate).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a.getStillPotential(), b.getStillPotential());
}

// Invariant: still water over the bar stays still (velocities at round-off), the
// volume is the hand value throughout.
TEST(TankBottom, StillTankWithABarStaysStill) {
  const TankOptions o = barTank();
  const Tank tank(o);
  TankSimulation sim(tank);
  double maxU = 0.0, maxVolErr = 0.0;
  for (int i = 0; i < 20; ++i) {
    sim.step();
    const TankEvaluation& ev = sim.current();
    maxU = std::max(maxU, ev.u_fs.cwiseAbs().maxCoeff());
    maxVolErr = std::max(maxVolErr, std::abs(tank.calcMeasurements(ev).volume - 4.75));
  }
  EXPECT_LT(maxU, 1e-12);
  EXPECT_LT(maxVolErr, 1e-12);
}

// A piston's foot slides along the level first piece (its kink beyond the reach).
TEST(TankBottom, PistonFootSlidesOnTheFirstPiece) {
  TankOptions o = barTank();
  o.wavemaker.type = WavemakerType::Piston;
  o.wavemaker.hinge_height = 0.0;
  o.wavemaker.amplitude = 0.05;
  o.wavemaker.frequency = 0.5;
  o.wavemaker.ramp = 0.0;
  const Tank tank(o);
  TankEvaluation ev;
  tank.evaluate(0.5, tank.initialState(), ev);  // X = 0.05 sin(pi / 2) = 0.05 m
  const auto& p = ev.mesh.piece(0).p;
  EXPECT_NEAR(p.front().x(), 0.05, 1e-12);
  EXPECT_EQ(p.back(), Eigen::Vector2d(2.0, -1.0));
}

// Bad input: every rule names its key.
TEST(TankBottom, BadProfilesThrowWithTheirKey) {
  auto with = [](std::vector<BottomPoint> b) {
    TankOptions o = barTank();
    o.tank.bottom = std::move(b);
    return o;
  };
  EXPECT_EQ(errorKey(with({{0, 1.0}})), "tank.bottom");                                   // one point
  EXPECT_EQ(errorKey(with({{0, 1.0}, {3, 0.5}, {2, 0.5}, {6, 1.0}})), "tank.bottom.2");   // x not increasing
  EXPECT_EQ(errorKey(with({{0.1, 1.0}, {6, 1.0}})), "tank.bottom.0");                     // not from 0
  EXPECT_EQ(errorKey(with({{0, 1.0}, {5, 1.0}})), "tank.bottom.1");                       // not to tank.length
  EXPECT_EQ(errorKey(with({{0, 1.0}, {3, 0.0}, {6, 1.0}})), "tank.bottom.1");             // depth 0
  EXPECT_EQ(errorKey(with({{0, 1.0}, {3, -0.1}, {6, 1.0}})), "tank.bottom.1");            // above the still water
  EXPECT_EQ(errorKey(with({{0, 0.9}, {6, 1.0}})), "tank.depth");                          // tank.depth != first depth
  TankOptions piston = barTank();
  piston.wavemaker.type = WavemakerType::Piston;
  piston.wavemaker.hinge_height = 0.0;
  piston.wavemaker.amplitude = 1.9;  // reaches the kink at x = 2 m (with the spacing)
  EXPECT_EQ(errorKey(piston), "tank.bottom");
  piston.wavemaker.amplitude = 0.05;
  piston.tank.bottom[1].depth = 0.9;  // first piece sloped under the piston
  EXPECT_EQ(errorKey(piston), "tank.bottom.1");
  TankOptions standing = barTank();
  standing.initial.type = InitialSurface::StandingWave;
  standing.initial.amplitude = 0.01;
  EXPECT_EQ(errorKey(standing), "tank.bottom");
  TankOptions shallowGauge = barTank();
  shallowGauge.tank.bottom = {{0, 1.0}, {3, 0.05}, {6, 1.0}};
  shallowGauge.gauges = {{1.0}, {3.0}};  // 0.05 m < 0.15 m elements
  EXPECT_EQ(errorKey(shallowGauge), "gauges.1.x");
  EXPECT_EQ(errorKey(barTank()), "");
}

// A body over the bar: clear at 0.3 m draft, touching at 0.6 m (polygon) or a circle
// of radius 0.55 m; the same box over the 1 m deep part is clear.
TEST(TankBottom, BodyTouchingTheBarThrows) {
  auto box = [](double D) { return HullSection::polygon({{-0.2, -D}, {0.2, -D}, {0.2, 0.2}, {-0.2, 0.2}}, 6); };
  BodyState over;
  over.p_WB = {3.5, 0.0};
  EXPECT_EQ(errorKey(barTank(), {box(0.3)}, {over}), "");
  EXPECT_EQ(errorKey(barTank(), {box(0.6)}, {over}), "bodies.0");
  BodyState deep;
  deep.p_WB = {1.0, 0.0};
  EXPECT_EQ(errorKey(barTank(), {box(0.6)}, {deep}), "");
  // a wide box whose keel vertices clear a triangular bar but whose keel edge the
  // bar's crest (x = 3 m, y = -0.4 m) pierces: keel at -0.45 m, bed at -0.5 m under its ends
  TankOptions peak = barTank();
  peak.tank.bottom = {{0, 1.0}, {3, 0.4}, {6, 1.0}};
  BodyState mid;
  mid.p_WB = {3.0, 0.0};
  const auto wide = HullSection::polygon({{-0.5, -0.45}, {0.5, -0.45}, {0.5, 0.2}, {-0.5, 0.2}}, 6);
  EXPECT_EQ(errorKey(peak, {wide}, {mid}), "bodies.0");
  mid.p_WB = {3.0, 0.1};  // keel at -0.35 m: clear
  EXPECT_EQ(errorKey(peak, {wide}, {mid}), "");
  EXPECT_EQ(errorKey(barTank(), {HullSection::circle(0.55, 12)}, {over}), "bodies.0");
  EXPECT_EQ(errorKey(barTank(), {HullSection::circle(0.45, 12)}, {over}), "");
}
