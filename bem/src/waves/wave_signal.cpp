// The wavemaker's signal before the ramps (see wave_signal.h).
#include "nwt/bem/waves/wave_signal.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"

namespace nwt::bem {
namespace {

std::string where(const PaddleTable& p, size_t i) {
  const std::string file = p.source.empty() ? "wavemaker.table" : p.source;
  const int line = i < p.lines.size() ? p.lines[i] : static_cast<int>(i) + 2;
  return detail::cat(file, ":", line, ": ");
}

[[noreturn]] void reject(const PaddleTable& p, size_t i, const std::string& msg) {
  throw InputError("wavemaker.file", where(p, i) + msg);
}

/// The strokes X_j [m] of the samples.
std::vector<double> strokes(const PaddleTable& p, double arm) {
  std::vector<double> X = p.value;
  if (p.kind == PaddleTable::Kind::Angle)
    for (double& x : X) x = arm * std::tan(x);
  return X;
}

}  // namespace

void checkPaddleTable(const PaddleTable& p, WavemakerType type, double arm) {
  const size_t n = p.t.size();
  if (n < 4 || p.value.size() != n)
    reject(p, n == 0 ? 0 : n - 1,
           detail::cat("a paddle signal needs >= 4 samples of t and its value (got ", n, ")"));
  const bool angle = p.kind == PaddleTable::Kind::Angle;
  if (angle && type != WavemakerType::Flap) reject(p, 0, "an `angle` signal needs wavemaker.type flap");
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(p.t[i]) || !std::isfinite(p.value[i]))
      reject(p, i, detail::cat("t = ", p.t[i], " s, ", angle ? "angle" : "stroke", " = ", p.value[i],
                               ": must be finite"));
    if (i > 0 && !(p.t[i] > p.t[i - 1]))
      reject(p, i, detail::cat("t = ", p.t[i], " s after t = ", p.t[i - 1], " s: t must be strictly increasing"));
    if (angle && !(std::abs(p.value[i]) < 0.5 * M_PI))
      reject(p, i, detail::cat("angle = ", p.value[i], " rad: must lie in (-pi/2, pi/2)"));
  }
  const std::vector<double> X = strokes(p, arm);
  const CubicSpline s(p.t, X);
  double xmax = 0.0, vmax = 0.0;
  for (size_t i = 0; i < n; ++i) xmax = std::max(xmax, std::abs(X[i])), vmax = std::max(vmax, std::abs(s.d1(p.t[i])));
  const double x0 = X[0], v0 = s.d1(p.t[0]);
  if (std::abs(x0) > kQuietStart * xmax || std::abs(v0) > kQuietStart * vmax)
    reject(p, 0, detail::cat("the paddle starts abruptly: stroke ", x0, " m and velocity ", v0,
                             " m/s at t = ", p.t[0], " s; both must be <= ", kQuietStart,
                             " of their largest values (", xmax, " m, ", vmax,
                             " m/s): start the signal at rest (or ramp it in)"));
}

PaddleSignal::PaddleSignal(const WavemakerOptions& o, double depth, double gravity) : kind_(o.signal) {
  if (o.type == WavemakerType::None) return;
  if (kind_ == WaveSignal::Irregular) c_ = irregularComponents(o, depth, gravity);
  if (kind_ == WaveSignal::Bichromatic) c_ = givenComponents(o, depth, gravity);
  if (kind_ == WaveSignal::Focused) {
    if (!(o.crest > 0.0 && o.crest < depth))
      throw InputError("wavemaker.crest",
                       detail::cat("wavemaker.crest = ", o.crest, " m: must be in (0, tank.depth = ", depth, " m)"));
    if (!std::isfinite(o.focus_x))
      throw InputError("wavemaker.focus_x", detail::cat("wavemaker.focus_x = ", o.focus_x, " m: must be finite"));
    if (!(o.focus_t > o.ramp && std::isfinite(o.focus_t)))
      throw InputError("wavemaker.focus_t", detail::cat("wavemaker.focus_t = ", o.focus_t, " s: must be > wavemaker.ramp = ",
                                                        o.ramp, " s (the group must not be ramped) and finite"));
    c_ = focusedComponents(o, depth, gravity);
  }
  if (kind_ == WaveSignal::File) {
    const double arm = o.type == WavemakerType::Flap ? depth - o.hinge_height : 1.0;
    checkPaddleTable(o.table, o.type, arm);
    spline_.fit(o.table.t, strokes(o.table, arm));
    t0_ = o.table.t.front(), t1_ = o.table.t.back();
  }
}

void PaddleSignal::evaluate(double t, double& s, double& sd, double& sdd) const {
  s = sd = sdd = 0.0;
  if (kind_ == WaveSignal::File) {
    if (spline_.size() == 0) return;
    const double tc = std::clamp(t, t0_, t1_);
    const int k = spline_.interval(tc);
    s = spline_.eval(k, tc, 0);
    if (t < t0_ || t > t1_) return;  // held at rest outside the samples
    sd = spline_.eval(k, tc, 1);
    sdd = spline_.eval(k, tc, 2);
    return;
  }
  for (const auto& w : c_) {
    const double arg = w.omega * t - w.phase;
    const double sn = std::sin(arg), cs = std::cos(arg);
    s += w.stroke * sn;
    sd += w.stroke * w.omega * cs;
    sdd -= w.stroke * w.omega * w.omega * sn;
  }
}

}  // namespace nwt::bem
