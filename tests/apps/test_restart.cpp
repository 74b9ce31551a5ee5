// Checkpoints and restarts of `nwt run` (docs/restart.md): a restarted run writes
// byte for byte the files of the uninterrupted run (tank only and with bodies),
// SIGTERM leaves a checkpoint and exit code 143, a new scenario can start from
// another run's state (--initial-state), and the end-of-run report.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "nwt_cli_util.h"

namespace fs = std::filesystem;
using nwt_test::slurp;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_restart";
int nwt(const std::string& args) { return nwt_test::runNwt(kWork, args); }
std::string err() { return slurp(nwt_test::errPath(kWork)); }

// The flap tank as these tests were written for: RK4 at 0.025 s (the file ships ABM4, dt auto).
const std::string kFlap = std::string(NWT_SOURCE_DIR) + "/data/flap_tank.yaml --set time.integrator=rk4 --set time.dt=0.025";
const std::string kCatamaran = std::string(NWT_SOURCE_DIR) + "/data/catamaran.yaml";
// The flap tank shortened to 6 m with 61 free-surface nodes: 1 s of it runs in under a second.
const std::string kSmall =
    " --set tank.length=6 --set mesh.free_surface_spacing=0.1 --set gauges.1.x=4.5 --set output.plots=false"
    " --set output.snapshot_every=0.1 --quiet";

fs::path fresh(const std::string& name) {
  fs::create_directories(kWork);
  fs::remove_all(kWork / name);
  return kWork / name;
}

/// Every file of the run folder `a` but summary.json and the checkpoints, byte for byte in `b`.
void expectSameFiles(const fs::path& a, const fs::path& b) {
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    const fs::path rel = fs::relative(e.path(), a);
    if (!e.is_regular_file() || rel.filename() == "summary.json" || *rel.begin() == "checkpoint") continue;
    ++files;
    EXPECT_TRUE(slurp(e.path()) == slurp(b / rel)) << rel << " differs between " << a << " and " << b;
  }
  EXPECT_GE(files, 4);
}

/// The checkpoint file name of a step.
std::string fmt_step(long step) {
  char b[32];
  std::snprintf(b, sizeof b, "ckpt_%08ld.bin", step);
  return b;
}

int lines(const fs::path& p) {
  const std::string s = slurp(p);
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

/// A run with checkpoints, copied and continued from its middle checkpoint (so the
/// copy holds rows past the checkpoint, as a killed run's folder does): the copy
/// ends up byte for byte equal to the run.
void checkRestartFromMiddle(const std::string& scenarioArgs, double every, long middleStep, const std::string& tag) {
  const fs::path run = fresh(tag), copy = fresh(tag + "_restarted");
  ASSERT_EQ(nwt("run " + scenarioArgs + " --out " + run.string() + " --checkpoint-every " + std::to_string(every)),
            0)
      << err();
  const std::string mid = (run / "checkpoint" / fmt_step(middleStep)).string();
  ASSERT_TRUE(fs::exists(mid)) << mid;
  fs::copy(run, copy, fs::copy_options::recursive);
  ASSERT_EQ(nwt("run --restart " + (copy / "checkpoint" / fmt_step(middleStep)).string() + " --quiet"), 0) << err();
  expectSameFiles(run, copy);
  const auto j = nlohmann::json::parse(slurp(copy / "summary.json"));
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["steps"], nlohmann::json::parse(slurp(run / "summary.json"))["steps"]);
  EXPECT_EQ(j["evaluations"], nlohmann::json::parse(slurp(run / "summary.json"))["evaluations"]);
}
}  // namespace

// RK4, and ABM4 (its four derivatives in the checkpoint) with the backward-difference
// pressure and mesh smoothing every 5 steps (the checkpoint at step 14 holds four derivatives).
TEST(Restart, TankRunRestartedIsByteForByteTheSame) {
  checkRestartFromMiddle(kFlap + kSmall + " --set time.end=0.5", 0.175, 14, "tank_rk4");
  checkRestartFromMiddle(kFlap + kSmall +
                             " --set time.end=0.5 --set time.integrator=abm4 --set time.dphidt=backward_difference"
                             " --set mesh.smoothing_every=5",
                         0.175, 14, "tank_abm4");
}

// Rows between the steps (output_every 0.05 s, dt 0.0174 s: each row interpolated from
// the four steps around it, written two steps late) and snapshots at the nearest steps
// (0.12 s): the checkpoint at step 22 holds the sampler's buffered steps and the next
// snapshot's index, and the restart writes the same files byte for byte.
TEST(Restart, DenseOutputRunRestartedIsByteForByteTheSame) {
  checkRestartFromMiddle(kFlap + kSmall +
                             " --set time.end=0.5 --set time.integrator=abm4 --set time.dt=0.0174"
                             " --set output.output_every=0.05 --set output.snapshot_every=0.12",
                         0.2, 22, "tank_dense");
}

