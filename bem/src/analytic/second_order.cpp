// Second-order piston wavemaker transfer functions (see second_order.h for the
// equations; docs/waves.md for the derivation's steps).
#include "nwt/bem/analytic/second_order.h"

#include <cmath>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"

namespace nwt::bem::analytic {
namespace {

/// int_{-h}^0 cosh a(z+h) cosh b(z+h) dz from sinh, cosh of ah and bh [m].
Complex overlap(Complex a, Complex sha, Complex cha, Complex b, Complex shb, Complex chb, double h) {
  const Complex d = a * a - b * b;
  if (std::abs(d) <= 1e-9 * std::abs(b * b)) return (2.0 * shb * chb + 2.0 * b * h) / (4.0 * b);
  return (a * sha * chb - b * cha * shb) / d;
}

}  // namespace

double evanescentWaveNumber(double omega, double depth, double gravity, int j) {
  NWT_ASSERT(j >= 1 && depth > 0.0 && gravity > 0.0, "evanescentWaveNumber: j >= 1, h > 0, g > 0");
  const double w2 = omega * omega;
  auto f = [&](double kap) { return gravity * kap * std::sin(kap * depth) + w2 * std::cos(kap * depth); };
  double a = (j - 0.5) * M_PI / depth, b = j * M_PI / depth, fa = f(a);
  for (int it = 0; it < 200 && b - a > 1e-15 * b; ++it) {
    const double m = 0.5 * (a + b), fm = f(m);
    if ((fm > 0.0) == (fa > 0.0)) a = m, fa = fm;
    else b = m;
  }
  return 0.5 * (a + b);
}

PistonModes pistonModes(double omega, double depth, double gravity, int evanescent) {
  PistonModes m;
  m.omega = omega;
  const double s = omega < 0.0 ? -1.0 : 1.0;
  m.k.push_back(s * waveNumber(std::abs(omega), depth, gravity));
  for (int j = 1; j <= evanescent; ++j)
    m.k.push_back(Complex(0.0, evanescentWaveNumber(omega, depth, gravity, j)));
  for (const Complex& k : m.k) {
    const Complex N = (std::sinh(2.0 * k * depth) + 2.0 * k * depth) / (4.0 * k);
    m.c.push_back(-omega * std::sinh(k * depth) / (k * k * N));
    m.sh.push_back(std::sinh(k * depth));
    m.ch.push_back(std::cosh(k * depth));
  }
  return m;
}

Complex pistonOrderedTransfer(const PistonModes& a, const PistonModes& b, double h, double g,
                              PaddleProjection proj) {
  const double wn = a.omega, wm = b.omega, ws = wn + wm;
  NWT_ASSERT(ws != 0.0, "pistonOrderedTransfer: w_a + w_b must not be 0");
  const Complex ks = (ws < 0.0 ? -1.0 : 1.0) * waveNumber(std::abs(ws), h, g);
  const Complex shs = std::sinh(ks * h), chs = std::cosh(ks * h);
  const bool free = proj == PaddleProjection::FreeMode;
  const Complex I(0.0, 1.0);
  // Paddle term: (1/2) xi_a phi_b,xx at x = 0, phi_b,xx = -k^2 phi_b, projected on the
  // test function: cosh k_s (z+h) (FreeMode) or 1 (DepthIntegral).
  Complex total = 0.0;
  for (size_t l = 0; l < b.k.size(); ++l) {
    const Complex& k = b.k[l];
    const Complex proj_l = free ? overlap(k, b.sh[l], b.ch[l], ks, shs, chs, h) : b.sh[l] / k;
    total += 0.5 * b.c[l] * k * k * proj_l;
  }
  // Bound waves of the free-surface forcing: -i K P proj(K), P = F / (g K sinh Kh - w_s^2 cosh Kh),
  // proj(K) = (K sinh Kh cosh k_s h - k_s cosh Kh sinh k_s h) / (K^2 - k_s^2) or sinh Kh / K,
  // as one division per pair of modes.
  const double w22 = wn * wn * wm * wm / (g * g), wm4 = wm * wm * wm * wm / g;
  for (size_t j = 0; j < a.k.size(); ++j) {
    const Complex Ca = a.c[j] * a.ch[j], kj = a.k[j];
    for (size_t l = 0; l < b.k.size(); ++l) {
      const Complex kl = b.k[l], K = kj + kl;
      const Complex shK = a.sh[j] * b.ch[l] + a.ch[j] * b.sh[l], chK = a.ch[j] * b.ch[l] + a.sh[j] * b.sh[l];
      const Complex F = Ca * b.c[l] * b.ch[l] * (0.5 * I) * (ws * (w22 - kj * kl) - (wn / g) * (g * kl * kl - wm4));
      const Complex den = g * K * shK - ws * ws * chK;
      const Complex d = K * K - ks * ks;
      if (!free) total -= I * F * shK / den;
      else if (std::abs(d) <= 1e-9 * std::abs(ks * ks)) total -= I * K * F * overlap(K, shK, chK, ks, shs, chs, h) / den;
      else total -= I * K * F * (K * shK * chs - ks * chK * shs) / (den * d);
    }
  }
  const Complex S = free ? shs / ks : Complex(h);
  return total / (I * ws * S);
}

Complex pistonSumTransfer(double w1, double w2, double depth, double gravity, int evanescent,
                          PaddleProjection p) {
  if (!(w1 > 0.0 && w2 > 0.0))
    throw InputError("omega", detail::cat("pistonSumTransfer: omega = ", w1, ", ", w2, " rad/s: must be > 0"));
  const PistonModes a = pistonModes(w1, depth, gravity, evanescent);
  if (w1 == w2) return pistonOrderedTransfer(a, a, depth, gravity, p);
  const PistonModes b = pistonModes(w2, depth, gravity, evanescent);
  return pistonOrderedTransfer(a, b, depth, gravity, p) + pistonOrderedTransfer(b, a, depth, gravity, p);
}

Complex pistonDifferenceTransfer(double w1, double w2, double depth, double gravity, int evanescent,
                                 PaddleProjection p) {
  if (!(w1 > w2 && w2 > 0.0))
    throw InputError("omega", detail::cat("pistonDifferenceTransfer: omega = ", w1, ", ", w2,
                                          " rad/s: need omega1 > omega2 > 0"));
  const PistonModes a = pistonModes(w1, depth, gravity, evanescent);
  const PistonModes b = pistonModes(-w2, depth, gravity, evanescent);  // the conjugate of mode 2
  return pistonOrderedTransfer(a, b, depth, gravity, p) + pistonOrderedTransfer(b, a, depth, gravity, p);
}

double madsenPistonStroke(double wave_height, double omega, double depth, double gravity) {
  const double kh = waveNumber(omega, depth, gravity) * depth;
  const double m1 = bieselPiston(kh / depth, depth);
  const double sh = std::sinh(kh);
  return wave_height * wave_height / (32.0 * depth) * (3.0 * std::cosh(kh) / (sh * sh * sh) - 2.0 / m1);
}

}  // namespace nwt::bem::analytic
