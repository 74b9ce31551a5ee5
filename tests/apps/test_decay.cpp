// Decay tests end to end (nwt run, then nwt analyze --decay roll; docs/waves.md, "Decay
// tests"): the seed's hull upright (its centre of mass on its centre line, so that roll does not
// exchange energy with heave), released 0.1 rad from rest in still water, once without and
// once with damping.linear [0, 0, 3] N m s/rad and quadratic [0, 0, 40] N m s^2/rad^2. The
// damped run's fitted B1 and B2 less those of the radiation alone (the run without) must give
// back the given ones within 3 % (the tolerance), by both fits (Froude's extinction
// curve and the equivalent linear damping against amplitude). The fast test runs a coarse mesh
// for 20 s (about 4 s a run); the validation one the data file's mesh (label validation).
// Measured spread, docs/validation.md "Decay tests": within -1.6 .. +1.8 % here; over two
// meshes, two releases and two damping levels -3.0 .. +4.4 % of the total, and the fitted
// added damping is low by about w a44'(w) / (2 (I + a44)) = 1.5 % (the frequency dependence of
// the roll added inertia, which a constant-coefficient decay model does not have).
// Also: roll: ikeda's coefficients in summary.json and the end report.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "nwt_cli_util.h"

namespace fs = std::filesystem;

namespace {
#ifdef NWT_DECAY_VALIDATION
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_decay_validation";
#else
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_decay";
#endif
const std::string kSeed = std::string(NWT_SOURCE_DIR) + "/data/seed_hull_roll.yaml";
const std::string kUpright =
    " --set bodies.0.center_of_mass=[0,-0.304] --set bodies.0.roll=0 --set bodies.0.initial.droll=0.1"
    " --set time.end=20 --set output.snapshot_every=0 --set output.plots=false --quiet --force";
#ifdef NWT_DECAY_VALIDATION
const std::string kMesh;  // the data file's: 0.08 m free surface, 9 nodes a segment, dt 0.02 s
#else
const std::string kMesh =
    " --set mesh.free_surface_spacing=0.16 --set mesh.wall_spacing=0.25 --set mesh.bottom_spacing=0.5"
    " --set bodies.0.nodes_per_segment=5 --set time.dt=0.04";
#endif

int nwt(const std::string& args) { return nwt_test::runNwt(kWork, args); }
using nwt_test::slurp;

nlohmann::json json(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

/// decay.json of a run of the upright seed hull with `extra` --set arguments.
nlohmann::json decay(const std::string& name, const std::string& extra) {
  const fs::path out = kWork / name;
  EXPECT_EQ(nwt("run " + kSeed + " --out " + out.string() + kUpright + kMesh + extra), 0)
      << slurp(nwt_test::errPath(kWork));
  EXPECT_EQ(nwt("analyze " + out.string() + " --decay roll"), 0) << slurp(nwt_test::errPath(kWork));
  return json(out / "decay.json");
}
}  // namespace

#ifdef NWT_DECAY_VALIDATION  // test_decay_validation (LABELS validation): the data file's mesh, ~35 s wall
#define DECAY_SUITE DecayValidation
#else
#define DECAY_SUITE Decay
#endif
TEST(DECAY_SUITE, GivenDampingPlusRadiationIsFittedBack) {
  const nlohmann::json rad = decay("radiation", "");
  const nlohmann::json tot = decay("damped", " --set 'bodies.0.damping={linear: [0, 0, 3], quadratic: [0, 0, 40]}'");
  const nlohmann::json summary = json(kWork / "damped" / "summary.json");
  EXPECT_EQ(summary["damping"]["hull"]["linear"][2].get<double>(), 3.0);
  EXPECT_EQ(summary["damping"]["hull"]["quadratic"][2].get<double>(), 40.0);
  EXPECT_EQ(rad["stiffness"], tot["stiffness"]);  // the hydrostatic K44 about G at the equilibrium
  for (const char* fit : {"froude", "equivalent_linear"}) {
    const double b = tot[fit]["B1"].get<double>() - rad[fit]["B1"].get<double>();
    const double q = tot[fit]["B2"].get<double>() - rad[fit]["B2"].get<double>();
    std::printf("  %s: radiation B1 %.4f B2 %.4f; damped B1 %.4f B2 %.4f; "
                "difference %.4f (%+.2f %%), %.3f (%+.2f %%)\n",
                fit, rad[fit]["B1"].get<double>(), rad[fit]["B2"].get<double>(), tot[fit]["B1"].get<double>(),
                tot[fit]["B2"].get<double>(), b, 100 * (b / 3 - 1), q, 100 * (q / 40 - 1));
    ::testing::Test::RecordProperty(std::string(fit) + "_B1_error_percent", std::to_string(100 * (b / 3 - 1)));
    ::testing::Test::RecordProperty(std::string(fit) + "_B2_error_percent", std::to_string(100 * (q / 40 - 1)));
    EXPECT_NEAR(b, 3.0, 0.03 * 3.0) << fit;
    EXPECT_NEAR(q, 40.0, 0.03 * 40.0) << fit;
  }
  // The roll frequency, and the added inertia from it (K44 / w0^2 - I), are the radiation run's.
  EXPECT_NEAR(rad["f0_hz"].get<double>(), 0.471, 0.003);
  EXPECT_GT(rad["inertia_added"].get<double>(), 3.5);
  EXPECT_LT(rad["inertia_added"].get<double>(), 5.0);
}

#ifndef NWT_DECAY_VALIDATION
// roll: ikeda on the seed's hull: the barge formula at its chines, in summary.json and the
// end report (1 s is enough); the coefficients themselves: tests/bem/test_roll_damping.cpp.
TEST(Decay, IkedaCoefficientsInTheSummaryAndTheReport) {
  const fs::path out = kWork / "ikeda";
  ASSERT_EQ(nwt("run " + std::string(NWT_SOURCE_DIR) + "/data/seed_hull_roll_ikeda.yaml --out " + out.string() +
                " --set time.end=0.2 --set output.snapshot_every=0 --set output.plots=false --force"),
            0)
      << slurp(nwt_test::errPath(kWork));
  const nlohmann::json d = json(out / "summary.json")["damping"]["hull"];
  EXPECT_EQ(d["ikeda"]["method"], "barge");
  EXPECT_NEAR(d["ikeda"]["C_R"].get<double>(), 0.6657, 1e-4);
  EXPECT_NEAR(d["ikeda"]["section"]["corner_depth_m"].get<double>(), 0.432, 1e-12);
  EXPECT_DOUBLE_EQ(d["quadratic"][2].get<double>(), d["ikeda"]["B2_N_m_s2_per_rad2"].get<double>());
  const std::string report = slurp(nwt_test::errPath(kWork));
  EXPECT_NE(report.find("damping    hull     ikeda (barge): C_R 0.6657"), std::string::npos) << report;
}
#endif
