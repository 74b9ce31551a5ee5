// Active absorption in linear theory: the paddle's elevation transfer functions and its
// reflection coefficient (active_absorption.h).
#include "nwt/bem/analytic/active_absorption.h"

#include <cmath>

#include "nwt/bem/analytic/second_order.h"
#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"

namespace nwt::bem::analytic {

PaddleElevation paddleElevationTransfer(double omega, double depth, double gravity, double arm, int evanescent) {
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw InputError("omega", detail::cat("paddleElevationTransfer: omega = ", omega, " rad/s must be > 0"));
  const PaddleModes m = paddleModes(omega, depth, gravity, evanescent, arm);
  const std::complex<double> I(0.0, 1.0), perVelocity = (I * omega / gravity) / (-I * omega);
  PaddleElevation p;
  p.G = perVelocity * m.c[0] * m.ch[0];
  for (size_t j = 1; j < m.c.size(); ++j) p.E += perVelocity * m.c[j] * m.ch[j];
  return p;
}

std::complex<double> idealAbsorptionGain(const PaddleElevation& p) { return -1.0 / (p.G - p.E); }

double absorptionReflection(std::complex<double> K, const PaddleElevation& p) {
  return std::abs(1.0 + K * (p.G - p.E)) / std::abs(1.0 - K * (p.G + p.E));
}

}  // namespace nwt::bem::analytic
