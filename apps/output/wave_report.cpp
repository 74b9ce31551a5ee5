// The wave report: per-gauge heights before the first reflection, and the incident wave
// split from the reflected one at the gauges in front of the first reflector
// (wave_report.h).
#include "nwt/output/wave_report.h"

#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <limits>
#include <optional>

#include "nwt/bem/analytic/harmonic_fit.h"
#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/analytic/reflection.h"
#include "nwt/bem/error.h"
#include "nwt/bem/wavemaker.h"

namespace nwt::app {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The paddle's regular wave in linear theory at the paddle's depth.
struct RegularWave {
  double omega = 0, k = 0, cg = 0, T = 0, height = 0, ramp = 0, stop = 0;
};

std::optional<RegularWave> regularWave(const bem::TankOptions& o) {
  const auto& w = o.wavemaker;
  if (w.type == bem::WavemakerType::None || w.signal != bem::WaveSignal::Regular || w.amplitude <= 0.0)
    return std::nullopt;
  RegularWave r;
  const double h = o.tank.depth, g = o.fluid.gravity;
  r.omega = 2.0 * M_PI * w.frequency;
  r.k = bem::analytic::waveNumber(r.omega, h, g);
  r.cg = bem::analytic::groupSpeed(r.omega, h, g);
  r.T = 1.0 / w.frequency;
  const double hs = w.type == bem::WavemakerType::Flap ? bem::analytic::bieselFlap(r.k, h, w.hinge_height)
                                                       : bem::analytic::bieselPiston(r.k, h);
  r.height = hs * 2.0 * w.amplitude;
  r.ramp = w.ramp;
  r.stop = w.stop;
  return r;
}

/// Complex first harmonic Z [m] (eta = Re(Z e^{i omega t})) over [t0, t1].
std::complex<double> firstHarmonic(const std::vector<double>& t, const std::vector<double>& eta, double omega,
                                   double t0, double t1) {
  const auto fit = bem::analytic::fitFirstHarmonic(t, eta, omega, t0, t1);
  return std::polar(fit.amplitude, -fit.phase);  // amplitude cos(omega t - phase)
}

bool insideZone(const bem::TankOptions& o, double x) {
  return o.absorber.enabled() && x > o.absorber.start && x < o.absorber.start + o.absorber.length;
}

/// The separation of `names`' gauges `use` over [t0, t0 + n T].
nlohmann::json separate(const bem::TankOptions& o, const RegularWave& w, const std::vector<std::string>& names,
                        const std::vector<int>& use, double t0, int n, const std::vector<double>& t,
                        const std::vector<std::vector<double>>& eta) {
  std::vector<double> x;
  std::vector<std::complex<double>> Z;
  nlohmann::json gauges = nlohmann::json::array();
  const double t1 = t0 + n * w.T;
  for (int g : use) {
    x.push_back(o.gauges[g].x);
    Z.push_back(firstHarmonic(t, eta[g], w.omega, t0, t1));
    gauges.push_back(names[g]);
  }
  const bem::analytic::WaveSeparation s = use.size() == 2
                                              ? bem::analytic::separateGodaSuzuki(w.k, x[0], x[1], Z[0], Z[1])
                                              : bem::analytic::separateReflection(w.k, x, Z);
  nlohmann::json j;
  j["method"] = use.size() == 2 ? "goda_suzuki_1976" : "mansard_funke_1980";
  j["gauges"] = gauges;
  j["window_s"] = {t0, t1};
  j["height_m"] = 2.0 * std::abs(s.incident);
  j["reflected_height_m"] = 2.0 * std::abs(s.reflected);
  j["reflection_coefficient"] = s.reflection;
  j["residual"] = s.residual;
  j["spacing_number"] = s.spacing;
  j["well_spaced"] = s.well_spaced;
  return j;
}
}  // namespace

double firstReflectorX(const bem::TankOptions& o, double bodyX) {
  double x = bodyX;
  const auto& b = o.tank.bottom;
  for (size_t i = 0; i + 1 < b.size(); ++i)
    if (b[i + 1].depth != o.tank.depth) {
      x = std::min(x, b[i].x);
      break;
    }
  if (!o.beach.enabled) x = std::min(x, o.tank.length);
  return x;
}

