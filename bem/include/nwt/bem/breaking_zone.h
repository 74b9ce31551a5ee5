// One breaking crest being damped: the region and time over which the eddy viscosity
// of Tian, Perlin & Choi (2010, 2012) acts on the free surface (docs/waves.md,
// "Breaking crests"). A plain value, part of a run's stepping state (breaking.h packs
// it); the tank's evaluation reads it (TankEvaluation::breaking). Tank frame W, SI.
#pragma once

#include <cmath>

namespace nwt::bem {

/// The eddy viscosity nu(x, t) = nu w(x, t) [m^2/s] of one breaking event on one
/// free-surface segment, with the weight
///
///   w(x, t) = S((x - (x0 - taper)) / taper) (1 - S((x - x1) / taper))
///           * S((t - t0) / ramp) (1 - S((t - (t1 - ramp)) / ramp)),
///
/// S the quintic smoothstep 10 s^3 - 15 s^4 + 6 s^5 (0 before, 1 after): full strength
/// on [x0, x1] x [t0 + ramp, t1 - ramp], quintic edges of `taper` [m] outside [x0, x1]
/// and of `ramp` [s] inside [t0, t1], so that w = 0 at t0 (the onset), at t1 and beyond
/// the tapers. taper = 0 or ramp = 0: a sharp edge (a test's constant viscosity).
struct BreakingZone {
  int segment = 0;      ///< free-surface segment (0: the wavemaker's; FreeSurfaceState::segments)
  double t0 = 0.0;      ///< [s] onset: the zone switches on from here
  double t1 = INFINITY; ///< [s] the zone is off from here
  double ramp = 0.0;    ///< [s] switch-on and switch-off, inside [t0, t1]
  double x0 = -INFINITY, x1 = INFINITY;  ///< [m] full strength between
  double taper = 0.0;   ///< [m] edges outside [x0, x1]
  double nu = 0.0;      ///< [m^2/s] the eddy viscosity at full strength
  // The event (events.h) it makes, at its onset:
  double x_crest = NAN;  ///< [m] the crest point
  double B = NAN;        ///< [-] u / c at the crest
  double u = NAN;        ///< [m/s] the crest's horizontal particle velocity
  double c = NAN;        ///< [m/s] the crest's speed
  double height = NAN;   ///< [m] H_b, crest to the mean of its two troughs
  double length = NAN;   ///< [m] the distance between the two troughs (the local wavelength)
  double period = NAN;   ///< [s] T_b, the linear period of that wavelength at the local depth
  // Its bookkeeping (trapezoid rule over the steps):
  double energy = 0.0;      ///< [J/m] removed so far
  double last_power = 0.0;  ///< [W/m] the removal rate at last_time
  double last_time = NAN;   ///< [s] when the removal rate was last evaluated

  /// w(x, t) in [0, 1] (above).
  double weight(double x, double t) const;
  /// nu w(x, t) [m^2/s].
  double viscosity(double x, double t) const { return nu * weight(x, t); }
  /// The x range where w can be > 0 [m]: [x0 - taper, x1 + taper].
  double lowest() const { return x0 - taper; }
  double highest() const { return x1 + taper; }
};

}  // namespace nwt::bem
