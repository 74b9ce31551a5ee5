// `nwt sweep` end to end on a tiny flap tank (0.2 s runs): the manifest, a failing case
// that leaves the others running, the skip of complete cases on a second call,
// --case-index for job arrays, and bad sweep files (exit 2, nothing written).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {
// Each test works in its own folder (ctest runs them in parallel).
fs::path work() {
  return fs::path(NWT_BINARY_DIR) / "test_sweep" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
}

// Runs `command` in the test's folder, stdout to out.txt, stderr to err.txt; its exit code.
int sh(const std::string& command) {
  const std::string cmd = "cd '" + work().string() + "' && " + command + " > out.txt 2> err.txt";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
int nwt(const std::string& args) { return sh("'" NWT_EXE "' " + args); }
std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
std::string err() { return slurp(work() / "err.txt"); }
nlohmann::json readJson(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

// 4 m x 1 m flap tank, 41 free-surface nodes, 8 steps of 0.025 s.
const std::string kTiny = R"(name: tiny
tank: {length: 4.0, depth: 1.0}
wavemaker: {type: flap, hinge_height: 0, frequency: 1.0, amplitude: 0.005, wave_height: 0, ramp: 0.2, stop: .inf}
mesh: {free_surface_spacing: 0.1, wall_spacing: 0.1, bottom_spacing: 0.3}
time: {dt: 0.025, end: 1.0, integrator: rk4}
gauges: [{name: g1, x: 2.0}]
output: {plots: false, snapshot_every: 0}
)";

// Three flap strokes at 1.5 Hz; the 0.4 m one tangles the surface at once (exit 3).
const std::string kSweep = R"(scenario: tiny.yaml
name: strokes
grid:
  wavemaker.amplitude: [0.005, 0.4, 0.006]   # m
set: {time.end: 0.2, wavemaker.frequency: 1.5}
)";

// Writes tiny.yaml and SWEEP (text) into the work folder; removes the output folder OUT.
void prepare(const std::string& sweep_file, const std::string& text, const std::string& out) {
  fs::create_directories(work());
  std::ofstream(work() / "tiny.yaml") << kTiny;
  std::ofstream(work() / sweep_file) << text;
  fs::remove_all(work() / out);
}
}  // namespace

TEST(Sweep, RunsEveryCaseAndAFailingCaseDoesNotStopTheOthers) {
  prepare("strokes.yaml", kSweep, "s1");
  EXPECT_EQ(nwt("sweep strokes.yaml --jobs 2 --out s1 --quiet"), 3) << err();
  const auto m = readJson(work() / "s1" / "manifest.json");
  EXPECT_EQ(m["name"], "strokes");
  EXPECT_EQ(m["keys"], nlohmann::json({"wavemaker.amplitude"}));
  ASSERT_EQ(m["cases"].size(), 3u);
  const std::vector<std::string> status{"completed", "failed", "completed"};
  const std::vector<double> stroke{0.005, 0.4, 0.006};
  for (int i = 0; i < 3; ++i) {
    const auto& c = m["cases"][i];
    EXPECT_EQ(c["index"], i);
    EXPECT_EQ(c["status"], status[i]) << c.dump();
    EXPECT_EQ(c["exit_code"], i == 1 ? 3 : 0);
    EXPECT_GT(c["wall_time_s"].get<double>(), 0.0);
    EXPECT_EQ(c["set"], nlohmann::json({"time.end=0.2", "wavemaker.frequency=1.5",
                                        "wavemaker.amplitude=" + c["values"]["wavemaker.amplitude"].get<std::string>()}));
    // The child ran the case's overrides: its summary has the stroke, its gauge 1 + 8 rows.
    const fs::path dir = work() / "s1" / c["folder"].get<std::string>();
    const auto s = readJson(dir / "summary.json");
    EXPECT_DOUBLE_EQ(s["wavemaker_amplitude_m"].get<double>(), stroke[i]);
    EXPECT_EQ(s["status"], status[i]);
    if (i != 1) {
      const std::string g = slurp(dir / "gauges.csv");
      EXPECT_EQ(std::count(g.begin(), g.end(), '\n'), 1 + 9);
    }
  }
  EXPECT_EQ(m["cases"][1]["folder"], "001_amplitude-0.4");
  EXPECT_NE(m["cases"][1]["error"].get<std::string>().find("run went bad"), std::string::npos) << m.dump(2);
  EXPECT_NE(err().find("001_amplitude-0.4 failed (exit 3)"), std::string::npos) << err();  // printed with --quiet
  const std::string csv = slurp(work() / "s1" / "manifest.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "index,folder,status,exit_code,wall_time_s,wavemaker.amplitude");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_NE(csv.find("\n1,001_amplitude-0.4,failed,3,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(work() / "s1" / "logs" / "001_amplitude-0.4.log"));
}

