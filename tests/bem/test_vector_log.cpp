// The far pass's block log (bem/src/solver/vector_log.h) against std::log: glibc's libmvec
// gives its functions at most 4 ulp (glibc 2.22, which introduced it), Eigen's log about 1 ulp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <limits>

#include "solver/vector_log.h"

using nwt::bem::detail::logBlock;
using nwt::bem::detail::logBlockIsLibmvec;

TEST(VectorLog, PathIsTheConfiguredOne) {
#if defined(NWT_BEM_LIBMVEC) && defined(__AVX2__)
  EXPECT_TRUE(logBlockIsLibmvec());
#else
  EXPECT_FALSE(logBlockIsLibmvec());
#endif
}

TEST(VectorLog, WithinFourUlpOfStdLog) {
  // r^2 of the far pass spans (chord kFarRatio)^2 .. tank length^2: 1e-8 .. 1e8 m^2
  // here with margin, log-spaced, plus values around 1 where ln x is near 0.
  using A = Eigen::Array<double, 8, 1>;
  double worst = 0.0;
  int n = 0;
  auto check = [&](const A& x) {
    const A y = logBlock<8>(x);
    for (int i = 0; i < 8; ++i) {
      const double ref = std::log(x[i]);
      const double ulp = std::nextafter(std::abs(ref), std::numeric_limits<double>::infinity()) - std::abs(ref);
      worst = std::max(worst, std::abs(y[i] - ref) / ulp);
      ++n;
    }
  };
  for (int k = 0; k < 4000; ++k) {
    A x;
    for (int i = 0; i < 8; ++i) x[i] = std::pow(10.0, -12.0 + 24.0 * (8 * k + i) / 32000.0);
    check(x);
    for (int i = 0; i < 8; ++i) x[i] = 0.99 + 0.02 * (8 * k + i) / 32000.0;
    check(x);
  }
  EXPECT_EQ(n, 64000);
  RecordProperty("worst_ulp", std::to_string(worst));
  std::printf("logBlock (%s): largest error %.2f ulp of std::log over %d values\n",
              logBlockIsLibmvec() ? "libmvec" : "Eigen", worst, n);
  EXPECT_LE(worst, 4.0) << "largest error in ulp of std::log";
}

TEST(VectorLog, SpecialValues) {
  Eigen::Array<double, 4, 1> x(1.0, std::exp(1.0), 0.0, 0.25);
  const Eigen::Array<double, 4, 1> y = logBlock<4>(x);
  EXPECT_EQ(y[0], 0.0);
  EXPECT_NEAR(y[1], 1.0, 4e-16);
  EXPECT_TRUE(std::isinf(y[2]) && y[2] < 0.0);
  EXPECT_NEAR(y[3], -2.0 * std::log(2.0), 4e-16);
}
