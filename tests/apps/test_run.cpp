// `nwt run` end to end: the outputs of a short run, a run that goes bad (exit 3,
// complete rows left behind), and an existing output folder (exit 2, untouched).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>
#include <regex>
#include <string>
#include <tuple>

#include "nwt_cli_util.h"

namespace fs = std::filesystem;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_run";

int nwt(const std::string& args) { return nwt_test::runNwt(kWork, args); }
using nwt_test::slurp;
// The flap tank as these tests were written for: RK4 at 0.025 s (the file ships ABM4, dt auto).
const std::string kFlap = std::string(NWT_SOURCE_DIR) + "/data/flap_tank.yaml --set time.integrator=rk4 --set time.dt=0.025";
const std::string kShort = " --set time.end=0.5 --set output.plots=false --set output.snapshot_every=0.25 --quiet";
}  // namespace

TEST(Run, ShortRunWritesEveryOutput) {
  fs::create_directories(kWork);
  const fs::path out = kWork / "short";
  fs::remove_all(out);
  ASSERT_EQ(nwt("run " + kFlap + " --out " + out.string() + kShort), 0) << slurp(nwt_test::errPath(kWork));
  const std::string g = slurp(out / "gauges.csv");
  EXPECT_EQ(g.substr(0, g.find('\n')), "t,g3,g6");
  EXPECT_EQ(std::count(g.begin(), g.end(), '\n'), 1 + 21);  // header + t = 0, 0.025, ..., 0.5
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["steps"], 20);
  EXPECT_LT(j["volume_error_rel"].get<double>(), 1e-6);
  EXPECT_TRUE(fs::exists(out / "snapshots" / "tank_000002.vtp"));
  const std::string pvd = slurp(out / "tank.pvd");
  EXPECT_NE(pvd.find("snapshots/tank_000002.vtp"), std::string::npos);
}

// time.dt: auto: the run takes the chosen step, and summary.json states it with the
// limits that chose it; a given step is stated too, without the limits.
TEST(Run, AutoTimeStepIsInTheSummary) {
  fs::create_directories(kWork);
  const fs::path out = kWork / "auto_dt";
  fs::remove_all(out);
  ASSERT_EQ(nwt("run " + kFlap + " --out " + out.string() + kShort + " --set time.dt=auto"), 0)
      << slurp(nwt_test::errPath(kWork));
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  const double dt = j["dt_s"].get<double>();
  const auto& a = j["dt_auto"];
  EXPECT_LE(dt, a["stability_s"].get<double>());
  EXPECT_LE(dt, a["accuracy_s"].get<double>());
  EXPECT_GT(a["courant_s"].get<double>(), 0.0);  // reported, not a limit
  EXPECT_EQ(a["phase_error_rad"].get<double>(), 1e-4);
  EXPECT_EQ(j["steps"].get<long>(), std::lround(std::ceil(0.5 / dt - 1e-9)));  // to time.end at least
  fs::remove_all(out);
  ASSERT_EQ(nwt("run " + kFlap + " --out " + out.string() + kShort), 0) << slurp(nwt_test::errPath(kWork));
  const auto k = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(k["dt_s"].get<double>(), 0.025);
  EXPECT_FALSE(k.contains("dt_auto"));
}

