// Goda & Suzuki (1976) and Mansard & Funke (1980): incident and reflected first
// harmonics from gauges on a flat bottom (reflection.h).
#include "nwt/bem/analytic/reflection.h"

#include <Eigen/Dense>
#include <cmath>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"

namespace nwt::bem::analytic {
namespace {
const std::complex<double> kI(0.0, 1.0);

/// ||Z - fit|| / ||Z|| and the spacing number of a separation.
void finish(WaveSeparation& s, double k, const std::vector<double>& x, const std::vector<std::complex<double>>& Z) {
  double r2 = 0.0, z2 = 0.0;
  for (size_t p = 0; p < x.size(); ++p) {
    r2 += std::norm(s.incident * std::exp(-kI * (k * x[p])) + s.reflected * std::exp(kI * (k * x[p])) - Z[p]);
    z2 += std::norm(Z[p]);
  }
  s.residual = z2 > 0.0 ? std::sqrt(r2 / z2) : 0.0;
  s.reflection = std::abs(s.incident) > 0.0 ? std::abs(s.reflected) / std::abs(s.incident) : 0.0;
  s.spacing = gaugeSpacingNumber(k, x);
  s.well_spaced = s.spacing < kGodaSuzukiSpacing;
}
}  // namespace

double gaugeSpacingNumber(double k, const std::vector<double>& x) {
  if (x.empty()) return 1.0;
  std::complex<double> S = 0.0;
  for (double xp : x) S += std::exp(2.0 * kI * (k * xp));
  return std::min(1.0, std::abs(S) / static_cast<double>(x.size()));
}

WaveSeparation separateGodaSuzuki(double k, double x1, double x2, std::complex<double> Z1, std::complex<double> Z2) {
  const double s = std::sin(k * (x2 - x1));
  if (!(std::abs(s) >= 1e-6))
    throw InputError("gauges", detail::cat("Goda & Suzuki separation: gauges at x = ", x1, " m and ", x2,
                                           " m are a multiple of half a wavelength apart (sin k dx = ", s,
                                           ", k = ", k, " 1/m): the incident and reflected waves cannot be told apart"));
  WaveSeparation r;
  const std::complex<double> d = 2.0 * kI * s;
  r.incident = (Z1 * std::exp(kI * (k * x2)) - Z2 * std::exp(kI * (k * x1))) / d;
  r.reflected = (Z2 * std::exp(-kI * (k * x1)) - Z1 * std::exp(-kI * (k * x2))) / d;
  finish(r, k, {x1, x2}, {Z1, Z2});
  return r;
}

WaveSeparation separateReflection(double k, const std::vector<double>& x, const std::vector<std::complex<double>>& Z) {
  const int n = static_cast<int>(x.size());
  if (n < 2 || Z.size() != x.size())
    throw InputError("gauges", detail::cat("separateReflection: ", n, " gauges and ", Z.size(),
                                           " amplitudes: needs >= 2, one amplitude per gauge"));
  const double q = gaugeSpacingNumber(k, x);
  // cond(A^H A) = (1 + q) / (1 - q) > 1e6
  if (!(q < 1.0 - 2e-6))
    throw InputError("gauges", detail::cat("separateReflection: the gauge spacings are (near) multiples of half "
                                           "a wavelength (spacing number q = ", q, ", k = ", k, " 1/m)"));
  Eigen::MatrixXcd A(n, 2);
  Eigen::VectorXcd b(n);
  for (int p = 0; p < n; ++p) {
    A(p, 0) = std::exp(-kI * (k * x[p]));
    A(p, 1) = std::exp(kI * (k * x[p]));
    b(p) = Z[p];
  }
  const Eigen::Vector2cd c = A.colPivHouseholderQr().solve(b);
  WaveSeparation r;
  r.incident = c(0);
  r.reflected = c(1);
  finish(r, k, x, Z);
  return r;
}

}  // namespace nwt::bem::analytic
