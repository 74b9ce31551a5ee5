// Small helpers shared by the tank tests: run a tank and record gauges.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "nwt/bem/tank/simulation.h"

namespace nwt::bem::testing {

/// A still tank of length L [m] and depth h [m] without a wavemaker, the free surface at
/// spacing dx [m], the walls at 2 dx, the bottom at 4 dx (the other options their defaults).
inline TankOptions stillTankOptions(double L, double h, double dx) {
  TankOptions o;
  o.tank.length = L;
  o.tank.depth = h;
  o.wavemaker.type = WavemakerType::None;
  o.mesh.free_surface_spacing = dx;
  o.mesh.wall_spacing = 2 * dx;
  o.mesh.bottom_spacing = 4 * dx;
  return o;
}

/// A box hull 0.6 m wide, 0.2 m draft, 0.1 m freeboard (its polygon in B).
inline HullSection boxHull() {
  HullSection box;
  box.shape = HullSection::Shape::Polygon;
  box.vertices_B = {{0.3, -0.2}, {0.3, 0.1}, {-0.3, 0.1}, {-0.3, -0.2}};
  return box;
}

/// One body held at rest at (x, 0) [m].
inline PrescribedBodies heldAt(double x) {
  return [x](double, std::vector<BodyState>& b, Eigen::VectorXd& a) {
    b.assign(1, BodyState{});
    b[0].p_WB = {x, 0.0};
    a.setZero(3);
  };
}

/// n points evenly from a to b [m], both ends included (a straight boundary piece).
inline std::vector<Eigen::Vector2d> line(Eigen::Vector2d a, Eigen::Vector2d b, int n) {
  std::vector<Eigen::Vector2d> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * double(i) / (n - 1));
  return v;
}

/// x(t) = S(t / ramp) sin(omega t) per unit amplitude and its two time derivatives,
/// S the quintic smoothstep 10 s^3 - 15 s^4 + 6 s^5 (1 after the ramp).
struct RampedSine {
  double x, v, a;
};
inline RampedSine rampedSine(double t, double ramp, double omega) {
  const double s = std::min(t / ramp, 1.0);
  const double S = s * s * s * (10 - 15 * s + 6 * s * s);
  const double Sd = t < ramp ? 30 * s * s * (1 - s) * (1 - s) / ramp : 0.0;
  const double Sdd = t < ramp ? 60 * s * (1 - s) * (1 - 2 * s) / (ramp * ramp) : 0.0;
  const double sn = std::sin(omega * t), cs = std::cos(omega * t);
  return {S * sn, Sd * sn + S * omega * cs, Sdd * sn + 2 * Sd * omega * cs - S * omega * omega * sn};
}

struct Record {
  std::vector<double> t;
  std::vector<std::vector<double>> eta;  // per gauge
  std::vector<double> volume, energy, work;
};

/// Runs `o` to `end` [s] (a run's RunSettings::end), recording every `every` steps the
/// gauges of `o`, the volume, the fluid energy and the wavemaker work (trapezoid over
/// every step).
inline Record runTank(const TankOptions& o, double end, int every = 1) {
  const Tank tank(o);
  TankSimulation sim(tank);
  Record r;
  r.eta.resize(o.gauges.size());
  const long n = std::lround(end / o.time.dt);
  double work = 0.0, lastPower = 0.0;
  for (long i = 0; i <= n; ++i) {
    if (i > 0) sim.step();
    const TankEvaluation& ev = sim.current(true);
    const TankMeasurements m = tank.calcMeasurements(ev);
    if (i > 0) work += 0.5 * o.time.dt * (lastPower + m.wavemakerPower);
    lastPower = m.wavemakerPower;
    if (i % every) continue;
    r.t.push_back(sim.getTime());
    const FreeSurfaceState s = sim.getSurface();
    for (size_t g = 0; g < o.gauges.size(); ++g) r.eta[g].push_back(tank.calcElevation(s, o.gauges[g].x));
    r.volume.push_back(m.volume);
    r.energy.push_back(m.kinetic + m.potential);
    r.work.push_back(work);
  }
  return r;
}

// Crest of the free surface: position and height from a parabola through the
// highest node and its neighbours.
inline std::pair<double, double> crest(const FreeSurfaceState& s) {
  int j = 1;
  for (int i = 1; i + 1 < s.size(); ++i)
    if (s.y(i) > s.y(j)) j = i;
  const double x0 = s.x(j - 1), x1 = s.x(j), x2 = s.x(j + 1), y0 = s.y(j - 1), y1 = s.y(j), y2 = s.y(j + 1);
  // Lagrange parabola through three points, its vertex
  const double d1 = (y1 - y0) / (x1 - x0), d2 = (y2 - y1) / (x2 - x1), c = (d2 - d1) / (x2 - x0);
  const double b = d1 - c * (x0 + x1);
  const double xv = -b / (2.0 * c);
  return {xv, y0 + d1 * (xv - x0) + c * (xv - x0) * (xv - x1)};
}

inline TankOptions solitaryTank() {
  TankOptions o;
  o.tank.length = 40.0;
  o.tank.depth = 1.0;
  o.wavemaker.type = WavemakerType::None;
  o.initial = {InitialSurface::SolitaryWave, 0.2, 1, 12.0};
  o.mesh.free_surface_spacing = 0.1;
  o.mesh.wall_spacing = 0.1;
  o.mesh.bottom_spacing = 0.25;
  o.time.dt = 0.02;
  o.time.integrator = Integrator::ABM4;
  return o;
}

}  // namespace nwt::bem::testing
