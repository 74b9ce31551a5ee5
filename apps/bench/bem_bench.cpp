// nwt_bench: cost of the BEM wave tank against one dense LU factorisation.
//
// For a flap tank (depth 1 m, flap 0.9 Hz, amplitude 0.005 m, ramp 1 s) whose
// boundary node count N = ev.mesh.numNodes() is about 250, 500, 1000, 2000, 4000
// (the tank length is scaled, the spacings are fixed), measures
//   (a) one evaluation: Tank::evaluate (assembly + the linear solve: an LU, or from
//       400 unknowns GMRES on an earlier LU, solver.linear: auto) and
//       Tank::calcPressure (the dPhi/dt solve on the same factorisation);
//   (b) one time step with RK4 (4 evaluations) and ABM4 (2 evaluations), averaged
//       over steps 5..k, i.e. after ABM4's RK4 start-up;
//   (c) one Eigen::PartialPivLU of a random N x N matrix (fixed seed);
//   (d) the ratios evaluation / LU and step / LU;
// prints a markdown table and the least-squares growth exponent of the step cost
// versus N over N = 500..4000.
//
// Single thread: Eigen::setNbThreads(1) is set here; run it as
//   OMP_NUM_THREADS=1 ./build/apps/nwt_bench [--quick]
// (--quick: only N up to 1000). This is a benchmark, not a test: it checks nothing.
#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <fmt/core.h>
#include <limits>
#include <string>
#include <vector>

#include "nwt/bem/tank/simulation.h"
#include "nwt/bem/tank/tank.h"
#include "nwt/bem/tank/tank_options.h"

namespace {

using Clock = std::chrono::steady_clock;
using nwt::bem::FreeSurfaceState;
using nwt::bem::Integrator;
using nwt::bem::Tank;
using nwt::bem::TankEvaluation;
using nwt::bem::TankOptions;
using nwt::bem::TankSimulation;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

constexpr double kSpacing = 0.05;  // [m] free-surface, wall and bottom spacing
constexpr double kDepth = 1.0;     // [m]

// Node count of the mesh for a tank of length M * kSpacing (flap hinged at the
// bottom): free surface and bottom M + 1 nodes each, wavemaker and far wall
// ceil(h / s) + 1 each. Checked against ev.mesh.numNodes() at run time.
int wallNodes() { return static_cast<int>(std::ceil(kDepth / kSpacing - 1e-9)) + 1; }
int cellsFor(int targetN) { return std::max(8, (targetN - 2 - 2 * wallNodes()) / 2); }

TankOptions flapTank(int cells, Integrator integ) {
  TankOptions o;
  o.tank.length = cells * kSpacing;
  o.tank.depth = kDepth;
  o.wavemaker.type = nwt::bem::WavemakerType::Flap;
  o.wavemaker.hinge_height = 0.0;
  o.wavemaker.frequency = 0.9;
  o.wavemaker.amplitude = 0.005;
  o.wavemaker.ramp = 1.0;
  o.mesh.free_surface_spacing = kSpacing;
  o.mesh.wall_spacing = kSpacing;
  o.mesh.bottom_spacing = kSpacing;
  o.time.dt = 0.02;
  o.time.integrator = integ;
  // The timed steps lie in the first 0.2 s of the ramp, where the nodes hardly move
  // and every corrector would keep the predictor's matrices: time the step that
  // assembles twice, as a developed wave field needs at coarser steps.
  o.time.corrector_reuse = 0.0;
  return o;
}

struct Plan {
  int target;
  int reps;   // repetitions (the minimum is kept)
  int steps;  // k: steps 5..k are timed
  int evalReps = 3;  // repetitions of the evaluation and LU timings
};

struct Row {
  int N = 0, unknowns = 0;
  double evalMs = 0, asmMs = 0, solve2Ms = 0, rk4Ms = 0, abm4Ms = 0, luMs = 0;
};

// Mean cost [ms] of steps 5..k of a fresh simulation; min over `reps` runs.
// The final (time, state) of the last run is returned in t / s.
double stepCost(const Tank& tank, int k, int reps, double* t = nullptr, FreeSurfaceState* s = nullptr) {
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < reps; ++r) {
    TankSimulation sim(tank);
    for (int i = 1; i <= 4; ++i) sim.step();  // start-up (ABM4: 3 RK4 steps + 1)
    const auto t0 = Clock::now();
    for (int i = 5; i <= k; ++i) sim.step();
    best = std::min(best, msSince(t0) / (k - 4));
    if (t) *t = sim.getTime();
    if (s) *s = sim.getSurface();
  }
  return best;
}

double luCost(int n, int reps) {
  std::srand(12345);
  const Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
    const double ms = msSince(t0);
    if (!std::isfinite(lu.matrixLU()(n - 1, n - 1))) std::fprintf(stderr, "LU: non-finite\n");
    best = std::min(best, ms);
  }
  return best;
}

