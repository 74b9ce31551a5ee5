// The separation of incident and reflected waves (reflection.h): hand values, synthetic
// waves recovered to round-off, and the gauge spacings that Goda & Suzuki (1976) warn of.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "nwt/bem/analytic/reflection.h"
#include "nwt/bem/error.h"

using namespace nwt::bem::analytic;
using cd = std::complex<double>;

namespace {
const cd kI(0.0, 1.0);

/// First harmonics at x of the incident AI and reflected AR waves (header).
std::vector<cd> harmonics(double k, const std::vector<double>& x, cd AI, cd AR) {
  std::vector<cd> Z;
  for (double xp : x) Z.push_back(AI * std::exp(-kI * (k * xp)) + AR * std::exp(kI * (k * xp)));
  return Z;
}
}  // namespace

// By hand, two gauges a quarter wavelength apart (k dx = pi/2): a pure incident wave
// Z = e^{-i k x} reads Z1 = 1, Z2 = -i, and Goda & Suzuki's formulas give A_I =
// (i Z1 - Z2) / (2i) = 1, A_R = (Z2 - Z1 e^{-i pi/2}) / (2i) = 0; a standing wave
// 2 cos kx reads Z1 = 2, Z2 = 0 and gives A_I = A_R = 1, Kr = 1. The spacing number
// is |cos pi/2| = 0, the best.
TEST(Reflection, GodaSuzukiByHand) {
  const double k = 2.0, dx = M_PI / 2 / k;
  const WaveSeparation p = separateGodaSuzuki(k, 0.0, dx, 1.0, -kI);
  EXPECT_NEAR(std::abs(p.incident - 1.0), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(p.reflected), 0.0, 1e-15);
  EXPECT_NEAR(p.spacing, 0.0, 1e-15);
  EXPECT_TRUE(p.well_spaced);
  const WaveSeparation s = separateGodaSuzuki(k, 0.0, dx, 2.0, 0.0);
  EXPECT_NEAR(std::abs(s.incident - 1.0), 0.0, 1e-15);
  EXPECT_NEAR(std::abs(s.reflected - 1.0), 0.0, 1e-15);
  EXPECT_NEAR(s.reflection, 1.0, 1e-15);
}

// A synthetic incident (10 mm) and reflected wave (3.7 mm, phase 1 rad) come back to
// round-off from 2, 3 and 5 gauges; the two-gauge least squares is Goda & Suzuki's
// closed form; the residual of consistent data is round-off, and a 0.1 mm error at one
// of three gauges shows in it.
TEST(Reflection, SyntheticWavesRecoveredExactly) {
  const double k = 4.03;
  const cd AI = 0.01 * std::exp(kI * 0.3), AR = 0.0037 * std::exp(kI * 1.0);
  for (const std::vector<double>& x : {std::vector<double>{2.0, 3.0}, std::vector<double>{2.0, 2.16, 2.4},
                                       std::vector<double>{1.0, 1.3, 1.75, 2.2, 2.9}}) {
    const auto Z = harmonics(k, x, AI, AR);
    const WaveSeparation s = separateReflection(k, x, Z);
    EXPECT_NEAR(std::abs(s.incident - AI), 0.0, 1e-15) << x.size();
    EXPECT_NEAR(std::abs(s.reflected - AR), 0.0, 1e-15) << x.size();
    EXPECT_NEAR(s.reflection, 0.37, 1e-12) << x.size();
    EXPECT_LT(s.residual, 1e-13) << x.size();
    if (x.size() == 2) {
      const WaveSeparation g = separateGodaSuzuki(k, x[0], x[1], Z[0], Z[1]);
      EXPECT_NEAR(std::abs(g.incident - s.incident), 0.0, 1e-15);
      EXPECT_NEAR(std::abs(g.reflected - s.reflected), 0.0, 1e-15);
      EXPECT_NEAR(g.spacing, s.spacing, 1e-15);
    }
  }
  const std::vector<double> x = {2.0, 2.16, 2.4};
  auto Z = harmonics(k, x, AI, AR);
  Z[1] += 1e-4;
  const WaveSeparation s = separateReflection(k, x, Z);
  EXPECT_GT(s.residual, 1e-3);
  EXPECT_LT(s.residual, 1e-2);
}

