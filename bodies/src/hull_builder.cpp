#include "nwt/bodies/hull_builder.h"

#include <cmath>
#include <string>

#include "nwt/core/detail/str.h"
#include "nwt/core/error.h"

namespace nwt::bodies {

using SimTK::MobilizedBody;
using SimTK::Vec2;
using SimTK::Vec3;

namespace {
constexpr double kPi = 3.14159265358979323846;

void requireFinite(const Vec2& v, const std::string& key) {
  if (!std::isfinite(v[0]) || !std::isfinite(v[1])) throw InputError(key, key + ": non-finite position [m]");
}

/// q = [theta, x, y] held at q0 except dof, which oscillates (Motion::Position level).
class OscillationMotion : public SimTK::Motion::Custom::Implementation {
 public:
  OscillationMotion(const SimTK::Vec3& q0, const PrescribedOscillation& m) : q0_(q0), m_(m) {
    index_ = m.dof == PrescribedOscillation::Dof::Roll ? 0 : m.dof == PrescribedOscillation::Dof::Sway ? 1 : 2;
  }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    for (int i = 0; i < nq; ++i) q[i] = q0_[i];
    q[index_] += m_.eval(s.getTime())[0];
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* qdot) const override {
    for (int i = 0; i < nq; ++i) qdot[i] = 0;
    qdot[index_] = m_.eval(s.getTime())[1];
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int nq, SimTK::Real* qddot) const override {
    for (int i = 0; i < nq; ++i) qddot[i] = 0;
    qddot[index_] = m_.eval(s.getTime())[2];
  }

 private:
  SimTK::Vec3 q0_;
  PrescribedOscillation m_;
  int index_;
};
}  // namespace

SimTK::Vec3 quinticSmoothstep(double s) {
  if (s <= 0) return Vec3(0, 0, 0);
  if (s >= 1) return Vec3(1, 0, 0);
  const double s2 = s * s, s3 = s2 * s;
  return Vec3(s3 * (10 - 15 * s + 6 * s2), 30 * s2 * (1 - 2 * s + s2), 60 * s * (1 - 3 * s + 2 * s2));
}

SimTK::Vec3 PrescribedOscillation::eval(double t) const {
  const double w = 2 * kPi * frequency;
  double r = 1, rd = 0, rdd = 0;
  if (ramp_time > 0) {
    const Vec3 S = quinticSmoothstep(t / ramp_time);
    r = S[0];
    rd = S[1] / ramp_time;
    rdd = S[2] / (ramp_time * ramp_time);
  }
  const double sn = std::sin(w * t), cs = std::cos(w * t);
  return amplitude * Vec3(sn * r, w * cs * r + sn * rd, -w * w * sn * r + 2 * w * cs * rd + sn * rdd);
}

SimTK::MassProperties planarMassProperties(double mass, double inertia_about_com, const Vec2& com_B,
                                           const char* key) {
  const std::string k(key);
  if (!(mass > 0) || !std::isfinite(mass)) {
    throw InputError(k + ".mass", k + ".mass = " + detail::cat(mass) + " kg/m: expected > 0");
  }
  if (!(inertia_about_com > 0) || !std::isfinite(inertia_about_com)) {
    throw InputError(k + ".inertia", k + ".inertia = " + detail::cat(inertia_about_com) +
                                         " kg m^2/m: expected > 0 (about the centre of mass)");
  }
  requireFinite(com_B, k + ".center_of_mass");
  const Vec3 c(com_B[0], com_B[1], 0);
  const SimTK::Inertia I_Bo = SimTK::Inertia(inertia_about_com).shiftFromMassCenter(c, mass);
  return SimTK::MassProperties(mass, c, I_Bo);
}

MobilizedBody::Planar addFreeHull(SimTK::SimbodyMatterSubsystem& matter, double mass, double inertia_about_com,
                                  const Vec2& com_B, const Vec2& p_WB0, double theta0) {
  requireFinite(p_WB0, "body.position");
  const SimTK::Body::Rigid body(planarMassProperties(mass, inertia_about_com, com_B));
  MobilizedBody::Planar hull(matter.updGround(), SimTK::Transform(), body, SimTK::Transform());
  hull.setDefaultAngle(theta0);
  hull.setDefaultTranslation(p_WB0);
  return hull;
}

MobilizedBody::Weld addFixedHull(SimTK::SimbodyMatterSubsystem& matter, double mass, double inertia_about_com,
                                 const Vec2& com_B, const Vec2& p_WB, double theta) {
  requireFinite(p_WB, "body.position");
  const SimTK::Body::Rigid body(planarMassProperties(mass, inertia_about_com, com_B));
  const SimTK::Transform X_GF(SimTK::Rotation(theta, SimTK::ZAxis), Vec3(p_WB[0], p_WB[1], 0));
  return MobilizedBody::Weld(matter.updGround(), X_GF, body, SimTK::Transform());
}

MobilizedBody::Planar addPrescribedHull(SimTK::SimbodyMatterSubsystem& matter, double mass,
                                        double inertia_about_com, const Vec2& com_B, const Vec2& p_WB0,
                                        double theta0, const PrescribedOscillation& motion) {
  if (!(motion.frequency > 0) || !std::isfinite(motion.frequency)) {
    throw InputError("body.motion.frequency", "body.motion.frequency = " + detail::cat(motion.frequency) +
                                                  " Hz: expected > 0");
  }
  if (!(motion.ramp_time >= 0) || !std::isfinite(motion.ramp_time)) {
    throw InputError("body.motion.ramp_time", "body.motion.ramp_time = " + detail::cat(motion.ramp_time) +
                                                  " s: expected >= 0");
  }
  if (!std::isfinite(motion.amplitude)) {
    throw InputError("body.motion.amplitude", "body.motion.amplitude: non-finite");
  }
  MobilizedBody::Planar hull = addFreeHull(matter, mass, inertia_about_com, com_B, p_WB0, theta0);
  SimTK::Motion::Custom(hull, new OscillationMotion(Vec3(theta0, p_WB0[0], p_WB0[1]), motion));
  return hull;
}

}  // namespace nwt::bodies
