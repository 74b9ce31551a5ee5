// Long runs with free-surface regridding (validation label: minutes each). The close
// catamaran at 0.8 Hz, dt = 0.01 s, started from its static equilibrium, whose free-surface
// nodes beside hull 2 cross at 35.66 s without regridding (35.40 s with
// time.corrector_reuse = 0; docs/validation.md, "Regridding"), completes 40 s with
// mesh.regrid_every = 10, mesh.regrid_ratio = 1.5; without, the failure says where and when. And 80 regrids of the flap tank keep its volume (docs/validation.md,
// "Regridding and long runs").
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "nwt_cli_util.h"

namespace fs = std::filesystem;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_long_runs";
int nwt(const std::string& args) { return nwt_test::runNwt(kWork, args); }
nlohmann::json summary(const fs::path& out) { return nlohmann::json::parse(nwt_test::slurp(out / "summary.json")); }
const std::string kClose = std::string(NWT_SOURCE_DIR) + "/data/catamaran_close.yaml" +
                           " --set wavemaker.frequency=0.8 --set time.end=40 --set output.plots=false --quiet -f";
const std::string kRegrid = " --set mesh.regrid_every=10 --set mesh.regrid_ratio=1.5";
}  // namespace

TEST(LongRuns, CloseCatamaranAt08HzCompletesWithRegridding) {
  fs::create_directories(kWork);
  const fs::path off = kWork / "close08_off", on = kWork / "close08_regrid";
  EXPECT_EQ(nwt("run " + kClose + " --out " + off.string()), 3);
  const auto a = summary(off);
  ASSERT_TRUE(a["failed_at"].is_object()) << a.dump(2);
  // Without regridding the surface folds beside hull 2's lee side in the run-up that
  // starts at about 35.3 s. When it stops depends on the path to a few 1e-10 of its
  // ranges: nodes 81 and 82 crossed at 35.40 s (time.corrector_reuse = 0) and at
  // 35.66 s (session 12); with the round-off of session 13's hull loads (the
  // catamaran's outputs within 1e-8 of their ranges) the folded waterline
  // degenerates the added mass at 35.92 s first. The test holds the event, not its
  // chaotic moment.
  const double tf = a["failed_at"]["t_s"].get<double>();
  EXPECT_GT(tf, 35.3);
  EXPECT_LT(tf, 36.0);
  ASSERT_EQ(nwt("run " + kClose + kRegrid + " --out " + on.string()), 0);
  const auto b = summary(on);
  EXPECT_EQ(b["status"], "completed");
  EXPECT_GE(b["regrids"].get<long>(), 1);  // measured: 9
  // With the regrids the 40 s keep the volume to the 1e-5 of check 3
  // (docs/validation.md) and the energy balance to 1e-3, five times the 20 s
  // catamaran's 2.1e-4. Measured: 8.5e-7 and 2.6e-5; the run without them had reached
  // 8.1e-5 and 9.2e-3 when it stopped at 35.40 s.
  EXPECT_LT(b["volume_error_rel"].get<double>(), 1e-5);
  EXPECT_LT(b["energy_balance_error_rel"].get<double>(), 1e-3);
}

// 80 regrids of every segment (every 10 RK4 steps) of data/flap_tank.yaml in 20 s: the
// largest volume error stays below 1e-6 (measured 3.6e-7; 3.3e-8 without) and the gauge
// heights within 1e-6 m of the run without regridding (measured 1.4e-7 m).
TEST(LongRuns, FlapTankRegriddedKeepsVolumeAndHeights) {
  fs::create_directories(kWork);
  const std::string flap = std::string(NWT_SOURCE_DIR) + "/data/flap_tank.yaml --set time.integrator=rk4 --set time.dt=0.025 --set output.plots=false --quiet -f";
  const fs::path off = kWork / "flap_off", on = kWork / "flap_regrid";
  ASSERT_EQ(nwt("run " + flap + " --out " + off.string()), 0);
  ASSERT_EQ(nwt("run " + flap + " --set mesh.regrid_every=10 --out " + on.string()), 0);
  const auto a = summary(off), b = summary(on);
  EXPECT_EQ(b["regrids"], 80);
  EXPECT_LT(b["volume_error_rel"].get<double>(), 1e-6);
  for (const char* g : {"g3", "g6"})
    EXPECT_NEAR(b["gauges"][g]["height_m"].get<double>(), a["gauges"][g]["height_m"].get<double>(), 1e-6) << g;
}