TEST(Sweep, ASecondCallSkipsTheCompleteCasesAndRerunsTheRest) {
  prepare("strokes2.yaml", kSweep, "s2");
  ASSERT_EQ(nwt("sweep strokes2.yaml --jobs 2 --out s2 --quiet"), 3) << err();
  const fs::path done = work() / "s2" / "000_amplitude-0.005" / "summary.json";
  const std::string before = slurp(done);  // holds the run's wall time: a rerun changes it
  ASSERT_EQ(nwt("sweep strokes2.yaml --jobs 2 --out s2 --quiet"), 3) << err();
  auto m = readJson(work() / "s2" / "manifest.json");
  EXPECT_EQ(m["cases"][0]["status"], "skipped");
  EXPECT_EQ(m["cases"][1]["status"], "failed");  // an incomplete case runs again
  EXPECT_EQ(m["cases"][2]["status"], "skipped");
  EXPECT_EQ(m["counts"]["skipped"], 2);
  EXPECT_EQ(slurp(done), before);
  // Other fixed overrides make other cases: nothing is skipped.
  std::string changed = kSweep;
  changed.replace(changed.find("time.end: 0.2"), 13, "time.end: 0.1");
  std::ofstream(work() / "strokes2.yaml") << changed;
  ASSERT_EQ(nwt("sweep strokes2.yaml --jobs 2 --out s2 --quiet"), 3) << err();
  m = readJson(work() / "s2" / "manifest.json");
  EXPECT_EQ(m["cases"][0]["status"], "completed");
  EXPECT_EQ(readJson(done)["steps"], 4);
  // --force reruns complete cases too.
  ASSERT_EQ(nwt("sweep strokes2.yaml --jobs 2 --out s2 --quiet --force"), 3) << err();
  EXPECT_EQ(readJson(work() / "s2" / "manifest.json")["cases"][2]["status"], "completed");
}

TEST(Sweep, CaseIndexRunsOneCaseForAJobArray) {
  prepare("strokes3.yaml", kSweep, "s3");
  ASSERT_EQ(nwt("sweep strokes3.yaml --list"), 0) << err();
  EXPECT_EQ(slurp(work() / "out.txt"),
            "0 000_amplitude-0.005 --set wavemaker.amplitude=0.005\n"
            "1 001_amplitude-0.4 --set wavemaker.amplitude=0.4\n"
            "2 002_amplitude-0.006 --set wavemaker.amplitude=0.006\n");
  EXPECT_FALSE(fs::exists(work() / "s3"));
  ASSERT_EQ(nwt("sweep strokes3.yaml --out s3 --case-index 2 --quiet"), 0) << err();
  EXPECT_TRUE(fs::exists(work() / "s3" / "002_amplitude-0.006" / "summary.json"));
  EXPECT_FALSE(fs::exists(work() / "s3" / "000_amplitude-0.005"));
  auto m = readJson(work() / "s3" / "manifest.json");
  EXPECT_EQ(m["cases"][0]["status"], "pending");
  EXPECT_EQ(m["cases"][2]["status"], "completed");
  EXPECT_EQ(nwt("sweep strokes3.yaml --out s3 --case-index 1 --quiet"), 3);  // the case's own exit code
  m = readJson(work() / "s3" / "manifest.json");
  EXPECT_EQ(m["cases"][1]["status"], "failed");
  EXPECT_EQ(m["cases"][2]["status"], "completed");  // from the other task's record
  EXPECT_EQ(nwt("sweep strokes3.yaml --out s3 --case-index 3"), 2);
  EXPECT_NE(err().find("--case-index 3: the sweep `strokes3.yaml` has 3 cases (0 to 2)"), std::string::npos) << err();
  // Collecting: a plain call runs what is left and skips the rest.
  EXPECT_EQ(nwt("sweep strokes3.yaml --out s3 --quiet"), 3);
  m = readJson(work() / "s3" / "manifest.json");
  EXPECT_EQ(m["cases"][0]["status"], "completed");
  EXPECT_EQ(m["cases"][2]["status"], "skipped");
}

