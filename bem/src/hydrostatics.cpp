// The hydrostatic stiffness of a hull section (nwt/bem/hydrostatics.h).
#include "nwt/bem/hydrostatics.h"

#include <cmath>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"

namespace nwt::bem {

HydrostaticStiffness calcHydrostaticStiffness(const HullSection& hull, const BodyState& pose,
                                              const Eigen::Vector2d& com_B, double density, double gravity,
                                              double level) {
  const double size = hull.shape == HullSection::Shape::Circle ? 2.0 * hull.radius : 4.0 * hull.attachmentTolerance();
  const double h = 1e-6 * size, rg = density * gravity;
  auto submerged = [&](const Eigen::Vector2d& p, double theta, Eigen::Vector2d& c) {
    double a = 0.0;
    hull.calcSubmerged(p, theta, level, a, c);
    return a;
  };
  HydrostaticStiffness k;
  Eigen::Vector2d c;
  k.area = submerged(pose.p_WB, pose.theta, c);
  const double up = submerged(pose.p_WB + Eigen::Vector2d(0, h), pose.theta, c);
  const double down = submerged(pose.p_WB - Eigen::Vector2d(0, h), pose.theta, c);
  const double dAdy = (up - down) / (2.0 * h);
  if (!(k.area > 0.0) || !(dAdy < 0.0))
    throw InputError("pose", detail::cat("the section is not afloat at y = ", pose.p_WB.y(), " m, roll ", pose.theta,
                                         " rad (submerged area ", k.area, " m^2): no hydrostatic stiffness"));
  k.heave = -rg * dAdy;
  // The moment about G of the buoyancy of the pose rolled by dtheta and refloated to k.area.
  auto moment = [&](double dtheta) {
    Eigen::Vector2d p = pose.p_WB;
    BodyState b = pose;
    b.theta += dtheta;
    double a = submerged(p, b.theta, c);
    for (int it = 0; it < 8 && std::abs(a - k.area) > 1e-15 * k.area; ++it) {
      p.y() += (k.area - a) / dAdy;
      a = submerged(p, b.theta, c);
    }
    b.p_WB = p;
    return rg * a * (c.x() - b.toWorld(com_B).x());
  };
  const double dth = 1e-6;
  k.roll = -(moment(dth) - moment(-dth)) / (2.0 * dth);
  return k;
}

}  // namespace nwt::bem