// The outputs do not change the run: with time.dt: auto, rows every 0.05 s or 0.1 s
// (neither a whole number of steps) take the same step, the same paddle.csv (every
// step) bit for bit, and the same rows at their common times (each interpolated from
// the same four steps); the rows are at k output_every.
TEST(Run, OutputIntervalDoesNotChangeTheRun) {
  fs::create_directories(kWork);
  auto run = [&](const std::string& every) {
    const fs::path out = kWork / ("every_" + every);
    fs::remove_all(out);
    EXPECT_EQ(nwt("run " + kFlap + " --out " + out.string() + kShort + " --set time.dt=auto --set output.output_every=" +
                  every),
              0)
        << slurp(nwt_test::errPath(kWork));
    return out;
  };
  const fs::path a = run("0.05"), b = run("0.1");
  const auto ja = nlohmann::json::parse(slurp(a / "summary.json")), jb = nlohmann::json::parse(slurp(b / "summary.json"));
  EXPECT_EQ(ja["dt_s"], jb["dt_s"]);
  const double dt = ja["dt_s"].get<double>();
  EXPECT_GT(std::abs(0.05 / dt - std::round(0.05 / dt)), 0.01) << "the test needs outputs between the steps";
  EXPECT_EQ(slurp(a / "paddle.csv"), slurp(b / "paddle.csv"));
  auto lines = [](const std::string& text) {
    std::vector<std::string> v;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) v.push_back(l);
    return v;
  };
  for (const char* f : {"gauges.csv", "tank.csv"}) {
    const auto la = lines(slurp(a / f)), lb = lines(slurp(b / f));
    ASSERT_EQ(la.size(), 1u + 11u) << f;  // header + t = 0, 0.05, ..., 0.5
    ASSERT_EQ(lb.size(), 1u + 6u) << f;
    for (size_t k = 0; k < lb.size(); ++k) EXPECT_EQ(lb[k], la[k == 0 ? 0 : 2 * k - 1]) << f << " row " << k;
    EXPECT_EQ(la[3].substr(0, la[3].find(',')), "0.1") << f;
  }
}

TEST(Run, RunThatGoesBadExitsThreeAndKeepsRows) {
  fs::create_directories(kWork);
  const fs::path out = kWork / "bad";
  fs::remove_all(out);
  // A 0.4 m flap stroke at 1.5 Hz in 1 m of water tangles the surface at once.
  const int code = nwt("run " + kFlap + " --out " + out.string() + kShort +
                       " --set wavemaker.wave_height=0 --set wavemaker.amplitude=0.4"
                       " --set wavemaker.frequency=1.5 --set wavemaker.ramp=0.2");
  EXPECT_EQ(code, 3);
  const std::string err = slurp(nwt_test::errPath(kWork));
  EXPECT_NE(err.find("run went bad at t = "), std::string::npos) << err;
  EXPECT_NE(err.find("crossed"), std::string::npos) << err;
  const auto j = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(j["status"], "failed");
  EXPECT_EQ(j["exit_code"], 3);
  // where and when: the time and the x of the crossing nodes, also in the message
  ASSERT_TRUE(j["failed_at"].is_object()) << j.dump(2);
  const double xBad = j["failed_at"]["x_m"].get<double>(), tBad = j["failed_at"]["t_s"].get<double>();
  EXPECT_GT(xBad, 0.0);
  EXPECT_LT(xBad, 15.0);
  EXPECT_GT(tBad, 0.0);
  EXPECT_LE(tBad, 0.5 + 1e-9);
  EXPECT_NE(err.find(", x = "), std::string::npos) << err;
  EXPECT_NE(j["failed_at"]["message"].get<std::string>().find("between the wavemaker and the far wall"), std::string::npos)
      << j.dump(2);
  const std::string g = slurp(out / "gauges.csv");
  ASSERT_FALSE(g.empty());
  EXPECT_EQ(g.back(), '\n');  // complete rows only
  bool lastGood = false;
  for (const auto& e : fs::directory_iterator(out / "snapshots"))
    lastGood |= e.path().filename().string().find("last_good") != std::string::npos;
  EXPECT_TRUE(lastGood);
  // A checkpoint of the last good state, named in summary.json.
  EXPECT_TRUE(fs::exists(out / "checkpoint" / "LATEST"));
  ASSERT_TRUE(j["checkpoint"].is_string()) << j.dump();
  EXPECT_TRUE(fs::exists(j["checkpoint"].get<std::string>()));
}

TEST(Run, ExistingOutputFolderIsNotOverwritten) {
  fs::create_directories(kWork / "taken");
  std::ofstream(kWork / "taken" / "mine.txt") << "keep";
  EXPECT_EQ(nwt("run " + kFlap + " --out " + (kWork / "taken").string() + kShort), 2);
  EXPECT_NE(slurp(nwt_test::errPath(kWork)).find("--force"), std::string::npos);
  EXPECT_EQ(slurp(kWork / "taken" / "mine.txt"), "keep");
}

