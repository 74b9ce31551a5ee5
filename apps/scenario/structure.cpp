#include "nwt/scenario/structure.h"

#include <fmt/format.h>

#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bodies/dry_modes.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/bodies/mooring.h"
#include "nwt/bodies/viscous_damping.h"

namespace nwt::app {

namespace {
/// The rig of body b (motion.dofs, axis, rig_mass; the axis by default at the centre of mass).
bodies::RigOptions rigOptions(const BodyOptions& b) {
  const BodyMotionOptions::Rig& r = b.motion.rig;
  bodies::RigOptions o;
  o.sway = r.sway, o.heave = r.heave, o.roll = r.roll;
  const Eigen::Vector2d a = r.axis_B.value_or(b.com_B);
  o.axis_B = SimTK::Vec2(a.x(), a.y());
  o.sway_mass = r.sway_mass;
  return o;
}
}  // namespace

Structure buildStructure(const Scenario& sc, SimTK::SimbodyMatterSubsystem& matter,
                         SimTK::GeneralForceSubsystem& forces) {
  Structure out;
  const int nb = static_cast<int>(sc.bodies.size());
  out.hulls.resize(nb);
  std::vector<int> carrier(nb, -1);
  for (size_t i = 0; i < sc.beams.size(); ++i) carrier[sc.beams[i].to] = static_cast<int>(i);
  auto pose = [&](int k) { return sc.structurePose(k); };
  for (int k = 0; k < nb; ++k) {
    if (carrier[k] >= 0) continue;
    const BodyOptions& b = sc.bodies[k];
    const bem::BodyState s = pose(k);
    const SimTK::Vec2 com(b.com_B.x(), b.com_B.y()), p0(s.p_WB.x(), s.p_WB.y());
    using T = BodyMotionOptions::Type;
    if (b.motion.onRig()) {
      out.rigs.push_back(bodies::addRigHull(matter, b.mass, b.inertia, com, p0, s.theta, rigOptions(b)));
      out.rigs.back().theta0 = b.roll;  // joints.csv's angle from the given roll
      out.rig_bodies.push_back(k);
      out.hulls[k] = out.rigs.back().hull;
    } else if (b.motion.type == T::Free) {
      out.hulls[k] = bodies::addFreeHull(matter, b.mass, b.inertia, com, p0, s.theta);
    } else if (b.motion.type == T::Fixed) {
      out.hulls[k] = bodies::addFixedHull(matter, b.mass, b.inertia, com, p0, s.theta);
    } else {
      bodies::PrescribedOscillation m;
      m.dof = b.motion.type == T::Heave  ? bodies::PrescribedOscillation::Dof::Heave
              : b.motion.type == T::Sway ? bodies::PrescribedOscillation::Dof::Sway
                                         : bodies::PrescribedOscillation::Dof::Roll;
      m.amplitude = b.motion.amplitude;
      m.frequency = b.motion.frequency;
      m.ramp_time = b.motion.ramp;
      out.hulls[k] = bodies::addPrescribedHull(matter, b.mass, b.inertia, com, p0, s.theta, m);
    }
  }
  // Beams in an order where each one's root body exists (the loader rejected loops).
  out.beams.resize(sc.beams.size());
  std::vector<bool> done(sc.beams.size(), false);
  for (size_t pass = 0; pass <= sc.beams.size(); ++pass)
    for (size_t i = 0; i < sc.beams.size(); ++i) {
      const BeamSpec& B = sc.beams[i];
      if (done[i] || !out.hulls[B.from].isInSubsystem()) continue;
      const bem::BodyState A = pose(B.from), C = pose(B.to);
      const Eigen::Vector2d pa = A.toWorld(B.from_point), pc = C.toWorld(B.to_point);
      const double alphaW = std::atan2(pc.y() - pa.y(), pc.x() - pa.x());
      bodies::BeamOptions opt;
      opt.links = B.links;
      opt.link_mass = B.link_mass;
      opt.link_length = B.link_length;
      opt.stiffness = B.stiffness;
      opt.damping = B.damping;
      opt.rigid = B.rigid;
      opt.name = B.name;
      // Body `to`: welded to the frame E at the end of the last link; at the start E
      // is at pc with the beam's direction, and B at its pose.
      const BodyOptions& to = sc.bodies[B.to];
      const SimTK::MassProperties mp =
          bodies::planarMassProperties(to.mass, to.inertia, SimTK::Vec2(to.com_B.x(), to.com_B.y()));
      // X_EB = ~X_WE * X_WB with X_WE = (R(alphaW), pc) and pc = p_WB + R(theta) to_point,
      // formed without the cancellation p_WB - pc: R_EB = R(theta - alphaW) and
      // p_EB = -R_EB to_point (exactly -to_point for a level beam and hull).
      const SimTK::Rotation R_EB(C.theta - alphaW, SimTK::ZAxis);
      const SimTK::Transform X_EB(R_EB, -(R_EB * SimTK::Vec3(B.to_point.x(), B.to_point.y(), 0)));
      out.beams[i] = bodies::addBeam(matter, forces, out.hulls[B.from], SimTK::Vec2(B.from_point.x(), B.from_point.y()),
                                     alphaW - A.theta, opt, &mp, &X_EB, {&sc.bodies[B.from].section, &to.section});
      out.hulls[B.to] = out.beams[i].endBody;
      done[i] = true;
    }
  for (size_t i = 0; i < sc.beams.size(); ++i)
    NWT_ASSERT(done[i], "beam tree bookkeeping (the loader rejects loops)");
  // Moorings: anchored where their point is in the body's rest pose (no release offset).
  for (int k = 0; k < nb; ++k) {
    const BodyOptions::Mooring& m = sc.bodies[k].mooring;
    if (!m.enabled()) continue;
    bodies::MooringOptions mo;
    mo.stiffness = m.stiffness;
    mo.damping = m.damping;
    mo.point_B = SimTK::Vec2(m.point_B.x(), m.point_B.y());
    mo.anchor_x = sc.bodies[k].restState().toWorld(m.point_B).x();
    bodies::addMooring(forces, out.hulls[k], mo, "bodies." + std::to_string(k) + ".mooring");
  }
  // Viscous damping at the roll axis (bodies/viscous_damping.h); none: no element at all.
  for (int k = 0; k < nb; ++k) {
    const BodyOptions::Damping& d = sc.bodies[k].damping;
    if (!d.enabled()) continue;
    const Eigen::Vector3d l = d.totalLinear(), q = d.totalQuadratic();
    bodies::ViscousDampingOptions vo;
    vo.linear = SimTK::Vec3(l(0), l(1), l(2));
    vo.quadratic = SimTK::Vec3(q(0), q(1), q(2));
    // At the roll axis: a rig's axle (the velocity the rig allows, no moment of its own about
    // the axle), else the centre of mass.
    const Eigen::Vector2d p_B = sc.bodies[k].motion.rig.axis_B.value_or(sc.bodies[k].com_B);
    vo.point_B = SimTK::Vec2(p_B.x(), p_B.y());
    bodies::addViscousDamping(forces, out.hulls[k], vo, "bodies." + std::to_string(k) + ".damping");
  }
  return out;
}

coupling::HullSet hullSet(const Scenario& sc, const Structure& structure) {
  if (structure.hulls.size() != sc.bodies.size())
    throw InputError("hulls", fmt::format("the structure has {} hulls, the scenario {} bodies: build it from this "
                                          "scenario (buildStructure)", structure.hulls.size(), sc.bodies.size()));
  coupling::HullSet hulls;
  for (size_t k = 0; k < sc.bodies.size(); ++k) hulls.add(sc.bodies[k].name, structure.hulls[k], sc.bodies[k].section);
  return hulls;
}

std::vector<double> dryModes(const Scenario& sc) {
  if (sc.bodies.empty()) throw InputError("bodies", "nwt modes: the scenario has no bodies");
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  buildStructure(sc, matter, forces);
  const SimTK::State s = system.realizeTopology();
  return bodies::calcDryModes(system, s);
}

}  // namespace nwt::app