// Check 6 of issue 15: an irregular sea (200 components of a JONSWAP spectrum, seed 3)
// restarted mid-way writes the same files byte for byte, paddle.csv included.
TEST(Restart, IrregularRunRestartedIsByteForByteTheSame) {
  checkRestartFromMiddle(kFlap + kSmall +
                             " --set time.end=0.5 --set wavemaker.wave_height=0 --set wavemaker.signal=irregular"
                             " --set wavemaker.hs=0.01 --set wavemaker.tp=1.2 --set wavemaker.seed=3"
                             " --set wavemaker.ramp=0.2",
                         0.175, 14, "tank_irregular");
}

// The catamaran of data/ (two hulls, a 7-link beam, Simbody's Y and the fluid in one state).
TEST(Restart, CoupledRunRestartedIsByteForByteTheSame) {
  checkRestartFromMiddle(kCatamaran + " --set time.end=0.1 --set output.plots=false --set output.snapshot_every=0.05"
                                      " --quiet",
                         0.04, 8, "catamaran");
}

// Smoothing in a coupled run (mesh.smoothing_every, through TankHydro::remapFluidState):
// every 3 steps the surface is filtered and the multirate history carried through the
// filter, one evaluation each (10 steps: 3 smoothings, 3 evaluations more than without);
// the checkpoint at step 8 follows the one at step 6, and the restart is byte for byte.
TEST(Restart, SmoothedCoupledRunRestartedIsByteForByteTheSame) {
  const std::string args = kCatamaran + " --set time.end=0.1 --set output.plots=false --set output.snapshot_every=0.05"
                                        " --quiet";
  checkRestartFromMiddle(args + " --set mesh.smoothing_every=3", 0.04, 8, "catamaran_smoothed");
  const fs::path plain = fresh("catamaran_plain");
  ASSERT_EQ(nwt("run " + args + " --out " + plain.string()), 0) << err();
  const auto a = nlohmann::json::parse(slurp(kWork / "catamaran_smoothed" / "summary.json"));
  const auto b = nlohmann::json::parse(slurp(plain / "summary.json"));
  EXPECT_EQ(a["evaluations"].get<long>(), b["evaluations"].get<long>() + 3);
  EXPECT_NE(slurp(kWork / "catamaran_smoothed" / "bodies.csv"), slurp(plain / "bodies.csv"));
}

// Free-surface regridding every 3 steps (mesh.regrid_every): the regrids at steps 3, 6, 9
// restart the integrator history, so the checkpoint at step 8 (tank: ABM4, dt 0.025 s;
// coupled: multirate ABM4, dt 0.01 s) falls in the RK4 start-up after a regrid; the
// regrid count comes back with it.
TEST(Restart, RegriddedRunsRestartedAreByteForByteTheSame) {
  checkRestartFromMiddle(kFlap + kSmall + " --set time.end=0.3 --set time.integrator=abm4 --set mesh.regrid_every=3",
                         0.2, 8, "tank_regrid");
  checkRestartFromMiddle(kCatamaran + " --set time.end=0.1 --set output.plots=false --set output.snapshot_every=0.05"
                                      " --set mesh.regrid_every=3 --quiet",
                         0.04, 8, "catamaran_regrid");
  for (const char* tag : {"tank_regrid", "catamaran_regrid"}) {
    const auto a = nlohmann::json::parse(slurp(kWork / tag / "summary.json"));
    const auto b = nlohmann::json::parse(slurp(kWork / (std::string(tag) + "_restarted") / "summary.json"));
    EXPECT_GE(a["regrids"].get<long>(), 3) << tag;
    EXPECT_EQ(a["regrids"], b["regrids"]) << tag;
  }
}

namespace {
/// The numbers of a CSV file, row by row (the header skipped).
std::vector<std::vector<double>> csvNumbers(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}
}  // namespace

