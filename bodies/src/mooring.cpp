#include "nwt/bodies/mooring.h"

#include <cmath>

#include "nwt/core/detail/str.h"
#include "nwt/core/error.h"

namespace nwt::bodies {
namespace {

/// Force::Custom implementation of mooring.h's horizontal spring and dashpot.
class HorizontalMooring : public SimTK::Force::Custom::Implementation {
 public:
  HorizontalMooring(const SimTK::MobilizedBody& body, const MooringOptions& m) : body_(body), m_(m) {}

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector&) const override {
    const SimTK::Vec3 station(m_.point_B[0], m_.point_B[1], 0);
    body_.applyForceToBodyPoint(s, station, SimTK::Vec3(calcMooringForce(s, body_, m_), 0, 0), bodyForces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    const SimTK::Vec3 p_W = body_.findStationLocationInGround(s, SimTK::Vec3(m_.point_B[0], m_.point_B[1], 0));
    const double dx = p_W[0] - m_.anchor_x;
    return 0.5 * m_.stiffness * dx * dx;
  }

  bool dependsOnlyOnPositions() const override { return m_.damping == 0.0; }

 private:
  SimTK::MobilizedBody body_;
  MooringOptions m_;
};

}  // namespace

double calcMooringForce(const SimTK::State& s, const SimTK::MobilizedBody& body, const MooringOptions& m) {
  const SimTK::Vec3 station(m.point_B[0], m.point_B[1], 0);
  const double x = body.findStationLocationInGround(s, station)[0];
  const double v = m.damping == 0.0 ? 0.0 : body.findStationVelocityInGround(s, station)[0];
  return -m.stiffness * (x - m.anchor_x) - m.damping * v;
}

SimTK::Force::Custom addMooring(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& body,
                                const MooringOptions& m, const std::string& key) {
  auto nonNegative = [&](double v, const char* name, const char* unit) {
    if (!std::isfinite(v) || v < 0.0)
      throw InputError(key + "." + name, detail::cat(key, ".", name, " = ", v, " ", unit, ": must be a finite number >= 0"));
  };
  nonNegative(m.stiffness, "stiffness", "N/m");
  nonNegative(m.damping, "damping", "N s/m");
  if (m.stiffness == 0.0 && m.damping == 0.0)
    throw InputError(key, detail::cat(key, ": stiffness 0 N/m and damping 0 N s/m: the mooring would do nothing "
                                                "(leave it out, or give a stiffness)"));
  if (!std::isfinite(m.point_B[0]) || !std::isfinite(m.point_B[1]) || !std::isfinite(m.anchor_x))
    throw InputError(key, detail::cat(key, ": the point or the anchor is not finite"));
  return SimTK::Force::Custom(forces, new HorizontalMooring(body, m));
}

}  // namespace nwt::bodies
