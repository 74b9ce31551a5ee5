// The quintic smoothstep of the wavemaker's ramp (wavemaker.h), for the incident wave's
// delayed ramps and the absorber's switch-on (internal to bem).
#pragma once

namespace nwt::bem::detail {

/// Quintic smoothstep S(s) = 10 s^3 - 15 s^4 + 6 s^5 on [0, 1], 0 before and 1 after.
inline double smoothstep(double s) {
  if (s <= 0.0) return 0.0;
  if (s >= 1.0) return 1.0;
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

}  // namespace nwt::bem::detail
