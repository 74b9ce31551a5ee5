// Active absorption in linear theory (active_absorption.h): the paddle's elevation
// transfer functions against Biesel and their shallow-water limits by hand, and the
// reflection coefficient at no gain and at the ideal gain.
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/analytic/active_absorption.h"
#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/error.h"

using namespace nwt::bem::analytic;

namespace {
constexpr double kG = 9.81, kH = 1.0;
double omegaAt(double kh) { return std::sqrt(kG * (kh / kH) * std::tanh(kh)); }
}  // namespace

// |G| omega is the Biesel transfer function H/S (the progressive wave per unit stroke) of a
// piston, a flap hinged at the bottom and one hinged 0.3 m above it; G is real (the wave in
// phase with the velocity) and E imaginary (the evanescent modes in phase with the stroke).
TEST(ActiveAbsorption, ProgressivePartIsBiesel) {
  for (double kh : {0.5, 1.0, 2.0, 4.0}) {
    const double w = omegaAt(kh), k = kh / kH;
    for (double hinge : {-1.0, 0.0, 0.3}) {  // -1: the piston
      const double arm = hinge < 0 ? 0.0 : kH - hinge;
      const PaddleElevation p = paddleElevationTransfer(w, kH, kG, arm);
      const double biesel = hinge < 0 ? bieselPiston(k, kH) : bieselFlap(k, kH, hinge);
      EXPECT_NEAR(std::abs(p.G) * w, biesel, 1e-10 * biesel) << kh << " " << hinge;
      EXPECT_GT(p.G.real(), 0.0);
      EXPECT_LT(std::abs(p.G.imag()), 1e-14);
      EXPECT_LT(std::abs(p.E.real()), 1e-14);
    }
  }
}

// Shallow water (kh = 0.005): the flux U h (piston) or U h / 2 (flap hinged at the bottom,
// depth-mean velocity U/2) equals c a, so G = sqrt(h/g) or sqrt(h/g) / 2 and the ideal gain
// of the piston is -sqrt(g/h) (the classic shallow-water absorber); the evanescent part
// vanishes relative to G. Both to O((kh)^2).
TEST(ActiveAbsorption, ShallowWaterLimitsByHand) {
  const double w = omegaAt(0.005), s = std::sqrt(kH / kG);
  const PaddleElevation piston = paddleElevationTransfer(w, kH, kG, 0.0);
  const PaddleElevation flap = paddleElevationTransfer(w, kH, kG, kH);
  EXPECT_NEAR(piston.G.real() / s, 1.0, 1e-4);
  EXPECT_NEAR(flap.G.real() / s, 0.5, 1e-4);
  EXPECT_LT(std::abs(piston.E / piston.G), 1e-2);
  EXPECT_NEAR(idealAbsorptionGain(piston).real() * s, -1.0, 1e-2);
  EXPECT_THROW(paddleElevationTransfer(0.0, kH, kG, 0.0), nwt::InputError);
}

// R = |1 + K (G - E)| / |1 - K (G + E)|: 1 without absorption, 0 with the ideal gain, and a
// gain that ignores the evanescent part (K = -1/G) leaves |E| / |2G + E| (from the formula:
// 1 - (G - E)/G = E/G over 1 + (G + E)/G = (2G + E)/G), here at kh = 4 for the flap.
TEST(ActiveAbsorption, ReflectionWithoutIdealAndWithoutEvanescentGain) {
  const PaddleElevation p = paddleElevationTransfer(omegaAt(4.0), kH, kG, kH);
  EXPECT_DOUBLE_EQ(absorptionReflection(0.0, p), 1.0);
  EXPECT_NEAR(absorptionReflection(idealAbsorptionGain(p), p), 0.0, 1e-14);
  const double R = absorptionReflection(-1.0 / p.G, p);
  EXPECT_NEAR(R, std::abs(p.E) / std::abs(2.0 * p.G + p.E), 1e-14);
  EXPECT_GT(R, 0.1);  // the evanescent part matters: 12 % at kh = 4
}
