// The wavemaker's signal s(t) before the ramps: the stroke at the still-water level
// [m] and its first two time derivatives, for every WaveSignal (docs/waves.md).
//  * Regular:   s = A sin(omega t)  (Wavemaker keeps its own code path for it).
//  * Irregular, Focused, Bichromatic: s = sum_i X_i sin(omega_i t - phi_i), X_i = a_i / (H/S)(k_i)
//    (wave_spectrum.h), which makes the linear wave sum_i a_i cos(k_i x - omega_i t + phi_i).
//  * File: a not-a-knot cubic spline (C2: continuous velocity and acceleration) through
//    the table's strokes (a flap's angles theta become X = (h - l) tan theta first);
//    before the first and after the last sample it holds the end value at rest.
#pragma once

#include <vector>

#include "nwt/bem/geometry/spline.h"
#include "nwt/bem/tank/tank_options.h"
#include "nwt/bem/waves/wave_spectrum.h"

namespace nwt::bem {

/// Start of a file signal: |X(t0)| <= kQuietStart max|X| and |X'(t0)| <= kQuietStart
/// max_j |X'(t_j)| (the spline's slopes at the samples), else the start is abrupt.
constexpr double kQuietStart = 1e-2;

/// Throws InputError("wavemaker.file", "FILE:LINE: ...") unless the table has >= 4
/// samples, finite values, strictly increasing t, a start at rest (kQuietStart), and
/// kind Angle only for a flap with |theta| < pi/2. `arm` = h - l [m] (flap) or 1.
void checkPaddleTable(const PaddleTable& p, WavemakerType type, double arm);

class PaddleSignal {
 public:
  /// Builds the components (Irregular, Focused) or the spline (File); nothing for
  /// Regular. Throws InputError as WaveSpectrum, componentBand, checkPaddleTable.
  PaddleSignal(const WavemakerOptions& o, double depth, double gravity);
  /// s [m], ds/dt [m/s], d2s/dt2 [m/s^2] at t [s] (not Regular).
  void evaluate(double t, double& s, double& sd, double& sdd) const;
  const std::vector<WaveComponent>& components() const { return c_; }

 private:
  WaveSignal kind_;
  std::vector<WaveComponent> c_;
  CubicSpline spline_;
  double t0_ = 0.0, t1_ = 0.0;
};

}  // namespace nwt::bem
