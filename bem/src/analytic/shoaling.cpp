#include "nwt/bem/analytic/shoaling.h"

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

}  // namespace nwt::bem::analytic