TEST(Run, BodiesWriteBodiesCsv) {
  fs::create_directories(kWork);
  const fs::path out = kWork / "bodies";
  fs::remove_all(out);
  const std::string file = std::string(NWT_SOURCE_DIR) + "/data/heave_decay.yaml";
  ASSERT_EQ(nwt("run " + file + " --out " + out.string() +
                " --set time.end=0.139 --set output.plots=false --set output.snapshot_every=0 --quiet"),
            0)
      << slurp(nwt_test::errPath(kWork));
  const std::string b = slurp(out / "bodies.csv");
  EXPECT_EQ(b.substr(0, b.find('\n')), "t,cylinder.x,cylinder.y,cylinder.roll,cylinder.fx,cylinder.fy,cylinder.mz");
  EXPECT_EQ(std::count(b.begin(), b.end(), '\n'), 1 + 11);
  // Released 5 mm above equilibrium, the cylinder falls.
  const std::string last = b.substr(b.rfind('\n', b.size() - 2) + 1);
  double t, x, y;
  ASSERT_EQ(std::sscanf(last.c_str(), "%lf,%lf,%lf", &t, &x, &y), 3);
  EXPECT_LT(y, 0.005);
  EXPECT_NEAR(x, 2.0, 1e-9);
}

TEST(Run, OverlappingBodiesAreRejected) {
  fs::create_directories(kWork);
  const std::string file = std::string(NWT_SOURCE_DIR) + "/data/floating_box.yaml";
  EXPECT_EQ(nwt("check " + file + " --set bodies.0.position.0=0.1"), 2);
  EXPECT_NE(slurp(nwt_test::errPath(kWork)).find("bodies.0"), std::string::npos) << slurp(nwt_test::errPath(kWork));
}

namespace {
// Two box hulls of the seed's mass and inertia joined by the seed's 7-link beam. Each
// box has G at its waterline, above its metacentre (GM = -0.13 m), and the beam's
// springs cannot hold it: statically unstable, so it runs from the given pose.
const std::string kCatamaran = R"(name: cat
initial: {statics: false}
tank: {length: 12.0, depth: 1.0}
wavemaker: {type: flap, hinge_height: 0, frequency: 1.0, amplitude: 0.01, wave_height: 0, ramp: 2, stop: .inf}
beach: {enabled: true, length: 4.0}
mesh: {free_surface_spacing: 0.08, wall_spacing: 0.1, bottom_spacing: 0.3}
time: {dt: 0.01, end: 0.1, integrator: rk4}
gauges: [{name: g2, x: 2.0}]
output: {plots: false, snapshot_every: 0}
bodies:
  - {name: hull1, shape: polygon, vertices: [[-0.3, -0.4], [0.3, -0.4], [0.3, 0.2], [-0.3, 0.2]], mass: 237.3, inertia: 20.0, position: [5.3, 0.0]}
  - {name: hull2, shape: polygon, vertices: [[-0.3, -0.4], [0.3, -0.4], [0.3, 0.2], [-0.3, 0.2]], mass: 237.3, inertia: 20.0, position: [6.7, 0.0]}
beams:
  - {name: beam, from: hull1, to: hull2, links: 7, link_mass: 0.9, stiffness: 67.71, damping: 0.1}
)";
std::vector<double> readNumbers(const fs::path& p) {
  std::vector<double> v;
  std::ifstream in(p);
  for (double x; in >> x;) v.push_back(x);
  return v;
}
}  // namespace

