// The wave report of the default run (issue 33, section 3): `nwt run data/catamaran.yaml`
// splits the first harmonics at its gauges g2 (2 m) and g3 (3 m), in front of the hulls,
// into the incident wave and the hulls' reflection (Goda & Suzuki 1976), over the window in
// which both are steady and the flap has not yet sent the reflection back
// (apps/output/wave_report.h); the incident H must be within 3% of the linear target
// (Biesel's flap transfer function, 50 mm; the tolerance). Figures in
// docs/validation.md, "The wave report". Long (a 20 s coupled run): LABELS validation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "nwt_cli_util.h"

namespace fs = std::filesystem;

TEST(WaveReportValidation, DefaultCatamaranRunsIncidentHeightIsTheTarget) {
  const fs::path work = fs::path(NWT_BINARY_DIR) / "test_wave_report_validation", out = work / "catamaran";
  fs::remove_all(out);
  ASSERT_EQ(nwt_test::runNwt(work, "run " + std::string(NWT_SOURCE_DIR) + "/data/catamaran.yaml --set output.plots=false "
                                       "--set output.snapshot_every=0 --quiet --out " + out.string()),
            0)
      << nwt_test::slurp(nwt_test::errPath(work));
  const auto j = nlohmann::json::parse(nwt_test::slurp(out / "summary.json"));
  const auto& iw = j["incident_wave"];
  ASSERT_EQ(iw["method"], "goda_suzuki_1976") << iw.dump();
  const double H = iw["height_m"].get<double>(), Hl = iw["linear_height_m"].get<double>();
  std::printf("incident H = %.5f m, linear %.5f m (%+.2f%%), reflected %.5f m, Kr = %.3f, window %.2f-%.2f s\n", H, Hl,
              100 * (H / Hl - 1), iw["reflected_height_m"].get<double>(), iw["reflection_coefficient"].get<double>(),
              iw["window_s"][0].get<double>(), iw["window_s"][1].get<double>());
  RecordProperty("incident_height_m", std::to_string(H));
  RecordProperty("reflection_coefficient", std::to_string(iw["reflection_coefficient"].get<double>()));
  EXPECT_NEAR(H / Hl, 1.0, 0.03);
  EXPECT_TRUE(iw["well_spaced"].get<bool>());
}