// With GMRES on an earlier LU (solver.linear: iterative) the preconditioner is not in
// the checkpoint, so the restarted run refactorises first and agrees with the
// uninterrupted one to the GMRES tolerance, not bit for bit (docs/restart.md): every
// value of gauges.csv and tank.csv within 1e-8 of its column's largest magnitude
// (tolerance 1e-12 on the residual, amplified by the condition number and 20 steps).
TEST(Restart, IterativeSolverRestartAgreesToTheTolerance) {
  const fs::path run = fresh("tank_gmres"), copy = fresh("tank_gmres_restarted");
  const std::string args = kFlap + kSmall + " --set time.end=0.5 --set solver.linear=iterative";
  ASSERT_EQ(nwt("run " + args + " --out " + run.string() + " --checkpoint-every 0.175"), 0) << err();
  const auto sj = nlohmann::json::parse(slurp(run / "summary.json"));
  EXPECT_GT(sj["linear_solver"]["gmres_columns"].get<long>() + sj["linear_solver"]["refinements"].get<long>(), 0);
  EXPECT_LT(sj["linear_solver"]["factorisations"].get<long>(), sj["timing_s"]["assemblies"].get<long>());
  fs::copy(run, copy, fs::copy_options::recursive);
  ASSERT_EQ(nwt("run --restart " + (copy / "checkpoint" / fmt_step(14)).string() + " --quiet"), 0) << err();
  for (const char* f : {"gauges.csv", "tank.csv"}) {
    const auto a = csvNumbers(run / f), b = csvNumbers(copy / f);
    ASSERT_EQ(a.size(), b.size()) << f;
    ASSERT_FALSE(a.empty());
    std::vector<double> scale(a[0].size(), 1e-300);
    for (const auto& r : a)
      for (size_t c = 0; c < r.size(); ++c) scale[c] = std::max(scale[c], std::abs(r[c]));
    for (size_t i = 0; i < a.size(); ++i)
      for (size_t c = 0; c < a[i].size(); ++c)
        EXPECT_LE(std::abs(a[i][c] - b[i][c]), 1e-8 * scale[c]) << f << " row " << i << " column " << c;
  }
}

TEST(Restart, RestartChecksTheScenario) {
  const fs::path run = fresh("checked");
  ASSERT_EQ(nwt("run " + kFlap + kSmall + " --set time.end=0.1 --out " + run.string()), 0) << err();
  const std::string latest = (run / "checkpoint" / "LATEST").string();
  EXPECT_EQ(nwt("run " + kFlap + kSmall + " --set time.end=0.1 --set wavemaker.frequency=1.1 --restart " + latest), 2);
  EXPECT_NE(err().find("wavemaker.frequency = 0.9 in the checkpoint, 1.1 here"), std::string::npos) << err();
  EXPECT_EQ(nwt("run --restart " + (run / "checkpoint" / "nothing.bin").string()), 2);
  EXPECT_NE(err().find("not found"), std::string::npos) << err();
  // time.end may change: the run goes on from its end state to 0.2 s.
  ASSERT_EQ(nwt("run --restart " + run.string() + " --set time.end=0.2 --quiet"), 0) << err();
  EXPECT_EQ(lines(run / "gauges.csv"), 1 + 9);  // t = 0, 0.025, ..., 0.2
}

// SIGTERM at some step: exit 143, summary "interrupted", a checkpoint; the restart
// (taken on to 0.25 s past the interruption) equals an uninterrupted run to that time.
TEST(Restart, SigtermWritesACheckpointAndTheRestartFinishesTheRun) {
  const fs::path run = fresh("signalled"), ref = fresh("signalled_ref");
  const std::string cmd = "exec '" NWT_EXE "' run " + kFlap + kSmall + " --set time.end=20 --out " + run.string() +
                          " 2> '" + nwt_test::testFile(kWork, "sig_err.txt").string() + "'";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (lines(run / "gauges.csv") < 8 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 143);
  const std::string e = slurp(nwt_test::testFile(kWork, "sig_err.txt"));
  EXPECT_NE(e.find("interrupted by SIGTERM"), std::string::npos) << e;
  EXPECT_NE(e.find("nwt run --restart " + (run / "checkpoint" / "LATEST").string()), std::string::npos) << e;
  const auto j = nlohmann::json::parse(slurp(run / "summary.json"));
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_EQ(j["exit_code"], 143);
  const double t = j["simulated_time_s"].get<double>();
  ASSERT_GT(t, 0.1);
  ASSERT_LT(t, 19.0);
  EXPECT_TRUE(fs::exists(run / "checkpoint" / fmt_step(j["steps"].get<long>())));
  const std::string end = " --set time.end=" + std::to_string(t + 0.25);
  ASSERT_EQ(nwt("run --restart " + (run / "checkpoint" / "LATEST").string() + end), 0) << err();
  ASSERT_EQ(nwt("run " + kFlap + kSmall + end + " --out " + ref.string()), 0) << err();
  expectSameFiles(ref, run);
  EXPECT_EQ(nlohmann::json::parse(slurp(run / "summary.json"))["status"], "completed");
}

