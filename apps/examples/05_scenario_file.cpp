// Example 5: a wave tank from a scenario file (nwt::scenario) instead of a C++
// options struct. Usage: example_scenario_file SCENARIO.yaml [KEY=VALUE]...
// (the KEY=VALUE overrides of `nwt run --set`). Prints gauges.csv of the tank
// alone on stdout, the same rows as `nwt run SCENARIO.yaml --set ...` writes.
// A tank without bodies only: one with bodies needs the Simbody coupling (example 2).
#include <cstdio>
#include <string>
#include <vector>

#include "nwt/bem/error.h"
#include "nwt/bem/tank/simulation.h"
#include "nwt/scenario/scenario.h"

namespace {

void printRow(const nwt::bem::Tank& tank, const nwt::bem::TankSimulation& sim,
              const std::vector<nwt::bem::GaugeOptions>& gauges) {
  std::printf("%.10g", sim.getTime());
  for (const auto& g : gauges) std::printf(",%.10g", tank.calcElevation(sim.getSurface(), g.x));  // [m]
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENARIO.yaml [KEY=VALUE]...\n", argv[0]);
    return 2;
  }
  try {
    const std::vector<std::string> sets(argv + 2, argv + argc);
    const nwt::app::Scenario sc = nwt::app::loadScenario(argv[1], sets);  // throws InputError
    for (const auto& w : sc.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (!sc.bodies.empty()) {
      std::fprintf(stderr, "%s: has bodies; this example runs a tank without bodies\n", argv[1]);
      return 2;
    }
    const nwt::bem::Tank tank(sc.tank, sc.hullSections());
    nwt::bem::TankSimulation sim(tank);
    std::printf("t");
    for (const auto& name : sc.run.gauge_names) std::printf(",%s", name.c_str());
    std::printf("\n");
    printRow(tank, sim, sc.tank.gauges);
    const double dt = sc.tank.time.dt;
    while (sim.getTime() < sc.run.end - 0.5 * dt) {  // whole steps of dt [s]
      sim.step();
      printRow(tank, sim, sc.tank.gauges);
    }
    std::fprintf(stderr, "%s: %ld steps of %g s\n", sc.name.c_str(), sim.getNumSteps(), dt);
    return 0;
  } catch (const nwt::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const nwt::RunError& e) {
    std::fprintf(stderr, "run failed: %s\n", e.what());
    return 3;
  }
}
