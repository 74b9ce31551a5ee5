// Static equilibrium (coupling/statics.h): a box with its centre of mass off the
// centreline heels to the angle hydrostatics gives by hand (small angles: the
// metacentric formula; moderate: the wall-sided formula; past deck immersion: a
// brute-force strip integration of the heeled box with bisection, independent of
// HullSection::calcSubmerged), and the failures are named.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "nwt/bem/error.h"
#include "nwt/bodies/beam_builder.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/coupling/statics.h"

namespace {

using nwt::coupling::StaticsHull;

constexpr double kRho = 1000.0, kG = 9.81;
constexpr double kHalfBeam = 0.3, kBottom = -0.4;  // [m] in the box frame B
constexpr double kDraft = 0.3;                    // [m] upright
constexpr double kMass = 2 * kHalfBeam * kDraft * kRho;  // 180 kg/m
constexpr double kYG = -0.25;                     // [m] KG = 0.15 m

nwt::bem::HullSection box(double top) {
  return nwt::bem::HullSection::polygon({{-kHalfBeam, kBottom}, {kHalfBeam, kBottom}, {kHalfBeam, top}, {-kHalfBeam, top}}, 9);
}

/// The box on a Planar with gravity, released 0.05 m low and 0.1 rad off; statics.
nwt::coupling::StaticsResult solveBox(double top, double d, double mass = kMass) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const SimTK::MobilizedBody hull = nwt::bodies::addFreeHull(matter, mass, 5.0, {d, kYG}, {2.0, 0.05}, -0.1);
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, kG);
  SimTK::State s = system.realizeTopology();
  nwt::bem::BodyState given;
  given.p_WB = {2.0, 0.05};
  given.theta = -0.1;
  return nwt::coupling::solveStatics(system, s, {{hull, box(top), "box", given}}, {kRho, kG});
}

// Metacentric quantities of the upright box: KB = T/2, BM = B^2/(12 T), KG.
const double kKB = kDraft / 2, kBM = 4 * kHalfBeam * kHalfBeam / (12 * kDraft), kKG = kYG - kBottom;
const double kGM = kKB + kBM - kKG;  // 0.1 m

/// Wall-sided box (exact while the deck edge is dry and the bottom corner wet): the
/// moment balance d = tan(phi) (GM + BM tan^2(phi) / 2), phi the heel magnitude.
double wallSidedHeel(double d) {
  double t = d / kGM;
  for (int i = 0; i < 50; ++i) t -= (t * (kGM + 0.5 * kBM * t * t) - d) / (kGM + 1.5 * kBM * t * t);
  return std::atan(t);
}

/// Brute force: area and centroid (in B) of the box part below y_W = 0 at heel theta
/// and origin height y0, by 10000 midpoint strips in B's x.
void strips(double top, double theta, double y0, double& area, double& xc, double& yc) {
  const int n = 10000;
  const double dx = 2 * kHalfBeam / n;
  area = xc = yc = 0;
  for (int i = 0; i < n; ++i) {
    const double x = -kHalfBeam + (i + 0.5) * dx;
    const double yw = std::clamp((-y0 - x * std::sin(theta)) / std::cos(theta), kBottom, top);
    const double len = yw - kBottom;
    area += len * dx;
    xc += x * len * dx;
    yc += 0.5 * (yw + kBottom) * len * dx;
  }
  xc /= area;
  yc /= area;
}

double bisect(const std::function<double(double)>& g, double a, double b) {
  double ga = g(a);
  for (int i = 0; i < 50; ++i) {
    const double m = 0.5 * (a + b), gm = g(m);
    if ((gm < 0) == (ga < 0)) a = m, ga = gm;
    else b = m;
  }
  return 0.5 * (a + b);
}

/// The heel (rad) of the box with its centre of mass at (d, kYG): for each heel the
/// origin height that floats the mass, then the heel where B is under G.
double bruteForceHeel(double top, double d) {
  auto height = [&](double theta) {
    return bisect([&](double y0) {
      double a, xc, yc;
      strips(top, theta, y0, a, xc, yc);
      return a - kMass / kRho;
    }, -0.5, 0.5);
  };
  return bisect([&](double theta) {
    double a, xc, yc;
    strips(top, theta, height(theta), a, xc, yc);
    const double c = std::cos(theta), s = std::sin(theta);
    return (xc * c - yc * s) - (d * c - kYG * s);  // x_W of B minus x_W of G
  }, -1.2, 0.0);
}

