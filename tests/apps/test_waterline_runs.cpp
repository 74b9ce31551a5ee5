// The fast versions of the 60 s waterline runs of test_waterline_validation (seconds
// each): the data files' first seconds, where the roll reaches 15 deg, the waves arrive and
// the released section falls through its draft, complete with their volume and energy.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "nwt_cli_util.h"

namespace fs = std::filesystem;
using nwt_test::slurp;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_waterline_runs";

/// Runs data/<file> with `sets` and the plots off; its summary.json (status completed asserted).
nlohmann::json run(const std::string& file, const std::string& tag, const std::string& sets) {
  const fs::path out = nwt_test::freshDir(kWork, tag);
  const int rc = nwt_test::runNwt(kWork, "run " + std::string(NWT_SOURCE_DIR) + "/data/" + file +
                                             " --set output.plots=false --set output.snapshot_every=0 --quiet " +
                                             sets + " --out " + out.string());
  EXPECT_EQ(rc, 0) << slurp(nwt_test::errPath(kWork));
  const nlohmann::json s = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(s["status"], "completed") << s["error"];
  return s;
}
}  // namespace

// 4 s of the forced roll: the 3 s ramp to 15 deg and a period at it; the volume to 1e-5
// (measured 1.4e-6, the beaches not yet reached by the waves).
TEST(WaterlineRuns, BoxForcedRollRampsToFifteenDegrees) {
  const nlohmann::json s = run("box_forced_roll.yaml", "box", "--set time.end=4");
  EXPECT_LT(s["volume_error_rel"].get<double>(), 1e-5);
  EXPECT_GT(s["runup"]["box"]["left"]["max_m"].get<double>(), 0.0);
}

// 4 s of the rounded-bilge section in its resonant waves, the ramp cut to 1 s: no event;
// the generating-absorbing zone at 1-3.2 m relaxes the surface toward the incident wave and
// does not keep the volume, so the volume is checked against the same tank without the
// section (`bodies=[]`, the zone's own change): the section and its waterlines may add at
// most the 1e-5 of V0 that the closed-tank runs here keep. (Measured: 1.8558e-5 with the
// section, 1.8456e-5 without.)
TEST(WaterlineRuns, BilgeSectionMeetsItsWaves) {
  const std::string sets = "--set time.end=4 --set wavemaker.ramp=1";
  const nlohmann::json s = run("bilge_waves.yaml", "bilge_waves", sets);
  const nlohmann::json alone = run("bilge_waves.yaml", "bilge_waves_no_body", sets + " --set bodies=[]");
  EXPECT_LT(s["volume_error_rel"].get<double>(), alone["volume_error_rel"].get<double>() + 1e-5);
  EXPECT_EQ(s["events"]["total"].get<int>(), 0);
}

// 2 s of the heave decay from half the draft: the fall and the first rebound, the fluid's
// and the body's energy kept to 2e-3 (the closed tank: no wavemaker, no beach).
TEST(WaterlineRuns, BilgeSectionFallsFromHalfItsDraft) {
  const nlohmann::json s = run("bilge_heave_decay.yaml", "heave_decay", "--set time.end=2");
  EXPECT_LT(s["volume_error_rel"].get<double>(), 1e-5);
  EXPECT_LT(s["energy_balance_error_rel"].get<double>(), 2e-3);
}
