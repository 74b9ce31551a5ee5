// A hull on a model-test rig (rig.h): every subset of the three planar motions builds
// the mobilizers it names, keeps the held motions, moves A along the free ones; the
// dynamics and the rig's reaction by hand (a pendulum about the axle, a hull with a sway
// carriage); the offsets and the bad inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bodies/dry_modes.h"
#include "nwt/bodies/rig.h"
#include "simbody_model.h"

namespace nb = nwt::bodies;
using SimTK::Vec2;
using SimTK::Vec3;

namespace {

using nwt_test::Model;
constexpr double kG = 9.81;

nb::RigOptions rig(bool sway, bool heave, bool roll, Vec2 axis = Vec2(0, 0), double M = 0.0) {
  nb::RigOptions o;
  o.sway = sway, o.heave = heave, o.roll = roll;
  o.axis_B = axis;
  o.sway_mass = M;
  return o;
}

double theta(const SimTK::State& s, const SimTK::MobilizedBody& b) {
  const SimTK::Mat33 R = b.getBodyRotation(s);
  return std::atan2(R(1, 0), R(0, 0));
}

}  // namespace

// Each of the 7 subsets: nq = nu = the number of free motions; the rest pose is the
// given one; each free coordinate moves A by itself (sway: x, heave: y) or turns B
// about A (roll), and the held ones stay.
TEST(Rig, EverySubsetHoldsWhatItShouldAndMovesTheRest) {
  const Vec2 p0(3.0, -0.05), com(0.01, -0.1), axis(0.05, 0.2);
  const double th0 = 0.1;
  for (int mask = 1; mask < 8; ++mask) {
    const bool sw = mask & 1, hv = mask & 2, rl = mask & 4;
    Model m;
    const nb::Rig r = nb::addRigHull(m.matter, 40.0, 0.7, com, p0, th0, rig(sw, hv, rl, axis));
    SimTK::State s = m.system.realizeTopology();
    m.system.realize(s, SimTK::Stage::Position);
    const std::string tag = "mask " + std::to_string(mask);
    ASSERT_EQ(s.getNQ(), int(sw) + int(hv) + int(rl)) << tag;
    ASSERT_EQ(s.getNU(), s.getNQ()) << tag;
    EXPECT_NEAR((r.hull.getBodyOriginLocation(s) - Vec3(p0[0], p0[1], 0)).norm(), 0.0, 1e-14) << tag;
    EXPECT_NEAR(theta(s, r.hull), th0, 1e-14) << tag;
    const Vec3 A0 = r.hull.findStationLocationInGround(s, Vec3(axis[0], axis[1], 0));
    if (mask == 7) {
      EXPECT_TRUE(SimTK::MobilizedBody::Planar::isInstanceOf(r.hull)) << tag;
      continue;
    }
    nb::addRigOffsets(s, r, Vec3(sw ? 0.02 : 0, hv ? -0.03 : 0, rl ? 0.2 : 0));
    m.system.realize(s, SimTK::Stage::Position);
    const Vec3 A = r.hull.findStationLocationInGround(s, Vec3(axis[0], axis[1], 0));
    EXPECT_NEAR(A[0] - A0[0], sw ? 0.02 : 0.0, 1e-14) << tag;
    EXPECT_NEAR(A[1] - A0[1], hv ? -0.03 : 0.0, 1e-14) << tag;
    EXPECT_NEAR(theta(s, r.hull), th0 + (rl ? 0.2 : 0.0), 1e-14) << tag;
    EXPECT_EQ(SimTK::MobilizedBody::Pin::isInstanceOf(r.hull), rl) << tag;
    // A held motion refuses an offset.
    EXPECT_THROW(nb::addRigOffsets(s, r, Vec3(sw ? 0 : 0.01, hv ? 0 : 0.01, rl ? 0 : 0.01)), nwt::InputError) << tag;
  }
}

// Roll alone about an axle A a distance l above G: a compound pendulum, with gravity only.
// Its period 2 pi sqrt(I_A / (m g l)), I_A = I_G + m l^2 (small amplitude: 0.01 rad, the
// amplitude correction phi0^2/16 = 6e-6 is below the tolerance 1e-5); at rest the rig
// carries the weight: [0, m g, 0] at A.
TEST(Rig, RollAboutAnAxleIsACompoundPendulum) {
  const double m = 40.0, I = 0.7, l = 0.25;
  Model md;
  SimTK::Force::Gravity(md.forces, md.matter, -SimTK::YAxis, kG);
  const nb::Rig r = nb::addRigHull(md.matter, m, I, Vec2(0, -0.1), Vec2(2, 0), 0.0, rig(false, false, true, Vec2(0, -0.1 + l)));
  SimTK::State s = md.system.realizeTopology();
  md.system.realize(s, SimTK::Stage::Acceleration);
  const Vec3 R0 = nb::calcRigReaction(s, r);
  EXPECT_NEAR(R0[0], 0.0, 1e-10);
  EXPECT_NEAR(R0[1], m * kG, 1e-10);
  EXPECT_NEAR(R0[2], 0.0, 1e-10);
  nb::addRigOffsets(s, r, Vec3(0, 0, 0.01));
  SimTK::RungeKuttaMersonIntegrator integ(md.system);
  integ.setAccuracy(1e-10);
  SimTK::TimeStepper ts(md.system, integ);
  ts.initialize(s);
  // The first upward zero crossing of the roll rate after t = 0: half a period.
  double tPrev = 0, wPrev = 0, half = 0;
  for (int i = 1; i <= 4000 && half == 0; ++i) {
    ts.stepTo(i * 1e-3);
    const SimTK::State& si = integ.getState();
    const double w = si.getU()[0];
    if (i > 1 && wPrev < 0 && w >= 0) half = tPrev + (si.getTime() - tPrev) * (-wPrev) / (w - wPrev);
    tPrev = si.getTime(), wPrev = w;
  }
  const double T = 2 * M_PI * std::sqrt((I + m * l * l) / (m * kG * l));
  EXPECT_NEAR(2 * half / T, 1.0, 1e-5);
}