TEST(Statics, UprightBoxFloatsAtItsDraft) {
  const auto r = solveBox(0.2, 0.0);
  ASSERT_EQ(r.bodies.size(), 1u);
  EXPECT_LE(r.residual, 1e-10);
  EXPECT_NEAR(r.bodies[0].heel, 0.0, 1e-10);
  EXPECT_NEAR(r.bodies[0].draft, kDraft, 1e-10);
  EXPECT_NEAR(r.bodies[0].pose.p_WB.x(), 2.0, 1e-15);  // sway held
  EXPECT_NEAR(r.bodies[0].offset.y(), -kBottom - kDraft - 0.05, 1e-10);  // from y = 0.05 m to 0.1 m
  EXPECT_NEAR(r.bodies[0].area, kMass / kRho, 1e-12);
  EXPECT_EQ(r.free_coordinates, 2);
  EXPECT_GT(r.min_stiffness, 0.0);
  EXPECT_LE(r.iterations, 10);
}

// Small heel: phi = d / GM (metacentric formula; the cubic term BM phi^3 / 2 is 5e-11 here).
TEST(Statics, SmallHeelIsTheMetacentricOne) {
  const double d = 1e-4;  // [m]
  const auto r = solveBox(0.2, d);
  EXPECT_LE(r.residual, 1e-10);
  EXPECT_NEAR(r.bodies[0].heel, -d / kGM, 1e-6);
  EXPECT_NEAR(r.bodies[0].heel, -wallSidedHeel(d), 1e-9);
}

// 24 deg: the wall-sided formula is exact for the box (deck edge dry, bottom wet).
TEST(Statics, ModerateHeelIsTheWallSidedOne) {
  const double d = 0.05;
  const auto r = solveBox(0.2, d);
  EXPECT_LE(r.residual, 1e-10);
  EXPECT_GT(std::abs(r.bodies[0].heel), 0.4);
  EXPECT_NEAR(r.bodies[0].heel, -wallSidedHeel(d), 1e-6);
  EXPECT_NEAR(r.bodies[0].heel, bruteForceHeel(0.2, d), 1e-6);
}

// Past deck immersion (freeboard 0.2 m: the deck edge goes under at 33.7 deg).
TEST(Statics, LargeHeelMatchesTheBruteForcePolygonBalance) {
  const double top = kBottom + kDraft + 0.2, d = 0.1;  // deck 0.2 m above the upright waterline
  const auto r = solveBox(top, d);
  const double expected = bruteForceHeel(top, d);
  EXPECT_LE(r.residual, 1e-10);
  EXPECT_GT(std::abs(expected), std::atan(0.2 / 0.3));  // the deck edge is wet
  EXPECT_NEAR(r.bodies[0].heel, expected, 1e-6);
}

// A welded box alone (bodies.N.motion: fixed): the structure has no mobility, nothing
// to solve; the pose stays and its submerged area is reported (issue 31: Simbody's
// residual indexed an empty vector).
TEST(Statics, WeldedBoxAloneHasNoFreeCoordinates) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const SimTK::MobilizedBody hull = nwt::bodies::addFixedHull(matter, kMass, 5.0, {0, kYG}, {2.0, 0.05}, -0.1);
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, kG);
  SimTK::State s = system.realizeTopology();
  nwt::bem::BodyState given;
  given.p_WB = {2.0, 0.05};
  given.theta = -0.1;
  const auto r = nwt::coupling::solveStatics(system, s, {{hull, box(0.2), "box", given}}, {kRho, kG});
  EXPECT_EQ(r.free_coordinates, 0);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_EQ(r.residual, 0.0);
  EXPECT_NEAR(r.bodies[0].pose.p_WB.y(), 0.05, 1e-15);
  EXPECT_NEAR(r.bodies[0].heel, -0.1, 1e-15);
  double a, xc, yc;
  strips(0.2, -0.1, 0.05, a, xc, yc);
  EXPECT_NEAR(r.bodies[0].area, a, 1e-7);
}

TEST(Statics, TooHeavyBoxSinksAndIsNamed) {
  try {
    solveBox(0.2, 0.0, 2 * kHalfBeam * 0.6 * kRho * 1.2);
    FAIL() << "no error";
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), "initial.statics");
    EXPECT_NE(std::string(e.what()).find("`box` sinks"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("last residual"), std::string::npos) << e.what();
  }
}

TEST(Statics, TopHeavyBoxCapsizes) {
  try {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    const SimTK::MobilizedBody hull = nwt::bodies::addFreeHull(matter, kMass, 5.0, {0, 0.1}, {2.0, -0.1 - kBottom});
    SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, kG);
    SimTK::State s = system.realizeTopology();
    nwt::bem::BodyState given;
    given.p_WB = {2.0, -0.1 - kBottom};
    nwt::coupling::solveStatics(system, s, {{hull, box(0.2), "tall", given}}, {kRho, kG});
    FAIL() << "no error";
  } catch (const nwt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("`tall` capsizes"), std::string::npos) << e.what();
  }
}

}  // namespace
