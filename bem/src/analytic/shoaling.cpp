#include "nwt/bem/analytic/shoaling.h"

#include <Eigen/Dense>
#include <cmath>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"

namespace nwt::bem::analytic {

double shoalingCoefficient(double omega, double h0, double h, double gravity) {
  return std::sqrt(groupSpeed(omega, h0, gravity) / groupSpeed(omega, h, gravity));
}

double greenLaw(double h0, double h) {
  if (!(h0 > 0.0 && h > 0.0))
    throw InputError("depth", detail::cat("greenLaw: depths ", h0, " m and ", h, " m must be > 0"));
  return std::pow(h0 / h, 0.25);
}

WaveSeparation separateReflection(double k, const std::vector<double>& x,
                                  const std::vector<std::complex<double>>& Z) {
  const int n = static_cast<int>(x.size());
  if (n < 2 || Z.size() != x.size())
    throw InputError("gauges", detail::cat("separateReflection: ", n, " gauges and ", Z.size(),
                                           " amplitudes: needs >= 2, one amplitude per gauge"));
  const std::complex<double> I(0.0, 1.0);
  Eigen::MatrixXcd A(n, 2);
  Eigen::VectorXcd b(n);
  for (int p = 0; p < n; ++p) {
    A(p, 0) = std::exp(-I * (k * x[p]));
    A(p, 1) = std::exp(I * (k * x[p]));
    b(p) = Z[p];
  }
  // Singular when every spacing is a multiple of half a wavelength (sin k dx = 0).
  const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const double cond = svd.singularValues()(0) / svd.singularValues()(1);
  if (!(cond < 1e3))
    throw InputError("gauges", detail::cat("separateReflection: the gauge spacings are (near) multiples of half "
                                           "a wavelength (condition number ", cond, ")"));
  const Eigen::Vector2cd c = svd.solve(b);
  return {c(0), c(1), std::abs(c(1)) / std::abs(c(0))};
}

}  // namespace nwt::bem::analytic
