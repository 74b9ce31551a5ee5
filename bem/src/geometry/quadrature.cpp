#include "nwt/bem/geometry/quadrature.h"

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <mutex>

#include "nwt/bem/error.h"

namespace nwt::bem {
namespace {
std::mutex g_mutex;

QuadratureRule computeGaussLegendre(int n) {
  QuadratureRule r;
  r.x.resize(n);
  r.w.resize(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = 0.0;
      for (int j = 1; j <= n; ++j) {
        const double p2 = p1;
        p1 = p0;
        p0 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p2) / j;
      }
      dp = n * (z * p0 - p1) / (z * z - 1.0);
      const double dz = p0 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    // map [-1, 1] -> [0, 1], ascending order
    r.x[n - 1 - i] = 0.5 * (1.0 + z);
    r.w[n - 1 - i] = 1.0 / ((1.0 - z * z) * dp * dp);  // = (2/((1-z^2) P'^2)) / 2
  }
  return r;
}
}  // namespace

const QuadratureRule& gaussLegendre(int n) {
  NWT_ASSERT(n >= 1 && n <= 32, "Gauss-Legendre order out of range");
  static std::map<int, QuadratureRule> cache;
  std::lock_guard<std::mutex> lock(g_mutex);
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, computeGaussLegendre(n)).first;
  return it->second;
}

const std::vector<double>& logWeights(int n) {
  const QuadratureRule& gl = gaussLegendre(n);
  static std::map<int, std::vector<double>> cache;
  std::lock_guard<std::mutex> lock(g_mutex);
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  // Solve V^T w = m with V_{gk} = P*_k(x_g) (shifted Legendre basis, well
  // conditioned), m_k = int_0^1 P*_k(x) ln x dx computed from the monomial moments.
  Eigen::MatrixXd V(n, n);
  for (int g = 0; g < n; ++g) {
    const double t = 2.0 * gl.x[g] - 1.0;
    double p0 = 1.0, p1 = t;
    for (int k = 0; k < n; ++k) {
      if (k == 0) V(g, k) = 1.0;
      else if (k == 1) V(g, k) = t;
      else {
        const double p2 = ((2.0 * k - 1.0) * t * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
        V(g, k) = p2;
      }
    }
  }
  // Shifted Legendre coefficients in monomials: P*_k(x) = sum_j c_kj x^j,
  // c_kj = (-1)^{k+j} C(k,j) C(k+j,j).
  Eigen::VectorXd m(n);
  for (int k = 0; k < n; ++k) {
    long double sum = 0.0L, ckj;
    for (int j = 0; j <= k; ++j) {
      long double binom1 = 1.0L, binom2 = 1.0L;
      for (int q = 1; q <= j; ++q) {
        binom1 *= static_cast<long double>(k - j + q) / q;
        binom2 *= static_cast<long double>(k + q) / q;
      }
      ckj = ((k + j) % 2 ? -1.0L : 1.0L) * binom1 * binom2;
      sum += ckj * (-1.0L / ((j + 1.0L) * (j + 1.0L)));
    }
    m(k) = static_cast<double>(sum);
  }
  Eigen::VectorXd w = V.transpose().fullPivLu().solve(m);
  std::vector<double> out(w.data(), w.data() + n);
  return cache.emplace(n, std::move(out)).first->second;
}

}  // namespace nwt::bem