// Goda & Suzuki's range of spacings for two gauges, 0.05 < dx / L < 0.45 modulo L / 2:
// the spacing number q = |cos k dx| flags 0.04 L, 0.46 L and 0.54 L and passes 0.06 L,
// 0.25 L, 0.44 L and 0.56 L; q at 0.05 L is cos(pi / 10), the bound. Three gauges at
// Mansard & Funke's recommended x12 = L/10, x13 = L/4 (their paper: L/6 < x13 < L/3,
// x13 != L/5, 3L/10) are well spaced: q = |1 + e^{i 0.4 pi} + e^{i pi}| / 3 = 1/3.
TEST(Reflection, GodaSuzukiRangeFlagsCloseAndHalfWavelengthSpacings) {
  const double k = 2.5, L = 2 * M_PI / k;
  const cd AI = 0.02, AR = 0.005;
  for (double r : {0.04, 0.46, 0.54, 0.06, 0.25, 0.44, 0.56}) {
    const auto Z = harmonics(k, {1.0, 1.0 + r * L}, AI, AR);
    const WaveSeparation s = separateGodaSuzuki(k, 1.0, 1.0 + r * L, Z[0], Z[1]);
    EXPECT_NEAR(s.spacing, std::abs(std::cos(2 * M_PI * r)), 1e-12) << r;
    const bool inside = r == 0.06 || r == 0.25 || r == 0.44 || r == 0.56;
    EXPECT_EQ(s.well_spaced, inside) << r;
    EXPECT_NEAR(std::abs(s.incident - AI), 0.0, 1e-14) << r;  // flagged, still exact on exact data
  }
  EXPECT_NEAR(gaugeSpacingNumber(k, {0.0, 0.05 * L}), kGodaSuzukiSpacing, 1e-15);
  EXPECT_NEAR(kGodaSuzukiSpacing, std::cos(M_PI / 10), 1e-16);
  const double q3 = gaugeSpacingNumber(k, {0.0, 0.1 * L, 0.25 * L});
  EXPECT_NEAR(q3, std::abs(1.0 + std::exp(kI * (0.4 * M_PI)) + std::exp(kI * M_PI)) / 3.0, 1e-15);
  EXPECT_NEAR(q3, 1.0 / 3.0, 1e-15);
  const auto Z = harmonics(k, {0.0, 0.1 * L, 0.25 * L}, AI, AR);
  EXPECT_TRUE(separateReflection(k, {0.0, 0.1 * L, 0.25 * L}, Z).well_spaced);
}

// The singular spacings: gauges half a wavelength (or a wavelength) apart see the two
// waves alike and are rejected, by both methods and for three gauges too; one gauge or
// a size mismatch are rejected.
TEST(Reflection, SingularSpacingsRejected) {
  const double k = 1.3, L = 2 * M_PI / k;
  const auto Z = harmonics(k, {1.0, 1.0 + L / 2, 1.0 + L}, 0.01, 0.002);
  EXPECT_THROW(separateGodaSuzuki(k, 1.0, 1.0 + L / 2, Z[0], Z[1]), nwt::InputError);
  EXPECT_THROW(separateGodaSuzuki(k, 1.0, 1.0, Z[0], Z[0]), nwt::InputError);
  EXPECT_THROW(separateReflection(k, {1.0, 1.0 + L / 2}, {Z[0], Z[1]}), nwt::InputError);
  EXPECT_THROW(separateReflection(k, {1.0, 1.0 + L}, {Z[0], Z[2]}), nwt::InputError);
  EXPECT_THROW(separateReflection(k, {1.0, 1.0 + L / 2, 1.0 + L}, Z), nwt::InputError);
  EXPECT_THROW(separateReflection(k, {1.0}, {Z[0]}), nwt::InputError);
  EXPECT_THROW(separateReflection(k, {1.0, 2.0}, {Z[0]}), nwt::InputError);
  // one gauge a quarter wavelength off the other two makes the three separable: q = 1/3
  const auto Z3 = harmonics(k, {1.0, 1.0 + L / 2, 1.0 + L / 4}, 0.01, 0.002);
  const WaveSeparation s = separateReflection(k, {1.0, 1.0 + L / 2, 1.0 + L / 4}, Z3);
  EXPECT_NEAR(s.spacing, 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(std::abs(s.incident - 0.01), 0.0, 1e-15);
}
