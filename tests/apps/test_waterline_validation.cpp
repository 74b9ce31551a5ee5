// The waterline under large motions, 60 s each (validation label: minutes each;
// docs/validation.md, "The waterline under large motions"):
//  - forced roll of a rectangular section (beam/draft 2) at 15 deg about its waterline
//    centre at its natural roll frequency (data/box_forced_roll.yaml): no stop, the volume
//    kept, and the mean power the section puts into the fluid leaves as the radiated waves'
//    energy flux on both sides (linear theory: 1/2 rho g a^2 cg each side);
//  - a rounded-bilge section (beam/draft 2) free in sway, heave and roll in regular waves of
//    1 % steepness at its natural roll frequency and 10 % below and above
//    (data/bilge_waves.yaml): no stop, the volume kept, the roll amplitude recorded;
//  - the same section's heave decay from a release of half its draft in a closed tank
//    (data/bilge_heave_decay.yaml): no stop, the volume kept, the fluid's and the body's
//    energy together kept (no wavemaker, no beach).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "nwt_cli_util.h"

namespace fs = std::filesystem;
using nwt_test::readColumns;
using nwt_test::slurp;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_waterline_validation";
const std::string kData = std::string(NWT_SOURCE_DIR) + "/data/";
int nwt(const std::string& args) { return nwt_test::runNwt(kWork, args); }
nlohmann::json summaryOf(const fs::path& run) { return nlohmann::json::parse(slurp(run / "summary.json")); }

/// The amplitude of the first harmonic at angular frequency w of the samples (t, y) over
/// [t0, t1] (least squares of mean, cos and sin).
double harmonic(const std::vector<double>& t, const std::vector<double>& y, double w, double t0, double t1) {
  double s[3][3] = {}, r[3] = {};
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] > t1) continue;
    const double b[3] = {1.0, std::cos(w * t[i]), std::sin(w * t[i])};
    for (int a = 0; a < 3; ++a) {
      r[a] += b[a] * y[i];
      for (int c = 0; c < 3; ++c) s[a][c] += b[a] * b[c];
    }
  }
  // Gauss elimination on the 3x3 normal equations.
  for (int k = 0; k < 3; ++k)
    for (int i = k + 1; i < 3; ++i) {
      const double f = s[i][k] / s[k][k];
      for (int j = k; j < 3; ++j) s[i][j] -= f * s[k][j];
      r[i] -= f * r[k];
    }
  double x[3];
  for (int i = 2; i >= 0; --i) {
    x[i] = r[i];
    for (int j = i + 1; j < 3; ++j) x[i] -= s[i][j] * x[j];
    x[i] /= s[i][i];
  }
  return std::hypot(x[1], x[2]);
}

/// Linear dispersion in depth h: the group speed [m/s] at angular frequency w.
double groupSpeed(double w, double h, double g = 9.81) {
  double k = w * w / g;
  for (int i = 0; i < 100; ++i) k = w * w / (g * std::tanh(k * h));
  const double c = w / k, kh = k * h;
  return 0.5 * c * (1.0 + 2.0 * kh / std::sinh(2.0 * kh));
}

/// Runs data/<file> with `sets` into the folder kWork/<tag>; false (with the error) when
/// nwt did not exit with 0.
::testing::AssertionResult runData(const std::string& file, const std::string& tag, const std::string& sets = "") {
  const int rc = nwt("run " + kData + file + " --set output.plots=false --quiet -f " + sets + " --out " +
                     (kWork / tag).string());
  if (rc == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << tag << ": exit " << rc << ", " << slurp(nwt_test::errPath(kWork));
}

/// The run completed, and its volume, with what its events removed counted back in, kept
/// to `tol` of the start.
void expectCompletedAndVolumeKept(const nlohmann::json& s, double tol) {
  ASSERT_EQ(s["status"], "completed") << s["error"];
  const double acc = s.contains("volume_error_accounted_rel") ? s["volume_error_accounted_rel"].get<double>() : 0.0;
  ::testing::Test::RecordProperty("volume_error_rel", std::to_string(s["volume_error_rel"].get<double>()));
  ::testing::Test::RecordProperty("volume_error_accounted_rel", std::to_string(acc));
  ::testing::Test::RecordProperty("events", s["events"]["counts"].dump());
  EXPECT_LT(std::abs(acc), tol);
  if (acc == 0.0) EXPECT_LT(s["volume_error_rel"].get<double>(), tol);
}
}  // namespace

// The box rolled 15 deg at 0.808 Hz for 60 s. Over the last 10 periods the mean power into
// the fluid, -<mz omega>, is the energy flux of the two radiated waves, 1/2 rho g a^2 cg
// each (linear: the gauges 1.5 m from the box, where the evanescent modes are down by
// e^{-pi 1.5} < 1 %; the beaches reflect < 1 % of the amplitude): within 10 %, the
// nonlinearity at 15 deg and the beach's reflection.
TEST(WaterlineValidation, BoxForcedRollAtFifteenDegreesFor60s) {
  const fs::path run = kWork / "box_forced_roll";
  ASSERT_TRUE(runData("box_forced_roll.yaml", "box_forced_roll"));
  const nlohmann::json s = summaryOf(run);
  expectCompletedAndVolumeKept(s, 1e-4);
  const double f = 0.808, w = 2.0 * M_PI * f, A = 0.261799, T = 1.0 / f, t1 = 60.0, t0 = t1 - 10.0 * T;
  const auto b = readColumns(run / "bodies.csv"), gz = readColumns(run / "gauges.csv");
  double P = 0.0;
  int n = 0;
  for (size_t i = 0; i < b.at("t").size(); ++i) {
    const double t = b.at("t")[i];
    if (t < t0 || t > t1) continue;
    P += -b.at("box.mz")[i] * A * w * std::cos(w * t);  // the ramp is over by 3 s
    ++n;
  }
  P /= n;
  const double aL = harmonic(gz.at("t"), gz.at("left"), w, t0, t1), aR = harmonic(gz.at("t"), gz.at("right"), w, t0, t1);
  const double flux = 0.5 * 1000.0 * 9.81 * (aL * aL + aR * aR) * groupSpeed(w, 1.0);
  RecordProperty("power_in_W_per_m", std::to_string(P));
  RecordProperty("radiated_flux_W_per_m", std::to_string(flux));
  RecordProperty("radiated_amplitudes_m", std::to_string(aL) + " " + std::to_string(aR));
  EXPECT_GT(P, 0.0);
  EXPECT_NEAR(flux / P, 1.0, 0.10) << "power in " << P << " W/m, radiated " << flux << " W/m";
}

