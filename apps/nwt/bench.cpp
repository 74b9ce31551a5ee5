#include "nwt/bench.h"

#include <fmt/format.h>
#include <stdlib.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "nwt/bem/bem_solver.h"
#include "nwt/bem/profile.h"
#include "nwt/output/plots.h"
#include "nwt/run.h"

namespace fs = std::filesystem;

namespace nwt::app {
namespace {

// One Eigen::PartialPivLU of a random n x n matrix (fixed seed), min over `reps` [s],
// after 0.3 s of the same factorisations untimed, so that it runs at the clock of a
// sustained load like the time loop's, not in a burst after the wait for the plots
// (session 12, N = 293: min of 20 without the warm-up 0.46-0.67 ms between runs whose
// loops took 5.22-5.30 ms a step; with it 0.59-0.63 ms).
double denseLuSeconds(int n, int reps) {
  std::srand(12345);
  const Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n) + n * Eigen::MatrixXd::Identity(n, n);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(n);
  for (const auto w0 = std::chrono::steady_clock::now();
       std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count() < 0.3;)
    lu.compute(A);
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    lu.compute(A);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

/// Seconds since this process started (/proc/self/stat field 22 against
/// /proc/uptime; 10 ms resolution); NaN where /proc is not readable.
double processSeconds() {
  std::ifstream stat("/proc/self/stat"), up("/proc/uptime");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  double uptime = NAN;
  up >> uptime;
  const std::size_t close = text.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos || !std::isfinite(uptime)) return NAN;
  std::istringstream rest(text.substr(close + 2));
  std::string field;
  for (int k = 3; k < 22 && rest >> field; ++k) {
  }
  unsigned long long start = 0;
  if (!(rest >> start)) return NAN;
  return uptime - double(start) / double(sysconf(_SC_CLK_TCK));
}

}  // namespace

int runBench(Scenario sc, int threads) {
  sc.output.plots = false;
  std::string tmpl = (fs::temp_directory_path() / "nwt_bench_XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("nwt bench: cannot create a temporary folder");
  const fs::path dir = fs::path(tmpl) / "run";
  RunOptions ro;
  ro.out_dir = dir.string();
  ro.quiet = true;
  ro.threads = threads;
  const int code = runScenario(sc, ro);
  // What the user waits for: the process from its start to the end of runScenario
  // (nwt run exits there; its plots are drawn in the background). The plots, drawn
  // here and waited for, are timed apart.
  const double process = processSeconds();
  const auto p0 = std::chrono::steady_clock::now();
  const PlotLaunch plots = drawPlots(dir.string(), true);
  const double plotSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
  nlohmann::json j;
  std::ifstream(dir / "summary.json") >> j;
  fs::remove_all(tmpl);

  const long steps = std::max(1L, j["steps"].get<long>());
  const nlohmann::json& t = j["timing_s"];
  const int unknowns = j["nodes"]["unknowns"].get<int>();
  const double wall = j["wall_time_s"].get<double>(), lu = denseLuSeconds(unknowns, 20);
  auto ms = [&](const char* k) { return 1e3 * t[k].get<double>() / steps; };
  const double total = 1e3 * wall / steps;
  fmt::print("nwt bench: {} ({} steps, {} BEM evaluations, {} boundary nodes, {} unknowns, {} assembly thread{})\n",
             sc.name, steps, j["evaluations"].get<long>(), j["nodes"]["total"].get<int>(), unknowns, threads,
             threads > 1 ? "s" : "");
  fmt::print("  wall time {:.2f} s for {:.2f} s simulated; status {}\n", wall, j["simulated_time_s"].get<double>(),
             j["status"].get<std::string>());
  const nlohmann::json& pr = j["linear_solver"];  // the run's solver (summary.json)
  const long gmresColumns = pr["gmres_columns"].get<long>();
  fmt::print("  {} LU factorisations for {} assemblies; {} evaluations on the previous one's matrices "
             "(time.corrector_reuse); {} refinement steps on an earlier LU; GMRES: {} right-hand sides, {:.2f} "
             "iterations each\n",
             pr["factorisations"].get<long>(), t["assemblies"].get<long>(), pr["reused_matrices"].get<long>(),
             pr["refinements"].get<long>(), gmresColumns,
             gmresColumns ? double(pr["gmres_iterations"].get<long>()) / gmresColumns : 0.0);
  fmt::print("  dense LU of the same size (PartialPivLU, random {}x{}, min of 20 after a 0.3 s warm-up): {:.3f} ms\n",
             unknowns, unknowns,
             1e3 * lu);
  fmt::print("\n| per step | ms | / LU |\n|---|---|---|\n");
  for (const char* k : {"assembly", "factorisation", "solves", "structure_substeps", "output", "breaking", "other"})
    fmt::print("| {} | {:.3f} | {:.2f} |\n", k, ms(k), ms(k) / (1e3 * lu));
  fmt::print("| total (the time loop) | {:.3f} | {:.2f} |\n", total, total / (1e3 * lu));
  const double whole = 1e3 * process / steps, plot = 1e3 * plotSeconds / steps;
  fmt::print("| whole process, start to exit (nwt run) | {:.3f} | {:.2f} |\n", whole, whole / (1e3 * lu));
  if (plots.ok)
    fmt::print("| plots (a background process after the run; {:.2f} s) | {:.3f} | {:.2f} |\n", plotSeconds, plot,
               plot / (1e3 * lu));
  else
    fmt::print("| plots | not drawn (python3 with matplotlib needed) | |\n");
  return code;
}

}  // namespace nwt::app
