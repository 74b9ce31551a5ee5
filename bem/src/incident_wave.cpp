#include "nwt/bem/incident_wave.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/wavemaker.h"
#include "smoothstep.h"

namespace nwt::bem {

namespace {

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

IncidentWave::IncidentWave(const TankOptions& o, const Wavemaker& wm)
    : depth_(o.tank.depth), g_(o.fluid.gravity), ramp_(o.wavemaker.ramp), stop_(o.wavemaker.stop) {
  if (o.wavemaker.type == WavemakerType::None || o.wavemaker.signal == WaveSignal::File) return;
  // An idle regular wavemaker (frequency 0) makes no wave; a bad frequency is Tank's to report.
  if (o.wavemaker.signal == WaveSignal::Regular && !(o.wavemaker.frequency > 0.0)) return;
  c_ = paddleComponents(o, wm);
  for (const auto& c : c_) cg_.push_back(analytic::groupSpeed(c.omega, depth_, g_));
}

double IncidentWave::ramp(double t) const {
  // Wavemaker::ramp's r(t) = S(t / T_r) (1 - S((t - t_stop) / T_r)); a step when T_r = 0.
  auto half = [this](double tau) { return ramp_ > 0.0 ? detail::smoothstep(tau / ramp_) : (tau > 0.0 ? 1.0 : 0.0); };
  return half(t) * (std::isfinite(stop_) ? 1.0 - half(t - stop_) : 1.0);
}

void IncidentWave::calc(double x, double y, double t, double& eta, double& phi) const {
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

double IncidentWave::calcElevation(double x, double t) const {
  double eta, phi;
  calc(x, 0.0, t, eta, phi);
  return eta;
}

double IncidentWave::getSlowestGroupSpeed() const {
  double slowest = INFINITY;
  for (double cg : cg_) slowest = std::min(slowest, cg);
  return slowest;
}

}  // namespace nwt::bem