// The same roll in a closed tank (no beaches, 60 s): the fluid's energy is the work the
// section did on it, W(t) = int -mz omega dt (the prescribed roll rate, its ramp included,
// trapezoids over the 0.02 s rows), to 10 % of the largest excess energy over the run: a
// box's sharp bilges keep the energy only to some 17 % at this resolution (docs/validation.md,
// "Floating bodies", the known limitation).
TEST(WaterlineValidation, BoxForcedRollInAClosedTankKeepsItsEnergy) {
  const fs::path run = kWork / "box_forced_roll_closed";
  ASSERT_TRUE(runData("box_forced_roll.yaml", "box_forced_roll_closed", "--set beach.enabled=false --set beach.left_length=0"));
  const nlohmann::json s = summaryOf(run);
  // The volume to 3e-3: the regrids of the standing waves that build up in the closed tank
  // (up to 4 cm) lose it (measured 1.7e-3 in 60 s; 1.9e-4 in 20 s, 3.1e-5 without
  // regridding, the same before the waterline treatment, which changes nothing here).
  expectCompletedAndVolumeKept(s, 3e-3);
  const double f = 0.808, w = 2.0 * M_PI * f, A = 0.261799, ramp = 3.0;
  const auto b = readColumns(run / "bodies.csv"), tk = readColumns(run / "tank.csv");
  const std::vector<double> &t = b.at("t"), &mz = b.at("box.mz"), &E = tk.at("energy");
  ASSERT_EQ(tk.at("t").size(), t.size());
  auto power = [&](size_t i) {
    const double r = std::min(t[i] / ramp, 1.0), S = r * r * r * (10 - 15 * r + 6 * r * r);
    const double Sd = t[i] < ramp ? 30 * r * r * (1 - r) * (1 - r) / ramp : 0.0;
    return -mz[i] * A * (Sd * std::sin(w * t[i]) + S * w * std::cos(w * t[i]));
  };
  double W = 0.0, worst = 0.0, most = 0.0;
  for (size_t i = 1; i < t.size(); ++i) {
    W += 0.5 * (t[i] - t[i - 1]) * (power(i - 1) + power(i));
    worst = std::max(worst, std::abs(E[i] - E[0] - W));
    most = std::max(most, std::abs(E[i] - E[0]));
  }
  RecordProperty("work_J_per_m", std::to_string(W));
  RecordProperty("energy_gain_J_per_m", std::to_string(E.back() - E[0]));
  RecordProperty("energy_error_rel", std::to_string(worst / most));
  EXPECT_LT(worst, 0.10 * most);
}

// The rounded-bilge section in waves of H / lambda = 0.01 at 0.76, 0.845 and 0.93 Hz, 60 s
// each: no stop, the volume (the beach's and the zone's damping do not keep it exactly)
// kept to 2e-4, and it rolls (the largest roll of the last 20 s recorded).
TEST(WaterlineValidation, BilgeSectionInWavesAroundItsRollResonanceFor60s) {
  const struct {
    const char* tag;
    double f, H;
  } cases[] = {{"bilge_waves_076", 0.76, 0.02656}, {"bilge_waves_0845", 0.845, 0.02173}, {"bilge_waves_093", 0.93, 0.01802}};
  for (const auto& c : cases) {
    const fs::path run = kWork / c.tag;
    ASSERT_TRUE(runData("bilge_waves.yaml", c.tag,
                        "--set wavemaker.frequency=" + std::to_string(c.f) +
                            " --set wavemaker.wave_height=" + std::to_string(c.H)));
    const nlohmann::json s = summaryOf(run);
    expectCompletedAndVolumeKept(s, 2e-4);
    const auto b = readColumns(run / "bodies.csv");
    double roll = 0.0;
    for (size_t i = 0; i < b.at("t").size(); ++i)
      if (b.at("t")[i] > 40.0) roll = std::max(roll, std::abs(b.at("section.roll")[i]));
    RecordProperty(std::string(c.tag) + "_roll_deg", std::to_string(roll * 180.0 / M_PI));
    EXPECT_GT(roll, 0.0);
  }
}

// The heave decay from half the draft in a closed tank: the fluid's and the body's energy
// together (summary.json's energy balance, no wavemaker work) kept to 2e-3 of its largest
// value over 60 s, the volume to 5e-5.
TEST(WaterlineValidation, BilgeHeaveDecayFromHalfTheDraftFor60s) {
  const fs::path run = kWork / "bilge_heave_decay";
  ASSERT_TRUE(runData("bilge_heave_decay.yaml", "bilge_heave_decay"));
  const nlohmann::json s = summaryOf(run);
  expectCompletedAndVolumeKept(s, 5e-5);
  RecordProperty("energy_balance_error_rel", std::to_string(s["energy_balance_error_rel"].get<double>()));
  EXPECT_LT(s["energy_balance_error_rel"].get<double>(), 2e-3);
}
