// The mesh's shortest wave under ABM4 (bem/time_step.h): PECE is not strictly stable on
// the imaginary axis, its principal root grows by calcOscillatorGrowth(omega dt) a step
// (1.0065 at omega dt = 0.75), so the two-node wave of a free surface grows by that
// factor each step however small its start, and a long run tangles once it has grown
// by e^7-e^11 (data/catamaran_irregular.yaml: at 33 s with dt = 0.019 s, 69 s with
// 0.0125 s, 158 s with 0.01 s; docs/scenario.md). The 5-point smoothing
// (mesh.smoothing_every, the history carried through it) damps it.
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/simulation.h"
#include "nwt/bem/tank.h"
#include "nwt/bem/time_step.h"

using namespace nwt::bem;

namespace {
/// A 2 m x 0.5 m closed tank, spacing 0.02 m, with the two-node wave of 10 um as its
/// initial surface (a standing wave of mode L / dx = 100: cos(k x_j) = (-1)^j), ABM4 at
/// omega_N dt = 0.75 (omega_N = sqrt(g pi / dx) = 39.25 rad/s): its energy after n steps
/// over its energy at the start.
double energyGrowth(int smoothingEvery, int n) {
  TankOptions o;
  o.tank.length = 2.0;
  o.tank.depth = 0.5;
  o.wavemaker.type = WavemakerType::None;
  o.mesh.free_surface_spacing = 0.02;
  o.mesh.wall_spacing = 0.05;
  o.mesh.bottom_spacing = 0.1;
  o.mesh.smoothing_every = smoothingEvery;
  o.initial.type = InitialSurface::StandingWave;
  o.initial.amplitude = 1e-5;
  o.initial.mode = 100;
  o.time.integrator = Integrator::ABM4;
  o.time.dt = 0.75 / calcShortestWaveFrequency(9.81, 0.02);
  const Tank tank(o);
  TankSimulation sim(tank);
  auto energy = [&] {
    const TankMeasurements m = tank.calcMeasurements(sim.current(false));
    return m.kinetic + m.potential;
  };
  const double e0 = energy();
  for (int i = 0; i < n; ++i) sim.step();
  return energy() / e0;
}
}  // namespace

// Without smoothing the two-node wave's energy grows as g^(2n), g = 1.0065 at 0.75:
// 48.8 after 300 steps by linear theory (the BEM's two-node wave at omega_N; measured
// 44). Tolerance: within 25 % in amplitude (0.64-1.56 in energy), the discrete surface's
// frequency being omega_N to a few per cent. With the smoothing every 20 steps it decays
// (below 5 % of its energy: measured 1 %).
TEST(ShortWaves, TwoNodeWaveGrowsUnderAbm4AndSmoothingDampsIt) {
  const double g = calcOscillatorGrowth(Integrator::ABM4, 0.75);
  EXPECT_NEAR(g, 1.0065, 1e-4);
  const double predicted = std::pow(g, 600);
  const double grown = energyGrowth(0, 300);
  EXPECT_GT(grown, 0.64 * predicted) << grown << " against " << predicted;
  EXPECT_LT(grown, 1.56 * predicted) << grown << " against " << predicted;
  EXPECT_LT(energyGrowth(20, 300), 0.05);
}