// --set on the command line: over the file's `set` (in its place), or added after it;
// a varying key or a bad form is refused (exit 2, nothing written). Other overrides make
// other cases: a call without them runs the case again.
TEST(Sweep, CommandLineSetOverridesEveryCase) {
  prepare("strokes4.yaml", kSweep, "s4");
  ASSERT_EQ(nwt("sweep strokes4.yaml --out s4 --case-index 0 --quiet --set time.end=0.1 --set time.integrator=abm4"), 0)
      << err();
  auto m = readJson(work() / "s4" / "manifest.json");
  EXPECT_EQ(m["cases"][0]["set"], nlohmann::json({"time.end=0.1", "wavemaker.frequency=1.5", "time.integrator=abm4",
                                                  "wavemaker.amplitude=0.005"}));
  const fs::path summary = work() / "s4" / "000_amplitude-0.005" / "summary.json";
  EXPECT_EQ(readJson(summary)["steps"], 4);
  ASSERT_EQ(nwt("sweep strokes4.yaml --out s4 --case-index 0 --quiet"), 0) << err();
  EXPECT_EQ(readJson(work() / "s4" / "manifest.json")["cases"][0]["status"], "completed");
  EXPECT_EQ(readJson(summary)["steps"], 8);

  EXPECT_EQ(nwt("sweep strokes4.yaml --out s5 --set wavemaker.amplitude=0.01"), 2);
  EXPECT_NE(err().find("--set wavemaker.amplitude=0.01: `wavemaker.amplitude` varies between the cases"),
            std::string::npos)
      << err();
  EXPECT_EQ(nwt("sweep strokes4.yaml --out s5 --set time.end"), 2);
  EXPECT_NE(err().find("--set time.end: expected KEY=VALUE"), std::string::npos) << err();
  EXPECT_EQ(nwt("sweep strokes4.yaml --out s5 --set time.end=-1"), 2);
  EXPECT_NE(err().find("strokes4.yaml: case 0 (000_amplitude-0.005): "), std::string::npos) << err();
  EXPECT_NE(err().find("time.end"), std::string::npos) << err();
  EXPECT_FALSE(fs::exists(work() / "s5"));
}

