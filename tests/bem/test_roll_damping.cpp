// A section's quantities for Ikeda's method (nwt/bem/roll_damping.h) by hand and by brute
// force, and the roll terms of the seed's hull (hard chines: the barge formula at its chines)
// and of a circle (the round-bilge formula) against the analytic functions.
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bem/roll_damping.h"

namespace nb = nwt::bem;
namespace an = nwt::bem::analytic;

namespace {

constexpr double kPi = 3.14159265358979323846;

nb::HullSection seedHull() {
  return nb::HullSection::polygon({{0.0, -0.492}, {0.3, -0.432}, {0.225, -0.1}, {0.225, 0.2}, {-0.225, 0.2},
                                   {-0.225, -0.1}, {-0.3, -0.432}},
                                  9);
}

// The seed's hull (docs/catamaran.md): A = 0.2373 m^2, centre of buoyancy y = -0.244954 m,
// B = 0.45 m, d = 0.492 m; wetted girth 2 (0.1 + |(0.075, 0.332)| + |(0.3, 0.06)|); chines
// 0.6 m apart, 0.432 m deep; G = (-0.006, -0.304): OG = 0.304 m. The mean distance of the
// girth from G against a midpoint sum over 2e5 pieces.
TEST(RollDampingSection, SeedHullByHandAndBruteForce) {
  const Eigen::Vector2d G(-0.006, -0.304);
  const nb::RollDampingSection s = nb::calcRollDampingSection(seedHull(), 0.0, G);
  EXPECT_NEAR(s.area, 0.2373, 1e-14);
  EXPECT_NEAR(s.centroid_y, -0.244954, 5e-7);
  EXPECT_NEAR(s.beam, 0.45, 1e-14);
  EXPECT_NEAR(s.draft, 0.492, 1e-14);
  EXPECT_NEAR(s.sigma, 0.2373 / (0.45 * 0.492), 1e-13);
  EXPECT_NEAR(s.OG, 0.304, 1e-15);
  const double girth = 2.0 * (0.1 + std::hypot(0.075, 0.332) + std::hypot(0.3, 0.06));
  EXPECT_NEAR(s.girth, girth, 1e-14);
  EXPECT_NEAR(s.corner_beam, 0.6, 1e-15);
  EXPECT_NEAR(s.corner_depth, 0.432, 1e-15);
  const std::vector<Eigen::Vector2d> path = {{0.225, 0.0},  {0.225, -0.1},  {0.3, -0.432}, {0.0, -0.492},
                                             {-0.3, -0.432}, {-0.225, -0.1}, {-0.225, 0.0}};
  double sum = 0.0, len = 0.0;
  const int n = 200000;
  for (size_t e = 0; e + 1 < path.size(); ++e) {
    const Eigen::Vector2d a = path[e], b = path[e + 1];
    for (int i = 0; i < n; ++i) sum += (a + (i + 0.5) / n * (b - a) - G).norm() * (b - a).norm() / n;
    len += (b - a).norm();
  }
  EXPECT_NEAR(s.mean_radius, sum / len, 1e-9);
}

// A circle of radius 0.5 m centred on the waterline: B = 1, d = 0.5, sigma = pi/4, girth pi/2,
// about its centre a mean radius of 0.5 m (the 4096-gon: within 4e-7).
TEST(RollDampingSection, HalfImmersedCircle) {
  const nb::RollDampingSection s =
      nb::calcRollDampingSection(nb::HullSection::circle(0.5, 9), 0.0, Eigen::Vector2d(0, 0));
  EXPECT_NEAR(s.beam, 1.0, 1e-12);
  EXPECT_NEAR(s.draft, 0.5, 1e-12);
  EXPECT_NEAR(s.sigma, kPi / 4.0, 4e-7);
  EXPECT_NEAR(s.girth, 0.5 * kPi, 4e-7);
  EXPECT_NEAR(s.mean_radius, 0.5, 4e-7);
  EXPECT_EQ(s.corner_beam, 0.0);
  EXPECT_THROW(nb::calcRollDampingSection(nb::HullSection::circle(0.5, 9), 0.6, Eigen::Vector2d(0, 0)),
               nwt::InputError);  // entirely below the level
  EXPECT_THROW(nb::calcRollDampingSection(seedHull(), -0.6, Eigen::Vector2d(0, 0)), nwt::InputError);  // dry
}

// The seed's hull has sharp chines: the barge formula at them, C_R = 1.5 (H0^2 + 1 - OG/d)
// (H0^2 + (1 - OG/d)^2) with H0 = 0.3 / 0.432, OG/d = 0.304 / 0.432, and B2 = rho d^4 C_R / 2 with
// d = 0.432 m; Kato's terms are katoFriction's for the section's girth and mean radius. A
// bilge radius turns it into the round-bilge formula of the waterline section.
TEST(IkedaRollDamping, SeedHullIsABargeAtItsChines) {
  nb::IkedaRollDampingOptions o;
  o.frequency = 2.95;
  const Eigen::Vector2d G(-0.006, -0.304);
  const nb::IkedaRollDamping r = nb::calcIkedaRollDamping(seedHull(), 0.0, G, o);
  EXPECT_EQ(r.eddy_method, "barge");
  const double H0 = 0.3 / 0.432, og = 0.304 / 0.432;
  const double CR = 1.5 * (H0 * H0 + 1 - og) * (H0 * H0 + (1 - og) * (1 - og));
  EXPECT_NEAR(r.C_R, CR, 1e-13);
  EXPECT_NEAR(r.eddy_B2, 0.5 * 1000.0 * std::pow(0.432, 4) * CR, 1e-11);
  const an::KatoFriction k = an::katoFriction(1000.0, 1e-6, r.section.girth, r.section.mean_radius, 2.95, 0.1);
  EXPECT_DOUBLE_EQ(r.B1(), k.B1);
  EXPECT_DOUBLE_EQ(r.B2(), r.eddy_B2 + k.B2);
  std::printf("  seed hull: C_R %.4f, eddy B2 %.4f N m s^2/rad^2, Kato B1 %.4f N m s/rad, B2 %.4f\n", r.C_R, r.eddy_B2,
              r.B1(), k.B2);
  o.bilge_radius = 0.05;
  const nb::IkedaRollDamping rb = nb::calcIkedaRollDamping(seedHull(), 0.0, G, o);
  EXPECT_EQ(rb.eddy_method, "round_bilge");
  EXPECT_NEAR(rb.C_R, an::ikedaRoundBilgeEddy(0.45, 0.492, r.section.sigma, 0.05, 0.304).C_R, 1e-12);
}

// A circle rolling about its centre on the waterline sheds (nearly) no eddies: the round-bilge
// formula with R = r gives C_R within 1 % of the barge value of its box; errors are scoped.
TEST(IkedaRollDamping, CircleUsesTheRoundBilgeFormula) {
  nb::IkedaRollDampingOptions o;
  o.frequency = 3.0;
  const nb::IkedaRollDamping r =
      nb::calcIkedaRollDamping(nb::HullSection::circle(0.5, 9), 0.0, Eigen::Vector2d(0, 0), o);
  EXPECT_EQ(r.eddy_method, "round_bilge");
  ASSERT_TRUE(r.round_bilge);
  EXPECT_NEAR(r.round_bilge->lewis.a1, 0.0, 1e-5);
  EXPECT_LT(r.C_R, 0.01 * an::ikedaBargeEddy(1.0, 0.5, 0.0));
  o.frequency = 0.0;
  try {
    nb::calcIkedaRollDamping(nb::HullSection::circle(0.5, 9), 0.0, Eigen::Vector2d(0, 0), o);
    FAIL() << "a zero frequency was accepted";
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), "damping.frequency");
  }
}

}  // namespace
