// time.dt: auto: the integrators on y' = i omega y, and the step they allow.
#include "nwt/bem/tank/time_step.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/tank/surface_filter.h"
#include "nwt/bem/waves/wave_spectrum.h"
#include "nwt/bem/waves/wavemaker.h"

namespace nwt::bem {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Cx = std::complex<double>;

// ABM4 PECE on y' = lam y, z = lam dt, state (y_n, z y_n', z y_{n-1}', z y_{n-2}', z y_{n-3}').
Eigen::Matrix<Cx, 5, 5> abm4Map(Cx z) {
  Eigen::Matrix<Cx, 5, 5> M;
  for (int j = 0; j < 5; ++j) {
    Eigen::Matrix<Cx, 5, 1> e = Eigen::Matrix<Cx, 5, 1>::Zero();
    e(j) = 1.0;
    const Cx yp = e(0) + (55.0 * e(1) - 59.0 * e(2) + 37.0 * e(3) - 9.0 * e(4)) / 24.0;
    const Cx yc = e(0) + (9.0 * z * yp + 19.0 * e(1) - 5.0 * e(2) + e(3)) / 24.0;
    M.col(j) << yc, z * yc, e(1), e(2), e(3);
  }
  return M;
}

Cx rk4(Cx z) { return 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0))); }

void checkX(double x) {
  if (!(x >= 0.0)) throw std::invalid_argument(detail::cat("omega dt = ", x, ": must be >= 0"));
}

}  // namespace

Cx calcOscillatorAmplification(Integrator method, double x) {
  checkX(x);
  const Cx z(0.0, x);
  if (method == Integrator::RK4) return rk4(z);
  const Eigen::Matrix<Cx, 5, 1> r = abm4Map(z).eigenvalues();
  const Cx target = std::exp(z);
  Cx best = r(0);
  for (int i = 1; i < 5; ++i)
    if (std::abs(r(i) - target) < std::abs(best - target)) best = r(i);
  return best;
}

double calcOscillatorGrowth(Integrator method, double x) {
  checkX(x);
  return calcAmplificationGrowth(method, Cx(0.0, x));
}

double calcAmplificationGrowth(Integrator method, Cx z) {
  if (method == Integrator::RK4) return std::abs(rk4(z));
  return abm4Map(z).eigenvalues().cwiseAbs().maxCoeff();
}

double calcPhaseErrorPerPeriod(Integrator method, double x) {
  checkX(x);
  if (x == 0.0) return 0.0;
  return std::abs(std::arg(calcOscillatorAmplification(method, x)) - x) * 2.0 * kPi / x;
}

double calcMeshWaveGrowthRate(Integrator method, double xN, int smoothingEvery, int smoothingPoints) {
  checkX(xN);
  double worst = -INFINITY;
  const int m = 96;  // theta = pi j / m
  for (int j = 1; j <= m; ++j) {
    const double theta = kPi * j / m, x = xN * std::sqrt(theta / kPi);
    double r = std::log(calcOscillatorGrowth(method, x));
    if (smoothingEvery > 0) {
      const double response = SurfaceFilter{smoothingPoints}.response(theta);
      r += response > 0.0 ? std::log(response) / smoothingEvery : -INFINITY;
    }
    worst = std::max(worst, r);
  }
  return worst;
}

double calcTopWaveFrequency(const WavemakerOptions& w) {
  if (!wavemakerMoves(w)) return 0.0;
  switch (w.signal) {
    case WaveSignal::Regular: return w.frequency;
    case WaveSignal::Bichromatic: return w.frequencies.empty() ? 0.0 : *std::max_element(w.frequencies.begin(), w.frequencies.end());
    case WaveSignal::Irregular: return componentBand(w, WaveSpectrum(w.spectrum)).f_max;
    case WaveSignal::Focused: return componentBand(w, WaveSpectrum(getFocusedShape(w.spectrum))).f_max;
    case WaveSignal::File: return 0.0;
  }
  return 0.0;
}