// nwt modes: 3 rigid planar modes, then the hulls rocking in opposite senses on the
// six springs in series, f = sqrt(2 (c/6) / I) / 2 pi = 0.1691 Hz for I = 20 kg m^2
// (the hulls' inertia about the beam ends; the links add 0.7%), then the beam modes.
TEST(Run, ModesOfTheCatamaranStructure) {
  fs::create_directories(kWork);
  const fs::path file = nwt_test::testFile(kWork, "cat.yaml");  // one per test: ctest runs them side by side
  std::ofstream(file) << kCatamaran;
  ASSERT_EQ(nwt("modes " + file.string()), 0) << slurp(nwt_test::errPath(kWork));
  const std::vector<double> f = readNumbers(nwt_test::outPath(kWork));
  ASSERT_EQ(f.size(), 9u);  // [x, y, phi1, ..., phi7] of the seed's Eq. 8
  for (int i = 0; i < 3; ++i) EXPECT_EQ(f[i], 0.0);
  EXPECT_NEAR(f[3], std::sqrt(2.0 * 67.71 / 6.0 / 20.0) / (2.0 * M_PI), 0.02 * f[3]);
  for (size_t i = 4; i < f.size(); ++i) EXPECT_GT(f[i], f[i - 1]);
  ASSERT_EQ(nwt("modes " + file.string() + " --set beams.0.rigid=true"), 0);
  EXPECT_EQ(readNumbers(nwt_test::outPath(kWork)), std::vector<double>({0.0, 0.0, 0.0}));
}

TEST(Run, CatamaranWritesJointsAndLinks) {
  fs::create_directories(kWork);
  const fs::path file = nwt_test::testFile(kWork, "cat.yaml"), out = kWork / "cat";
  std::ofstream(file) << kCatamaran;
  fs::remove_all(out);
  ASSERT_EQ(nwt("run " + file.string() + " --out " + out.string() + " --quiet"), 0) << slurp(nwt_test::errPath(kWork));
  const std::string j = slurp(out / "joints.csv");
  const std::string header = j.substr(0, j.find('\n'));
  EXPECT_EQ(header.substr(0, 60), "t,beam.root.angle,beam.root.moment,beam.root.rx,beam.root.ry");
  EXPECT_NE(header.find("beam.j6.rmz,beam.end.angle"), std::string::npos);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), 8 * 5);  // root, 6 pins, end
  EXPECT_EQ(std::count(j.begin(), j.end(), '\n'), 1 + 11);
  const std::string b = slurp(out / "bodies.csv");
  const std::string bh = b.substr(0, b.find('\n'));
  EXPECT_EQ(bh.substr(0, 13), "t,hull1.x,hul");
  EXPECT_NE(bh.find("hull2.mz,beam.link1.x"), std::string::npos);  // hulls first, then the links
  EXPECT_EQ(std::count(bh.begin(), bh.end(), ','), 9 * 6);
  // Its statics finds the upright equilibrium unstable: exit 2 naming a hull.
  EXPECT_EQ(nwt("statics " + file.string()), 2);
  EXPECT_NE(slurp(nwt_test::errPath(kWork)).find("capsizes"), std::string::npos) << slurp(nwt_test::errPath(kWork));
}

