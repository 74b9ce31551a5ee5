#include "nwt/bem/incident_wave.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/wavemaker.h"
#include "smoothstep.h"
#include "vector_math.h"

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
  const size_t padded = (c_.size() + 7) / 8 * 8;
  for (auto* v : {&k_, &w_, &ph_, &a_, &pa_, &e2_, &d_, &icg_}) v->assign(padded, 0.0);
  for (size_t i = 0; i < c_.size(); ++i) {
    const WaveComponent& c = c_[i];
    k_[i] = c.k, w_[i] = c.omega, ph_[i] = c.phase, a_[i] = c.a, pa_[i] = g_ * c.a / c.omega;
    e2_[i] = std::exp(-2.0 * c.k * depth_);
    d_[i] = 1.0 / (1.0 + e2_[i]);
    icg_[i] = 1.0 / cg_[i];
    icgMax_ = std::max(icgMax_, icg_[i]);
  }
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

void IncidentWave::calcMany(const double* x, const double* y, int n, double t, double* eta, double* phi) const {
  using detail::Block8;
  const size_t nc = k_.size();
  std::vector<double> r(nc, 0.0);
  for (int j = 0; j < n; ++j) {
    // Every component's ramp r(t - x / cg_i) is 1 once the slowest one has ramped up.
    const bool ramped = !std::isfinite(stop_) && t - x[j] * icgMax_ >= ramp_;
    for (size_t i = 0; i < c_.size(); ++i) r[i] = ramped ? 1.0 : ramp(t - x[j] * icg_[i]);
    Block8 se = Block8::Zero(), sp = Block8::Zero();
    for (size_t i = 0; i < nc; i += 8) {
      const Eigen::Map<const Block8> k(&k_[i]), w(&w_[i]), ph(&ph_[i]), a(&a_[i]), pa(&pa_[i]), e2(&e2_[i]),
          d(&d_[i]), ri(&r[i]);
      const Block8 th = k * x[j] - w * t + ph;
      const Block8 e = detail::expBlock(k * y[j]);
      se += ri * a * detail::cosBlock(th);
      sp += ri * pa * (e + e2 / e) * d * detail::sinBlock(th);
    }
    // The lanes summed in order (Eigen's sum() of an AVX-512 packet draws a false
    // -Wmaybe-uninitialized from GCC 12).
    eta[j] = phi[j] = 0.0;
    for (int l = 0; l < 8; ++l) eta[j] += se[l], phi[j] += sp[l];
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
