// The hydrostatic stiffness of a section (nwt/bem/hydrostatics.h) against rho g b (heave) and
// rho g (b^3 / 12 + A (y_B - y_G)) = rho g A GM (roll) for a box, the seed's hull (also heeled:
// wall-sided, rho g b / cos theta) and a half-immersed circle about its centre (neutral).
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bem/hydrostatics.h"
#include "nwt/bem/roll_damping.h"

namespace nb = nwt::bem;

namespace {

constexpr double kRhoG = 1000.0 * 9.81;

TEST(HydrostaticStiffness, BoxSeedHullAndCircle) {
  // Box 0.4 m wide, 0.2 m draft, G 0.05 m below the waterline: K44 = rho g (0.4^3/12 + 0.08 (-0.1 + 0.05)).
  const nb::HullSection box = nb::HullSection::polygon({{-0.2, -0.2}, {0.2, -0.2}, {0.2, 0.3}, {-0.2, 0.3}}, 9);
  const nb::HydrostaticStiffness b = nb::calcHydrostaticStiffness(box, {}, {0.0, -0.05}, 1000.0, 9.81);
  EXPECT_NEAR(b.heave, kRhoG * 0.4, 1e-6 * kRhoG * 0.4);
  EXPECT_NEAR(b.roll, kRhoG * (0.064 / 12.0 - 0.004), 1e-6 * kRhoG * 0.064 / 12.0);
  // The seed's hull (docs/catamaran.md: 4414.5 N/m, 211.9 N m/rad).
  const nb::HullSection seed = nb::HullSection::polygon({{0.0, -0.492}, {0.3, -0.432}, {0.225, -0.1}, {0.225, 0.2},
                                                         {-0.225, 0.2}, {-0.225, -0.1}, {-0.3, -0.432}},
                                                        9);
  const Eigen::Vector2d G(-0.006, -0.304);
  const double yB = nb::calcRollDampingSection(seed, 0.0, G).centroid_y;
  const nb::HydrostaticStiffness s = nb::calcHydrostaticStiffness(seed, {}, G, 1000.0, 9.81);
  EXPECT_NEAR(s.heave, 4414.5, 1e-6 * 4414.5);
  EXPECT_NEAR(s.roll, kRhoG * (std::pow(0.45, 3) / 12.0 + 0.2373 * (yB - G.y())), 1e-6 * 211.9);
  EXPECT_NEAR(s.roll, 211.9, 0.1);
  nb::BodyState heeled;
  heeled.theta = 0.065755;
  EXPECT_NEAR(nb::calcHydrostaticStiffness(seed, heeled, G, 1000.0, 9.81).heave, 4414.5 / std::cos(0.065755),
              1e-6 * 4414.5);
  // A half-immersed circle about its centre: b^3/12 = A (y_G - y_B) exactly, K44 = 0 (720-gon).
  const nb::HydrostaticStiffness c =
      nb::calcHydrostaticStiffness(nb::HullSection::circle(0.5, 9), {}, {0.0, 0.0}, 1000.0, 9.81);
  EXPECT_LT(std::abs(c.roll), 1e-4 * kRhoG / 12.0);
  nb::BodyState dry;
  dry.p_WB = {0.0, 2.0};
  EXPECT_THROW(nb::calcHydrostaticStiffness(seed, dry, G, 1000.0, 9.81), nwt::InputError);
}

}  // namespace
