// bodies.N.motion's rig keys (docs/scenario.md, bodies/rig.h): a free body with some of
// its motions held, as on a model-test rig: motion.dofs, motion.axis and
// motion.rig_mass.sway; and the rules that tie them to the rest of the body (release
// offsets on held motions, the axis point in the tank).
#include <algorithm>

#include "scenario_reader.h"

namespace nwt::app::detail {
namespace {

const std::vector<std::string> kDofs = {"sway", "heave", "roll"};

/// A list as written, "[a, b]" (its scalars; what else it holds as shown() reads it).
std::string listText(const YAML::Node& n) {
  if (!n.IsSequence()) return shown(n);
  std::vector<std::string> v;
  for (const auto& e : n) v.push_back(e.IsScalar() ? e.Scalar() : shown(e));
  return "[" + join(v, ", ") + "]";
}

/// motion.dofs: a non-empty list of distinct motion names.
void readDofs(const Reader& r, const YAML::Node& dofs, const std::string& key, BodyMotionOptions::Rig& rig) {
  if (!dofs.IsSequence() || dofs.size() == 0)
    r.fail(key, dofs, fmt::format("{} = {}: expected a non-empty list of sway, heave, roll (the free motions; default "
                                  "all three)", key, listText(dofs)));
  bool on[3] = {false, false, false};
  for (std::size_t j = 0; j < dofs.size(); ++j) {
    const std::string at = fmt::format("{}.{}", key, j);
    const YAML::Node n = dofs[j];
    const auto it = n.IsScalar() ? std::find(kDofs.begin(), kDofs.end(), n.Scalar()) : kDofs.end();
    if (it == kDofs.end()) {
      const std::string near = n.IsScalar() ? nearest(n.Scalar(), kDofs) : "";
      r.wrongType(at, n, "one of sway, heave, roll" + (near.empty() ? "" : fmt::format("; did you mean `{}`?", near)));
    }
    bool& flag = on[it - kDofs.begin()];
    if (flag) r.wrongType(at, n, fmt::format("a motion not listed before in {} (`{}` is there twice)", key, *it));
    flag = true;
  }
  rig.sway = on[0], rig.heave = on[1], rig.roll = on[2];
}

}  // namespace

void readRig(const Reader& r, const YAML::Node& motion, const std::string& path, BodyMotionOptions& m) {
  const std::string base = path + ".motion";
  const YAML::Node dofs = Reader::get(motion, "dofs"), axis = Reader::get(motion, "axis"),
                   mass = Reader::get(motion, "rig_mass");
  const bool free = m.type == BodyMotionOptions::Type::Free;
  for (const auto& [key, node] : {std::pair{"dofs", dofs}, {"axis", axis}, {"rig_mass", mass}})
    if (node.IsDefined() && !free)
      r.fail(base + "." + key, node, fmt::format("{}.{}: only for motion.type free (the body's motion is `{}`)", base,
                                                  key, Reader::get(motion, "type").Scalar()));
  if (dofs.IsDefined()) readDofs(r, dofs, base + ".dofs", m.rig);
  if (mass.IsDefined()) {
    if (!mass.IsMap()) r.wrongType(base + ".rig_mass", mass, "a map {sway: M} in kg/m");
    r.checkKeys(mass, base + ".rig_mass");
    const Num M = r.number(mass, base + ".rig_mass.sway", 0.0);
    m.rig.sway_mass = r.nonNegative(M);
    r.check(m.rig.sway || M.v == 0, M, "sway is held (motion.dofs), so the rig mass cannot move");
  }
  if (axis.IsDefined()) {
    Eigen::Vector2d a;
    const bool pair = axis.IsSequence() && axis.size() == 2 && axis[0].IsScalar() && axis[1].IsScalar();
    for (int i = 0; i < 2; ++i)
      if (!pair || !YAML::convert<double>::decode(axis[i], a[i]) || !std::isfinite(a[i]))
        r.fail(base + ".axis", axis, fmt::format("{}.axis = {} m: expected a pair of finite numbers [x, y] in m (the "
                                                 "rig's axis point in the body frame)", base, listText(axis)));
    m.rig.axis_B = a;
    if (!m.onRig())
      r.fail(base + ".axis", axis, fmt::format("{}.axis = [{}, {}] m: the body is on no rig (every motion free, no "
                                               "rig_mass), so an axis would do nothing", base, str(a.x()), str(a.y())));
  }
}

void checkRigBody(const Reader& r, const YAML::Node& item, const std::string& path, const BodyOptions& b,
                  const bem::TankGeometryOptions& tank) {
  if (!b.motion.onRig()) return;
  // A held motion takes no release offset.
  const YAML::Node init = Reader::get(item, "initial");
  const bool free[3] = {b.motion.rig.sway, b.motion.rig.heave, b.motion.rig.roll};
  const char* keys[3] = {"dx", "dy", "droll"};
  for (int i = 0; i < 3; ++i) {
    const Num d = r.number(init, fmt::format("{}.initial.{}", path, keys[i]), 0.0);
    r.check(free[i] || d.v == 0, d, fmt::format("{} is held by the rig ({}.motion.dofs)", kDofs[i], path));
  }
  // The axis point at rest lies in the tank: between the walls, above the bottom.
  const Eigen::Vector2d a_B = b.motion.rig.axis_B.value_or(b.com_B), a = b.restState().toWorld(a_B);
  double depth = tank.depth;
  for (std::size_t i = 1; i < tank.bottom.size(); ++i)
    if (a.x() <= tank.bottom[i].x) {
      const auto &p = tank.bottom[i - 1], &q = tank.bottom[i];
      depth = p.depth + (q.depth - p.depth) * (a.x() - p.x) / (q.x - p.x);
      break;
    }
  if (a.x() < 0 || a.x() > tank.length || a.y() <= -depth) {
    const YAML::Node at = Reader::get(Reader::get(item, "motion"), "axis");
    r.fail(path + ".motion.axis", at.IsDefined() ? at : item,
           fmt::format("{}.motion.axis = [{}, {}] m{}: the rig's axis point is at ({}, {}) m in the tank at rest, "
                       "outside it (x in [0, {}] m, above the bottom at y = {} m)",
                       path, str(a_B.x()), str(a_B.y()), b.motion.rig.axis_B ? "" : " (the centre of mass)", str(a.x()),
                       str(a.y()), str(tank.length), str(-depth)));
  }
}

}  // namespace nwt::app::detail
