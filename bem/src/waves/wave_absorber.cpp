#include "nwt/bem/waves/wave_absorber.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/waves/wavemaker.h"
#include "smoothstep.h"

namespace nwt::bem {

WaveAbsorber::WaveAbsorber(const TankOptions& o, const Wavemaker& wm) {
  const AbsorberOptions& a = o.absorber;
  if (!(a.length >= 0.0) || !std::isfinite(a.length))
    throw InputError("absorber.length", detail::cat("absorber.length = ", a.length, " m: must be >= 0 (0 = no zone)"));
  if (a.length == 0.0) return;
  const double end = o.tank.length - (o.beach.enabled ? o.beach.length : 0.0);
  if (!(a.start > 0.0) || !(a.start + a.length <= end))
    throw InputError("absorber.start", detail::cat("absorber.start = ", a.start, " m, length ", a.length,
                                                   " m: the zone must lie in (0, ", end,
                                                   " m] (from the paddle to the beach or the far wall)"));
  if (!(a.strength > 0.0) || !std::isfinite(a.strength))
    throw InputError("absorber.strength", detail::cat("absorber.strength = ", a.strength, ": must be > 0"));
  if (!std::isnan(a.on) && !std::isfinite(a.on))
    throw InputError("absorber.on", detail::cat("absorber.on = ", a.on, " s: must be a finite time"));
  if (o.wavemaker.type == WavemakerType::None || o.wavemaker.signal == WaveSignal::File)
    throw InputError("absorber.length", "absorber: the zone relaxes towards the paddle's linear wave, and this "
                                        "wavemaker has none (type none, or signal file)");
  for (const auto& p : o.tank.bottom)
    if (p.x > 0.0 && p.x < a.start + a.length && p.depth != o.tank.depth)
      throw InputError("absorber.length", detail::cat("absorber: the bottom under the zone must be flat at the paddle's "
                                                      "depth ", o.tank.depth, " m (tank.bottom has ", p.depth, " m at x = ",
                                                      p.x, " m)"));
  enabled_ = true;
  x0_ = a.start;
  L_ = a.length;
  omega_ = 2.0 * M_PI * o.wavemaker.frequency;
  nu_ = a.strength * omega_;
  incident_ = IncidentWave(o, wm);
  const double slowest = incident_.getSlowestGroupSpeed();
  on_ = std::isnan(a.on) ? o.wavemaker.ramp + (x0_ + L_) / slowest : a.on;
}

double WaveAbsorber::damping(double x, double t) const {
  if (!enabled_ || x <= x0_ || x >= x0_ + L_ || t <= on_) return 0.0;
  const double s = std::sin(M_PI * (x - x0_) / L_);
  return nu_ * s * s * detail::smoothstep((t - on_) * omega_ / (2.0 * M_PI));
}

void WaveAbsorber::target(double x, double y, double t, double& eta, double& phi) const {
  incident_.calc(x, y, t, eta, phi);
}

}  // namespace nwt::bem
