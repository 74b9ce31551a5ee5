// Tadjbakhsh & Keller (1960) third-order standing wave; formulas and conventions
// in the header.
#include "nwt/bem/analytic/standing_wave.h"

#include <cmath>
#include <sstream>

#include "nwt/bem/error.h"

namespace nwt::bem::analytic {
namespace {

constexpr double kPi = 3.14159265358979323846;

void requireFinite(double value, const char* key, const char* unit, bool positive) {
  if (!std::isfinite(value) || (positive && !(value > 0.0))) {
    std::ostringstream msg;
    msg.precision(10);
    msg << key << " = " << value << " " << unit << ": expected a finite value"
        << (positive ? " > 0" : "");
    throw InputError(key, msg.str());
  }
}

/// TK coefficients for w0 = sqrt(tanh kh) (header comment).
struct Coeffs {
  double w0, w2, e1s, e1c, b11, b13, b31, b33, p1lin, p1unif, p1c2, be13, be31, be33;
  explicit Coeffs(double w) : w0(w) {
    const double m4 = std::pow(w, -4), m8 = m4 * m4, p4 = w * w * w * w;
    w2 = (9.0 * std::pow(w, -7) - 12.0 * std::pow(w, -3) - 3.0 * w - 2.0 * w * p4) / 32.0;
    e1s = (w * w + 1.0 / (w * w)) / 8.0;
    e1c = (1.0 / (w * w) - 3.0 * std::pow(w, -6)) / 8.0;
    b11 = (3.0 * m8 + 6.0 * m4 - 5.0 + 2.0 * p4) / 32.0;
    b13 = 3.0 * (9.0 * m8 + 27.0 * m4 - 15.0 + p4 + 2.0 * p4 * p4) / 128.0;
    b31 = (3.0 * m8 + 18.0 * m4 - 5.0) / 128.0;
    b33 = 3.0 * (-9.0 * m8 * m4 + 3.0 * m8 - 3.0 * m4 + 1.0) / 128.0;
    p1lin = (w - std::pow(w, -3)) / 8.0;
    p1unif = -(3.0 * w + std::pow(w, -3)) / 16.0;
    p1c2 = -3.0 / 16.0 * (w - std::pow(w, -7));
    be13 = (1.0 + 3.0 * p4) * (3.0 * std::pow(w, -9) - 5.0 / w + 2.0 * w * w * w) / 128.0;
    be31 = (9.0 * std::pow(w, -9) + 62.0 * std::pow(w, -5) - 31.0 / w) / 128.0;
    be33 = (1.0 + 3.0 * p4) * (-9.0 * std::pow(w, -13) + 22.0 * std::pow(w, -9) - 13.0 * std::pow(w, -5)) / 128.0;
  }
};

/// cosh n(Y+H) / cosh nH for Y = ky in [-H, ~eps], without overflow at large H.
double coshRatio(int n, double Y, double H) {
  return std::exp(n * Y) * (1.0 + std::exp(-2.0 * n * (Y + H))) / (1.0 + std::exp(-2.0 * n * H));
}

}  // namespace

double linearOmega(double k, double depth, double gravity) {
  requireFinite(k, "wavenumber", "1/m", true);
  requireFinite(depth, "depth", "m", true);
  requireFinite(gravity, "gravity", "m/s^2", true);
  return std::sqrt(gravity * k * std::tanh(k * depth));
}

double viscousDecay(double nu, double k, double t) {
  requireFinite(k, "wavenumber", "1/m", true);
  requireFinite(nu, "viscosity", "m^2/s", false);
  requireFinite(t, "time", "s", false);
  if (nu < 0.0) throw InputError("viscosity", "viscosity < 0 m^2/s: expected >= 0");
  if (t < 0.0) throw InputError("time", "time < 0 s: expected >= 0");
  return std::exp(-2.0 * nu * k * k * t);
}

StandingWave tadjbakhshKeller(double a, double k, double h, double g) {
  requireFinite(a, "amplitude", "m", false);
  StandingWave w;
  w.omega0 = linearOmega(k, h, g);
  w.a = a, w.k = k, w.h = h, w.g = g;
  const Coeffs c(std::sqrt(std::tanh(k * h)));
  // k a = eps + q eps^3 with q = (b11 - b31)/2 > 0: monotone, one real root; Newton.
  const double q = 0.5 * (c.b11 - c.b31), ka = k * a;
  double e = ka;
  for (int it = 0; it < 100; ++it) {
    const double de = (e + q * e * e * e - ka) / (1.0 + 3.0 * q * e * e);
    e -= de;
    if (std::abs(de) <= 1e-16 * std::abs(e)) break;
  }
  w.epsilon = e;
  w.omega = std::sqrt(g * k) * (c.w0 + 0.5 * e * e * c.w2);
  return w;
}

double StandingWave::period() const { return 2.0 * kPi / omega; }

double StandingWave::eta0(double x) const { return eta(x, 0.0); }

double StandingWave::eta(double x, double t) const {
  const Coeffs c(std::sqrt(std::tanh(k * h)));
  const double X = k * x, tau = omega * t + 0.5 * kPi, e = epsilon;
  const double e0 = std::sin(tau) * std::cos(X);
  const double e1 = (c.e1s + c.e1c * std::cos(2.0 * tau)) * std::cos(2.0 * X);
  const double e2 = (c.b11 * std::sin(tau) + c.b31 * std::sin(3.0 * tau)) * std::cos(X) +
                    (c.b13 * std::sin(tau) + c.b33 * std::sin(3.0 * tau)) * std::cos(3.0 * X);
  return (e * e0 + e * e * e1 + 0.5 * e * e * e * e2) / k;
}

double StandingWave::potential(double x, double y, double t) const {
  const Coeffs c(std::sqrt(std::tanh(k * h)));
  const double X = k * x, Y = k * y, H = k * h, tau = omega * t + 0.5 * kPi, e = epsilon;
  const double c1 = coshRatio(1, Y, H), c2 = coshRatio(2, Y, H), c3 = coshRatio(3, Y, H);
  const double p0 = std::cos(tau) * std::cos(X) * c1 / c.w0;
  // phi_1's spatially uniform part, shifted by a constant so that it vanishes at t = 0.
  const double p1 = c.p1lin * (tau - 0.5 * kPi) + c.p1unif * std::sin(2.0 * tau) +
                    c.p1c2 * std::sin(2.0 * tau) * std::cos(2.0 * X) * c2;
  const double p2 = c.be13 * std::cos(tau) * std::cos(3.0 * X) * c3 +
                    c.be31 * std::cos(3.0 * tau) * std::cos(X) * c1 +
                    c.be33 * std::cos(3.0 * tau) * std::cos(3.0 * X) * c3;
  return std::sqrt(g / (k * k * k)) * (e * p0 + e * e * p1 + 0.5 * e * e * e * p2);
}

}  // namespace nwt::bem::analytic