TEST(Run, BeamEndsMustBeOnTheirHulls) {
  fs::create_directories(kWork);
  const fs::path file = nwt_test::testFile(kWork, "cat.yaml");  // one per test: ctest runs them side by side
  std::ofstream(file) << kCatamaran;
  EXPECT_EQ(nwt("check " + file.string() + " --set beams.0.link_length=0.25"), 2);
  // the distance 6.7 - 5.3 m as a person reads it, not 1.4000000000000004 (issue 18)
  EXPECT_NE(slurp(nwt_test::errPath(kWork)).find("1.4 m, over 7 links = 0.2 m: the ends are not on their hulls"),
            std::string::npos)
      << slurp(nwt_test::errPath(kWork));
  // With link_length left out (as here), the ends are checked on the hull sections all
  // the same (issue 18): 0.4 m above hull 1's deck, or 0.5 m beyond hull 2's side, is
  // more than a quarter of the 0.6 m box (0.15 m): exit 2 at the line, naming both.
  EXPECT_EQ(nwt("check " + file.string() + " --set beams.0.from_point=[0.0,0.6]"), 2);
  EXPECT_NE(slurp(nwt_test::errPath(kWork)).find("(--set beams.0.from_point=[0.0,0.6]): beam `beam`: "
                                                 "beams.0.from_point = [0, 0.6] m is 0.4 m outside the section of "
                                                 "body `hull1`"),
            std::string::npos)
      << slurp(nwt_test::errPath(kWork));
  std::ofstream(file) << std::regex_replace(kCatamaran, std::regex("links: 7,"), "to_point: [-0.8, 0.0], links: 7,");
  EXPECT_EQ(nwt("check " + file.string()), 2);
  EXPECT_NE(slurp(nwt_test::errPath(kWork)).find("cat.yaml:14:"), std::string::npos) << slurp(nwt_test::errPath(kWork));
  EXPECT_NE(slurp(nwt_test::errPath(kWork)).find("beam `beam`: beams.0.to_point = [-0.8, 0] m is 0.5 m outside the "
                                                 "section of body `hull2`"),
            std::string::npos)
      << slurp(nwt_test::errPath(kWork));
  std::ofstream(file) << kCatamaran;
  EXPECT_EQ(nwt("check " + file.string() + " --set beams.0.to=hull1"), 2);
  // A typo'd link count is refused before a model of millions of bodies is built.
  EXPECT_EQ(nwt("check " + file.string() + " --set beams.0.links=7000000"), 2);
  EXPECT_NE(slurp(nwt_test::errPath(kWork)).find("beams.0.links = 7000000: must be an integer in [1, 10000]"),
            std::string::npos)
      << slurp(nwt_test::errPath(kWork));
}

// The trimaran of data/ runs with no code change; the middle hull hangs on beam12
// (its end weld) and carries beam23 (its root weld): both welds carry a moment.
TEST(Run, TrimaranRunsAndTheMiddleHullCarriesBothBeams) {
  fs::create_directories(kWork);
  const fs::path out = kWork / "tri";
  fs::remove_all(out);
  const std::string file = std::string(NWT_SOURCE_DIR) + "/data/trimaran.yaml";
  ASSERT_EQ(nwt("run " + file + " --out " + out.string() +
                " --set time.end=0.05 --set output.plots=false --set output.snapshot_every=0 --quiet"),
            0)
      << slurp(nwt_test::errPath(kWork));
  std::ifstream in(out / "joints.csv");
  std::string header, row;
  std::getline(in, header);
  for (std::string line; std::getline(in, line);) row = line;
  std::vector<std::string> cols, vals;
  std::stringstream hs(header), rs(row);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  for (std::string v; std::getline(rs, v, ',');) vals.push_back(v);
  ASSERT_EQ(cols.size(), vals.size());
  auto value = [&](const std::string& name) {
    const auto it = std::find(cols.begin(), cols.end(), name);
    EXPECT_NE(it, cols.end()) << name;
    return it == cols.end() ? 0.0 : std::stod(vals[it - cols.begin()]);
  };
  EXPECT_GT(std::abs(value("beam12.end.moment")), 1.0);   // [N m]
  EXPECT_GT(std::abs(value("beam23.root.moment")), 1.0);  // [N m]
}

