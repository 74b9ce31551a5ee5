// The structure sections of a scenario: bodies.* (hull sections, mass, motion,
// mooring), initial.statics and beams.*. The hulls' rules and their placement in the
// tank are bem's (HullSection, Tank); a beam's ends are checked on its hulls by
// HullSection::requireAttachment, the rule of bodies::addBeam.
#include <algorithm>

#include "nwt/bem/tank/tank.h"
#include "scenario_reader.h"

namespace nwt::app::detail {
namespace {

/// The pair [x, y] in m of node `n` (given) at `path`.
Eigen::Vector2d pointOf(const Reader& r, const YAML::Node& n, const std::string& path) {
  if (!n.IsSequence() || n.size() != 2 || !n[0].IsScalar() || !n[1].IsScalar()) r.wrongType(path, n, "a pair [x, y] in m");
  try {
    return Eigen::Vector2d(n[0].as<double>(), n[1].as<double>());
  } catch (const YAML::Exception&) {
    r.wrongType(path, n, "a pair of numbers [x, y] in m");
  }
}

/// The pair [x, y] in m at map[leaf of path], or `def` when it is not given.
Eigen::Vector2d readPoint(const Reader& r, const YAML::Node& map, const std::string& path, Eigen::Vector2d def) {
  const YAML::Node n = Reader::get(map, leafOf(path));
  return !n.IsDefined() || n.IsNull() ? def : pointOf(r, n, path);
}

/// The section of body `path`: a circle or a polygon (bem checks the geometry and
/// the node counts; its errors are located at the body's key).
bem::HullSection readHull(const Reader& r, const YAML::Node& item, const std::string& path) {
  const bem::HullSection def;
  const std::string shape = r.string(item, path + ".shape", std::string("polygon"));
  const int nodes = int(r.integer(item, path + ".nodes_per_segment", def.nodes_per_segment).v);
  const double grading = r.number(item, path + ".node_grading", def.node_grading).v;
  auto hull = [&](auto make) {  // HullSection's keys are relative: "radius", "vertices"
    try {
      return make();
    } catch (const InputError& e) {
      const std::string key = path + "." + e.key(), what = e.what();
      r.fail(key, nodeAt(item, e.key()),
             what.rfind(e.key(), 0) == 0 ? path + "." + what : fmt::format("{}: {}", key, what));
    }
  };
  bem::HullSection h;
  if (shape == "circle") {
    const double radius = r.number(item, path + ".radius", std::nullopt).v;
    const Eigen::Vector2d c = readPoint(r, item, path + ".center", {0, 0});
    h = hull([&] { return bem::HullSection::circle(radius, nodes, c); });
  } else if (shape == "polygon") {
    const YAML::Node v = Reader::get(item, "vertices");
    if (!v.IsDefined()) r.missing(path + ".vertices", item, "a list of [x, y] in m", " for a polygon");
    if (!v.IsSequence() || v.size() < 3) r.wrongType(path + ".vertices", v, "a list of >= 3 pairs [x, y] in m");
    std::vector<Eigen::Vector2d> pts;
    for (std::size_t j = 0; j < v.size(); ++j)
      pts.push_back(pointOf(r, v[j], fmt::format("{}.vertices.{}", path, j)));
    h = hull([&] { return bem::HullSection::polygon(pts, nodes); });
  } else {
    r.wrongType(path + ".shape", Reader::get(item, "shape"), "circle or polygon");
  }
  h.node_grading = grading;
  static const std::vector<std::pair<std::string, bem::HullSection::GreenWater>> kGreenWater = {
      {"cut", bem::HullSection::GreenWater::Cut}, {"stop", bem::HullSection::GreenWater::Stop}};
  h.green_water = r.choice(item, path + ".green_water", kGreenWater, def.green_water);
  h.jet_angle = r.number(item, path + ".jet_angle", def.jet_angle).v;  // Tank checks its range
  return h;
}

/// bodies.N.motion: free, fixed or a prescribed sine.
BodyMotionOptions readMotion(const Reader& r, const YAML::Node& item, const std::string& path) {
  using Type = BodyMotionOptions::Type;
  const YAML::Node motion = Reader::get(item, "motion");
  if (motion.IsDefined()) r.checkKeys(motion, path + ".motion");
  static const std::vector<std::pair<std::string, Type>> kTypes = {
      {"free", Type::Free}, {"fixed", Type::Fixed}, {"heave", Type::Heave}, {"sway", Type::Sway}, {"roll", Type::Roll}};
  BodyMotionOptions m;
  m.type = r.choice(motion, path + ".motion.type", kTypes, m.type);
  const bool prescribed = m.type != Type::Free && m.type != Type::Fixed;
  auto sine = [&](const char* key, double def) {
    return r.number(motion, path + ".motion." + key, prescribed ? std::nullopt : std::optional<double>(def));
  };
  m.amplitude = r.nonNegative(sine("amplitude", m.amplitude));
  m.frequency = r.positive(sine("frequency", m.frequency));
  m.ramp = r.nonNegative(r.number(motion, path + ".motion.ramp", m.ramp));
  readRig(r, motion, path, m);
  return m;
}

/// bodies.N.mooring: a soft line on a free body; both 0 is a mistake.
void readMooring(const Reader& r, const YAML::Node& item, const std::string& path, BodyOptions& b) {
  const YAML::Node moor = Reader::get(item, "mooring");
  if (!moor.IsDefined() || moor.IsNull()) return;
  if (!moor.IsMap()) r.wrongType(path + ".mooring", moor, "a map (stiffness, damping, point)");
  r.checkKeys(moor, path + ".mooring");
  auto& m = b.mooring;
  m.stiffness = r.nonNegative(r.number(moor, path + ".mooring.stiffness", m.stiffness));
  m.damping = r.nonNegative(r.number(moor, path + ".mooring.damping", m.damping));
  m.point_B = readPoint(r, moor, path + ".mooring.point", m.point_B);
  if (!m.enabled())
    r.fail(path + ".mooring", moor, fmt::format("{}.mooring: stiffness and damping are both 0 N/m, N s/m: "
                                                 "the mooring would do nothing (leave it out, or give a stiffness)", path));
  if (b.motion.type != BodyMotionOptions::Type::Free)
    r.fail(path + ".mooring", moor, fmt::format("{}.mooring: body `{}` is not free (motion.type); a mooring acts "
                                                 "on a free body only", path, b.name));
}

BodyOptions readBody(const Reader& r, const YAML::Node& item, const std::string& path, std::size_t i) {
  if (!item.IsMap()) r.wrongType(path, item, "a map (name, shape, mass, ...)");
  r.checkKeys(item, path);
  BodyOptions b;
  b.name = r.string(item, path + ".name", fmt::format("body{}", i));
  b.section = readHull(r, item, path);
  b.section.name = b.name;  // bem's messages name the hull
  b.motion = readMotion(r, item, path);
  // A fixed or prescribed body needs no mass properties (1 kg/m, 1 kg m^2/m).
  const std::optional<double> unit = b.motion.type == BodyMotionOptions::Type::Free ? std::nullopt : std::optional(1.0);
  b.mass = r.positive(r.number(item, path + ".mass", unit));
  b.inertia = r.positive(r.number(item, path + ".inertia", unit));
  b.com_B = readPoint(r, item, path + ".center_of_mass", b.com_B);
  b.position = readPoint(r, item, path + ".position", b.position);
  b.roll = r.number(item, path + ".roll", b.roll).v;
  const YAML::Node init = Reader::get(item, "initial");
  if (init.IsDefined()) r.checkKeys(init, path + ".initial");
  const Eigen::Vector3d rel = b.release;
  b.release = {r.number(init, path + ".initial.dx", rel(0)).v, r.number(init, path + ".initial.dy", rel(1)).v,
               r.number(init, path + ".initial.droll", rel(2)).v};
  readMooring(r, item, path, b);
  return b;
}

/// Beam `path`'s body `key` (from, to): the index of the body of that name.
int bodyIndex(const Reader& r, const YAML::Node& item, const std::string& path, const char* key, const Scenario& s) {
  const std::string n = r.string(item, path + "." + key, std::nullopt);
  for (std::size_t k = 0; k < s.bodies.size(); ++k)
    if (s.bodies[k].name == n) return int(k);
  r.wrongType(path + "." + key, Reader::get(item, key), "the name of a body in `bodies`");
}

/// The topology of beam `path`: two bodies, the carried one free and on no other beam.
void checkBeamBodies(const Reader& r, const YAML::Node& item, const std::string& path, const BeamSpec& b,
                     const Scenario& s, const std::vector<int>& carried) {
  const YAML::Node to = Reader::get(item, "to");
  const BodyOptions& body = s.bodies[b.to];
  if (b.from == b.to) r.fail(path + ".to", to, path + ".to: a beam needs two different bodies");
  if (carried[b.to] >= 0)
    r.fail(path + ".to", to, fmt::format("{}.to: body `{}` already hangs on beam {} (closed loops of beams are not "
                                         "supported)", path, body.name, carried[b.to]));
  if (body.motion.type != BodyMotionOptions::Type::Free)
    r.fail(path + ".to", to, fmt::format("{}.to: body `{}` is carried by the beam, so its motion must be free", path, body.name));
  if (body.motion.onRig())
    r.fail(path + ".to", to, fmt::format("{}.to: body `{}` is carried by the beam, so it cannot be on a rig as well "
                                         "(bodies.{}.motion.dofs, rig_mass)", path, body.name, b.to));
  if (s.statics && body.release != Eigen::Vector3d::Zero())
    r.fail(path + ".to", to,
           fmt::format("{}.to: body `{}` hangs on the beam, so with initial.statics its release offsets "
                       "(bodies.{}.initial) cannot move it alone: release the beam's root body",
                       path, body.name, b.to));
}

/// beams.N.wet_deck: the underside's offset below the links and what a contact does.
void readWetDeck(const Reader& r, const YAML::Node& item, const std::string& path, BeamSpec& b) {
  const YAML::Node deck = Reader::get(item, "wet_deck");
  if (!deck.IsDefined() || deck.IsNull()) return;
  if (!deck.IsMap()) r.wrongType(path + ".wet_deck", deck, "a map (offset, on_contact)");
  r.checkKeys(deck, path + ".wet_deck");
  b.wet_deck.offset = r.nonNegative(r.number(deck, path + ".wet_deck.offset", b.wet_deck.offset));
  static const std::vector<std::pair<std::string, bool>> kOnContact = {{"report", false}, {"stop", true}};
  b.wet_deck.stop_on_contact = r.choice(deck, path + ".wet_deck.on_contact", kOnContact, b.wet_deck.stop_on_contact);
}

BeamSpec readBeam(const Reader& r, const YAML::Node& item, const std::string& path, std::size_t i, const Scenario& s,
                  const std::vector<int>& carried) {
  if (!item.IsMap()) r.wrongType(path, item, "a map (name, from, to, links, ...)");
  r.checkKeys(item, path);
  BeamSpec b;
  b.name = r.string(item, path + ".name", fmt::format("beam{}", i));
  b.from = bodyIndex(r, item, path, "from", s);
  b.to = bodyIndex(r, item, path, "to", s);
  b.from_point = readPoint(r, item, path + ".from_point", b.from_point);
  b.to_point = readPoint(r, item, path + ".to_point", b.to_point);
  // The rule of bodies::addBeam (HullSection::requireAttachment): each end on its hull.
  auto onHull = [&](const char* key, int k, const Eigen::Vector2d& p_B) {
    const YAML::Node at = Reader::get(item, key);
    try {
      s.bodies[k].section.requireAttachment(p_B, fmt::format("beam `{}`: {}.{}", b.name, path, key), path + "." + key,
                                            "body `" + s.bodies[k].name + "`");
    } catch (const InputError& e) {
      r.fail(path + "." + key, at.IsDefined() ? at : item, e.what());
    }
  };
  onHull("from_point", b.from, b.from_point);
  onHull("to_point", b.to, b.to_point);
  const Num links = r.integer(item, path + ".links", b.links);
  // A Simbody body per link: 1e4 links is far beyond any beam (the seed: 7) and
  // keeps a typo from building a model of millions of bodies.
  r.check(links.v >= 1 && links.v <= 10000, links, "must be an integer in [1, 10000]");
  b.links = int(links.v);
  b.link_mass = r.positive(r.number(item, path + ".link_mass", b.link_mass));
  b.stiffness = r.nonNegative(r.number(item, path + ".stiffness", b.stiffness));
  b.damping = r.nonNegative(r.number(item, path + ".damping", b.damping));
  b.rigid = r.boolean(item, path + ".rigid", b.rigid);
  readWetDeck(r, item, path, b);
  checkBeamBodies(r, item, path, b, s, carried);
  // The beam is straight in the pose it is built in: its length follows from the end points.
  auto world = [&](int k, const Eigen::Vector2d& p_B) { return s.structurePose(k).toWorld(p_B); };
  const double dist = (world(b.to, b.to_point) - world(b.from, b.from_point)).norm();
  const Num given = r.number(item, path + ".link_length", b.link_length);
  if (given.given)
    r.check(std::abs(given.v * b.links - dist) < 1e-6 * std::max(1.0, dist), given,
            fmt::format("must equal the distance between the beam's end points on its bodies, {:.6g} m, over {} "
                        "links = {:.6g} m: the ends are not on their hulls",
                        dist, b.links, dist / b.links));
  if (!(dist > 0)) r.fail(path, item, path + ": the beam's end points coincide");
  b.link_length = dist / b.links;
  return b;
}

}  // namespace

void readBodies(const Reader& r, const YAML::Node& root, Scenario& s) {
  const YAML::Node bodies = Reader::get(root, "bodies");
  if (bodies.IsDefined() && !bodies.IsNull()) {
    if (!bodies.IsSequence()) r.wrongType("bodies", bodies, "a list of bodies");
    std::map<std::string, std::string> names;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const std::string path = fmt::format("bodies.{}", i);
      s.bodies.push_back(readBody(r, bodies[i], path, i));
      checkRigBody(r, bodies[i], path, s.bodies.back(), s.tank.tank);
      readDamping(r, bodies[i], path, s.bodies.back(), s.tank.fluid);
      r.unique(names, s.bodies.back().name, Reader::get(bodies[i], "name"), path + ".name");
    }
    // Placement: each body pierces the surface, none overlaps another, a wall or the bottom.
    r.library([&] { bem::Tank(s.tank, s.hullSections()).initialState(s.initialStates()); });
  }
  // Statics: default on when a body is free (docs/statics.md).
  const bool anyFree = std::any_of(s.bodies.begin(), s.bodies.end(),
                                   [](const BodyOptions& b) { return b.motion.type == BodyMotionOptions::Type::Free; });
  s.statics = r.boolean(Reader::get(root, "initial"), "initial.statics", anyFree);
}

void readBeams(const Reader& r, const YAML::Node& root, Scenario& s) {
  const YAML::Node beams = Reader::get(root, "beams");
  if (!beams.IsDefined() || beams.IsNull()) return;
  if (!beams.IsSequence()) r.wrongType("beams", beams, "a list of beams");
  std::vector<int> carried(s.bodies.size(), -1);
  for (std::size_t i = 0; i < beams.size(); ++i) {
    s.beams.push_back(readBeam(r, beams[i], fmt::format("beams.{}", i), i, s, carried));
    carried[s.beams.back().to] = int(i);
  }
  // The beams must hang off a body that is not itself further down the same chain.
  for (std::size_t i = 0; i < s.beams.size(); ++i)
    for (int k = s.beams[i].from, hops = 0; carried[k] >= 0; k = s.beams[carried[k]].from)
      if (++hops > int(s.beams.size())) r.fail("beams", beams, "beams: the beams form a closed loop (not supported)");
}

}  // namespace nwt::app::detail
