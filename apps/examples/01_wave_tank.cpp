// Example 1: a plain wave tank in C++ — a bottom-hinged flap, one gauge, and the
// wave height it measures against linear wavemaker theory.
#include <cmath>
#include <cstdio>
#include <vector>

#include "nwt/bem/analytic/harmonic_fit.h"
#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/tank/simulation.h"

int main() {
  using namespace nwt::bem;
  TankOptions o;                       // SI units throughout (tank_options.h)
  o.tank.length = 10.0;                // [m]
  o.tank.depth = 1.0;                  // [m]
  o.wavemaker.type = WavemakerType::Flap;
  o.wavemaker.frequency = 1.0;         // [Hz]
  o.wavemaker.amplitude = 0.005;       // [m] half stroke at the still-water level
  o.wavemaker.ramp = 2.0;              // [s]
  o.beach = {true, 3.0, 1.0, 0.0};     // absorbing beach, 3 m at the far end
  o.mesh.free_surface_spacing = 0.07;  // [m] (22 nodes per wavelength)
  o.time.dt = 0.025;                   // [s]
  o.time.integrator = Integrator::ABM4;
  const double xg = 3.0;               // [m] gauge position

  const Tank tank(o);
  TankSimulation sim(tank);
  std::vector<double> t, eta;
  while (sim.getTime() < 12.0 - 1e-9) {
    sim.step();
    t.push_back(sim.getTime());
    eta.push_back(tank.calcElevation(sim.getSurface(), xg));
  }
  const double omega = 2.0 * M_PI * o.wavemaker.frequency;
  const double k = analytic::waveNumber(omega, o.tank.depth, o.fluid.gravity);
  const auto fit = analytic::fitFirstHarmonic(t, eta, omega, 7.5, 12.0);  // after the ramp and the front (c_g = 0.78 m/s)
  const double H = 2.0 * fit.amplitude;
  const double Hlin = analytic::bieselFlap(k, o.tank.depth, 0.0) * 2.0 * o.wavemaker.amplitude;
  std::printf("wave height at x = %.1f m: %.3f mm (linear theory %.3f mm, %+.2f%%)\n", xg, 1e3 * H, 1e3 * Hlin,
              100.0 * (H / Hlin - 1.0));
  return std::abs(H / Hlin - 1.0) < 0.05 ? 0 : 1;
}
