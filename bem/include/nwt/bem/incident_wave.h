// The paddle's linear incident wave eta_I(x, t), Phi_I(x, y, t): what the wavemaker is
// asked to make, as linear theory carries it down an empty tank of the paddle's depth.
// It is the target of the generating-absorbing zone (wave_absorber.h) and the record
// of an incident gauge (`gauges.N.incident: true`), the reference of a body's RAO that
// neither the body's reflection nor a travel delay spoils (docs/waves.md).
//   eta_I = sum_i r_i a_i cos(theta_i),
//   Phi_I = sum_i r_i (g a_i / omega_i) cosh(k_i (y + h)) / cosh(k_i h) sin(theta_i),
//   theta_i = k_i x - omega_i t + phi_i,   r_i = r(t - x / cg_i),
// the components of the paddle's signal (wave_signal.h; a regular signal is one
// component of amplitude a = A H/S, phase 0), r the wavemaker's ramp (wavemaker.h)
// delayed by each component's group speed cg_i, h the depth at the paddle. Linear: the
// bound second-order waves and the evanescent near field of the paddle are not in it.
#pragma once

#include <vector>

#include "nwt/bem/tank_options.h"
#include "nwt/bem/wave_spectrum.h"

namespace nwt::bem {

class Wavemaker;

class IncidentWave {
 public:
  IncidentWave() = default;
  /// Empty (no components) for wavemaker type none, signal file, or a regular signal of
  /// frequency <= 0: these have no linear components. Keeps copies of what it needs from `wm`.
  IncidentWave(const TankOptions& o, const Wavemaker& wm);
  bool empty() const { return c_.empty(); }
  /// eta_I [m] at x [m] and Phi_I [m^2/s] at (x, y) [m], time t [s]; 0 when empty.
  void calc(double x, double y, double t, double& eta, double& phi) const;
  /// eta_I [m] and Phi_I [m^2/s] at n points (x_j, y_j) [m], time t [s], into eta[j],
  /// phi[j]: calc's sums lane by lane over the components (sin, cos, exp by libmvec where
  /// the build has it, bem/src/vector_math.h; within round-off of calc, about 1e-15 of
  /// the sum of the amplitudes, tests/bem/test_incident_wave.cpp), with the depth
  /// factor as (e^{k y} + e^{-2kh} e^{-k y}) / (1 + e^{-2kh}) and the ramp skipped
  /// where every component's delayed ramp is 1. The generating-absorbing zone's target
  /// (Tank::calcAbsorberTargets). 0 when empty.
  void calcMany(const double* x, const double* y, int n, double t, double* eta, double* phi) const;
  /// eta_I [m] at x [m], time t [s].
  double calcElevation(double x, double t) const;
  /// The slowest group speed of the components [m/s] (infinite when empty).
  double getSlowestGroupSpeed() const;

 private:
  double depth_ = 1, g_ = 9.81;
  std::vector<WaveComponent> c_;
  std::vector<double> cg_;
  /// calcMany's per-component columns, padded with zero amplitudes to a multiple of 8:
  /// k, omega, phase, a, g a / omega, e^{-2kh}, 1 / (1 + e^{-2kh}), 1 / cg.
  std::vector<double> k_, w_, ph_, a_, pa_, e2_, d_, icg_;
  double icgMax_ = 0;  ///< 1 / the slowest group speed [s/m]
  double ramp_ = 0, stop_ = 0;  ///< the wavemaker's ramp T_r and stop time [s]
  /// The wavemaker's ramp r(t) [-] (wavemaker.h), at the paddle.
  double ramp(double t) const;
};

}  // namespace nwt::bem
