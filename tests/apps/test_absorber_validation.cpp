// The generating-absorbing zone in a reflecting tank (data/absorber_tank.yaml; figures
// in docs/validation.md, "Absorbing the reflections at the paddle"). Three runs: with
// the zone, without it, and a reference with a beach instead of the zone (no reflection
// at all). Between the flap and the zone (gauge g06, 0.6 m) the first harmonic of the
// wave over 5 s windows from 5 s to 30 s must stay within 2% of the reference's with
// the zone; without it the wall's reflection, re-reflected by the flap, must move it by
// more than 20% in some window (so the check can fail). Long: LABELS validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "nwt/bem/analytic/harmonic_fit.h"
#include "nwt_cli_util.h"

namespace fs = std::filesystem;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_absorber_validation";


/// First-harmonic amplitudes [m] of gauge g06 at 1 Hz over [5, 10), [10, 15), ... [25, 30) s.
std::vector<double> windows(const std::string& sets, const std::string& tag) {
  const fs::path out = kWork / tag;
  fs::remove_all(out);
  EXPECT_EQ(nwt_test::runNwt(kWork, "run " + std::string(NWT_SOURCE_DIR) + "/data/absorber_tank.yaml" + sets +
                                        " --quiet --out " + out.string()),
            0)
      << nwt_test::slurp(nwt_test::errPath(kWork));
  auto c = nwt_test::readColumns(out / "gauges.csv");
  std::vector<double> a;
  for (double t0 = 5.0; t0 < 29.0; t0 += 5.0)
    a.push_back(nwt::bem::analytic::fitFirstHarmonic(c["t"], c["g06"], 2 * M_PI, t0, t0 + 5.0 - 1e-9).amplitude);
  return a;
}
}  // namespace

TEST(AbsorberValidation, ZoneMakesAReflectingTankLookAbsorbingAtThePaddle) {
  fs::create_directories(kWork);
  const auto zone = windows("", "zone");
  const auto wall = windows(" --set absorber.length=0", "wall");
  const auto beach = windows(" --set absorber.length=0 --set beach.enabled=true", "beach");
  double worstZone = 0.0, worstWall = 0.0;
  for (size_t i = 0; i < beach.size(); ++i) {
    worstZone = std::max(worstZone, std::abs(zone[i] / beach[i] - 1.0));
    worstWall = std::max(worstWall, std::abs(wall[i] / beach[i] - 1.0));
    std::printf("window %zu: beach %.3f mm, zone %.3f mm, wall %.3f mm\n", i, 1e3 * beach[i], 1e3 * zone[i], 1e3 * wall[i]);
  }
  EXPECT_LT(worstZone, 0.02);
  EXPECT_GT(worstWall, 0.20);
}
