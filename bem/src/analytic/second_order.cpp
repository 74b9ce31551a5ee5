// Second-order piston wavemaker transfer functions (see second_order.h for the
// equations; docs/waves.md for the derivation's steps).
#include "nwt/bem/analytic/second_order.h"

#include <cmath>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/geometry/quadrature.h"

namespace nwt::bem::analytic {
namespace {

/// int_{-h}^0 cosh a(z+h) cosh b(z+h) dz from sinh, cosh of ah and bh [m].
Complex overlap(Complex a, Complex sha, Complex cha, Complex b, Complex shb, Complex chb, double h) {
  const Complex d = a * a - b * b;
  if (std::abs(d) <= 1e-9 * std::abs(b * b)) return (2.0 * shb * chb + 2.0 * b * h) / (4.0 * b);
  return (a * sha * chb - b * cha * shb) / d;
}

/// int_{u0}^{u1} g(u) du by 16-point Gauss-Legendre.
template <class G>
Complex gauss16(double u0, double u1, G g) {
  const QuadratureRule& q = gaussLegendre(16);
  Complex sum = 0.0;
  for (size_t i = 0; i < q.x.size(); ++i) sum += q.w[i] * g(u0 + (u1 - u0) * q.x[i]);
  return (u1 - u0) * sum;
}

/// The paddle terms of the flap's free-mode projection (test wavenumber q: k_s or 0):
/// (1/2) c k^2 int f cosh(k u) cosh(q u) dz + (1/2) c k int f' sinh(k u) cosh(q u) dz.
Complex flapPaddleTerm(const Complex& c, const Complex& k, const Complex& q, double h, double d) {
  const Complex I1 = 0.5 * (shapeCosh(k + q, h, d) + shapeCosh(k - q, h, d));
  const Complex I2 = 0.5 * (shapeSlope(k + q, h, d) + shapeSlope(k - q, h, d));
  return 0.5 * c * k * (k * I1 + I2);
}

void requireArm(double arm, double depth) {
  if (!(arm >= 0.0 && arm <= depth))
    throw InputError("wavemaker.hinge_height",
                     detail::cat("second-order flap: the hinge depth d = ", arm, " m must lie in (0, h = ", depth, " m]"));
}

}  // namespace

Complex shapeCosh(Complex rho, double h, double d) {
  const bool small = std::abs(rho) * h < 0.5;
  if (d == 0.0) return small ? gauss16(0.0, h, [&](double u) { return std::cosh(rho * u); }) : std::sinh(rho * h) / rho;
  const double u0 = h - d;
  if (small) return gauss16(u0, h, [&](double u) { return (u - u0) / d * std::cosh(rho * u); });
  return std::sinh(rho * h) / rho - (std::cosh(rho * h) - std::cosh(rho * u0)) / (rho * rho * d);
}

Complex shapeSlope(Complex rho, double h, double d) {
  if (d == 0.0) return 0.0;
  const double u0 = h - d;
  if (std::abs(rho) * h < 0.5) return gauss16(u0, h, [&](double u) { return std::sinh(rho * u) / d; });
  return (std::cosh(rho * h) - std::cosh(rho * u0)) / (rho * d);
}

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

PaddleModes paddleModes(double omega, double depth, double gravity, int evanescent, double arm) {
  requireArm(arm, depth);
  PaddleModes m;
  m.omega = omega;
  m.arm = arm;
  const double s = omega < 0.0 ? -1.0 : 1.0;
  m.k.push_back(s * waveNumber(std::abs(omega), depth, gravity));
  for (int j = 1; j <= evanescent; ++j)
    m.k.push_back(Complex(0.0, evanescentWaveNumber(omega, depth, gravity, j)));
  for (const Complex& k : m.k) {
    const Complex N = (std::sinh(2.0 * k * depth) + 2.0 * k * depth) / (4.0 * k);
    if (arm == 0.0) m.c.push_back(-omega * std::sinh(k * depth) / (k * k * N));
    else m.c.push_back(-omega * shapeCosh(k, depth, arm) / (k * N));
    m.sh.push_back(std::sinh(k * depth));
    m.ch.push_back(std::cosh(k * depth));
  }
  return m;
}

Complex paddleOrderedTransfer(const PaddleModes& a, const PaddleModes& b, double h, double g,
                              PaddleProjection proj) {
  const double wn = a.omega, wm = b.omega, ws = wn + wm;
  NWT_ASSERT(ws != 0.0, "paddleOrderedTransfer: w_a + w_b must not be 0");
  NWT_ASSERT(a.arm == b.arm, "paddleOrderedTransfer: both modes of one paddle");
  const double d = a.arm;
  const Complex ks = (ws < 0.0 ? -1.0 : 1.0) * waveNumber(std::abs(ws), h, g);
  const Complex shs = std::sinh(ks * h), chs = std::cosh(ks * h);
  const bool free = proj == PaddleProjection::FreeMode;
  const Complex I(0.0, 1.0);
  // Paddle term: (1/2) xi_a phi_b,xx at x = 0, phi_b,xx = -k^2 phi_b, projected on the
  // test function: cosh k_s (z+h) (FreeMode) or 1 (DepthIntegral).
  Complex total = 0.0;
  for (size_t l = 0; l < b.k.size(); ++l) {
    const Complex& k = b.k[l];
    if (d > 0.0) {  // a flap: its shape and the face's slope term
      total += flapPaddleTerm(b.c[l], k, free ? ks : Complex(0.0), h, d);
      continue;
    }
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
  const Complex S = d > 0.0 ? shapeCosh(free ? ks : Complex(0.0), h, d) : free ? shs / ks : Complex(h);
  return total / (I * ws * S);
}

namespace {
Complex sumTransfer(double w1, double w2, double depth, double gravity, double arm, int evanescent,
                    PaddleProjection p, const char* who) {
  if (!(w1 > 0.0 && w2 > 0.0))
    throw InputError("omega", detail::cat(who, ": omega = ", w1, ", ", w2, " rad/s: must be > 0"));
  const PaddleModes a = paddleModes(w1, depth, gravity, evanescent, arm);
  if (w1 == w2) return paddleOrderedTransfer(a, a, depth, gravity, p);
  const PaddleModes b = paddleModes(w2, depth, gravity, evanescent, arm);
  return paddleOrderedTransfer(a, b, depth, gravity, p) + paddleOrderedTransfer(b, a, depth, gravity, p);
}

Complex differenceTransfer(double w1, double w2, double depth, double gravity, double arm, int evanescent,
                           PaddleProjection p, const char* who) {
  if (!(w1 > w2 && w2 > 0.0))
    throw InputError("omega", detail::cat(who, ": omega = ", w1, ", ", w2, " rad/s: need omega1 > omega2 > 0"));
  const PaddleModes a = paddleModes(w1, depth, gravity, evanescent, arm);
  const PaddleModes b = paddleModes(-w2, depth, gravity, evanescent, arm);  // the conjugate of mode 2
  return paddleOrderedTransfer(a, b, depth, gravity, p) + paddleOrderedTransfer(b, a, depth, gravity, p);
}
}  // namespace

Complex pistonSumTransfer(double w1, double w2, double depth, double gravity, int evanescent, PaddleProjection p) {
  return sumTransfer(w1, w2, depth, gravity, 0.0, evanescent, p, "pistonSumTransfer");
}

Complex pistonDifferenceTransfer(double w1, double w2, double depth, double gravity, int evanescent,
                                 PaddleProjection p) {
  return differenceTransfer(w1, w2, depth, gravity, 0.0, evanescent, p, "pistonDifferenceTransfer");
}

Complex flapSumTransfer(double w1, double w2, double depth, double gravity, double arm, int evanescent) {
  return sumTransfer(w1, w2, depth, gravity, arm, evanescent, PaddleProjection::FreeMode, "flapSumTransfer");
}

Complex flapDifferenceTransfer(double w1, double w2, double depth, double gravity, double arm, int evanescent) {
  return differenceTransfer(w1, w2, depth, gravity, arm, evanescent, PaddleProjection::FreeMode,
                            "flapDifferenceTransfer");
}

double madsenPistonStroke(double wave_height, double omega, double depth, double gravity) {
  const double kh = waveNumber(omega, depth, gravity) * depth;
  const double m1 = bieselPiston(kh / depth, depth);
  const double sh = std::sinh(kh);
  return wave_height * wave_height / (32.0 * depth) * (3.0 * std::cosh(kh) / (sh * sh * sh) - 2.0 / m1);
}

}  // namespace nwt::bem::analytic
