#include "nwt/bem/geometry/spline.h"

#include <algorithm>

#include "nwt/bem/error.h"
#include "nwt/bem/geometry/quadrature.h"

namespace nwt::bem {

void CubicSpline::fit(const std::vector<double>& s, const std::vector<double>& f) {
  const int n = static_cast<int>(s.size());
  NWT_ASSERT(n >= 2 && static_cast<int>(f.size()) == n, "spline needs >= 2 knots and matching values");
  for (int i = 0; i + 1 < n; ++i) NWT_ASSERT(s[i + 1] > s[i], "spline knots must increase");
  s_ = s;
  f_ = f;
  m_.assign(n, 0.0);
  if (n == 2) return;
  if (n == 3) {  // the parabola through three points: constant second derivative
    const double d0 = (f[1] - f[0]) / (s[1] - s[0]), d1 = (f[2] - f[1]) / (s[2] - s[1]);
    const double m = 2.0 * (d1 - d0) / (s[2] - s[0]);
    m_.assign(3, m);
    return;
  }
  if (n == 4) {
    // The not-a-knot spline through four points is the single cubic through them:
    // p(x) = f0 + f01 (x-x0) + f012 (x-x0)(x-x1) + f0123 (x-x0)(x-x1)(x-x2).
    const double f01 = (f[1] - f[0]) / (s[1] - s[0]), f12 = (f[2] - f[1]) / (s[2] - s[1]),
                 f23 = (f[3] - f[2]) / (s[3] - s[2]);
    const double f012 = (f12 - f01) / (s[2] - s[0]), f123 = (f23 - f12) / (s[3] - s[1]);
    const double f0123 = (f123 - f012) / (s[3] - s[0]);
    for (int i = 0; i < 4; ++i)
      m_[i] = 2.0 * f012 + 2.0 * f0123 * ((s[i] - s[0]) + (s[i] - s[1]) + (s[i] - s[2]));
    return;
  }
  // Unknowns M_1..M_{n-2}; M_0 and M_{n-1} are eliminated with the not-a-knot
  // conditions (third derivative continuous at s_1 and s_{n-2}), which keeps the
  // reduced system tridiagonal and diagonally dominant.
  const int m = n - 2;
  std::vector<double> h(n - 1), a(m), b(m), c(m), r(m);
  for (int i = 0; i < n - 1; ++i) h[i] = s[i + 1] - s[i];
  for (int j = 0; j < m; ++j) {
    const int i = j + 1;
    a[j] = h[i - 1];
    b[j] = 2.0 * (h[i - 1] + h[i]);
    c[j] = h[i];
    r[j] = 6.0 * ((f[i + 1] - f[i]) / h[i] - (f[i] - f[i - 1]) / h[i - 1]);
  }
  // first row with M_0 = ((h0 + h1) M_1 - h0 M_2) / h1
  b[0] = (h[0] + h[1]) * (h[0] + 2.0 * h[1]) / h[1];
  c[0] = (h[1] * h[1] - h[0] * h[0]) / h[1];
  {  // last row with M_{n-1} = ((hA + hB) M_{n-2} - hB M_{n-3}) / hA
    const double hA = h[n - 3], hB = h[n - 2];
    a[m - 1] = (hA * hA - hB * hB) / hA;
    b[m - 1] = (hA + hB) * (hB + 2.0 * hA) / hA;
  }
  // Thomas algorithm
  for (int j = 1; j < m; ++j) {
    const double w = a[j] / b[j - 1];
    b[j] -= w * c[j - 1];
    r[j] -= w * r[j - 1];
  }
  std::vector<double> x(m);
  x[m - 1] = r[m - 1] / b[m - 1];
  for (int j = m - 2; j >= 0; --j) x[j] = (r[j] - c[j] * x[j + 1]) / b[j];
  for (int j = 0; j < m; ++j) m_[j + 1] = x[j];
  m_[0] = ((h[0] + h[1]) * m_[1] - h[0] * m_[2]) / h[1];
  const double hA = h[n - 3], hB = h[n - 2];
  m_[n - 1] = ((hA + hB) * m_[n - 2] - hB * m_[n - 3]) / hA;
}

int CubicSpline::interval(double s) const {
  const int n = size();
  if (s <= s_[1]) return 0;
  if (s >= s_[n - 2]) return n - 2;
  return static_cast<int>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()) - 1;
}

double CubicSpline::eval(int k, double s, int derivative) const {
  const double h = s_[k + 1] - s_[k];
  const double A = (s_[k + 1] - s) / h, B = (s - s_[k]) / h;
  const double m0 = m_[k], m1 = m_[k + 1];
  switch (derivative) {
    case 0:
      return A * f_[k] + B * f_[k + 1] + ((A * A * A - A) * m0 + (B * B * B - B) * m1) * h * h / 6.0;
    case 1:
      return (f_[k + 1] - f_[k]) / h - (3.0 * A * A - 1.0) * h / 6.0 * m0 + (3.0 * B * B - 1.0) * h / 6.0 * m1;
    case 2:
      return A * m0 + B * m1;
    default:
      return (m1 - m0) / h;
  }
}

void CubicSpline::eval01(int k, double s, double& f, double& fp) const {
  const double h = s_[k + 1] - s_[k], ih = 1.0 / h;
  const double A = (s_[k + 1] - s) * ih, B = (s - s_[k]) * ih;
  const double m0 = m_[k], m1 = m_[k + 1], h6 = h / 6.0;
  f = A * f_[k] + B * f_[k + 1] + ((A * A * A - A) * m0 + (B * B * B - B) * m1) * h * h6;
  fp = (f_[k + 1] - f_[k]) * ih - (3.0 * A * A - 1.0) * h6 * m0 + (3.0 * B * B - 1.0) * h6 * m1;
}

void calcSplineMoments(const std::vector<Eigen::Vector2d>& pts, double& a, double& m) {
  const int n = static_cast<int>(pts.size());
  std::vector<double> c(n, 0.0), xs(n), ys(n);
  for (int j = 0; j < n; ++j) {
    if (j > 0) c[j] = c[j - 1] + (pts[j] - pts[j - 1]).norm();
    xs[j] = pts[j].x(), ys[j] = pts[j].y();
  }
  const CubicSpline sx(c, xs), sy(c, ys);
  const QuadratureRule& q = gaussLegendre(5);
  a = m = 0.0;
  for (int k = 0; k + 1 < n; ++k) {
    const double h = c[k + 1] - c[k];
    for (size_t i = 0; i < q.x.size(); ++i) {
      const double cc = c[k] + h * q.x[i];
      double x, y, xp, yp;
      sx.eval01(k, cc, x, xp);
      sy.eval01(k, cc, y, yp);
      a += q.w[i] * h * x * yp;
      m += q.w[i] * h * x * y * yp;
    }
  }
}

}  // namespace nwt::bem