TEST(Sweep, CasesListAndGridMakeTheirProduct) {
  prepare("product.yaml", R"(scenario: tiny.yaml
cases:
  - {wavemaker.type: flap}
  - {wavemaker.type: piston, wavemaker.amplitude: 0.004}
grid: {time.end: [0.05, 0.1]}
)",
          "p");
  ASSERT_EQ(nwt("sweep product.yaml --out p --quiet --jobs 2"), 0) << err();
  const auto m = readJson(work() / "p" / "manifest.json");
  EXPECT_EQ(m["name"], "product");  // the file stem
  EXPECT_EQ(m["keys"], nlohmann::json({"wavemaker.type", "wavemaker.amplitude", "time.end"}));
  ASSERT_EQ(m["cases"].size(), 4u);
  EXPECT_EQ(m["cases"][3]["folder"], "003_type-piston_amplitude-0.004_end-0.1");
  EXPECT_EQ(readJson(work() / "p" / "003_type-piston_amplitude-0.004_end-0.1" / "summary.json")["steps"], 4);
  const std::string csv = slurp(work() / "p" / "manifest.csv");
  EXPECT_NE(csv.find("\n0,000_type-flap_end-0.05,completed,0,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",flap,,0.05\n"), std::string::npos) << csv;  // no amplitude in case 0
}

TEST(Sweep, BadSweepFilesExitTwoAndWriteNothing) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"scenario: tiny.yaml\ngrid: {wavemaker.frequency: [1.0, -1.0]}\n",
       "bad.yaml:2:35: case 1 (001_frequency--1.0): "},  // then the scenario's own message
      {"scenario: tiny.yaml\ngrid: {wavemaker.frequency: [1.0, -1.0]}\n", "wavemaker.frequency = -1 Hz: must be > 0"},
      {"scenario: tiny.yaml\ngrid: {wavemaker.freq: [1.0]}\n", "bad.yaml:2:25: case 0 (000_freq-1.0): --set wavemaker.freq=1.0: "
                                                            "unknown key `wavemaker.freq`; did you mean"},
      {"scenario: tiny.yaml\ngrdi: {wavemaker.frequency: [1.0]}\n", "bad.yaml:2:1: unknown key `grdi`"},
      {"scenario: nope.yaml\ngrid: {time.end: [0.1]}\n", "bad.yaml:1:11: case 0 (000_end-0.1): cannot open scenario file"},
      {"grid: {time.end: [0.1]}\n", "bad.yaml:1:1: missing required key `scenario`"},
      {"scenario: tiny.yaml\ngrid: {time.end: 0.1}\n", "bad.yaml:2:18: grid.time.end = 0.1: expected a non-empty list"},
      {"scenario: tiny.yaml\ngrid: {time.end: []}\n", "grid.time.end = []: expected a non-empty list"},
      {"scenario: tiny.yaml\ngrid: {time.end: [0.1, 0.1]}\n", "bad.yaml:2:24: grid.time.end: the value 0.1 is given twice"},
      {"scenario: tiny.yaml\nset: {time.end: 0.1}\ngrid: {time.end: [0.2]}\n",
       "`time.end` is given in both `set` and `grid`"},
      {"scenario: tiny.yaml\nset: {time.end: 0.1}\n", "missing `grid` (or `cases`)"},
      {"scenario: tiny.yaml\ngrid: {time.end: [0.1}\n", "bad.yaml:2:22: YAML syntax error"},
      {"scenario: tiny.yaml\ncases: [{tank.depth: -1}]\n", "bad.yaml:2:22: case 0 (000_depth--1): "},
      {"scenario: tiny.yaml\ncases: [7]\n", "bad.yaml:2:9: cases.0 = 7: expected a map of scenario keys"},
      {"scenario: tiny.yaml\nname: a/b\ngrid: {time.end: [0.1]}\n", "bad.yaml:2:7: name = a/b: expected a folder name"},
      {"scenario: tiny.yaml\ngrid: {time.end: [0.1]}\ngrid: {time.end: [0.2]}\n",
       "bad.yaml:3:1: duplicate key `grid` (first at line 2)"},
  };
  for (const auto& [text, message] : bad) {
    prepare("bad.yaml", text, "bad_out");
    EXPECT_EQ(nwt("sweep bad.yaml --out bad_out"), 2) << text;
    EXPECT_NE(err().find(message), std::string::npos) << text << "\n" << err();
    EXPECT_FALSE(fs::exists(work() / "bad_out")) << text;
  }
  // An output folder that holds something else is not written into.
  prepare("strokes4.yaml", kSweep, "taken");
  fs::create_directories(work() / "taken");
  std::ofstream(work() / "taken" / "mine.txt") << "keep";
  EXPECT_EQ(nwt("sweep strokes4.yaml --out taken"), 2);
  EXPECT_NE(err().find("holds no sweep"), std::string::npos) << err();
  EXPECT_FALSE(fs::exists(work() / "taken" / "manifest.json"));
  EXPECT_EQ(nwt("sweep strokes4.yaml --jobs 0"), 2);  // CLI check: jobs >= 1
}

namespace {
// Two box hulls of the seed's mass and inertia on the seed's 7-link beam (as in
// test_run.cpp), with plots and snapshots: every plot of nwt_plot.py applies.
// Box hulls with G above the metacentre (as test_run's): statically unstable, run from the given pose.
const std::string kCatamaran = R"(name: cat
initial: {statics: false}
tank: {length: 12.0, depth: 1.0}
wavemaker: {type: flap, hinge_height: 0, frequency: 1.0, amplitude: 0.01, wave_height: 0, ramp: 2, stop: .inf}
beach: {enabled: true, length: 4.0}
mesh: {free_surface_spacing: 0.08, wall_spacing: 0.1, bottom_spacing: 0.3}
time: {dt: 0.01, end: 0.1, integrator: rk4}
gauges: [{name: g2, x: 2.0}]
output: {plots: true, snapshot_every: 0.05}
bodies:
  - {name: hull1, shape: polygon, vertices: [[-0.3, -0.4], [0.3, -0.4], [0.3, 0.2], [-0.3, 0.2]], mass: 237.3, inertia: 20.0, position: [5.3, 0.0]}
  - {name: hull2, shape: polygon, vertices: [[-0.3, -0.4], [0.3, -0.4], [0.3, 0.2], [-0.3, 0.2]], mass: 237.3, inertia: 20.0, position: [6.7, 0.0]}
beams:
  - {name: beam, from: hull1, to: hull2, links: 7, link_mass: 0.9, stiffness: 67.71, damping: 0.1}
)";

