// Wave spectra and their linear components (see wave_spectrum.h for the equations).
#include "nwt/bem/waves/wave_spectrum.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"

namespace nwt::bem {
namespace {

/// x^-5 exp(-5/4 x^-4) gamma^r(x): the JONSWAP shape at fp = 1 (0 for x <= 0).
double jonswapShape(double x, double gamma) {
  if (x <= 0.0) return 0.0;
  const double x4 = x * x * x * x;
  const double pm = std::exp(-1.25 / x4) / (x4 * x);
  if (gamma == 1.0) return pm;
  const double sigma = x <= 1.0 ? 0.07 : 0.09;
  const double r = std::exp(-(x - 1.0) * (x - 1.0) / (2.0 * sigma * sigma));
  return pm * std::pow(gamma, r);
}

void requireFinitePositive(double v, const char* key, const char* unit) {
  if (!(std::isfinite(v) && v > 0.0))
    throw InputError(key, detail::cat(key, " = ", v, " ", unit, ": must be > 0 and finite"));
}

}  // namespace

double jonswapShapeIntegral(double gamma) {
  // Below x = 0.25 the integrand is < 4^5 e^-320: nothing. Above X = 12, gamma^r
  // = gamma^exp(-(11)^2/(2 0.09^2)) = 1 exactly in double and the PM factor
  // integrates to (1 - exp(-5/4 X^-4)) / 5.
  const double a = 0.25, X = 12.0;
  const int n = 4000;
  const double h = (X - a) / n;
  double sum = jonswapShape(a, gamma) + jonswapShape(X, gamma);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * jonswapShape(a + i * h, gamma);
  return sum * h / 3.0 - std::expm1(-1.25 / std::pow(X, 4)) / 5.0;
}

WaveSpectrum::WaveSpectrum(const SpectrumOptions& o) : o_(o) {
  if (o.type == SpectrumType::Table) {
    const auto& f = o.table_f;
    const auto& S = o.table_S;
    const char* key = "wavemaker.spectrum_file";
    if (f.size() < 2 || f.size() != S.size())
      throw InputError(key, detail::cat(key, ": a spectrum table needs >= 2 rows of f [Hz], S [m^2/Hz] (got ",
                                        f.size(), " f and ", S.size(), " S)"));
    double smax = 0.0;
    for (size_t i = 0; i < f.size(); ++i) {
      if (!(std::isfinite(f[i]) && f[i] >= 0.0 && std::isfinite(S[i]) && S[i] >= 0.0))
        throw InputError(key, detail::cat(key, ": row ", i + 1, " (f = ", f[i], " Hz, S = ", S[i],
                                          " m^2/Hz): f and S must be finite and >= 0"));
      if (i > 0 && !(f[i] > f[i - 1]))
        throw InputError(key, detail::cat(key, ": row ", i + 1, " (f = ", f[i],
                                          " Hz): f must be strictly increasing"));
      if (S[i] > smax) smax = S[i], fp_ = f[i];
    }
    if (!(smax > 0.0)) throw InputError(key, detail::cat(key, ": S is 0 everywhere"));
    if (!(o.tp >= 0.0 && std::isfinite(o.tp)))
      throw InputError("wavemaker.tp", detail::cat("wavemaker.tp = ", o.tp, " s: must be >= 0 (0 = the table's peak)"));
    if (o.tp > 0.0) fp_ = 1.0 / o.tp;
    return;
  }
  requireFinitePositive(o.hs, "wavemaker.hs", "m");
  requireFinitePositive(o.tp, "wavemaker.tp", "s");
  fp_ = 1.0 / o.tp;
  if (o.type == SpectrumType::PiersonMoskowitz) {
    norm_ = 5.0;
    return;
  }
  if (!(o.gamma >= 1.0 && o.gamma <= 20.0))
    throw InputError("wavemaker.gamma", detail::cat("wavemaker.gamma = ", o.gamma, ": must be in [1, 20]"));
  norm_ = 1.0 / jonswapShapeIntegral(o.gamma);
}

double WaveSpectrum::density(double f) const {
  if (!(f > 0.0)) return 0.0;
  if (o_.type == SpectrumType::Table) {
    const auto& F = o_.table_f;
    if (f < F.front() || f > F.back()) return 0.0;
    const size_t j = std::min<size_t>(std::upper_bound(F.begin(), F.end(), f) - F.begin(), F.size() - 1);
    const double s = (f - F[j - 1]) / (F[j] - F[j - 1]);
    return (1.0 - s) * o_.table_S[j - 1] + s * o_.table_S[j];
  }
  const double gamma = o_.type == SpectrumType::PiersonMoskowitz ? 1.0 : o_.gamma;
  return o_.hs * o_.hs / (16.0 * fp_) * norm_ * jonswapShape(f / fp_, gamma);
}

double WaveSpectrum::tableMin() const { return o_.type == SpectrumType::Table ? o_.table_f.front() : 0.0; }
double WaveSpectrum::tableMax() const {
  return o_.type == SpectrumType::Table ? o_.table_f.back() : INFINITY;
}

ComponentBand componentBand(const WavemakerOptions& o, const WaveSpectrum& s) {
  if (!(o.components >= 1 && o.components <= 100000))
    throw InputError("wavemaker.components",
                     detail::cat("wavemaker.components = ", o.components, ": must be an integer in [1, 100000]"));
  for (const auto& [key, f] : {std::pair{"wavemaker.f_min", o.f_min}, std::pair{"wavemaker.f_max", o.f_max}})
    if (!(f >= 0.0 && std::isfinite(f)))
      throw InputError(key, detail::cat(key, " = ", f, " Hz: must be > 0 (0 = the default band edge)"));
  ComponentBand b;
  b.n = o.components;
  const double fp = s.peakFrequency();
  b.f_min = o.f_min > 0.0 ? o.f_min : s.options().type == SpectrumType::Table && s.options().tp == 0.0
                                          ? std::max(s.tableMin(), 1e-6 * s.tableMax()) : 0.5 * fp;
  b.f_max = o.f_max > 0.0 ? o.f_max : s.options().type == SpectrumType::Table && s.options().tp == 0.0
                                          ? s.tableMax() : 3.0 * fp;
  if (!(std::isfinite(b.f_min) && b.f_min > 0.0))
    throw InputError("wavemaker.f_min", detail::cat("wavemaker.f_min = ", b.f_min, " Hz: must be > 0 and finite"));
  if (!(std::isfinite(b.f_max) && b.f_max > b.f_min))
    throw InputError("wavemaker.f_max", detail::cat("wavemaker.f_max = ", b.f_max,
                                                    " Hz: must be finite and > wavemaker.f_min = ", b.f_min, " Hz"));
  return b;
}

double paddleTransfer(const WavemakerOptions& o, double k, double depth) {
  return o.type == WavemakerType::Flap ? analytic::bieselFlap(k, depth, o.hinge_height)
                                       : analytic::bieselPiston(k, depth);
}

namespace {
/// Components at the band centres with amplitude a_i = amp(i, S_i df) and phase 0;
/// wave number by dispersion, stroke by the paddle's transfer function.
template <class Amp>
std::vector<WaveComponent> bandComponents(const WavemakerOptions& o, double depth, double gravity, Amp amp) {
  const WaveSpectrum s(o.spectrum);
  const ComponentBand b = componentBand(o, s);
  std::vector<WaveComponent> c(b.n);
  for (int i = 0; i < b.n; ++i) {
    WaveComponent& w = c[i];
    w.f = b.frequency(i);
    w.omega = 2.0 * M_PI * w.f;
    w.k = analytic::waveNumber(w.omega, depth, gravity);
    w.a = amp(i, s.density(w.f) * b.df());
    w.stroke = o.type == WavemakerType::None ? 0.0 : w.a / paddleTransfer(o, w.k, depth);
  }
  return c;
}
}  // namespace

std::vector<WaveComponent> givenComponents(const WavemakerOptions& o, double depth, double gravity) {
  const auto& f = o.frequencies;
  const auto& a = o.amplitudes;
  if (f.empty() || a.size() != f.size())
    throw InputError("wavemaker.amplitudes", detail::cat("wavemaker.frequencies has ", f.size(), " values and ",
                                                         "wavemaker.amplitudes ", a.size(),
                                                         ": give one amplitude [m] per frequency [Hz], at least one"));
  std::vector<WaveComponent> c(f.size());
  for (size_t i = 0; i < f.size(); ++i) {
    if (!(std::isfinite(f[i]) && f[i] > 0.0) || std::count(f.begin(), f.end(), f[i]) > 1)
      throw InputError("wavemaker.frequencies",
                       detail::cat("wavemaker.frequencies[", i, "] = ", f[i], " Hz: must be finite, > 0 and distinct"));
    if (!(std::isfinite(a[i]) && a[i] >= 0.0))
      throw InputError("wavemaker.amplitudes",
                       detail::cat("wavemaker.amplitudes[", i, "] = ", a[i], " m: must be finite and >= 0"));
    WaveComponent& w = c[i];
    w.f = f[i];
    w.omega = 2.0 * M_PI * f[i];
    w.k = analytic::waveNumber(w.omega, depth, gravity);
    w.a = a[i];
    w.stroke = o.type == WavemakerType::None ? 0.0 : w.a / paddleTransfer(o, w.k, depth);
  }
  return c;
}

std::vector<WaveComponent> irregularComponents(const WavemakerOptions& o, double depth, double gravity) {
  if (o.spectrum.type != SpectrumType::Table && !(o.spectrum.hs < depth))
    throw InputError("wavemaker.hs", detail::cat("wavemaker.hs = ", o.spectrum.hs, " m: must be in (0, tank.depth = ",
                                                 depth, " m)"));
  std::vector<WaveComponent> c = bandComponents(o, depth, gravity, [](int, double sdf) { return std::sqrt(2.0 * sdf); });
  PortableUniform u(o.seed);
  for (auto& w : c) w.phase = 2.0 * M_PI * u.next();
  if (o.random_amplitudes)
    for (auto& w : c) {
      const double scale = std::sqrt(-std::log1p(-u.next()));  // Rayleigh: a^2 = -2 ln(1-u) S df
      w.a *= scale, w.stroke *= scale;
    }
  return c;
}

SpectrumOptions getFocusedShape(const SpectrumOptions& o) {
  SpectrumOptions shape = o;
  if (!(shape.hs > 0.0)) shape.hs = 1.0;
  return shape;
}

std::vector<WaveComponent> focusedComponents(const WavemakerOptions& o, double depth, double gravity) {
  WavemakerOptions shape = o;  // only the spectrum's shape matters: its height is `crest`
  shape.spectrum = getFocusedShape(o.spectrum);
  std::vector<WaveComponent> c = bandComponents(shape, depth, gravity, [](int, double sdf) { return sdf; });
  double sum = 0.0;
  for (const auto& w : c) sum += w.a;
  if (!(sum > 0.0))
    throw InputError("wavemaker.spectrum", "wavemaker: the spectrum is 0 over the band [f_min, f_max]");
  for (auto& w : c) {
    const double scale = o.crest / sum;
    w.a *= scale, w.stroke *= scale;
    w.phase = w.omega * o.focus_t - w.k * o.focus_x;
  }
  return c;
}

double linearElevation(const std::vector<WaveComponent>& c, double x, double t) {
  double eta = 0.0;
  for (const auto& w : c) eta += w.a * std::cos(w.k * x - w.omega * t + w.phase);
  return eta;
}

}  // namespace nwt::bem
