// Statics before dynamics through the CLI (docs/statics.md): `nwt statics`, the
// equilibrium a run starts from (summary.json, bodies.csv), the seed's catamaran at
// rest in still water, the trimaran, and the failures (exit 2 naming the body).
// Built twice: test_statics_cli (fast) and, with NWT_STATICS_VALIDATION, the 20 s run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "nwt_cli_util.h"

namespace fs = std::filesystem;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_statics_cli";
const std::string kData = std::string(NWT_SOURCE_DIR) + "/data/";
int nwt(const std::string& args) { return nwt_test::runNwt(kWork, args); }
using nwt_test::slurp;
std::string err() { return slurp(nwt_test::errPath(kWork)); }
constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// The columns of a CSV file by name.
std::vector<std::vector<double>> columns(const fs::path& p, const std::vector<std::string>& names) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) head.push_back(c);
  std::vector<int> idx;
  for (const auto& n : names) idx.push_back(int(std::find(head.begin(), head.end(), n) - head.begin()));
  std::vector<std::vector<double>> out(names.size());
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream rs(line);
    for (std::string v; std::getline(rs, v, ',');) row.push_back(std::stod(v));
    for (size_t k = 0; k < names.size(); ++k) out[k].push_back(row.at(idx[k]));
  }
  return out;
}

/// Largest |roll - roll(0)| [deg] and |y - y(0)| [m] of the hulls over bodies.csv.
void drift(const fs::path& csv, const std::vector<std::string>& hulls, double& roll, double& heave) {
  roll = heave = 0.0;
  for (const auto& h : hulls) {
    const auto c = columns(csv, {h + ".roll", h + ".y"});
    for (size_t i = 0; i < c[0].size(); ++i) {
      roll = std::max(roll, std::abs(c[0][i] - c[0][0]) / kDeg);
      heave = std::max(heave, std::abs(c[1][i] - c[1][0]));
    }
  }
}

/// The seed's catamaran in still water from statics for `end` seconds: at rest within
/// 0.01 deg of roll and 0.1 mm of heave (issue 16; before statics it drifted ~0.3 deg).
void stillCatamaran(const std::string& end) {
  const fs::path out = kWork / ("still_" + end);
  fs::remove_all(out);
  ASSERT_EQ(nwt("run " + kData + "catamaran.yaml --out " + out.string() + " --set wavemaker.type=none --set time.end=" +
                end + " --set output.plots=false --set output.snapshot_every=0 --quiet"),
            0)
      << err();
  double roll, heave;
  drift(out / "bodies.csv", {"hull1", "hull2"}, roll, heave);
  EXPECT_LT(roll, 0.01);
  EXPECT_LT(heave, 1e-4);
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  ASSERT_TRUE(j.contains("statics"));
  EXPECT_LE(j["statics"]["residual"].get<double>(), 1e-10);
  // The run starts at the equilibrium heel, not at the given upright pose.
  const auto c = columns(out / "bodies.csv", {"hull1.roll"});
  EXPECT_NEAR(c[0][0], j["statics"]["bodies"]["hull1"]["heel_deg"].get<double>() * kDeg, 1e-9);
  EXPECT_GT(std::abs(c[0][0]), 0.1 * kDeg);
}
}  // namespace

#ifdef NWT_STATICS_VALIDATION  // test_statics_validation (LABELS validation): the 20 s, ~70 s wall
TEST(StaticsValidation, CatamaranStaysAtRestInStillWaterFor20s) { stillCatamaran("20"); }
#else
TEST(StaticsCli, CatamaranStaysAtRestInStillWater) { stillCatamaran("0.1"); }

TEST(StaticsCli, PrintsTheEquilibriumOfTheTrimaran) {
  ASSERT_EQ(nwt("statics " + kData + "trimaran.yaml"), 0) << err();
  const std::string o = slurp(nwt_test::outPath(kWork));
  for (const char* h : {"hull1", "hull2", "hull3"}) EXPECT_NE(o.find(h), std::string::npos) << o;
  EXPECT_NE(o.find("Newton iterations"), std::string::npos) << o;
  double residual = 1;
  const auto at = o.find("residual |f|/(W, W L) = ");
  ASSERT_NE(at, std::string::npos) << o;
  residual = std::stod(o.substr(at + 24));
  EXPECT_LE(residual, 1e-10) << o;
}

TEST(StaticsCli, TooHeavyHullSinksWithExit2NamingIt) {
  // A lone hull of 1.5 times the mass its whole section can float.
  EXPECT_EQ(nwt("statics " + kData + "seed_hull_roll.yaml --set bodies.0.mass=600"), 2);
  EXPECT_NE(err().find("`hull` sinks"), std::string::npos) << err();
  EXPECT_NE(err().find("last residual"), std::string::npos) << err();
  // The run refuses it before writing anything.
  const fs::path out = kWork / "sinks";
  fs::remove_all(out);
  EXPECT_EQ(nwt("run " + kData + "seed_hull_roll.yaml --set bodies.0.mass=600 --out " + out.string()), 2);
  EXPECT_NE(err().find("`hull` sinks"), std::string::npos) << err();
  EXPECT_FALSE(fs::exists(out));
}

TEST(StaticsCli, StaticsKeyIsCheckedAndCanBeTurnedOff) {
  EXPECT_EQ(nwt("check " + kData + "catamaran.yaml --set initial.statics=maybe"), 2);
  EXPECT_NE(err().find("initial.statics"), std::string::npos) << err();
  ASSERT_EQ(nwt("check " + kData + "catamaran.yaml"), 0) << err();
  EXPECT_NE(slurp(nwt_test::outPath(kWork)).find("statics: true"), std::string::npos);
  ASSERT_EQ(nwt("check " + kData + "flap_tank.yaml"), 0) << err();
  EXPECT_NE(slurp(nwt_test::outPath(kWork)).find("statics: false"), std::string::npos);
  // Off: the run starts from the given upright pose.
  const fs::path out = kWork / "off";
  fs::remove_all(out);
  ASSERT_EQ(nwt("run " + kData + "catamaran.yaml --set initial.statics=false --set time.end=0.02 --out " + out.string() +
                " --set output.plots=false --set output.snapshot_every=0 --quiet"),
            0)
      << err();
  EXPECT_EQ(columns(out / "bodies.csv", {"hull1.roll"})[0][0], 0.0);
  EXPECT_FALSE(nlohmann::json::parse(slurp(out / "summary.json")).contains("statics"));
}

TEST(StaticsCli, CarriedHullCannotBeReleasedAlone) {
  EXPECT_EQ(nwt("check " + kData + "catamaran.yaml --set bodies.1.initial.dy=0.01"), 2);
  EXPECT_NE(err().find("beams.0.to"), std::string::npos) << err();
  EXPECT_NE(err().find("catamaran.yaml:"), std::string::npos) << err();
}
#endif
