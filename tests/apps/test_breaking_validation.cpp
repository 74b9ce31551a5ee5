// Validation of the breaking model (bem/breaking.h; issue 30, section 3; figures in
// docs/validation.md, "Breaking crests"): non-breaking focused groups trigger nothing;
// breaking groups of the Rapp & Melville (1990) kind lose energy flux between a gauge
// before and one after the break, more at larger steepness. Long: LABELS validation.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt_cli_util.h"

namespace fs = std::filesystem;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_breaking_validation";
const std::string kData = std::string(NWT_SOURCE_DIR) + "/data/";
const std::string kQuiet = " --set output.plots=false --set output.snapshot_every=0 --quiet";
constexpr double kRho = 1000.0, kG = 9.81;

/// Runs the scenario into build/test_breaking_validation/TAG (nwt_test::runValidation).
fs::path run(const std::string& scenario, const std::string& sets, const std::string& tag) {
  return nwt_test::runValidation(kWork, kData + scenario, sets + kQuiet, tag);
}

nlohmann::json summary(const fs::path& out) { return nlohmann::json::parse(nwt_test::slurp(out / "summary.json")); }

/// The energy flux [J/m] past a gauge over its record eta(t) on [ta, tb], by linear theory
/// as Rapp & Melville (1990) measured it: int F dt = rho g int c_g(f) E(f) df over the
/// band [f1, f2] [Hz], E(f) = 2 |X(f)|^2 the one-sided energy density of the record
/// (X = sum eta e^{-2 pi i f t} dt, the DFT of the samples at the bins f = k / (tb - ta)),
/// c_g the linear group speed at the depth h [m].
double fluxIntegral(const std::vector<double>& t, const std::vector<double>& eta, double ta, double tb, double f1,
                    double f2, double h) {
  std::vector<double> tt, e;
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i] >= ta && t[i] <= tb) tt.push_back(t[i]), e.push_back(eta[i]);
  const double dt = tt[1] - tt[0], T = dt * double(tt.size()), df = 1.0 / T;
  double sum = 0.0;
  for (int k = int(std::ceil(f1 / df)); k * df <= f2; ++k) {
    const double f = k * df;
    std::complex<double> X = 0.0;
    for (size_t i = 0; i < e.size(); ++i) X += e[i] * std::polar(1.0, -2.0 * M_PI * f * (tt[i] - tt[0]));
    X *= dt;
    sum += nwt::bem::analytic::groupSpeed(2.0 * M_PI * f, h, kG) * 2.0 * std::norm(X) * df;
  }
  return kRho * kG * sum;
}

struct FluxLoss {
  double up = 0, down = 0, loss = 0, removed = 0;  // [J/m], [J/m], [-], [J/m]
  int events = 0;
};

/// The flux loss 1 - F(down) / F(up) between the gauges `up` and `down` of a run, their
/// windows [ta, tb] around the group's passage, and the events' energy removed.
FluxLoss fluxLoss(const fs::path& out, double upFrom, double upTo, double downFrom, double downTo, double f1,
                  double f2, double h) {
  auto c = nwt_test::readColumns(out / "gauges.csv");
  FluxLoss r;
  r.up = fluxIntegral(c["t"], c["up"], upFrom, upTo, f1, f2, h);
  r.down = fluxIntegral(c["t"], c["down"], downFrom, downTo, f1, f2, h);
  r.loss = 1.0 - r.down / r.up;
  const nlohmann::json s = summary(out);
  r.events = s["events"]["total"].get<int>();
  r.removed = s["events"]["energy_removed_J_per_m"].get<double>();
  return r;
}
}  // namespace

// A non-breaking focused group triggers nothing: data/focused_wave.yaml (NewWave, kp A =
// 0.021) and its steeper variant (crest 0.05 m, kp A = 0.106) complete without an event.
TEST(BreakingValidation, NonBreakingFocusedGroupsTriggerNothing) {
  for (const std::string crest : {"0.01", "0.05"}) {
    const fs::path out = run("focused_wave.yaml", " --set wavemaker.crest=" + crest, "focused_" + crest);
    const nlohmann::json s = summary(out);
    EXPECT_EQ(s["status"], "completed") << crest;
    EXPECT_EQ(s["events"]["total"].get<int>(), 0) << crest;
    std::printf("focused_wave.yaml, crest %s m: %s, %d events\n", crest.c_str(), s["status"].get<std::string>().c_str(),
                s["events"]["total"].get<int>());
  }
}

