#include "nwt/bodies/viscous_damping.h"

#include <cmath>

#include "nwt/core/detail/str.h"
#include "nwt/core/error.h"

namespace nwt::bodies {
namespace {

/// Force::Custom implementation of viscous_damping.h's linear and quadratic damping.
class LinearQuadraticDamping : public SimTK::Force::Custom::Implementation {
 public:
  LinearQuadraticDamping(const SimTK::MobilizedBody& body, const ViscousDampingOptions& d) : body_(body), d_(d) {}

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {
    const SimTK::Vec3 f = calcViscousDampingLoad(s, body_, d_);
    body_.applyForceToBodyPoint(s, SimTK::Vec3(d_.point_B[0], d_.point_B[1], 0), SimTK::Vec3(f[0], f[1], 0),
                                bodyForces);
    body_.applyBodyTorque(s, SimTK::Vec3(0, 0, f[2]), bodyForces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  bool dependsOnlyOnPositions() const override { return false; }

 private:
  SimTK::MobilizedBody body_;
  ViscousDampingOptions d_;
};

}  // namespace

SimTK::Vec3 calcViscousDampingLoad(const SimTK::State& s, const SimTK::MobilizedBody& body,
                                   const ViscousDampingOptions& d) {
  const SimTK::Vec3 v = body.findStationVelocityInGround(s, SimTK::Vec3(d.point_B[0], d.point_B[1], 0));
  const SimTK::Vec3 rate(v[0], v[1], body.getBodyAngularVelocity(s)[2]);
  SimTK::Vec3 f;
  for (int i = 0; i < 3; ++i) f[i] = -d.linear[i] * rate[i] - d.quadratic[i] * rate[i] * std::abs(rate[i]);
  return f;
}

SimTK::Force::Custom addViscousDamping(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& body,
                                       const ViscousDampingOptions& d, const std::string& key) {
  static const char* kDof[3] = {"sway", "heave", "roll"};
  static const char* kLinearUnit[3] = {"N s/m^2", "N s/m^2", "N m s/rad"};
  static const char* kQuadraticUnit[3] = {"N s^2/m^3", "N s^2/m^3", "N m s^2/rad^2"};
  auto check = [&](const SimTK::Vec3& c, const char* name, const char* const* unit) {
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(c[i]) || c[i] < 0.0)
        throw InputError(key + "." + name, detail::cat(key, ".", name, ".", i, " (", kDof[i], ") = ", c[i], " ",
                                                       unit[i], ": must be a finite number >= 0"));
  };
  check(d.linear, "linear", kLinearUnit);
  check(d.quadratic, "quadratic", kQuadraticUnit);
  if (!std::isfinite(d.point_B[0]) || !std::isfinite(d.point_B[1]))
    throw InputError(key, detail::cat(key, ": the point is not finite"));
  return SimTK::Force::Custom(forces, new LinearQuadraticDamping(body, d));
}

}  // namespace nwt::bodies