bool matplotlibAvailable() { return std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0; }

// A non-empty PNG file (its signature and more than a header).
::testing::AssertionResult isPng(const fs::path& p) {
  const std::string s = slurp(p);
  if (s.size() < 1000 || s.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) != 0)
    return ::testing::AssertionFailure() << p << ": not a PNG of more than 1000 bytes (" << s.size() << " bytes)";
  return ::testing::AssertionSuccess();
}
}  // namespace

// The seed-like plots on real runs: nwt run draws roll, beam and moments (and the
// time series) per case; nwt sweep overlays the cases with nwt_compare.py.
TEST(Sweep, PlotsOfTheSeedOnAShortCatamaranSweep) {
  if (!matplotlibAvailable()) GTEST_SKIP() << "/usr/bin/python3 lacks matplotlib";
  fs::create_directories(work());
  std::ofstream(work() / "cat.yaml") << kCatamaran;
  std::ofstream(work() / "rigid.yaml") << "scenario: cat.yaml\ngrid: {beams.0.rigid: [false, true]}\n";
  fs::remove_all(work() / "r");
  ASSERT_EQ(nwt("sweep rigid.yaml --out r --jobs 2 --quiet"), 0) << err();
  for (const char* c : {"000_rigid-false", "001_rigid-true"})
    for (const char* png : {"gauges", "bodies", "joints", "roll", "beam", "moments"})
      EXPECT_TRUE(isPng(work() / "r" / c / "plots" / (std::string(png) + ".png")));
  EXPECT_TRUE(isPng(work() / "r" / "compare.png"));
  const std::string printout = slurp(work() / "r" / "compare.txt");
  EXPECT_NE(printout.find("001_rigid-true vs 000_rigid-false, hull1: max |dx| = "), std::string::npos) << printout;
  EXPECT_NE(printout.find("largest sway difference between two runs: "), std::string::npos) << printout;

  // The comparison script by hand: differences from the reference, given labels.
  const std::string compare = "/usr/bin/python3 '" NWT_SOURCE_DIR "/apps/plots/nwt_compare.py' ";
  EXPECT_EQ(sh(compare + "r/001_rigid-true r/000_rigid-false --labels rigid elastic --diff --out diff/fig.png"), 0)
      << err();
  EXPECT_TRUE(isPng(work() / "diff" / "fig.png"));
  EXPECT_NE(slurp(work() / "out.txt").find("elastic vs rigid, hull2: max |dx| = "), std::string::npos)
      << slurp(work() / "out.txt");
  // And nwt_plot.py with chosen times and factor.
  EXPECT_EQ(sh("/usr/bin/python3 '" NWT_SOURCE_DIR "/apps/plots/nwt_plot.py' r/000_rigid-false --times 0.02 0.08 "
               "--exaggerate 20"),
            0)
      << err();
  EXPECT_TRUE(isPng(work() / "r" / "000_rigid-false" / "plots" / "beam.png"));
  EXPECT_EQ(sh(compare + "r/000_rigid-false r/nothere"), 1);
  EXPECT_NE(err().find("r/nothere: no bodies.csv"), std::string::npos) << err();
}

// The sweeps of data/ (the seed's figures) check: every case of each loads.
TEST(Sweep, EveryDataSweepFileChecks) {
  fs::create_directories(work());
  int sweeps = 0;
  for (const auto& e : fs::directory_iterator(fs::path(NWT_SOURCE_DIR) / "data"))
    if (e.path().extension() == ".yaml" && slurp(e.path()).find("\nscenario: ") != std::string::npos) {
      ++sweeps;
      EXPECT_EQ(nwt("sweep '" + e.path().string() + "' --list"), 0) << e.path() << "\n" << err();
      const std::string cases = slurp(work() / "out.txt");
      EXPECT_GE(std::count(cases.begin(), cases.end(), '\n'), 2) << cases;
    }
  EXPECT_EQ(sweeps, 7);  // catamaran, catamaran_rigid, catamaran_nodes, catamaran_close, catamaran_seeds, catamaran_ikeda,
                        // catamaran_survival
}
