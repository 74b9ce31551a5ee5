// Hand-computable checks of the spline and quadrature building blocks.
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/geometry/quadrature.h"
#include "nwt/bem/geometry/spline.h"

using namespace nwt::bem;

TEST(Spline, NotAKnotReproducesCubicsExactly) {
  // A not-a-knot spline reproduces any cubic, on uneven knots too.
  auto f = [](double s) { return 1.0 - 2.0 * s + 0.5 * s * s + 0.25 * s * s * s; };
  std::vector<double> s{0.0, 0.3, 0.7, 1.5, 2.0, 2.2, 3.1}, v;
  for (double x : s) v.push_back(f(x));
  const CubicSpline sp(s, v);
  for (double x = 0.0; x <= 3.1; x += 0.05) {
    EXPECT_NEAR(sp.value(x), f(x), 1e-12);
    EXPECT_NEAR(sp.d1(x), -2.0 + x + 0.75 * x * x, 1e-11);
    EXPECT_NEAR(sp.d2(x), 1.0 + 1.5 * x, 1e-10);
  }
}

TEST(Spline, FourAndThreeKnots) {
  const CubicSpline c4({0, 1, 2, 4}, {0, 1, 8, 64});  // x^3
  EXPECT_NEAR(c4.value(3.0), 27.0, 1e-12);
  const CubicSpline c3({0, 1, 3}, {0, 1, 9});  // x^2
  EXPECT_NEAR(c3.value(2.0), 4.0, 1e-12);
  EXPECT_NEAR(c3.d1(2.0), 4.0, 1e-12);
}

TEST(Spline, SineConvergesAtFourthOrder) {
  double prev = 0.0;
  for (int n : {11, 21, 41}) {
    std::vector<double> s(n), v(n);
    for (int i = 0; i < n; ++i) s[i] = 2.0 * i / (n - 1), v[i] = std::sin(s[i]);
    const CubicSpline sp(s, v);
    double err = 0.0;
    for (double x = 0.0; x <= 2.0; x += 0.013) err = std::max(err, std::abs(sp.value(x) - std::sin(x)));
    if (prev > 0.0) EXPECT_GT(prev / err, 12.0) << "n = " << n;  // 2^4 = 16 expected
    prev = err;
  }
}

TEST(Quadrature, GaussLegendreExactness) {
  for (int n : {1, 3, 4, 8, 10}) {
    const QuadratureRule& q = gaussLegendre(n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double sum = 0.0;
      for (int g = 0; g < n; ++g) sum += q.w[g] * std::pow(q.x[g], k);
      EXPECT_NEAR(sum, 1.0 / (k + 1), 1e-14) << "n = " << n << ", k = " << k;
    }
  }
}

TEST(Quadrature, LogWeightsIntegrateLogMoments) {
  const int n = 10;
  const QuadratureRule& q = gaussLegendre(n);
  const std::vector<double>& w = logWeights(n);
  for (int k = 0; k < n; ++k) {  // int_0^1 x^k ln x dx = -1/(k+1)^2
    double sum = 0.0;
    for (int g = 0; g < n; ++g) sum += w[g] * std::pow(q.x[g], k);
    EXPECT_NEAR(sum, -1.0 / ((k + 1.0) * (k + 1.0)), 1e-12) << "k = " << k;
  }
  // int_0^1 cos(x) ln x dx = -Si(1) = -0.946083070367183 (Abramowitz & Stegun 5.2.14)
  double sum = 0.0;
  for (int g = 0; g < n; ++g) sum += w[g] * std::cos(q.x[g]);
  EXPECT_NEAR(sum, -0.946083070367183, 1e-10);
}