double calcShortestWaveFrequency(double gravity, double dx) { return std::sqrt(gravity * kPi / dx); }

double getOscillatorStepBound(Integrator method) { return method == Integrator::RK4 ? 2.4 : 0.8; }

AutoTimeStep calcAutoTimeStep(const AutoTimeStepInputs& in) {
  if (!(in.phase_error > 0.0 && in.phase_error < 1.0))
    throw InputError("time.dt_phase_error",
                     detail::cat("time.dt_phase_error = ", in.phase_error, " rad: must be in (0, 1) (per wave period)"));
  if (!(in.dx_min > 0.0))
    throw InputError("mesh.free_surface_spacing",
                     detail::cat("the free surface's smallest spacing = ", in.dx_min, " m: must be > 0"));
  AutoTimeStep a;
  const double xs = getOscillatorStepBound(in.method);
  a.omega_nyquist = calcShortestWaveFrequency(in.gravity, in.dx_min);
  a.phase_error = in.phase_error;
  a.dt_stability = xs / a.omega_nyquist;
  if (in.f_top > 0.0 && calcPhaseErrorPerPeriod(in.method, xs) > in.phase_error) {
    // The phase error grows monotonically in x on (0, xs]: bisect for the tolerance.
    double lo = 0.0, hi = xs;
    for (int k = 0; k < 100 && hi - lo > 1e-12 * xs; ++k) {
      const double mid = 0.5 * (lo + hi);
      (calcPhaseErrorPerPeriod(in.method, mid) <= in.phase_error ? lo : hi) = mid;
    }
    a.dt_accuracy = lo / (2.0 * kPi * in.f_top);
  }
  if (in.wave_speed > 0.0) a.dt_courant = in.dx_min / in.wave_speed;  // reported, not a limit
  if (in.duration > 0.0) {
    // The growth over the run, (duration / dt) rate(omega_N dt), rises with dt: bisect.
    const bool blended = in.dx_wide > 0.0 && in.smoothing_points > 5;
    const double omegaWide = blended ? calcShortestWaveFrequency(in.gravity, in.dx_wide) : 0.0;
    auto grown = [&](double dt) {
      double r = calcMeshWaveGrowthRate(in.method, a.omega_nyquist * dt, in.smoothing_every,
                                        blended ? 5 : in.smoothing_points);
      if (blended)
        r = std::max(r, calcMeshWaveGrowthRate(in.method, omegaWide * dt, in.smoothing_every, in.smoothing_points));
      return in.duration / dt * r;
    };
    if (grown(a.dt_stability) > kMeshWaveGrowthLog) {
      double lo = 0.0, hi = a.dt_stability;
      for (int k = 0; k < 60 && hi - lo > 1e-6 * hi; ++k) {
        const double mid = 0.5 * (lo + hi);
        (grown(mid) <= kMeshWaveGrowthLog ? lo : hi) = mid;
      }
      a.dt_growth = lo;
    }
  }
  const double dtMax = std::min({a.dt_stability, a.dt_accuracy, a.dt_growth});
  NWT_ASSERT(dtMax > 0.0 && std::isfinite(dtMax), "calcAutoTimeStep: no positive step");
  // Rounded down to three significant digits: n / 10^m, the double nearest that decimal,
  // which the resolved scenario writes and reads back as it is.
  const int m = 2 - static_cast<int>(std::floor(std::log10(dtMax)));
  const double p = std::pow(10.0, std::abs(m));  // exact for |m| <= 22
  auto decimal = [&](double n) { return m >= 0 ? n / p : n * p; };
  const double n = std::floor(m >= 0 ? dtMax * p : dtMax / p);
  a.dt = decimal(n) <= dtMax ? decimal(n) : decimal(n - 1.0);
  return a;
}

}  // namespace nwt::bem