nlohmann::json gaugeHeight(const bem::TankOptions& o, int g, double bodyX, const std::vector<double>& t,
                           const std::vector<double>& eta) {
  const std::optional<RegularWave> w = regularWave(o);
  if (!w) return nullptr;
  const double x = o.gauges[g].x, xR = firstReflectorX(o, bodyX);
  nlohmann::json j;
  j["linear_height_m"] = w->height;
  const double t0 = w->ramp + x / w->cg + w->T;
  double t1 = std::min(t.empty() ? 0.0 : t.back(), w->stop + x / w->cg);
  std::string limit;
  if (!o.gauges[g].incident) {
    if (x < xR && std::isfinite(xR)) {
      if ((2.0 * xR - x) / w->cg < t1) limit = fmt::format("the reflection from x = {:.4g} m", xR);
      t1 = std::min(t1, (2.0 * xR - x) / w->cg);
    } else if (x >= xR) {
      j["behind_m"] = xR;
      if (!o.beach.enabled) t1 = std::min(t1, (2.0 * o.tank.length - x) / w->cg);
    }
  }
  j["window_s"] = {t0, t1};
  if (t1 - t0 < 2.0 * w->T) {
    j["height_m"] = nullptr;
    j["note"] = limit.empty() ? std::string("record too short between the arrival of the steady train and its end")
                : t1 < t0 ? fmt::format("{} reaches the gauge at {:.2f} s, before the train is steady there ({:.2f} s)",
                                        limit, t1, t0)
                          : fmt::format("{} reaches the gauge at {:.2f} s, less than 2 periods after the train is "
                                        "steady there ({:.2f} s)",
                                        limit, t1, t0);
    return j;
  }
  const auto fit = bem::analytic::fitFirstHarmonic(t, eta, w->omega, t0, t1);
  j["height_m"] = 2.0 * fit.amplitude;
  j["mean_m"] = fit.mean;
  return j;
}

nlohmann::json incidentWave(const bem::TankOptions& o, const std::vector<std::string>& names, double bodyX,
                            const std::vector<double>& t, const std::vector<std::vector<double>>& eta) {
  const std::optional<RegularWave> w = regularWave(o);
  if (!w) return nullptr;
  const double xR = firstReflectorX(o, bodyX);
  std::vector<int> use;
  for (int g = 0; g < static_cast<int>(o.gauges.size()); ++g) {
    const double x = o.gauges[g].x;
    if (!o.gauges[g].incident && x > 0.0 && x < xR && !insideZone(o, x)) use.push_back(g);
  }
  double xmin = kInf, xmax = -kInf;
  for (int g : use) xmin = std::min(xmin, o.gauges[g].x), xmax = std::max(xmax, o.gauges[g].x);
  std::string why;
  if (use.size() >= 2) {
    const bool reflects = std::isfinite(xR);
    const double t0 = w->ramp + w->T + std::max(xmax, reflects ? 2.0 * xR - xmin : xmax) / w->cg;
    double t1 = std::min(t.empty() ? 0.0 : t.back(), w->stop + xmin / w->cg);
    const bool absorbs = o.absorber.enabled() || o.wavemaker.absorption != bem::Absorption::Zone;
    if (reflects && !absorbs) t1 = std::min(t1, (2.0 * xR + xmin) / w->cg);
    if (xR < o.tank.length && !o.beach.enabled) t1 = std::min(t1, (2.0 * o.tank.length - xmax) / w->cg);
    const int n = static_cast<int>(std::floor((t1 - t0) / w->T + 1e-9));
    if (n >= 2) {
      try {
        nlohmann::json j = separate(o, *w, names, use, t0, n, t, eta);
        j["linear_height_m"] = w->height;
        j["reflector_x_m"] = reflects ? nlohmann::json(xR) : nlohmann::json(nullptr);
        if (!j["well_spaced"].get<bool>())
          j["note"] = "the gauge spacings are outside Goda & Suzuki's range 0.05-0.45 wavelengths (modulo half a "
                      "wavelength): the separation amplifies errors";
        return j;
      } catch (const InputError& e) {
        why = e.what();
      }
    } else {
      why = fmt::format("{} gauges in front of the first reflector, but less than 2 periods in which the incident "
                        "and reflected waves are both steady ({:.2f}-{:.2f} s)",
                        use.size(), t0, t1);
    }
  } else {
    why = fmt::format("{} gauge(s) on the paddle's flat depth in front of the first reflector; a separation needs 2",
                      use.size());
  }
  // Otherwise: the height of the gauge with the longest window before the first reflection.
  nlohmann::json j;
  j["linear_height_m"] = w->height;
  j["reflector_x_m"] = std::isfinite(xR) ? nlohmann::json(xR) : nlohmann::json(nullptr);
  j["note"] = why;
  int best = -1;
  double longest = 0.0;
  for (int g = 0; g < static_cast<int>(o.gauges.size()); ++g) {
    if (o.gauges[g].incident || o.gauges[g].x >= xR) continue;
    const nlohmann::json e = gaugeHeight(o, g, bodyX, t, eta[g]);
    const double len = e["window_s"][1].get<double>() - e["window_s"][0].get<double>();
    if (!e["height_m"].is_null() && len > longest) best = g, longest = len;
  }
  if (best < 0) {
    j["method"] = "none";
    j["height_m"] = nullptr;
    return j;
  }
  const nlohmann::json e = gaugeHeight(o, best, bodyX, t, eta[best]);
  j["method"] = "before_first_reflection";
  j["gauges"] = {names[best]};
  j["window_s"] = e["window_s"];
  j["height_m"] = e["height_m"];
  return j;
}

