#include "nwt/bem/wavemaker.h"

#include <cmath>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"

namespace nwt::bem {
namespace {

/// The checks of the options common to every signal, before any is built.
const WavemakerOptions& checked(const WavemakerOptions& w, double depth) {
  if (w.type == WavemakerType::None) return w;
  if (w.type == WavemakerType::Flap && !(w.hinge_height >= 0.0 && w.hinge_height < depth))
    throw InputError("wavemaker.hinge_height", detail::cat("wavemaker.hinge_height = ", w.hinge_height,
                                                           " m: must be in [0, tank.depth = ", depth, " m)"));
  if (!(w.amplitude >= 0.0))
    throw InputError("wavemaker.amplitude", detail::cat("wavemaker.amplitude = ", w.amplitude, " m: must be >= 0"));
  if (!(w.wave_height >= 0.0))
    throw InputError("wavemaker.wave_height",
                     detail::cat("wavemaker.wave_height = ", w.wave_height, " m: must be >= 0"));
  if (w.order != 1 && w.order != 2)
    throw InputError("wavemaker.order", detail::cat("wavemaker.order = ", w.order, ": must be 1 or 2"));
  if (w.order == 2 && w.signal == WaveSignal::File)
    throw InputError("wavemaker.order",
                     "wavemaker.order = 2 with wavemaker.signal file: a replayed stroke has no linear components "
                     "to correct; correct it before writing the file, or use order 1");
  if (!(w.ramp >= 0.0))
    throw InputError("wavemaker.ramp", detail::cat("wavemaker.ramp = ", w.ramp, " s: must be >= 0"));
  if (!(w.stop > 0.0))
    throw InputError("wavemaker.stop", detail::cat("wavemaker.stop = ", w.stop, " s: must be > 0 (.inf = never)"));
  return w;
}

/// A regular wave needs a frequency: InputError (wavemaker.frequency) unless finite and > 0.
void requireMovingFrequency(double f) {
  if (!(std::isfinite(f) && f > 0.0))
    throw InputError("wavemaker.frequency",
                     detail::cat("wavemaker.frequency = ", f, " Hz: must be > 0 when the wavemaker moves"));
}

/// The second-order correction of the signal's linear components (order 2 only).
SecondOrderPaddle correction(const WavemakerOptions& o, const PaddleSignal& s, double depth, double gravity) {
  if (o.order != 2 || o.type == WavemakerType::None) return {};
  const double arm = o.type == WavemakerType::Flap ? depth - o.hinge_height : 0.0;  // [m] the flap's hinge depth
  const int J = analytic::kSecondOrderEvanescentModes;
  if (o.signal != WaveSignal::Regular) return SecondOrderPaddle(s.components(), depth, gravity, J, arm);
  if (!(o.amplitude > 0.0)) return {};
  WaveComponent c;  // X = A sin(omega t)
  c.f = o.frequency, c.omega = 2.0 * M_PI * o.frequency, c.stroke = o.amplitude;
  return SecondOrderPaddle({c}, depth, gravity, J, arm);
}

WavemakerOptions withAmplitude(WavemakerOptions o, double depth, double gravity) {
  if (o.type != WavemakerType::None && o.signal == WaveSignal::Regular && depth > 0.0 && gravity > 0.0)
    o.amplitude = regularAmplitude(checked(o, depth), depth, gravity);
  return o;
}

}  // namespace

double regularAmplitude(const WavemakerOptions& o, double depth, double gravity) {
  if (o.type == WavemakerType::None || !(o.wave_height > 0.0)) return o.amplitude;
  requireMovingFrequency(o.frequency);
  const double k = analytic::waveNumber(2.0 * M_PI * o.frequency, depth, gravity);
  const double a = o.wave_height / (2.0 * paddleTransfer(o, k, depth));  // H = (H/S) 2 A
  if (o.amplitude > 0.0 && std::abs(o.amplitude - a) > 1e-12 * a)
    throw InputError("wavemaker.wave_height",
                     detail::cat("wavemaker.wave_height = ", o.wave_height, " m gives the amplitude ", a,
                                 " m, but wavemaker.amplitude = ", o.amplitude,
                                 " m: give wavemaker.amplitude or wavemaker.wave_height, not both > 0; set the other to 0"));
  return a;
}

bool wavemakerMoves(const WavemakerOptions& o) {
  if (o.type == WavemakerType::None) return false;
  return o.signal != WaveSignal::Regular || o.amplitude > 0.0 || o.wave_height > 0.0;
}

Wavemaker::Wavemaker(const WavemakerOptions& o, double depth, double gravity)
    : o_(withAmplitude(checked(o, depth), depth, gravity)),
      depth_(depth),
      signal_(o_, depth, gravity),
      order2_(correction(o_, signal_, depth, gravity)) {
  if (o_.type != WavemakerType::None && o_.signal == WaveSignal::Regular && o_.amplitude > 0.0)
    requireMovingFrequency(o_.frequency);
}

void wavemakerRamp(double t, double Tr, double stop, double& r, double& rd, double& rdd) {
  // r = r_up(t) * r_down(t - t_stop): each factor is a quintic smoothstep of duration T_r.
  auto half = [Tr](double tau, double& f, double& fd, double& fdd) {  // 0 -> 1 over [0, Tr]
    f = 1.0, fd = 0.0, fdd = 0.0;
    if (tau <= 0.0) f = 0.0;
    else if (Tr > 0.0 && tau < Tr) {  // quintic smoothstep: f, f', f'' continuous
      const double s = tau / Tr;
      f = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
      fd = 30.0 * s * s * (1.0 - s) * (1.0 - s) / Tr;
      fdd = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (Tr * Tr);
    }
  };
  double u, ud, udd, d = 1.0, dd = 0.0, ddd = 0.0;
  half(t, u, ud, udd);
  if (std::isfinite(stop)) {
    half(t - stop, d, dd, ddd);
    d = 1.0 - d, dd = -dd, ddd = -ddd;
  }
  r = u * d;
  rd = ud * d + u * dd;
  rdd = udd * d + 2.0 * ud * dd + u * ddd;
}

void Wavemaker::ramp(double t, double& r, double& rd, double& rdd) const {
  wavemakerRamp(t, o_.ramp, o_.stop, r, rd, rdd);
}

void Wavemaker::displacement(double t, double& X, double& Xd, double& Xdd) const {
  linearDisplacement(t, X, Xd, Xdd);
  if (order2_.empty()) return;
  double r, rd, rdd, s, sd, sdd;
  ramp(t, r, rd, rdd);
  order2_.evaluate(t, s, sd, sdd);
  // X2 = r^2 s2: (r^2)' = 2 r r', (r^2)'' = 2 (r'^2 + r r'').
  const double q = r * r, qd = 2.0 * r * rd, qdd = 2.0 * (rd * rd + r * rdd);
  X += q * s;
  Xd += qd * s + q * sd;
  Xdd += qdd * s + 2.0 * qd * sd + q * sdd;
}

void Wavemaker::linearDisplacement(double t, double& X, double& Xd, double& Xdd) const {
  X = Xd = Xdd = 0.0;
  if (o_.type == WavemakerType::None) return;
  double r, rd, rdd;
  if (o_.signal != WaveSignal::Regular) {
    double s, sd, sdd;
    signal_.evaluate(t, s, sd, sdd);
    ramp(t, r, rd, rdd);
    X = r * s;
    Xd = rd * s + r * sd;
    Xdd = rdd * s + 2.0 * rd * sd + r * sdd;
    return;
  }
  if (o_.amplitude == 0.0) return;
  ramp(t, r, rd, rdd);
  const double w = 2.0 * M_PI * o_.frequency, A = o_.amplitude;
  const double s = std::sin(w * t), c = std::cos(w * t);
  X = A * r * s;
  Xd = A * (rd * s + r * w * c);
  Xdd = A * (rdd * s + 2.0 * rd * w * c - r * w * w * s);
}

void Wavemaker::angle(double t, double& th, double& thd, double& thdd) const {
  double X, Xd, Xdd;
  displacement(t, X, Xd, Xdd);
  angleOf(X, Xd, Xdd, th, thd, thdd);
}

void Wavemaker::angleOf(double X, double Xd, double Xdd, double& th, double& thd, double& thdd) const {
  const double arm = depth_ - o_.hinge_height;
  const double u = X / arm, ud = Xd / arm, udd = Xdd / arm, q = 1.0 + u * u;
  th = std::atan(u);
  thd = ud / q;
  thdd = udd / q - 2.0 * u * ud * ud / (q * q);
}

RigidMotion Wavemaker::motion(double t) const {
  double X, Xd, Xdd;
  displacement(t, X, Xd, Xdd);
  return motionOf(X, Xd, Xdd);
}

RigidMotion Wavemaker::motionOf(double X, double Xd, double Xdd) const {
  RigidMotion m;
  if (o_.type == WavemakerType::Flap) {
    double th, thd, thdd;
    angleOf(X, Xd, Xdd, th, thd, thdd);
    m.p_ref = hinge();
    m.omega = -thd;  // positive theta turns the flap clockwise (top towards +x)
    m.alpha = -thdd;
  } else if (o_.type == WavemakerType::Piston) {
    m.p_ref = {X, -depth_};
    m.v = {Xd, 0.0};
    m.a = {Xdd, 0.0};
  }
  return m;
}

}  // namespace nwt::bem
