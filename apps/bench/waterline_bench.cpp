// Benchmark (not a test): the cost of the after-step treatment of the waterlines
// (bem::treatWaterlines, jet_cut.h) on an ordinary step, where nothing triggers, against
// one dense LU of the step's N (the unknowns of the scenario's boundary), timed in the
// same process (docs/benchmarks.md, "The waterline treatment").
//   ./build/apps/nwt_waterline_bench [scenario.yaml]     # default data/catamaran.yaml
#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "nwt/bem/tank/jet_cut.h"
#include "nwt/bem/tank/tank.h"
#include "nwt/scenario/scenario.h"

namespace {
using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }
}  // namespace

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : std::string(NWT_SOURCE_DIR) + "/data/catamaran.yaml";
  const nwt::app::Scenario sc = nwt::app::loadScenario(file);
  const nwt::bem::Tank tank(sc.tank, sc.hullSections());
  const std::vector<nwt::bem::BodyState> bodies = sc.initialStates();
  const nwt::bem::FreeSurfaceState s0 = tank.initialState(bodies);
  nwt::bem::TankEvaluation ev;
  tank.evaluate(0.0, s0, bodies, ev);
  const int N = ev.mesh.numLocations();
  // One dense LU of N (a random matrix, fixed seed): the least of 20.
  std::srand(1);
  const Eigen::MatrixXd A = Eigen::MatrixXd::Random(N, N) + N * Eigen::MatrixXd::Identity(N, N);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(N);
  double tLu = 1e9;
  for (int r = 0; r < 20; ++r) {
    const auto t0 = Clock::now();
    lu.compute(A);
    tLu = std::min(tLu, seconds(t0));
  }
  // The treatment of every contact, nothing to change: the least of 20 batches of 200.
  double tW = 1e9;
  int changed = 0;
  for (int r = 0; r < 20; ++r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < 200; ++i) {
      nwt::bem::FreeSurfaceState s = s0;
      nwt::bem::EventList events;
      changed += nwt::bem::treatWaterlines(tank, 0.0, s, bodies, events);
    }
    tW = std::min(tW, seconds(t0) / 200);
  }
  std::printf("%s: N = %d unknowns, %d hulls, %d free-surface nodes\n", file.c_str(), N, tank.getNumBodies(),
              s0.size());
  std::printf("dense LU(N): %.3f ms; treatWaterlines: %.4f ms a step (contacts changed: %d) = %.4f LU\n",
              1e3 * tLu, 1e3 * tW, changed, tW / tLu);
  return 0;
}
