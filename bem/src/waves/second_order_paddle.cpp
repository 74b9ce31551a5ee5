// The second-order piston or flap stroke from the linear components (second_order_paddle.h).
#include "nwt/bem/waves/second_order_paddle.h"

#include <cmath>

namespace nwt::bem {

SecondOrderPaddle::SecondOrderPaddle(const std::vector<WaveComponent>& c, double depth, double gravity,
                                     int evanescent, double arm) {
  using analytic::Complex;
  const size_t M = c.size();
  std::vector<analytic::PaddleModes> pos, neg;  // each component's modes at +w and -w (conjugate)
  std::vector<Complex> xi;
  for (const auto& w : c) {
    pos.push_back(analytic::paddleModes(w.omega, depth, gravity, evanescent, arm));
    neg.push_back(analytic::paddleModes(-w.omega, depth, gravity, evanescent, arm));
    xi.push_back(Complex(0.0, 1.0) * w.stroke * std::polar(1.0, w.phase));
  }
  auto g = [&](const analytic::PaddleModes& a, const analytic::PaddleModes& b) {
    return analytic::paddleOrderedTransfer(a, b, depth, gravity);
  };
  for (size_t n = 0; n < M; ++n)
    for (size_t m = n; m < M; ++m) {
      if (xi[n] == 0.0 || xi[m] == 0.0) continue;
      const Complex Gp = n == m ? g(pos[n], pos[n]) : g(pos[n], pos[m]) + g(pos[m], pos[n]);
      terms_.push_back({c[n].omega + c[m].omega, Gp * xi[n] * xi[m]});
      if (c[n].omega == c[m].omega) continue;  // no difference wave (a mean set-down only)
      const size_t hi = c[n].omega > c[m].omega ? n : m, lo = hi == n ? m : n;
      const Complex Gm = g(pos[hi], neg[lo]) + g(neg[lo], pos[hi]);
      terms_.push_back({c[hi].omega - c[lo].omega, Gm * xi[hi] * std::conj(xi[lo])});
    }
}

void SecondOrderPaddle::evaluate(double t, double& s, double& sd, double& sdd) const {
  s = sd = sdd = 0.0;
  for (const Term& p : terms_) {
    const double cs = std::cos(p.omega * t), sn = std::sin(p.omega * t);
    const double v = p.q.real() * cs + p.q.imag() * sn;  // Re(q e^{-i w t})
    s += v;
    sd += p.omega * (p.q.imag() * cs - p.q.real() * sn);
    sdd -= p.omega * p.omega * v;
  }
}

}  // namespace nwt::bem