// A new wavemaker frequency on the waves of another run: the new run starts at t = 0
// from the other run's end state (its first gauge row is the other run's last).
TEST(Restart, InitialStateFromAnotherRun) {
  const fs::path first = fresh("first"), second = fresh("second");
  const std::string stop = " --set wavemaker.ramp=0.2 --set wavemaker.stop=0.3";  // at rest from 0.5 s on
  ASSERT_EQ(nwt("run " + kFlap + kSmall + stop + " --set time.end=0.6 --out " + first.string()), 0) << err();
  ASSERT_EQ(nwt("run " + kFlap + kSmall + " --set time.end=0.1 --set wavemaker.frequency=1.2 --out " +
                second.string() + " --initial-state " + (first / "checkpoint" / "LATEST").string()),
            0)
      << err();
  const std::string a = slurp(first / "gauges.csv"), b = slurp(second / "gauges.csv");
  const std::string lastA = a.substr(a.rfind('\n', a.size() - 2) + 1);
  const std::string firstB = b.substr(b.find('\n') + 1, b.find('\n', b.find('\n') + 1) - b.find('\n'));
  ASSERT_EQ(lastA.substr(0, 4), "0.6,");
  ASSERT_EQ(firstB.substr(0, 2), "0,");
  EXPECT_EQ(lastA.substr(lastA.find(',')), firstB.substr(firstB.find(',')));  // the same elevations
  EXPECT_NE(lastA.substr(lastA.find(',')), ",0,0\n");
  EXPECT_EQ(nlohmann::json::parse(slurp(second / "summary.json"))["initial_state"],
            (first / "checkpoint" / fmt_step(24)).string());
  // Another tank, and a wavemaker still moving at the checkpoint, are refused with the key.
  EXPECT_EQ(nwt("run " + kFlap + kSmall + " --set tank.length=7 --out " + fresh("bad").string() +
                " --initial-state " + first.string()),
            2);
  EXPECT_NE(err().find("tank.length = 6 in the checkpoint, 7 here"), std::string::npos) << err();
  const fs::path moving = fresh("moving");  // at full stroke at 0.6 s
  ASSERT_EQ(nwt("run " + kFlap + kSmall + " --set wavemaker.ramp=0.2 --set time.end=0.6 --out " + moving.string()), 0)
      << err();
  EXPECT_EQ(nwt("run " + kFlap + kSmall + " --set time.end=0.1 --out " + fresh("bad").string() + " --initial-state " +
                moving.string()),
            2);
  EXPECT_NE(err().find("wavemaker.stop + wavemaker.ramp"), std::string::npos) << err();
  EXPECT_FALSE(fs::exists(kWork / "bad"));
}

// The bodies too: a catamaran released 10 mm above its static equilibrium (hull 1's
// release lifts the whole structure: hull 2 hangs on the beam), then run on from where it got.
TEST(Restart, InitialStateCarriesTheBodies) {
  const fs::path first = fresh("cat_first"), second = fresh("cat_second");
  const std::string opts = " --set output.plots=false --set output.snapshot_every=0 --quiet";
  ASSERT_EQ(nwt("run " + kCatamaran + opts + " --set wavemaker.type=none --set bodies.0.initial.dy=0.01"
                " --set time.end=0.1 --out " + first.string()),
            0)
      << err();
  ASSERT_EQ(nwt("run " + kCatamaran + opts + " --set time.end=0.02 --out " + second.string() + " --initial-state " +
                first.string()),
            0)
      << err();
  const std::string a = slurp(first / "bodies.csv"), b = slurp(second / "bodies.csv");
  const std::string lastA = a.substr(a.rfind('\n', a.size() - 2) + 1);
  const std::string firstB = b.substr(b.find('\n') + 1);
  auto pose = [](const std::string& row) {  // hull1.x, .y, .roll as written
    std::vector<std::string> v;
    std::stringstream ss(row);
    for (std::string x; std::getline(ss, x, ',') && v.size() < 4;) v.push_back(x);
    return std::vector<std::string>(v.begin() + 1, v.end());
  };
  ASSERT_EQ(pose(firstB).size(), 3u);
  EXPECT_EQ(pose(lastA), pose(firstB));
  EXPECT_NE(pose(firstB)[1], "0");  // released 10 mm high: moving
}

TEST(Restart, EndReportListsTheResultsUnlessQuiet) {
  const fs::path run = fresh("report");
  std::string args = "run " + kFlap + kSmall + " --set time.end=0.05 --out " + run.string();
  args.erase(args.find(" --quiet"), 8);
  ASSERT_EQ(nwt(args), 0) << err();
  const std::string e = err();
  for (const std::string& s : std::vector<std::string>{"nwt: run completed (exit code 0)", "2 steps", "evaluations", "max |V - V0|/V0",
                              "energy", "gauge g3", "linear", (run / "gauges.csv").string(),
                              (run / "tank.csv").string(), (run / "summary.json").string(),
                              (run / "tank.pvd").string(), (run / "checkpoint").string()})
    EXPECT_NE(e.find(s), std::string::npos) << s << " not in\n" << e;
  ASSERT_EQ(nwt(args + " --force --quiet"), 0);
  EXPECT_EQ(err(), "");
}