Row measure(const Plan& p) {
  Row row;
  const int cells = cellsFor(p.target);
  const Tank rk4(flapTank(cells, Integrator::RK4));
  const Tank abm4(flapTank(cells, Integrator::ABM4));

  // (b) steps; the RK4 run leaves the state (flap moving, t = k dt) for (a).
  double t = 0;
  FreeSurfaceState s;
  row.rk4Ms = stepCost(rk4, p.steps, p.reps, &t, &s);
  row.abm4Ms = stepCost(abm4, p.steps, p.reps);

  // (a) one evaluation at that state.
  TankEvaluation ev;
  double asmBest = std::numeric_limits<double>::infinity(), solveBest = asmBest;
  for (int r = 0; r < p.evalReps; ++r) {
    auto t0 = Clock::now();
    rk4.evaluate(t, s, ev);
    asmBest = std::min(asmBest, msSince(t0));
    t0 = Clock::now();
    rk4.calcPressure(ev);
    solveBest = std::min(solveBest, msSince(t0));
  }
  row.N = ev.mesh.numNodes();
  row.unknowns = static_cast<int>(ev.solver.H().rows());
  row.asmMs = asmBest;
  row.solve2Ms = solveBest;
  row.evalMs = asmBest + solveBest;

  // (c) dense LU of the same N.
  row.luMs = luCost(row.N, p.evalReps);
  return row;
}

// Least-squares slope of log(y) vs log(x).
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const int n = static_cast<int>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 0; i < n; ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx; sy += ly; sxx += lx * lx; sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      fmt::print("usage: OMP_NUM_THREADS=1 nwt_bench [--quick]\n"
                 "  --quick  only N up to 1000\n");
      return 0;
    } else {
      fmt::print(stderr, "nwt_bench: unknown option '{}'\n", argv[i]);
      return 2;
    }
  }
  Eigen::setNbThreads(1);
  const char* omp = std::getenv("OMP_NUM_THREADS");
  fmt::print("nwt_bench: Eigen threads = {}, OMP_NUM_THREADS = {}\n", Eigen::nbThreads(),
             omp ? omp : "(unset)");
  fmt::print("flap tank: depth {} m, flap 0.9 Hz, amplitude 0.005 m, ramp 1 s, spacing {} m, dt 0.02 s\n\n",
             kDepth, kSpacing);

  // reps: runs of the step timing (min kept); steps: k; evalReps: runs of the
  // evaluation and LU timings. Sized for < 4 min on a 2-core machine (about
  // 3 min unloaded; N = 4000 alone takes about 2 min).
  std::vector<Plan> plans = {{250, 3, 12, 3}, {500, 3, 8, 3}, {1000, 3, 6, 3}, {2000, 2, 5, 3}, {4000, 1, 5, 2}};
  if (quick) plans.resize(3);

  std::vector<Row> rows;
  for (const Plan& p : plans) {
    const auto t0 = Clock::now();
    rows.push_back(measure(p));
    fmt::print("  N = {} measured in {:.1f} s\n", rows.back().N, msSince(t0) / 1000.0);
    std::fflush(stdout);
  }

  fmt::print("\n| N | unknowns | eval ms | assembly+solve ms | 2nd solve ms | RK4 step ms | ABM4 step ms | LU ms |"
             " eval/LU | RK4/LU | ABM4/LU | (ABM4+2nd solve)/LU |\n");
  fmt::print("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows)
    fmt::print("| {} | {} | {:.2f} | {:.2f} | {:.3f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} |\n",
               r.N, r.unknowns, r.evalMs, r.asmMs, r.solve2Ms, r.rk4Ms, r.abm4Ms, r.luMs, r.evalMs / r.luMs,
               r.rk4Ms / r.luMs, r.abm4Ms / r.luMs, (r.abm4Ms + r.solve2Ms) / r.luMs);

  std::vector<double> n, rk, ab, lu, evc;
  for (const Row& r : rows)
    if (r.N >= 450) {
      n.push_back(r.N);
      rk.push_back(r.rk4Ms);
      ab.push_back(r.abm4Ms);
      lu.push_back(r.luMs);
      evc.push_back(r.evalMs);
    }
  if (n.size() >= 2) {
    fmt::print("\ngrowth exponent (least squares of log cost vs log N, N = {}..{}):\n", n.front(), n.back());
    fmt::print("  RK4 step  ~ N^{:.2f}\n  ABM4 step ~ N^{:.2f}\n  evaluation ~ N^{:.2f}\n  dense LU  ~ N^{:.2f}\n",
               slope(n, rk), slope(n, ab), slope(n, evc), slope(n, lu));
  }
  return 0;
}