// Sway alone with a carriage of mass M and a horizontal force F at A: a = F / (m + M),
// the rig's force on the hull rx = -M a (it drives the carriage), ry = m g (no heave),
// and rmz what holds the roll about A: G is at (0.03, -0.1) m from A, so gravity turns it
// by -0.03 m g and the acceleration needs r_AG x m a = 0.1 m a: rmz = 0.03 m g + 0.1 m a.
// With sway and heave and a carriage, heave does not carry M: a_y = F_y / m.
TEST(Rig, SwayCarriageMovesInSwayOnly) {
  const double m = 40.0, M = 15.0, F = 12.0;
  {
    Model md;
    SimTK::Force::Gravity(md.forces, md.matter, -SimTK::YAxis, kG);
    const nb::Rig r = nb::addRigHull(md.matter, m, 0.7, Vec2(0.03, -0.1), Vec2(2, 0), 0.0, rig(true, false, false, Vec2(0, 0), M));
    SimTK::Force::ConstantForce(md.forces, r.hull, Vec3(0), Vec3(F, 0, 0));
    SimTK::State s = md.system.realizeTopology();
    md.system.realize(s, SimTK::Stage::Acceleration);
    ASSERT_EQ(s.getNU(), 1);
    const double a = s.getUDot()[0];
    EXPECT_NEAR(a, F / (m + M), 1e-12);
    const Vec3 R = nb::calcRigReaction(s, r);
    EXPECT_NEAR(R[0], -M * a, 1e-10);
    EXPECT_NEAR(R[1], m * kG, 1e-10);
    EXPECT_NEAR(R[2], 0.03 * m * kG + 0.1 * m * a, 1e-10);
  }
  {
    Model md;
    const nb::Rig r = nb::addRigHull(md.matter, m, 0.7, Vec2(0.03, -0.1), Vec2(2, 0), 0.0, rig(true, true, false, Vec2(0, 0), M));
    SimTK::Force::ConstantForce(md.forces, r.hull, Vec3(0), Vec3(F, F, 0));
    SimTK::State s = md.system.realizeTopology();
    md.system.realize(s, SimTK::Stage::Acceleration);
    const SimTK::SpatialVec A = r.hull.getBodyAcceleration(s);
    EXPECT_NEAR(A[1][0], F / (m + M), 1e-12);
    EXPECT_NEAR(A[1][1], F / m, 1e-12);
    EXPECT_NEAR(A[0][2], 0.0, 1e-14);
    EXPECT_NEAR(nb::calcRigReaction(s, r)[1], 0.0, 1e-10);  // heave is free: no vertical rig force
  }
}

// The dry structure's modes: one rigid (zero) mode per free motion.
TEST(Rig, DryModesCountTheFreeMotions) {
  for (int mask = 1; mask < 8; ++mask) {
    Model md;
    nb::addRigHull(md.matter, 40.0, 0.7, Vec2(0, -0.1), Vec2(2, 0), 0.0, rig(mask & 1, mask & 2, mask & 4, Vec2(0, 0), mask & 1 ? 5.0 : 0.0));
    const SimTK::State s = md.system.realizeTopology();
    const std::vector<double> f = nb::calcDryModes(md.system, s);
    EXPECT_EQ(f.size(), size_t(bool(mask & 1) + bool(mask & 2) + bool(mask & 4))) << mask;
    for (double fi : f) EXPECT_EQ(fi, 0.0);
  }
}

TEST(Rig, BadOptionsAreRefused) {
  Model md;
  EXPECT_THROW(nb::addRigHull(md.matter, 40, 0.7, Vec2(0, 0), Vec2(2, 0), 0, rig(false, false, false)), nwt::InputError);
  EXPECT_THROW(nb::addRigHull(md.matter, 40, 0.7, Vec2(0, 0), Vec2(2, 0), 0, rig(true, true, true, Vec2(0, 0), -1)),
               nwt::InputError);
  EXPECT_THROW(nb::addRigHull(md.matter, 40, 0.7, Vec2(0, 0), Vec2(2, 0), 0, rig(false, true, true, Vec2(0, 0), 3)),
               nwt::InputError);
  EXPECT_THROW(nb::addRigHull(md.matter, 40, 0.7, Vec2(0, 0), Vec2(2, 0), 0, rig(false, true, true, Vec2(NAN, 0))),
               nwt::InputError);
}