namespace {
// The largest |a - b| / (1e-12 S + 1e-9 |b|) over two CSV files with the same header
// and rows, S the largest |value| of file b: <= 1 when every value agrees to 1e-12 of
// the file's scale or to the CSV's own precision (10 significant digits: a value
// 1e-16 off may print with its 10th digit 1 apart). Columns whose name ends with one of
// `skip` are left out.
double csvRoundOffRatio(const fs::path& a, const fs::path& b, const std::vector<std::string>& skip = {}) {
  auto read = [](const fs::path& f, std::string& header) {
    std::ifstream in(f);
    std::getline(in, header);
    std::vector<std::vector<double>> rows;
    for (std::string line; std::getline(in, line);) {
      std::stringstream ss(line);
      rows.emplace_back();
      for (std::string x; std::getline(ss, x, ',');) rows.back().push_back(std::stod(x));
    }
    return rows;
  };
  std::string ha, hb;
  const auto ra = read(a, ha), rb = read(b, hb);
  EXPECT_EQ(ha, hb) << a << " vs " << b;
  EXPECT_EQ(ra.size(), rb.size()) << a << " vs " << b;
  EXPECT_GT(rb.size(), 5u) << b;
  std::vector<bool> used;
  std::stringstream hs(hb);
  for (std::string c; std::getline(hs, c, ',');)
    used.push_back(std::none_of(skip.begin(), skip.end(), [&](const std::string& s) {
      return c.size() >= s.size() && c.compare(c.size() - s.size(), s.size(), s) == 0;
    }));
  double scale = 0.0, worst = 0.0;
  for (const auto& r : rb)
    for (size_t j = 0; j < r.size(); ++j)
      if (j >= used.size() || used[j]) scale = std::max(scale, std::abs(r[j]));
  for (size_t i = 0; i < std::min(ra.size(), rb.size()); ++i) {
    EXPECT_EQ(ra[i].size(), rb[i].size()) << a << " row " << i;
    for (size_t j = 0; j < std::min(ra[i].size(), rb[i].size()); ++j)
      if (j >= used.size() || used[j])
        worst = std::max(worst, std::abs(ra[i][j] - rb[i][j]) / (1e-12 * scale + 1e-9 * std::abs(rb[i][j])));
  }
  return worst;
}
}  // namespace

