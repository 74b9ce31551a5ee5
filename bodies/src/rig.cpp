// A hull on a model-test rig: a chain of Sliders and a Pin from Ground (rig.h).
#include "nwt/bodies/rig.h"

#include <cmath>
#include <string>

#include "nwt/bodies/hull_builder.h"
#include "nwt/core/detail/str.h"
#include "nwt/core/error.h"

namespace nwt::bodies {

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec2;
using SimTK::Vec3;

namespace {
constexpr double kQuarterTurn = 1.57079632679489661923;  // [rad]

void checkRig(const RigOptions& o) {
  if (!o.sway && !o.heave && !o.roll)
    throw InputError("motion.dofs", "motion.dofs: no free motion (give at least one of sway, heave, roll)");
  if (!(o.sway_mass >= 0) || !std::isfinite(o.sway_mass))
    throw InputError("motion.rig_mass.sway",
                     "motion.rig_mass.sway = " + detail::cat(o.sway_mass) + " kg/m: expected >= 0 and finite");
  if (o.sway_mass > 0 && !o.sway)
    throw InputError("motion.rig_mass.sway", "motion.rig_mass.sway = " + detail::cat(o.sway_mass) +
                                                 " kg/m: sway is held (motion.dofs), so the rig mass cannot move");
  if (!std::isfinite(o.axis_B[0]) || !std::isfinite(o.axis_B[1]))
    throw InputError("motion.axis", "motion.axis: non-finite point [m]");
}

/// X_BM of a body whose mobilizer's F frame is turned by `turnF` [rad] in W, so that
/// the body keeps the rotation `theta` [rad] in W, with M's origin at `origin_B` [m].
Transform frameM(double turnF, double theta, const Vec2& origin_B) {
  return Transform(Rotation(turnF - theta, SimTK::ZAxis), Vec3(origin_B[0], origin_B[1], 0));
}
}  // namespace

Rig addRigHull(SimTK::SimbodyMatterSubsystem& matter, double mass, double inertia_about_com, const Vec2& com_B,
               const Vec2& p_WB0, double theta0, const RigOptions& o) {
  checkRig(o);
  Rig rig;
  rig.options = o;
  rig.theta0 = theta0;
  if (o.isPlanar()) {
    rig.hull = rig.sway = rig.heave = rig.roll = addFreeHull(matter, mass, inertia_about_com, com_B, p_WB0, theta0);
    return rig;
  }
  if (!std::isfinite(p_WB0[0]) || !std::isfinite(p_WB0[1]) || !std::isfinite(theta0))
    throw InputError("body.position", "body.position: non-finite pose");
  const SimTK::Body::Rigid hullBody(planarMassProperties(mass, inertia_about_com, com_B));
  const Vec2 a = o.axis_B;
  const double c = std::cos(theta0), s = std::sin(theta0);
  const Vec3 p_WA0(p_WB0[0] + c * a[0] - s * a[1], p_WB0[1] + s * a[0] + c * a[1], 0);
  // The chain: each joint's F frame on its parent (Ground at A's rest position, a rig
  // body at its origin, which is at A), parent = the previous body.
  MobilizedBody parent = matter.updGround();
  Vec3 p_PF = p_WA0;
  const bool carriage = o.sway && (o.sway_mass > 0 || o.heave || o.roll);
  if (o.sway) {
    const Transform X_PF(Rotation(), p_PF);
    if (carriage) {
      const SimTK::Body body = o.sway_mass > 0
                                   ? SimTK::Body(SimTK::Body::Rigid(SimTK::MassProperties(o.sway_mass, Vec3(0), SimTK::Inertia(0))))
                                   : SimTK::Body(SimTK::Body::Massless());
      rig.carriage = rig.sway = MobilizedBody::Slider(parent, X_PF, body, Transform());
      parent = rig.carriage;
      p_PF = Vec3(0);
    } else {
      rig.hull = rig.sway = MobilizedBody::Slider(parent, X_PF, hullBody, frameM(0, theta0, a));
    }
  }
  if (o.heave) {
    const Transform X_PF(Rotation(kQuarterTurn, SimTK::ZAxis), p_PF);
    if (o.roll) {
      rig.heave = MobilizedBody::Slider(parent, X_PF, SimTK::Body::Massless(), frameM(kQuarterTurn, 0, Vec2(0, 0)));
      parent = rig.heave;
      p_PF = Vec3(0);
    } else {
      rig.hull = rig.heave = MobilizedBody::Slider(parent, X_PF, hullBody, frameM(kQuarterTurn, theta0, a));
    }
  }
  if (o.roll) {
    MobilizedBody::Pin pin(parent, Transform(Rotation(), p_PF), hullBody, frameM(0, 0, a));
    pin.setDefaultAngle(theta0);
    rig.hull = rig.roll = pin;
  }
  if (!rig.hull.isInSubsystem())  // sway alone on a carriage with mass: the hull rides on it
    rig.hull = MobilizedBody::Weld(parent, Transform(), hullBody, frameM(0, theta0, a));
  return rig;
}

SimTK::Vec3 calcRigReaction(const SimTK::State& s, const Rig& rig) {
  if (rig.options.isPlanar()) return Vec3(0);
  SimTK::Vector_<SimTK::SpatialVec> r;
  rig.hull.getMatterSubsystem().calcMobilizerReactionForces(s, r);
  const SimTK::SpatialVec& f = r[rig.hull.getMobilizedBodyIndex()];
  return Vec3(f[1][0], f[1][1], f[0][2]);
}

void addRigOffsets(SimTK::State& s, const Rig& rig, const Vec3& d, const std::string& key) {
  if (rig.options.isPlanar()) {  // Planar q = [theta, x, y] of B's origin
    const int q0 = rig.hull.getFirstQIndex(s);
    s.updQ()[q0] += d[2];
    s.updQ()[q0 + 1] += d[0];
    s.updQ()[q0 + 2] += d[1];
    return;
  }
  const char* names[3] = {"dx", "dy", "droll"};
  const char* motions[3] = {"sway", "heave", "roll"};
  const MobilizedBody* of[3] = {&rig.sway, &rig.heave, &rig.roll};
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    if (!of[i]->isInSubsystem())
      throw InputError(key + "." + names[i], key + "." + names[i] + " = " + detail::cat(d[i]) +
                                                 (i < 2 ? " m" : " rad") + ": " + motions[i] +
                                                 " is held by the rig (motion.dofs)");
    s.updQ()[of[i]->getFirstQIndex(s)] += d[i];
  }
}

}  // namespace nwt::bodies