// Rapp & Melville (1990, Phil. Trans. R. Soc. Lond. A 331, 735-800) measured that a
// breaking packet loses from about 10% (a single spilling breaker) to as much as 25%
// (plunging) of its energy flux between gauges before and after the break, more at larger
// linear steepness S = sum a_n k_n; below breaking, none. Their kind of packet here
// (data/rapp_melville_group.yaml: 32 equal components over 0.56-1.20 Hz in 0.6 m of water,
// f_c = 0.88 Hz, bandwidth 0.73 f_c) at S = 0.20 and 0.275 (below breaking: no event; the
// flux measure's own error, within 3%) and S = 0.30, 0.35, 0.40 (each breaks, completes,
// and loses 10-25% of the flux, R&M's range widened by that 3% of the measure, and more
// at larger S). Flux by linear theory over 0.3-3 Hz (the packet's band and its bound
// harmonics) at the gauges 2 m and 10 m from the flap, their windows [2, 17] s and
// [10, 26] s around its passage.
TEST(BreakingValidation, RappMelvillePacketsLoseTheirFluxAsMeasured) {
  const double h = 0.6, meanK = 3.4124;  // sum a_n k_n = crest meanK (32 equal components)
  double lastLoss = -1.0;
  constexpr double kMeasure = 0.03;  // the flux measure's error without breaking (S = 0.20, 0.275)
  for (const double S : {0.20, 0.275, 0.30, 0.35, 0.40}) {
    const std::string crest = std::to_string(S / meanK);  // 6 digits: 0.058610 for S = 0.20
    const fs::path out = run("rapp_melville_group.yaml", " --set wavemaker.crest=" + crest, "rm_S" + std::to_string(S));
    EXPECT_EQ(summary(out)["status"], "completed") << S;
    const FluxLoss r = fluxLoss(out, 2.0, 17.0, 10.0, 26.0, 0.3, 3.0, h);
    std::printf("S = %.3f: F(2 m) = %.3f J/m, F(10 m) = %.3f J/m, loss %.4f; %d events removed %.3f J/m (%.4f of F(2 m))\n",
                S, r.up, r.down, r.loss, r.events, r.removed, r.removed / r.up);
    RecordProperty("loss_S" + std::to_string(S), std::to_string(r.loss));
    if (S < 0.29) {
      EXPECT_EQ(r.events, 0) << S;
      EXPECT_NEAR(r.loss, 0.0, kMeasure) << S;
      continue;
    }
    EXPECT_GE(r.events, 1) << S;
    EXPECT_GE(r.loss, 0.10 - kMeasure) << S;
    EXPECT_LE(r.loss, 0.25 + kMeasure) << S;
    EXPECT_GT(r.loss, lastLoss) << S;
    lastLoss = r.loss;
  }
}

// The NewWave (JONSWAP) group of data/breaking_wave.yaml at kp A = 0.28 breaks near 5 m
// and completes its 40 s: one event at least, flux lost between 2 m and 10 m, recorded
// (docs/validation.md; the crest 0.05 m run of the same file is its reference).
TEST(BreakingValidation, BreakingNewWaveGroupCompletes) {
  const double h = 1.0, f1 = 0.3, f2 = 3.0;
  const fs::path ref = run("breaking_wave.yaml", " --set wavemaker.crest=0.05", "newwave_0.05");
  const FluxLoss r0 = fluxLoss(ref, 4.0, 27.0, 22.0, 40.0, f1, f2, h);
  const fs::path out = run("breaking_wave.yaml", "", "newwave_0.13");
  EXPECT_EQ(summary(out)["status"], "completed");
  const FluxLoss r = fluxLoss(out, 4.0, 27.0, 22.0, 40.0, f1, f2, h);
  std::printf("NewWave crest 0.05 m: loss %.4f, %d events; crest 0.13 m: F(2 m) = %.3f J/m, F(10 m) = %.3f J/m, loss %.4f; "
              "%d events removed %.3f J/m (%.4f of F(2 m))\n",
              r0.loss, r0.events, r.up, r.down, r.loss, r.events, r.removed, r.removed / r.up);
  EXPECT_EQ(r0.events, 0);
  EXPECT_GE(r.events, 1);
  EXPECT_GT(r.loss, r0.loss);
}
