// Validation of the wavemaker's irregular and focused signals in the 15 m x 1 m flap
// tank (issue 15, checks 1 and 2; figures in docs/validation.md). Long: LABELS validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "nwt/bem/analytic/harmonic_fit.h"
#include "nwt/bem/analytic/linear_waves.h"
#include "nwt_cli_util.h"

namespace fs = std::filesystem;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_waves_validation";
const std::string kData = std::string(NWT_SOURCE_DIR) + "/data/";
const std::string kQuiet = " --set output.plots=false --set output.snapshot_every=0 --quiet";


/// Runs the scenario into build/test_waves_validation/TAG (nwt_test::runValidation).
fs::path run(const std::string& scenario, const std::string& sets, const std::string& tag) {
  return nwt_test::runValidation(kWork, kData + scenario, sets + kQuiet, tag);
}
}  // namespace

// Check 1: JONSWAP Hs = 50 mm, Tp = 1.4 s (data/irregular_tank.yaml), gauge g3 3 m from
// the flap, seeds 1 and 2. Over one repeat period of the sea, T = 1/df = 112 s (the
// components are orthogonal over it), from t0 = ramp + 3 m / cg(f_max) = 13.3 s:
// Hm0 = 4 std(eta) within 5% of Hs, and the peak of the measured component spectrum
// S_i = A_i^2 / (2 df) (A_i: least-squares amplitude at f_i, averaged over 5 bands)
// within 5% of 1/Tp.
/// One seed of check 1.
void checkJonswapSeed(int seed) {
  const double hs = 0.05, tp = 1.4, fmin = 0.5 / tp, fmax = 3 / tp, df = (fmax - fmin) / 200;
  const double t0 = 5.0 + 3.0 / nwt::bem::analytic::groupSpeed(2 * M_PI * fmax, 1.0, 9.81), T = 1 / df;
  {
    const fs::path out = run("irregular_tank.yaml", " --set time.end=" + std::to_string(t0 + T + 0.5) +
                                                        " --set wavemaker.seed=" + std::to_string(seed),
                             "jonswap_seed" + std::to_string(seed));
    auto c = nwt_test::readColumns(out / "gauges.csv");
    const auto& t = c["t"];
    const auto& eta = c["g3"];
    double sum = 0, sum2 = 0;
    int n = 0;
    for (size_t i = 0; i < t.size(); ++i)
      if (t[i] >= t0 && t[i] < t0 + T) sum += eta[i], sum2 += eta[i] * eta[i], ++n;
    ASSERT_GT(n, 1000) << "seed " << seed;
    const double mean = sum / n, hm0 = 4 * std::sqrt(sum2 / n - mean * mean);
    std::vector<double> S(200);
    for (int i = 0; i < 200; ++i) {
      const double f = fmin + (i + 0.5) * df;
      const double A = nwt::bem::analytic::fitFirstHarmonic(t, eta, 2 * M_PI * f, t0, t0 + T).amplitude;
      S[i] = A * A / (2 * df);
    }
    int peak = 0;
    double best = 0;
    for (int i = 2; i < 198; ++i) {
      const double s5 = (S[i - 2] + S[i - 1] + S[i] + S[i + 1] + S[i + 2]) / 5;
      if (s5 > best) best = s5, peak = i;
    }
    const double tpMeasured = 1 / (fmin + (peak + 0.5) * df);
    std::printf("check 1, seed %d: window [%.2f, %.2f] s, Hm0 = %.5f m (%.2f%% off Hs), Tp = %.4f s (%.2f%% off)\n",
                seed, t0, t0 + T, hm0, 100 * (hm0 / hs - 1), tpMeasured, 100 * (tpMeasured / tp - 1));
    EXPECT_NEAR(hm0 / hs, 1.0, 0.05) << "seed " << seed;
    EXPECT_NEAR(tpMeasured / tp, 1.0, 0.05) << "seed " << seed;
  }
}
TEST(WavesValidation, JonswapSpectrumAtThreeMetresSeed1) { checkJonswapSeed(1); }
TEST(WavesValidation, JonswapSpectrumAtThreeMetresSeed2) { checkJonswapSeed(2); }

namespace {
struct Focus {
  double x = 0, t = 0, crest = 0;
};
/// The largest elevation over the gauges x004..x008 (every 0.25 m) and time, refined by
/// a parabola through its neighbours in t and in x.
Focus measuredFocus(const fs::path& out) {
  auto c = nwt_test::readColumns(out / "gauges.csv");
  Focus f;
  int gi = -1;
  size_t ti = 0;
  std::vector<std::string> names;
  for (int g = 0; g < 17; ++g) {
    char name[8];
    std::snprintf(name, sizeof name, "x%03d", 400 + 25 * g);
    names.push_back(name);
    const auto& e = c[name];
    for (size_t i = 1; i + 1 < e.size(); ++i)
      if (e[i] > f.crest) f.crest = e[i], gi = g, ti = i;
  }
  auto vertex = [](double ym, double y0, double yp, double& peak) {  // offset in steps of the parabola's top
    const double d = ym - 2 * y0 + yp, s = d < 0 ? 0.5 * (ym - yp) / d : 0.0;
    peak = y0 - 0.25 * (ym - yp) * s;
    return s;
  };
  const auto& t = c["t"];
  const auto& e = c[names[gi]];
  double peak;
  f.t = t[ti] + vertex(e[ti - 1], e[ti], e[ti + 1], peak) * (t[ti + 1] - t[ti]);
  f.x = 4.0 + 0.25 * gi;
  if (gi > 0 && gi < 16) f.x += 0.25 * vertex(c[names[gi - 1]][ti], e[ti], c[names[gi + 1]][ti], peak);
  return f;
}
}  // namespace

// Check 2: a NewWave group (data/focused_wave.yaml) asked to focus at x = 6 m, t = 25 s:
// at kp A = 0.02 (crest 10 mm) the measured focus lies within 0.5 m and 0.3 s of it and the
// crest within 10% of the linear 10 mm; at kp A = 0.1 (50 mm) the crest exceeds the linear
// sum by more, the nonlinear increase (second-order Stokes, narrow band: 1 + kp A / 2).
TEST(WavesValidation, FocusedGroupFocusesWhereAsked) {
  const double kp = nwt::bem::analytic::waveNumber(2 * M_PI / 1.4, 1.0, 9.81);
  double ratio[2] = {0, 0};
  int k = 0;
  for (double crest : {0.01, 0.05}) {
    const fs::path out = run("focused_wave.yaml", " --set wavemaker.crest=" + std::to_string(crest),
                             "focused_" + std::to_string(int(crest * 1000)));
    const Focus f = measuredFocus(out);
    ratio[k] = f.crest / crest;
    std::printf("check 2, crest %.3f m (kp A = %.3f): focus at x = %.3f m, t = %.3f s, crest %.5f m = %.4f x linear "
                "(second-order estimate %.4f)\n",
                crest, kp * crest, f.x, f.t, f.crest, ratio[k], 1 + kp * crest / 2);
    if (k++ == 0) {
      EXPECT_NEAR(f.x, 6.0, 0.5);
      EXPECT_NEAR(f.t, 25.0, 0.3);
      EXPECT_NEAR(ratio[0], 1.0, 0.1);
    }
  }
  EXPECT_GT(ratio[1], ratio[0]);
}
