// A generating-absorbing zone in front of the wavemaker (`absorber.*`, docs/waves.md).
//
// In a closed tank the waves that the bodies reflect travel back to the paddle, which
// reflects them again: between the paddle and a strongly reflecting hull the energy of
// a long irregular run grows (the catamaran of data/catamaran_irregular.yaml: Hm0 at
// x = 2 m grew from 1.2 hs at 5-15 s to 2.7 hs at 35-46 s, until the water reached the
// deck). A laboratory absorbs them at the paddle (active absorption); a numerical tank
// relaxes the free surface towards the wave it is asked to make (a relaxation zone:
// Mayer, Garapon & Sorensen 1998; Jacobsen, Fuhrman & Fredsoe 2012; here as a damping
// term, like the beach's, Clément 1996). On the free-surface nodes in [x_a, x_a + L]:
//   Dy/Dt   = v                  - nu(x, t) (y   - eta_I(x, t)),
//   DPhi/Dt = -g y + |u|^2 / 2   - nu(x, t) (Phi - Phi_I(x, y, t)),
//   nu(x, t) = strength omega sin^2(pi (x - x_a) / L) S((t - t_on) omega / 2 pi),
// omega = 2 pi wavemaker.frequency, S the quintic smoothstep on [0, 1] (one period).
// The target eta_I, Phi_I is the paddle's linear incident wave (incident_wave.h). The
// incident wave passes the zone nearly unchanged (it is the target to linear order); a
// reflected wave, far from the target, is damped. Bound (second-order) waves are relaxed
// towards zero in the zone: an O((ka)^2) error there.
#pragma once

#include <vector>

#include "nwt/bem/incident_wave.h"
#include "nwt/bem/tank_options.h"
#include "nwt/bem/wave_spectrum.h"

namespace nwt::bem {

class Wavemaker;

class WaveAbsorber {
 public:
  /// Off when o.absorber.length = 0. Keeps copies of what it needs from `wm` (the
  /// components, the ramp), so the Tank that owns both may be copied. Throws InputError("absorber.*") for start <= 0,
  /// length < 0, start + length beyond the tank or the beach, strength <= 0, a
  /// non-finite `on`, a file signal (no target) or no wavemaker, and a bottom that is
  /// not flat (at the paddle's depth) under the zone.
  WaveAbsorber(const TankOptions& o, const Wavemaker& wm);
  bool enabled() const { return enabled_; }
  /// nu(x, t) [1/s]; 0 outside the zone or before t_on.
  double damping(double x, double t) const;
  /// eta_I [m] at x and Phi_I [m^2/s] at (x, y) [m], time t [s].
  void target(double x, double y, double t, double& eta, double& phi) const;
  /// The same at n points (IncidentWave::calcMany: one pass over the components, lane by lane).
  void targets(const double* x, const double* y, int n, double t, double* eta, double* phi) const {
    incident_.calcMany(x, y, n, t, eta, phi);
  }
  /// t_on [s].
  double onTime() const { return on_; }

 private:
  bool enabled_ = false;
  double x0_ = 0, L_ = 0, nu_ = 0, omega_ = 0, on_ = 0;
  IncidentWave incident_;  ///< the target
};

}  // namespace nwt::bem