// The installed apps `catamaran` and `trimaran` (apps/examples/03, 04: built with the C++
// API, no scenario file) give the results of `nwt run` on data/catamaran.yaml and
// data/trimaran.yaml: the same model and the same RunRecorder, so the same rows of
// every CSV file to round-off and the same summary. Not bit for bit: the static
// equilibrium differs in its last bits (the hulls' fx at t = 0: -1.7e-12 vs -6.9e-12 N/m
// on a weight of 2359 N/m), and every value after it (measured over 1 s, Intel Xeon with
// AVX-512, 2026-12-18: csvRoundOffRatio at most 0.45 for the catamaran and 0.64 for the
// trimaran, both joints.csv). Until 2026-12-18 the loader also formed the carried hull's
// frame X_EB as 5.425 - (5.425 - 0.225) = 0.22499999999999964 m from the beam's end,
// where the app has 0.225 m; the ratio was then 1.02 on this machine (apps/scenario/
// structure.cpp now forms it without that cancellation). Tolerance: csvRoundOffRatio <= 1.
TEST(Run, ExampleAppsMatchTheScenarioRuns) {
  fs::create_directories(kWork);
  for (const auto& [exe, scenario, end] : {std::tuple<std::string, std::string, std::string>{EXAMPLE_CATAMARAN, "catamaran", "1"},
                                           {EXAMPLE_TRIMARAN, "trimaran", "0.2"}}) {
    const fs::path app = kWork / (scenario + "_app"), cli = kWork / (scenario + "_cli");
    fs::remove_all(app);
    fs::remove_all(cli);
    ASSERT_EQ(std::system(("'" + exe + "' --end " + end + " --out '" + app.string() + "' --plots none > /dev/null").c_str()), 0);
    ASSERT_EQ(nwt("run " + std::string(NWT_SOURCE_DIR) + "/data/" + scenario + ".yaml --out " + cli.string() +
                  " --set time.end=" + end + " --set output.plots=false --quiet"),
              0)
        << slurp(nwt_test::errPath(kWork));
    for (const char* f : {"gauges.csv", "tank.csv", "paddle.csv", "bodies.csv", "joints.csv"})
      EXPECT_LE(csvRoundOffRatio(app / f, cli / f), 1.0) << scenario << " " << f;
    // The air gap's place and the velocity there are left out: under the level middle link of
    // the sagging beam, over a still surface, every x is the least to round-off, so the two
    // runs may pick others (4.40 and 4.60 m at t = 0 on this machine).
    EXPECT_LE(csvRoundOffRatio(app / "airgap.csv", cli / "airgap.csv", {".x", ".velocity"}), 1.0)
        << scenario << " airgap.csv";
    EXPECT_EQ(slurp(app / "tank.pvd"), slurp(cli / "tank.pvd")) << scenario;
    const auto ja = nlohmann::json::parse(slurp(app / "summary.json"));
    const auto jc = nlohmann::json::parse(slurp(cli / "summary.json"));
    EXPECT_EQ(ja["steps"], jc["steps"]);
    EXPECT_EQ(ja["evaluations"], jc["evaluations"]);
    EXPECT_EQ(ja["status"], "completed");
    EXPECT_NEAR(ja["energy_balance_error_rel"].get<double>(), jc["energy_balance_error_rel"].get<double>(), 1e-8);
    EXPECT_NEAR(ja["volume_error_rel"].get<double>(), jc["volume_error_rel"].get<double>(), 1e-12);
    EXPECT_EQ(ja["gauges"]["g2"]["linear_height_m"], jc["gauges"]["g2"]["linear_height_m"]);
    // The snapshots hold the hulls' outlines (piece_kind 5) and the beam links (6).
    const std::string vtp = slurp(app / "snapshots" / "tank_000001.vtp");
    EXPECT_NE(vtp.find("Name=\"body\""), std::string::npos);
    EXPECT_NE(slurp(app / "tank.pvd").find("snapshots/tank_000001.vtp"), std::string::npos);
  }
  // A bad command line exits 2, as nwt does for bad input; --help 0.
  EXPECT_EQ(WEXITSTATUS(std::system(("'" + std::string(EXAMPLE_CATAMARAN) + "' --end -1 2> /dev/null").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system(("'" + std::string(EXAMPLE_TRIMARAN) + "' --bogus 2> /dev/null").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system(("'" + std::string(EXAMPLE_TRIMARAN) + "' --help > /dev/null").c_str())), 0);
}

// Plots (output.plots) come last and off the critical path: by default nwt returns as
// soon as the CSVs and summary.json are complete, and nwt_plot.py draws plots/ in a
// detached process (its pid and log in the report); --wait-plots draws them first.
TEST(Run, PlotsAreDrawnInTheBackgroundOrAwaited) {
  fs::create_directories(kWork);
  const std::string opts = " --set time.end=0.1 --set output.snapshot_every=0";
  const fs::path waited = kWork / "plots_waited", background = kWork / "plots_background";
  fs::remove_all(waited);
  fs::remove_all(background);
  ASSERT_EQ(nwt("run " + kFlap + " --out " + waited.string() + opts + " --quiet --wait-plots"), 0)
      << slurp(nwt_test::errPath(kWork));
  EXPECT_TRUE(fs::exists(waited / "plots" / "gauges.png"));
  ASSERT_EQ(nwt("run " + kFlap + " --out " + background.string() + opts), 0) << slurp(nwt_test::errPath(kWork));
  const std::string report = slurp(nwt_test::errPath(kWork));
  EXPECT_NE(report.find("being drawn in the background by pid"), std::string::npos) << report;
  EXPECT_NE(report.find((background / "plots" / "plot.log").string()), std::string::npos) << report;
  EXPECT_TRUE(fs::exists(background / "summary.json"));  // complete before nwt returned
  // The drawing process finishes on its own (a few seconds; generous on a loaded CI machine).
  bool drawn = false;
  for (int i = 0; i < 600 && !drawn; ++i) {
    const std::string log = fs::exists(background / "plots" / "plot.log") ? slurp(background / "plots" / "plot.log") : "";
    drawn = log.find("gauges.png") != std::string::npos;
    if (!drawn) ::usleep(100000);
  }
  ASSERT_TRUE(drawn) << slurp(background / "plots" / "plot.log");
  EXPECT_EQ(slurp(background / "plots" / "gauges.png").substr(0, 4), std::string("\x89PNG", 4));
}
