// Ikeda's eddy making (round bilge, sharp-cornered barge) and Kato's skin friction: the
// equations and sources are in nwt/bem/analytic/ikeda_roll_damping.h.
#include "nwt/bem/analytic/ikeda_roll_damping.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"

namespace nwt::bem::analytic {
namespace {

constexpr double kPi = 3.14159265358979323846;

void requirePositive(double v, const char* key, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError(key, detail::cat(key, " = ", v, " ", unit, ": must be a finite number > 0"));
}

/// |dz/dzeta|^2 / M^2 of the Lewis map on the contour at psi [I78 appendix, H].
double lewisJacobian(const LewisForm& f, double psi) {
  const double a1 = f.a1, a3 = f.a3;
  return 1 + a1 * a1 + 9 * a3 * a3 + 2 * a1 * (1 - 3 * a3) * std::cos(2 * psi) - 6 * a3 * std::cos(4 * psi);
}

}  // namespace

LewisForm lewisForm(double beam, double draft, double sigma) {
  requirePositive(beam, "beam", "m");
  requirePositive(draft, "draft", "m");
  requirePositive(sigma, "sigma", "(area coefficient)");
  const double H0 = beam / (2.0 * draft), k = (H0 - 1.0) / (H0 + 1.0), s = 4.0 * sigma / kPi;
  const double C1 = 3.0 + s + (1.0 - s) * k * k;
  if (9.0 - 2.0 * C1 < 0.0)
    throw InputError("sigma", detail::cat("sigma = ", sigma, " with H0 = B / (2 d) = ", H0,
                                          ": no Lewis form has this area coefficient (9 - 2 C1 = ", 9.0 - 2.0 * C1,
                                          " < 0)"));
  LewisForm f;
  f.a3 = (-C1 + 3.0 + std::sqrt(9.0 - 2.0 * C1)) / C1;
  f.a1 = (1.0 + f.a3) * k;
  f.M = beam / (2.0 * (1.0 + f.a1 + f.a3));
  // The half contour must not fold (a vanishing Jacobian: a cusp or a loop), cross the centre
  // line (x < 0) or rise above the waterline (y > 0): a re-entrant form is no section.
  for (int i = 0; i <= 400; ++i) {
    const double psi = 0.5 * kPi * i / 400.0;
    const double x = (1.0 + f.a1) * std::sin(psi) - f.a3 * std::sin(3.0 * psi);
    const double depth = (1.0 - f.a1) * std::cos(psi) + f.a3 * std::cos(3.0 * psi);
    if (lewisJacobian(f, psi) <= 1e-9 || x < -1e-12 || depth < -1e-12)
      throw InputError("sigma", detail::cat("sigma = ", sigma, " with H0 = B / (2 d) = ", H0,
                                            ": the Lewis form (a1 = ", f.a1, ", a3 = ", f.a3,
                                            ") is re-entrant at psi = ", psi, " rad; no section of this kind"));
  }
  return f;
}

double lewisRadius(const LewisForm& f, double psi) {
  const double x = (1.0 + f.a1) * std::sin(psi) - f.a3 * std::sin(3.0 * psi);
  const double y = (1.0 - f.a1) * std::cos(psi) + f.a3 * std::cos(3.0 * psi);
  return f.M * std::sqrt(x * x + y * y);
}

double ikedaPressureCoefficient(double gamma) {
  return 0.5 * (0.87 * std::exp(-gamma) - 4.0 * std::exp(-0.187 * gamma) + 3.0);
}

RoundBilgeEddy ikedaRoundBilgeEddy(double beam, double draft, double sigma, double bilge_radius, double OG) {
  RoundBilgeEddy e;
  e.lewis = lewisForm(beam, draft, sigma);
  const double d = draft, R = bilge_radius, H0 = beam / (2.0 * d);
  if (!(R >= 0.0) || R > std::min(d, 0.5 * beam) * (1.0 + 1e-12))
    throw InputError("bilge_radius", detail::cat("bilge radius R = ", R, " m: must be in [0, min(d, B/2)] = [0, ",
                                                 std::min(d, 0.5 * beam), "] m"));
  const double og = OG / d;
  if (!std::isfinite(OG) || og >= 1.0 || sigma - og <= 0.0)
    throw InputError("OG", detail::cat("OG = ", OG, " m (the roll axis below the waterline): the axis must lie "
                                       "above the keel with sigma > OG/d (d = ", d, " m, sigma = ", sigma, ")"));
  const LewisForm& f = e.lewis;
  const double a1 = f.a1, a3 = f.a3;
  // The greatest distance of the contour from O: at the keel or at psi2.
  e.psi = 0.0;
  e.r_max = lewisRadius(f, 0.0);
  if (a3 != 0.0) {
    const double c = a1 * (1.0 + a3) / (4.0 * a3);
    if (std::abs(c) <= 1.0) {
      const double psi2 = 0.5 * std::acos(c);
      if (lewisRadius(f, psi2) > e.r_max) {
        e.psi = psi2;
        e.r_max = lewisRadius(f, psi2);
      }
    }
  }
  const double p = e.psi;
  const double H = lewisJacobian(f, p);
  const double A = -2 * a3 * std::cos(5 * p) + a1 * (1 - a3) * std::cos(3 * p) +
                   ((6 - 3 * a1) * a3 * a3 + (a1 * a1 - 3 * a1) * a3 + a1 * a1) * std::cos(p);
  const double B = -2 * a3 * std::sin(5 * p) + a1 * (1 - a3) * std::sin(3 * p) +
                   ((6 + 3 * a1) * a3 * a3 + (3 * a1 + a1 * a1) * a3 + a1 * a1) * std::sin(p);
  e.f1 = 0.5 * (1.0 + std::tanh(20.0 * sigma - 14.0));
  e.f2 = 0.5 * (1.0 - std::cos(kPi * sigma)) -
         1.5 * (1.0 - std::exp(-5.0 * (1.0 - sigma))) * std::pow(std::sin(kPi * sigma), 2);
  e.f3 = 1.0 + 4.0 * std::exp(-1.65e5 * (1.0 - sigma) * (1.0 - sigma));
  const double H0p = H0 / (1.0 - og), sigmap = (sigma - og) / (1.0 - og);
  e.gamma = std::sqrt(kPi) * e.f3 / (2.0 * d * (1.0 - og) * std::sqrt(H0p * sigmap)) *
            (e.r_max + 2.0 * f.M / H * std::sqrt(A * A + B * B));
  e.C_P = ikedaPressureCoefficient(e.gamma);
  const double rb = e.f1 * R / d;
  e.C_R = std::pow(e.r_max / d, 2) * e.C_P * ((1.0 - rb) * (1.0 - og - rb) + e.f2 * (H0 - rb) * (H0 - rb));
  return e;
}

double ikedaBargeEddy(double beam, double draft, double OG) {
  if (!(beam >= 0.0) || !std::isfinite(beam))
    throw InputError("beam", detail::cat("beam = ", beam, " m: must be a finite number >= 0"));
  requirePositive(draft, "draft", "m");
  const double og = OG / draft, H0 = beam / (2.0 * draft);
  if (!std::isfinite(OG) || og >= 1.0)
    throw InputError("OG", detail::cat("OG = ", OG, " m (the roll axis below the waterline): must be above the "
                                       "bilge corners, d = ", draft, " m"));
  return 1.5 * (H0 * H0 + 1.0 - og) * (H0 * H0 + (1.0 - og) * (1.0 - og));
}

double eddyQuadraticDamping(double density, double draft, double C_R) {
  return 0.5 * density * std::pow(draft, 4) * C_R;
}

KatoFriction katoFriction(double density, double viscosity, double girth, double radius, double frequency,
                          double amplitude) {
  requirePositive(density, "density", "kg/m^3");
  requirePositive(viscosity, "viscosity", "m^2/s");
  requirePositive(girth, "girth", "m");
  requirePositive(radius, "radius", "m");
  requirePositive(frequency, "frequency", "rad/s");
  requirePositive(amplitude, "amplitude", "rad");
  KatoFriction k;
  k.reynolds = 0.512 * std::pow(radius * amplitude, 2) * frequency / viscosity;
  k.Cf_laminar = 1.328 / std::sqrt(k.reynolds);
  k.Cf_turbulent = 0.014 * std::pow(k.reynolds, -0.114);
  k.B1 = 4.0 * 1.328 / (3.0 * kPi * std::sqrt(0.512)) * density * girth * radius * radius *
         std::sqrt(frequency * viscosity);
  k.B2 = 0.5 * density * girth * std::pow(radius, 3) * k.Cf_turbulent;
  return k;
}

}  // namespace nwt::bem::analytic
