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
  // measured: t = 35.66 s, x = 5.705 m (beside hull 2, on its lee side; with
  // time.corrector_reuse = 0, 35.40 s and 5.697 m: the waterline node's run-up before
  // the crossing is fast, and a 1e-6 change of the path moves its end by 0.26 s)
  EXPECT_NEAR(a["failed_at"]["t_s"].get<double>(), 35.66, 0.05);
  EXPECT_NEAR(a["failed_at"]["x_m"].get<double>(), 5.70, 0.2);
  ASSERT_EQ(nwt("run " + kClose + kRegrid + " --out " + on.string()), 0);
  const auto b = summary(on);
  EXPECT_EQ(b["status"], "completed");
  EXPECT_GE(b["regrids"].get<long>(), 1);  // measured: 9
  // the regrids keep the volume and the energy balance at the level of the run without
  // them or better (measured 8.4e-7 / 2.6e-5 over 40 s against 8.1e-5 / 9.2e-3 until
  // 35.40 s, before time.corrector_reuse): 2x tolerance
  EXPECT_LT(b["volume_error_rel"].get<double>(), 2.0 * a["volume_error_rel"].get<double>());
  EXPECT_LT(b["energy_balance_error_rel"].get<double>(), 2.0 * a["energy_balance_error_rel"].get<double>());
}

// 80 regrids of every segment (every 10 RK4 steps) of data/flap_tank.yaml in 20 s: the
// largest volume error stays below 1e-6 (measured 3.6e-7; 3.3e-8 without) and the gauge
// heights within 1e-6 m of the run without regridding (measured 1.4e-7 m).
TEST(LongRuns, FlapTankRegriddedKeepsVolumeAndHeights) {
  fs::create_directories(kWork);
  const std::string flap = std::string(NWT_SOURCE_DIR) + "/data/flap_tank.yaml --set output.plots=false --quiet -f";
  const fs::path off = kWork / "flap_off", on = kWork / "flap_regrid";
  ASSERT_EQ(nwt("run " + flap + " --out " + off.string()), 0);
  ASSERT_EQ(nwt("run " + flap + " --set mesh.regrid_every=10 --out " + on.string()), 0);
  const auto a = summary(off), b = summary(on);
  EXPECT_EQ(b["regrids"], 80);
  EXPECT_LT(b["volume_error_rel"].get<double>(), 1e-6);
  for (const char* g : {"g3", "g6"})
    EXPECT_NEAR(b["gauges"][g]["height_m"].get<double>(), a["gauges"][g]["height_m"].get<double>(), 1e-6) << g;
}
