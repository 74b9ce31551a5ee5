#include "nwt/bodies/beam_builder.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "nwt/core/detail/str.h"
#include "nwt/core/error.h"

namespace nwt::bodies {

using SimTK::MobilizedBody;
using SimTK::Transform;
using SimTK::Vec3;

namespace {

void requirePositive(double v, const char* key, const char* unit) {
  if (!(v > 0) || !std::isfinite(v)) {
    throw InputError(key, std::string(key) + " = " + detail::cat(v) + " " + unit + ": expected > 0");
  }
}

void requireNonNegative(double v, const char* key, const char* unit) {
  if (!(v >= 0) || !std::isfinite(v)) {
    throw InputError(key, std::string(key) + " = " + detail::cat(v) + " " + unit + ": expected >= 0");
  }
}

void checkJoint(const Beam& beam, int i, const char* fn) {
  if (i < 1 || i > static_cast<int>(beam.joints.size())) {
    throw std::out_of_range(std::string(fn) + ": joint " + std::to_string(i) + " not in 1.." +
                            std::to_string(beam.joints.size()));
  }
}

SimTK::SpatialVec reactionOn(const SimTK::State& s, const MobilizedBody& b) {
  SimTK::Vector_<SimTK::SpatialVec> r;
  b.getMatterSubsystem().calcMobilizerReactionForces(s, r);
  return r[b.getMobilizedBodyIndex()];
}

Vec3 planar(const SimTK::SpatialVec& r) { return Vec3(r[1][0], r[1][1], r[0][2]); }

}  // namespace

SimTK::MassProperties linkMassProperties(double mass, double length) {
  requirePositive(mass, "beam.link_mass", "kg/m");
  requirePositive(length, "beam.link_length", "m");
  const double Izz = mass * length * length / 12.0;
  const SimTK::Inertia I_com(1e-3 * Izz, Izz, Izz);
  const Vec3 com(0.5 * length, 0, 0);
  return SimTK::MassProperties(mass, com, I_com.shiftFromMassCenter(com, mass));
}

Beam addBeam(SimTK::SimbodyMatterSubsystem& matter, SimTK::GeneralForceSubsystem& forces,
             const MobilizedBody& A, const SimTK::Vec2& p_A, double alpha_A, const BeamOptions& opts,
             const SimTK::MassProperties* massB, const Transform* X_endB, const BeamEnds& ends) {
  if (opts.links < 1) throw InputError("beam.links", "beam.links = " + std::to_string(opts.links) + ": expected >= 1");
  requireNonNegative(opts.stiffness, "beam.stiffness", "N m/rad");
  requireNonNegative(opts.damping, "beam.damping", "N m s");
  if (!std::isfinite(p_A[0]) || !std::isfinite(p_A[1]) || !std::isfinite(alpha_A)) {
    throw InputError("beam.attachment", "beam.attachment: non-finite point [m] or angle [rad]");
  }
  if (!A.getMatterSubsystem().isSameSubsystem(matter)) {
    throw std::invalid_argument("addBeam: body A is not in this SimbodyMatterSubsystem");
  }
  if (X_endB && !massB) throw InputError("beam.end_body", "beam.end_body: a placement X_endB without mass properties");
  if (ends.B && !massB) throw InputError("beam.end_body", "beam.end_body: a section ends.B without mass properties");
  const std::string who = "beam `" + opts.name + "`: its ";
  if (ends.A) ends.A->requireAttachment({p_A[0], p_A[1]}, who + "start p_A", "beam.p_A", "body A");
  if (ends.B) {
    const Vec3 p_BE = X_endB ? (~(*X_endB)).p() : Vec3(0);  // link n's end in B
    ends.B->requireAttachment({p_BE[0], p_BE[1]}, who + "end (~X_endB).p()", "beam.X_endB", "body B");
  }
  const double l = opts.link_length;
  const SimTK::Body::Rigid linkBody(linkMassProperties(opts.link_mass, l));

  // Root: A -> link 1 (A is taken as const by the API; Simbody wants a mutable parent handle).
  MobilizedBody& parent = const_cast<MobilizedBody&>(A);
  const Transform X_AF(SimTK::Rotation(alpha_A, SimTK::ZAxis), Vec3(p_A[0], p_A[1], 0));
  Beam beam;
  switch (opts.root) {
    case BeamRoot::Weld: beam.links.push_back(MobilizedBody::Weld(parent, X_AF, linkBody, Transform())); break;
    case BeamRoot::Pin: beam.links.push_back(MobilizedBody::Pin(parent, X_AF, linkBody, Transform())); break;
    case BeamRoot::Free: beam.links.push_back(MobilizedBody::Planar(parent, X_AF, linkBody, Transform())); break;
  }

  // Joints i = 1..n-1 at (l, 0) of link i.
  const Transform X_end(Vec3(l, 0, 0));
  for (int i = 1; i < opts.links; ++i) {
    MobilizedBody& prev = beam.links.back();
    if (opts.rigid) {
      beam.links.push_back(MobilizedBody::Weld(prev, X_end, linkBody, Transform()));
    } else {
      MobilizedBody::Pin pin(prev, X_end, linkBody, Transform());
      beam.links.push_back(pin);
      beam.springs.emplace_back(forces, pin, SimTK::MobilizerQIndex(0), opts.stiffness, 0.0);
      beam.dampers.emplace_back(forces, pin, SimTK::MobilizerUIndex(0), opts.damping);
    }
    beam.joints.push_back(beam.links.back());
  }

  if (massB) {
    // F on link n at its end, M on B at the same point (X_BM = X_EB^-1): the weld's
    // reaction (calcMobilizerReactionForces, at M) is then at the joint, not at B's origin.
    const Transform X_BM = X_endB ? ~(*X_endB) : Transform();
    beam.endBody = MobilizedBody::Weld(beam.links.back(), X_end, SimTK::Body::Rigid(*massB), X_BM);
  }
  return beam;
}

double calcJointAngle(const SimTK::State& s, const Beam& beam, int i) {
  checkJoint(beam, i, "jointAngle");
  const SimTK::Rotation R = ~beam.links[i - 1].getBodyRotation(s) * beam.links[i].getBodyRotation(s);
  const SimTK::Mat33& m = R.asMat33();
  return std::atan2(m(1, 0), m(0, 0));
}

double calcJointMoment(const SimTK::State& s, const Beam& beam, int i) {
  checkJoint(beam, i, "jointMoment");
  if (beam.springs.empty()) return -reactionOn(s, beam.joints[i - 1])[0][2];  // weld
  const auto& spring = beam.springs[i - 1];
  const auto& damper = beam.dampers[i - 1];
  const double dphidot =
      beam.links[i].getBodyAngularVelocity(s)[2] - beam.links[i - 1].getBodyAngularVelocity(s)[2];
  return spring.getStiffness(s) * (calcJointAngle(s, beam, i) - spring.getQZero(s)) + damper.getDamping(s) * dphidot;
}

Vec3 calcJointReaction(const SimTK::State& s, const Beam& beam, int i) {
  checkJoint(beam, i, "jointReaction");
  return planar(reactionOn(s, beam.joints[i - 1]));
}

std::vector<Vec3> calcBeamReactions(const SimTK::State& s, const Beam& beam) {
  std::vector<Vec3> out;
  if (beam.links.empty()) return out;
  SimTK::Vector_<SimTK::SpatialVec> r;
  beam.links.front().getMatterSubsystem().calcMobilizerReactionForces(s, r);
  for (const auto& b : beam.links) out.push_back(planar(r[b.getMobilizedBodyIndex()]));
  if (!beam.endBody.isEmptyHandle()) out.push_back(planar(r[beam.endBody.getMobilizedBodyIndex()]));
  return out;
}

}  // namespace nwt::bodies
