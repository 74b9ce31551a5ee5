// Active absorption at the paddle: the target's elevation at the paddle, the filter and
// its design at the wavemaker's frequency (active_absorber.h).
#include "nwt/bem/active_absorber.h"

#include <cmath>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/wave_spectrum.h"
#include "nwt/bem/wavemaker.h"

namespace nwt::bem {
namespace {
const std::complex<double> kI(0.0, 1.0);

/// The paddle's linear components: the regular sine's, or the signal's.
std::vector<WaveComponent> strokeComponents(const TankOptions& o, const Wavemaker& wm) {
  if (o.wavemaker.signal != WaveSignal::Regular) return wm.components();
  WaveComponent c;
  c.omega = 2.0 * M_PI * o.wavemaker.frequency;
  c.stroke = wm.options().amplitude;
  return {c};
}
}  // namespace

ActiveAbsorber::ActiveAbsorber(const TankOptions& o, const Wavemaker& wm) {
  const auto& w = o.wavemaker;
  if (w.absorption == Absorption::Zone) return;
  const char* key = "wavemaker.absorption";
  const std::string name = w.absorption == Absorption::Active ? "active" : "both";
  if (w.type == WavemakerType::None || w.signal == WaveSignal::File)
    throw InputError(key, detail::cat("wavemaker.absorption = ", name, ": active absorption subtracts the elevation "
                                      "the paddle's own motion makes at it, and this wavemaker has none (type none, "
                                      "or signal file)"));
  if (!(w.frequency > 0.0) || !std::isfinite(w.frequency))
    throw InputError(key, detail::cat("wavemaker.absorption = ", name, ": the filter is designed at "
                                      "wavemaker.frequency = ", w.frequency, " Hz, which must be > 0"));
  if (w.absorption == Absorption::Active && o.absorber.enabled())
    throw InputError(key, detail::cat("wavemaker.absorption = active with an absorbing zone (absorber.length = ",
                                      o.absorber.length, " m): use `both`, or drop the zone"));
  if (w.absorption == Absorption::Both && !o.absorber.enabled())
    throw InputError(key, "wavemaker.absorption = both needs an absorbing zone (absorber.start, absorber.length > 0)");
  enabled_ = true;
  depth_ = o.tank.depth;
  g_ = o.fluid.gravity;
  arm_ = w.type == WavemakerType::Flap ? depth_ - w.hinge_height : 0.0;
  ramp_ = w.ramp;
  stop_ = w.stop;
  for (const WaveComponent& c : strokeComponents(o, wm)) {
    // the stroke X sin(w t - phase) = Re(xi e^{-i w t}), xi = i X e^{i phase}; per unit
    // velocity -i w xi the elevation at the paddle is (G + E)
    const analytic::PaddleElevation p = analytic::paddleElevationTransfer(c.omega, depth_, g_, arm_, kEvanescentModes);
    const std::complex<double> xi = kI * c.stroke * std::exp(kI * c.phase);
    omega_.push_back(c.omega);
    elevation_.push_back((p.G + p.E) * (-kI * c.omega) * xi);
  }
  // The design: H (alpha + beta L) = K at w0, H = -i w0 / (-i w0 + 1/tau), L = 1 / (1 - i).
  w0_ = 2.0 * M_PI * w.frequency;
  tau_ = kHighPassPeriods / w.frequency;
  const std::complex<double> H = -kI * w0_ / (-kI * w0_ + 1.0 / tau_), L = w0_ / (-kI * w0_ + w0_);
  const std::complex<double> Q =
      analytic::idealAbsorptionGain(analytic::paddleElevationTransfer(w0_, depth_, g_, arm_, kEvanescentModes)) / H;
  beta_ = Q.imag() / L.imag();
  alpha_ = Q.real() - beta_ * L.real();
}

double ActiveAbsorber::targetElevation(double t, double* rate) const {
  double r, rd, rdd;
  wavemakerRamp(t, ramp_, stop_, r, rd, rdd);
  double e = 0.0, ed = 0.0;
  for (size_t i = 0; i < omega_.size(); ++i) {
    const std::complex<double> z = elevation_[i] * std::exp(-kI * (omega_[i] * t));
    e += z.real();
    ed += (-kI * omega_[i] * z).real();
  }
  if (rate) *rate = rd * e + r * ed;
  return r * e;
}

void ActiveAbsorber::correction(double t, double etaP, const Eigen::Ref<const Eigen::VectorXd>& z, double& X,
                                double& V) const {
  const double rhp = etaP - targetElevation(t) - z(0);
  X = z(2);
  V = alpha_ * rhp + beta_ * z(1);
}

double ActiveAbsorber::rates(double t, double etaP, double etaPRate, const Eigen::Ref<const Eigen::VectorXd>& z,
                             Eigen::Ref<Eigen::VectorXd> dz) const {
  double target_rate;
  const double rhp = etaP - targetElevation(t, &target_rate) - z(0);
  dz(0) = rhp / tau_;
  dz(1) = w0_ * (rhp - z(1));
  dz(2) = alpha_ * rhp + beta_ * z(1);
  const double rhpRate = etaPRate - target_rate - dz(0);
  return alpha_ * rhpRate + beta_ * dz(1);
}

std::complex<double> ActiveAbsorber::gain(double omega) const {
  const std::complex<double> H = -kI * omega / (-kI * omega + 1.0 / tau_), L = w0_ / (-kI * omega + w0_);
  return H * (alpha_ + beta_ * L);
}

double ActiveAbsorber::reflection(double omega) const {
  return analytic::absorptionReflection(gain(omega),
                                        analytic::paddleElevationTransfer(omega, depth_, g_, arm_, kEvanescentModes));
}

}  // namespace nwt::bem
