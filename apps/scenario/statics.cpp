#include "nwt/scenario/statics.h"

#include <fmt/format.h>

#include <cmath>

#include "nwt/bem/error.h"

namespace nwt::app {

namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;
}

coupling::StaticsResult solveScenarioStatics(const Scenario& sc, const SimTK::MultibodySystem& system,
                                             SimTK::State& state, const Structure& structure) {
  std::vector<coupling::StaticsHull> hulls;
  for (size_t k = 0; k < sc.bodies.size(); ++k)
    hulls.push_back({structure.hulls[k], sc.bodies[k].section, sc.bodies[k].name, sc.bodies[k].restState()});
  coupling::StaticsOptions o;
  o.density = sc.tank.fluid.density;
  o.gravity = sc.tank.fluid.gravity;
  coupling::StaticsResult r;
  try {
    r = coupling::solveStatics(system, state, hulls, o);
  } catch (const InputError& e) {
    throw InputError(e.key(), fmt::format("{}: {}", sc.path, e.what()));
  }
  // Release offsets on the free root bodies (the loader rejects them on carried ones).
  for (size_t k = 0; k < sc.bodies.size(); ++k) {
    const SimTK::MobilizedBody& b = structure.hulls[k];
    if (sc.bodies[k].release == Eigen::Vector3d::Zero() || b.hasMotion() ||
        !SimTK::MobilizedBody::Planar::isInstanceOf(b) || !b.getParentMobilizedBody().isGround())
      continue;
    const Eigen::Vector3d& d = sc.bodies[k].release;
    const int q0 = b.getFirstQIndex(state);
    state.updQ()[q0] += d(2);  // Planar q = [theta, x, y]
    state.updQ()[q0 + 1] += d(0);
    state.updQ()[q0 + 2] += d(1);
  }
  // On a rig: dx, dy move the axis point along its free translations, droll turns about it.
  for (size_t i = 0; i < structure.rigs.size(); ++i) {
    const int k = structure.rig_bodies[i];
    const Eigen::Vector3d& d = sc.bodies[k].release;
    bodies::addRigOffsets(state, structure.rigs[i], SimTK::Vec3(d(0), d(1), d(2)), fmt::format("bodies.{}.initial", k));
  }
  system.realize(state, SimTK::Stage::Position);
  return r;
}

coupling::StaticsResult solveScenarioStatics(const Scenario& sc) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const Structure structure = buildStructure(sc, matter, forces);
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, sc.tank.fluid.gravity);
  SimTK::State s = system.realizeTopology();
  return solveScenarioStatics(sc, system, s, structure);
}

nlohmann::json staticsJson(const coupling::StaticsResult& r) {
  nlohmann::json j = {{"iterations", r.iterations},
                      {"evaluations", r.evaluations},
                      {"residual", r.residual},
                      {"free_coordinates", r.free_coordinates},
                      {"min_stiffness", r.min_stiffness},
                      {"wall_s", r.wall_s}};
  j["bodies"] = nlohmann::json::object();
  for (const auto& b : r.bodies)
    j["bodies"][b.name] = {{"draft_m", b.draft},
                           {"heel_deg", b.heel * kDeg},
                           {"x_m", b.pose.p_WB.x()},
                           {"y_m", b.pose.p_WB.y()},
                           {"offset", {{"dx_m", b.offset(0)}, {"dy_m", b.offset(1)}, {"droll_deg", b.offset(2) * kDeg}}}};
  return j;
}

std::string staticsReport(const coupling::StaticsResult& r) {
  std::string s = fmt::format("  statics    equilibrium in still water: {} Newton iterations, {} hydrostatic evaluations, "
                              "residual |f|/(W, W L) = {:.1e}, {} free coordinates (sway held), {:.1f} ms\n",
                              r.iterations, r.evaluations, r.residual, r.free_coordinates, 1e3 * r.wall_s);
  for (const auto& b : r.bodies)
    s += fmt::format("  statics    {:<8} draft {:.5f} m, heel {:+.4f} deg, offset from the given pose dx {:+.2e} m, "
                     "dy {:+.5f} m, droll {:+.4f} deg\n",
                     b.name, b.draft, b.heel * kDeg, b.offset(0), b.offset(1), b.offset(2) * kDeg);
  return s;
}

}  // namespace nwt::app