std::string waveReport(const nlohmann::json& summary, const bem::TankOptions& o, const std::vector<std::string>& names) {
  std::string r;
  const nlohmann::json& iw = summary.contains("incident_wave") ? summary["incident_wave"] : nlohmann::json(nullptr);
  auto pct = [](double H, double Hl) { return 100.0 * (H / Hl - 1.0); };
  if (iw.is_object()) {
    const double Hl = iw["linear_height_m"].get<double>();
    const std::string method = iw["method"].get<std::string>();
    if (method == "none") {
      r += fmt::format("  waves      incident H = -- ({}), linear {:.4g} m\n", iw["note"].get<std::string>(), Hl);
    } else {
      const double H = iw["height_m"].get<double>();
      std::string gauges;
      for (const auto& g : iw["gauges"]) gauges += (gauges.empty() ? "" : ", ") + g.get<std::string>();
      const double t0 = iw["window_s"][0].get<double>(), t1 = iw["window_s"][1].get<double>();
      r += fmt::format("  waves      incident H = {:.4g} m, linear {:.4g} m ({:+.1f}%)", H, Hl, pct(H, Hl));
      if (method == "before_first_reflection") {
        r += fmt::format(": gauge {} over {:.2f}-{:.2f} s, before the first reflection reaches it ({})\n", gauges, t0,
                         t1, iw["note"].get<std::string>());
      } else {
        const nlohmann::json& xR = iw["reflector_x_m"];
        r += fmt::format("; reflected H = {:.4g} m, Kr = {:.3f}: {} separation of {} over {:.2f}-{:.2f} s{}{}\n",
                         iw["reflected_height_m"].get<double>(), iw["reflection_coefficient"].get<double>(),
                         method == "goda_suzuki_1976" ? "Goda & Suzuki (1976)" : "Mansard & Funke (1980)", gauges,
                         t0, t1,
                         xR.is_null() ? std::string()
                                      : fmt::format(" (both waves steady; the first reflector at x = {:.4g} m)",
                                                    xR.get<double>()),
                         iw["well_spaced"].get<bool>() ? "" : "; the gauge spacings are outside Goda & Suzuki's range");
      }
    }
  }
  for (std::size_t i = 0; i < o.gauges.size(); ++i) {
    const nlohmann::json& e = summary["gauges"][names[i]];
    r += fmt::format("  gauge {:<6} x = {:g} m: ", names[i], o.gauges[i].x);
    if (!e.contains("linear_height_m")) r += "no wavemaker motion\n";
    else if (e["height_m"].is_null())
      r += fmt::format("H = -- ({}), linear {:.4g} m\n", e["note"].get<std::string>(),
                       e["linear_height_m"].get<double>());
    else {
      const double H = e["height_m"].get<double>(), Hl = e["linear_height_m"].get<double>();
      const double t0 = e["window_s"][0].get<double>(), t1 = e["window_s"][1].get<double>();
      r += fmt::format("H = {:.4g} m, linear {:.4g} m ({:+.1f}%) over {:.2f}-{:.2f} s{}\n", H, Hl, pct(H, Hl), t0, t1,
                       e.contains("behind_m") ? fmt::format(", behind x = {:.4g} m", e["behind_m"].get<double>())
                                              : std::string());
    }
  }
  return r;
}

}  // namespace nwt::app
