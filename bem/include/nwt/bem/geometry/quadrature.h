// Quadrature rules on [0, 1].
#pragma once

#include <vector>

namespace nwt::bem {

struct QuadratureRule {
  std::vector<double> x;  ///< abscissae in (0, 1)
  std::vector<double> w;  ///< weights, sum = 1
};

/// n-point Gauss-Legendre rule on [0, 1] (exact for polynomials of degree 2n-1),
/// 1 <= n <= 32, computed once by Newton iteration on P_n and cached.
const QuadratureRule& gaussLegendre(int n);

/// Product-integration weights for the logarithmic singularity at 0:
///   sum_g wlog[g] f(x_g) = int_0^1 f(x) ln(x) dx,
/// exact when f is a polynomial of degree <= n-1, with x_g the abscissae of
/// gaussLegendre(n). Built from the moments int_0^1 x^k ln x dx = -1/(k+1)^2.
const std::vector<double>& logWeights(int n);

}  // namespace nwt::bem
