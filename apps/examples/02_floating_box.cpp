// Example 2: one floating box in your own Simbody system. The tank is a plugin:
// build the MultibodySystem as usual, add your forces, then add the HydroForce
// (last), and step with CoupledSimulation (or read Simbody's own quantities).
#include <Simbody.h>

#include <cstdio>

#include "nwt/bem/tank/tank.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/coupling/coupled_simulation.h"
#include "nwt/coupling/hull_set.h"
#include "nwt/coupling/hydro_force.h"
#include "nwt/coupling/tank_hydro.h"

int main() {
  using namespace nwt;
  // The tank: 6 m long, 1 m deep, a flap making 1 Hz waves, a beach at the far end.
  bem::TankOptions o;
  o.tank.length = 6.0;
  o.tank.depth = 1.0;
  o.wavemaker.frequency = 1.0;
  o.wavemaker.amplitude = 0.01;
  o.wavemaker.ramp = 1.5;
  o.beach = {true, 2.0, 1.0, 0.0};
  o.mesh.free_surface_spacing = 0.06;
  // The hull section in its body frame B (origin at the waterline centre), 9 nodes a side.
  const bem::HullSection box = bem::HullSection::polygon({{-0.2, -0.1}, {0.2, -0.1}, {0.2, 0.1}, {-0.2, 0.1}}, 9);

  // Your Simbody model: a free planar body of 40 kg/m (floats at 0.1 m draft).
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, 9.81);
  SimTK::MobilizedBody::Planar hull = bodies::addFreeHull(matter, 40.0, 0.667, {0, 0}, {3.0, 0.0});

  // The hull, named once with its section and its body; the tank takes its pose from
  // the Simbody model, and the tank's force element goes in after all your own forces.
  coupling::HullSet hulls;
  hulls.add("box", hull, box);
  const bem::Tank tank(o, hulls.getSections());
  coupling::TankHydro hydro(tank, hulls.calcPoses(system.realizeTopology()));
  coupling::HydroForce force(system, hydro, hulls.getBodies());
  const SimTK::State s0 = system.realizeTopology();

  coupling::CoupledSimulation sim(system, s0, 0.02, bem::Integrator::ABM4);
  sim.runTo(6.0, [&](const SimTK::State& s) {
    if (sim.getNumSteps() % 50) return;
    const SimTK::Vec3 p = hull.getBodyOriginLocation(s);
    const double roll = hull.getOneQ(s, 0);  // Planar q = [theta, x, y]
    std::printf("t = %4.1f s  x = %.4f m  y = %+.4f m  roll = %+.4f rad  KE = %.4f J/m\n", s.getTime(), p[0], p[1],
                roll, system.calcKineticEnergy(s));
  });
  return 0;
}
