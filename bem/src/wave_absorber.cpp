#include "nwt/bem/wave_absorber.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/wavemaker.h"

namespace nwt::bem {

namespace {

/// Quintic smoothstep S(s) on [0, 1], 0 before and 1 after.
double smoothstep(double s) {
  if (s <= 0.0) return 0.0;
  if (s >= 1.0) return 1.0;
  return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

/// The paddle's components: those of an irregular or focused signal, or the regular sine's.
std::vector<WaveComponent> paddleComponents(const TankOptions& o, const Wavemaker& wm) {
  if (o.wavemaker.signal != WaveSignal::Regular) return wm.components();
  WaveComponent c;
  c.f = o.wavemaker.frequency;
  c.omega = 2.0 * M_PI * c.f;
  c.k = analytic::waveNumber(c.omega, o.tank.depth, o.fluid.gravity);
  c.stroke = wm.options().amplitude;
  c.a = c.stroke * paddleTransfer(wm.options(), c.k, o.tank.depth);
  return {c};
}

}  // namespace

WaveAbsorber::WaveAbsorber(const TankOptions& o, const Wavemaker& wm)
    : ramp_(o.wavemaker.ramp), stop_(o.wavemaker.stop) {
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
  depth_ = o.tank.depth;
  g_ = o.fluid.gravity;
  c_ = paddleComponents(o, wm);
  double slowest = INFINITY;
  for (const auto& c : c_) {
    cg_.push_back(analytic::groupSpeed(c.omega, depth_, g_));
    slowest = std::min(slowest, cg_.back());
  }
  on_ = std::isnan(a.on) ? o.wavemaker.ramp + (x0_ + L_) / slowest : a.on;
}

double WaveAbsorber::ramp(double t) const {
  // Wavemaker::ramp's r(t) = S(t / T_r) (1 - S((t - t_stop) / T_r)); a step when T_r = 0.
  auto half = [this](double tau) { return ramp_ > 0.0 ? smoothstep(tau / ramp_) : (tau > 0.0 ? 1.0 : 0.0); };
  return half(t) * (std::isfinite(stop_) ? 1.0 - half(t - stop_) : 1.0);
}

double WaveAbsorber::damping(double x, double t) const {
  if (!enabled_ || x <= x0_ || x >= x0_ + L_ || t <= on_) return 0.0;
  const double s = std::sin(M_PI * (x - x0_) / L_);
  return nu_ * s * s * smoothstep((t - on_) * omega_ / (2.0 * M_PI));
}

void WaveAbsorber::target(double x, double y, double t, double& eta, double& phi) const {
  eta = 0.0, phi = 0.0;
  for (size_t i = 0; i < c_.size(); ++i) {
    const WaveComponent& c = c_[i];
    const double r = ramp(t - x / cg_[i]);
    if (r == 0.0) continue;
    const double th = c.k * x - c.omega * t + c.phase;
    eta += r * c.a * std::cos(th);
    // cosh(k (y + h)) / cosh(k h) without overflow for deep water: e^{k y} (1 + e^{-2k(y+h)}) / (1 + e^{-2kh}).
    const double depthFactor = std::exp(c.k * y) * (1.0 + std::exp(-2.0 * c.k * (y + depth_))) /
                               (1.0 + std::exp(-2.0 * c.k * depth_));
    phi += r * (g_ * c.a / c.omega) * depthFactor * std::sin(th);
  }
}

}  // namespace nwt::bem
