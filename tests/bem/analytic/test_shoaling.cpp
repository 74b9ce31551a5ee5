// Linear shoaling: hand values and limits (the separation: test_reflection.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/analytic/shoaling.h"
#include "nwt/bem/error.h"

using namespace nwt::bem::analytic;

// Hand value: (16 / 1)^(1/4) = 2.
TEST(Shoaling, GreensLawByHand) {
  EXPECT_DOUBLE_EQ(greenLaw(16.0, 1.0), 2.0);
  EXPECT_THROW(greenLaw(0.0, 1.0), nwt::InputError);
}

// Limits: in shallow water (kh = 6e-4 at 4 m) Ks is Green's law to 1e-6 (the
// difference is O((kh)^2)); between two deep depths (kh > 10) cg is the same, Ks = 1
// to 1e-8.
TEST(Shoaling, EnergyFluxCoefficientLimits) {
  const double g = 9.81, omega = 0.001;
  EXPECT_NEAR(shoalingCoefficient(omega, 4.0, 1.0, g), greenLaw(4.0, 1.0), 1e-6);
  EXPECT_NEAR(shoalingCoefficient(10.0, 20.0, 10.0, g), 1.0, 1e-8);
  // cg(h0) / cg(h) by the formulas of linear_waves.h at kh = 0.6 -> 0.29
  const double w = 1.988, r = groupSpeed(w, 0.8, g) / groupSpeed(w, 0.2, g);
  EXPECT_DOUBLE_EQ(shoalingCoefficient(w, 0.8, 0.2, g), std::sqrt(r));
}
