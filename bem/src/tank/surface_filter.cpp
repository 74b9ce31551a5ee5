#include "nwt/bem/tank/surface_filter.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/error.h"

namespace nwt::bem {
namespace {
/// The integer weights b_i, i = -p .. p, of 4^p F: 4^p [i = 0] - (-1)^i C(2p, p + i).
std::vector<double> integerWeights(int p) {
  std::vector<double> b(2 * p + 1);
  double c = 1.0;  // C(2p, k), k = 0 .. 2p
  for (int k = 0; k <= 2 * p; ++k) {
    const int i = k - p;
    b[k] = (i % 2 == 0 ? -c : c) + (i == 0 ? std::ldexp(1.0, 2 * p) : 0.0);
    c = c * (2 * p - k) / (k + 1);
  }
  return b;
}

/// The 5-point filter at node j of v, as written before the wider ones (to its last bit).
double filter5(const Eigen::VectorXd& v, int j) {
  return (-v(j - 2) + 4.0 * v(j - 1) + 10.0 * v(j) + 4.0 * v(j + 1) - v(j + 2)) / 16.0;
}

/// The filter of half-width p (integer weights b) at node j of v.
double filterWide(const Eigen::VectorXd& v, int j, int p, const std::vector<double>& b) {
  double acc = b[0] * v(j - p);
  for (int i = 1; i <= 2 * p; ++i) acc += b[i] * v(j - p + i);
  return acc / std::ldexp(1.0, 2 * p);
}
}  // namespace

double SurfaceFilter::response(double theta) const {
  const int p = (points - 1) / 2;
  return 1.0 - std::pow(std::sin(0.5 * theta), 2 * p);
}

void SurfaceFilter::apply(Eigen::Ref<Eigen::VectorXd> f, const std::vector<int>& segments) const {
  NWT_ASSERT(points % 2 == 1 && points >= 5 && points <= 13 && taper >= 0 && contact_nodes >= 0,
             "SurfaceFilter: points 5..13, odd; taper, contact_nodes >= 0");
  const int p = (points - 1) / 2;
  const std::vector<double> b = integerWeights(p);
  const int last = static_cast<int>(segments.size()) - 1;
  for (int g = 0, o = 0; g <= last; o += segments[g++]) {
    const int n = segments[g];
    if (n < 2 * p + 3) continue;
    const Eigen::VectorXd v = f.segment(o, n);
    const int from = contact_nodes > 0 && p > 2 ? 2 : p;  // the 5-point filter reaches 2 nodes from an end
    for (int j = from; j < n - from; ++j) {
      int d = n;  // nodes to the nearer hull contact
      if (g > 0) d = std::min(d, j);
      if (g < last) d = std::min(d, n - 1 - j);
      const bool wideReaches = j >= p && j < n - p;
      double filtered;
      if (p == 2) {
        filtered = filter5(v, j);
      } else if (contact_nodes > 0 && d < contact_nodes) {
        // near a hull: blended to the 5-point filter, all of it within p nodes of the contact
        const double w = d < p ? 0.0 : double(d) / contact_nodes;
        filtered = w == 0.0 ? filter5(v, j) : w * filterWide(v, j, p, b) + (1.0 - w) * filter5(v, j);
      } else if (wideReaches) {
        filtered = filterWide(v, j, p, b);
      } else {
        continue;  // within p nodes of the paddle's or a wall's end
      }
      f(o + j) = taper == 0 || d >= taper ? filtered : v(j) + (filtered - v(j)) * d / taper;
    }
  }
}

}  // namespace nwt::bem
