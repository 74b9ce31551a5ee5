// The deep-water packet of docs/waves.md's breaking limits (issue 30), not built: 20 equal
// linear components over 0.8-1.6 Hz focused (linear theory) at x = 3 m, t = 1.5 s, put as
// the initial state of a closed 6 m x 1.5 m tank (eta and Phi of the linear field on the
// surface), linear steepness S = sum a_n k_n. Prints, every 0.04 s, the largest B = u/c of
// the crests (bem::findCrests), the tank's energy and the zones; after t_dbg every step with
// the smallest node spacing and the steepest slope; and the crests between 3.5 and 3.8 m
// (CRESTS=1), to compare c with the crest tracked from step to step.
//   g++ -O2 -march=native -DNDEBUG -std=c++17 $(NWT_BEM_ISA flags of the build) \
//     -Ibem/include -Icore/include -isystem /usr/include/eigen3 docs/prototypes/breaking_packet.cpp \
//     build/bem/libnwt_bem.a -fopenmp -o packet
//   ./packet S MODE DX DT [T_DBG]      MODE 0: model, 1: stop, 2: no model (B_th = 2)
//   ./packet 0.4 2 0.04 0.008          B = 0.89 at t = 0.8 s (the crest does not break)
//   ./packet 0.4 2 0.02 0.004 1.78     the face turns vertical at 1.84 s, B = 0.73
//   CRESTS=1 ./packet 0.4 2 0.01 0.002 1.73   B = 0.79 at 1.836 s; c against the tracked crest
//   REGRID=2 ./packet 0.4 2 0.01 0.002 1.78   (mesh.regrid_every = 2, ratio 1.3): B = 0.85 at 1.846 s
// (the flags: `ninja -C build -t commands test_breaking | grep test_breaking.cpp`).
#include <cstdio>
#include <cstdlib>

#include "nwt/bem/breaking.h"
#include "nwt/bem/error.h"
#include "nwt/bem/simulation.h"

using namespace nwt::bem;

int main(int argc, char** argv) {
  if (argc < 5) return std::fprintf(stderr, "usage: packet S MODE DX DT [T_DBG]\n"), 2;
  const double S = std::atof(argv[1]), dx = std::atof(argv[3]), dt = std::atof(argv[4]);
  const int mode = std::atoi(argv[2]);
  const double tdbg = argc > 5 ? std::atof(argv[5]) : 1e9, tf = 1.5, xc = 3.0, g = 9.81;
  TankOptions o;
  o.tank.length = 6.0;
  o.tank.depth = 1.5;
  o.wavemaker.type = WavemakerType::None;
  o.mesh.free_surface_spacing = dx;
  o.mesh.wall_spacing = o.mesh.bottom_spacing = 0.1;
  o.time.dt = dt;
  if (mode == 1) o.breaking.mode = BreakingMode::Stop;
  if (mode == 2) o.breaking.threshold = 2.0;
  if (std::getenv("REGRID")) {
    o.mesh.regrid_every = std::atoi(std::getenv("REGRID"));
    o.mesh.regrid_ratio = 1.3;
  }
  const Tank tank(o);
  FreeSurfaceState s = tank.initialState();
  const int N = 20;
  std::vector<double> k(N), w(N);
  double sumk = 0.0;
  for (int n = 0; n < N; ++n) {
    w[n] = 2.0 * M_PI * (0.8 + 0.8 * (n + 0.5) / N);
    k[n] = w[n] * w[n] / g;  // deep water
    sumk += k[n];
  }
  const double a = S / sumk;
  for (int j = 0; j < s.size(); ++j) {
    double eta = 0.0, phi = 0.0;
    for (int n = 0; n < N; ++n) eta += a * std::cos(k[n] * (s.x(j) - xc) + w[n] * tf);
    for (int n = 0; n < N; ++n) phi += g * a / w[n] * std::exp(k[n] * eta) * std::sin(k[n] * (s.x(j) - xc) + w[n] * tf);
    s.y(j) = eta;
    s.phi(j) = phi;
  }
  TankSimulation sim(tank, s);
  double E0 = 0.0;
  try {
    for (int i = 0; sim.getTime() < tf + 1.5; ++i) {
      const TankEvaluation& ev = sim.current(true);
      const TankMeasurements m = tank.calcMeasurements(ev);
      if (i == 0) E0 = m.kinetic + m.potential;
      const FreeSurfaceState ss = sim.getSurface();
      double Bmax = 0.0, xB = 0.0;
      for (const Crest& c : findCrests(tank, ss, ev))
        if (c.B > Bmax) Bmax = c.B, xB = c.x;
      if (sim.getTime() > tdbg) {
        double hmin = 1e9, smax = 0.0;
        for (int j = 0; j + 1 < ss.size(); ++j) {
          hmin = std::min(hmin, std::hypot(ss.x(j + 1) - ss.x(j), ss.y(j + 1) - ss.y(j)));
          smax = std::max(smax, std::abs(std::atan2(ss.y(j + 1) - ss.y(j), ss.x(j + 1) - ss.x(j))));
        }
        std::printf("  t %.4f Bmax %.3f at %.3f hmin %.4f maxslope %.1f deg\n", sim.getTime(), Bmax, xB, hmin,
                    smax * 180.0 / M_PI);
        if (std::getenv("CRESTS"))
          for (const Crest& c : findCrests(tank, ss, ev))
            if (c.x > 3.5 && c.x < 3.8)
              std::printf("  crest t %.4f x %.6f c %.4f u %.4f B %.4f\n", sim.getTime(), c.x, c.c, c.u, c.B);
      }
      if (i % std::max(1L, std::lround(0.04 / dt)) == 0)
        std::printf("t %.3f Bmax %.3f at %.3f E/E0 %.5f zones %zu\n", sim.getTime(), Bmax, xB,
                    (m.kinetic + m.potential) / E0, sim.getBreaking().zones().size());
      sim.step();
      for (const Event& e : sim.takeEvents())
        std::printf("EVENT t %.3f x %.3f energy %.5g J/m (%.4f of E0)\n", e.t, e.x, e.energy, e.energy / E0);
    }
  } catch (const nwt::RunError& e) {
    std::printf("RunError t = %g s, x = %g m: %s\n", e.time(), e.x(), e.what());
  }
  return 0;
}
