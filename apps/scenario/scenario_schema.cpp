// The scenario's schema: every key with its unit and note (kKeys), the dotted-path
// helpers built on it, and the spelling of values in messages.
#include "scenario_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

namespace nwt::app::detail {


// ---- schema: every leaf key (list index as '#'), its unit ("-" = dimensionless,
// "" = not a number) and a comment for the resolved YAML. Sections and the
// allowed children of each map are derived from this table; `bodies` is free-form.
const std::vector<KeyInfo> kKeys = {
    {"name", "", "names the output folder"},
    {"fluid.density", "kg/m^3", ""},
    {"fluid.gravity", "m/s^2", ""},
    {"tank.length", "m", ""},
    {"tank.depth", "m", ""},
    {"tank.bottom", "m", "[[x, depth], ...] piecewise-linear bottom, x from 0 to tank.length; omitted = flat at tank.depth (the depth at the wavemaker, then its first depth)"},
    {"wavemaker.type", "", "flap | piston | none"},
    {"wavemaker.hinge_height", "m", "above the bottom"},
    {"wavemaker.frequency", "Hz", ""},
    {"wavemaker.amplitude", "m", "at the still-water level"},
    {"wavemaker.wave_height", "m", "> 0: amplitude from Biesel"},
    {"wavemaker.ramp", "s", ""},
    {"wavemaker.stop", "s", ".inf = never"},
    {"wavemaker.signal", "", "regular | irregular | focused | file | bichromatic"},
    {"wavemaker.spectrum", "", "jonswap | pierson_moskowitz | file (irregular, focused)"},
    {"wavemaker.hs", "m", "significant wave height 4 sqrt(m0) (irregular)"},
    {"wavemaker.tp", "s", "peak period (irregular, focused)"},
    {"wavemaker.gamma", "-", "JONSWAP peak enhancement, in [1, 20]"},
    {"wavemaker.spectrum_file", "", "CSV f [Hz], S [m^2/Hz] (spectrum file)"},
    {"wavemaker.components", "-", "linear components, integer in [1, 100000]"},
    {"wavemaker.f_min", "Hz", "lowest band edge (default 0.5 / tp)"},
    {"wavemaker.f_max", "Hz", "highest band edge (default 3 / tp)"},
    {"wavemaker.seed", "-", "integer >= 0: the random phases (std::mt19937_64)"},
    {"wavemaker.random_amplitudes", "", "true: Rayleigh amplitudes; false: sqrt(2 S df)"},
    {"wavemaker.focus_x", "m", "where the focused group crests"},
    {"wavemaker.focus_t", "s", "when it crests"},
    {"wavemaker.crest", "m", "linear crest amplitude of the focused group"},
    {"wavemaker.file", "", "CSV t [s], stroke [m] or angle [rad] (signal file)"},
    {"wavemaker.frequencies", "Hz", "bichromatic: list of the components' frequencies"},
    {"wavemaker.amplitudes", "m", "bichromatic: list of their linear wave amplitudes"},
    {"wavemaker.order", "-", "1 | 2: second-order stroke correction (Schaeffer 1996; piston or flap)"},
    {"wavemaker.absorption", "", "zone | active | both: the absorbing zone (absorber.*), the paddle's active absorption, or both"},
    {"beach.enabled", "", ""},
    {"beach.length", "m", ""},
    {"beach.strength", "-", "nu_max / omega"},
    {"beach.left_length", "m", "damping zone at x = 0 too (wavemaker type none)"},
    {"absorber.start", "m", "paddle-side end x_a of the generating-absorbing zone, > 0"},
    {"absorber.length", "m", "length of the zone; 0 = none"},
    {"absorber.strength", "-", "nu_max / omega"},
    {"absorber.on", "s", "when the zone switches on; default after the ramp and the slowest front"},
    {"waves.breaking", "", "model | stop: a crest with B = u/c >= 0.85 is damped (Tian et al. eddy viscosity) or stops the run"},
    {"mesh.free_surface_spacing", "m", ""},
    {"mesh.body_spacing", "m", "initial free-surface spacing at the bodies' waterline points; 0 = off"},
    {"mesh.body_transition", "m", "distance over which body_spacing grows to free_surface_spacing"},
    {"mesh.wall_spacing", "m", ""},
    {"mesh.bottom_spacing", "m", ""},
    {"mesh.smoothing_every", "steps", "0 = off"},
    {"mesh.smoothing_points", "nodes", "the smoothing filter's width: 5 (Longuet-Higgins & Cokelet), 7, 9, 11, 13"},
    {"mesh.smoothing_taper", "nodes", "the smoothing's strength rises over this many nodes from a hull's contact; 0 = none"},
    {"mesh.smoothing_contact_nodes", "nodes", "within this many nodes of a hull's contact the filter blends to the 5-point one; 0 = none"},
    {"mesh.regrid_every", "steps", "free-surface regrid check every n steps; 0 = off (every step with regrid_ratio > 0)"},
    {"mesh.regrid_ratio", "-", "0 = regrid at every check; > 1: only where the spacing drifted beyond this ratio"},
    {"solver.linear", "", "auto | direct | iterative (GMRES on an earlier LU)"},
    {"solver.body_loads", "", "green_identity | pressure (how the hull loads are integrated)"},
    {"solver.tolerance", "-", "GMRES relative residual"},
    {"solver.max_iterations", "-", "GMRES iterations before a refactorisation"},
    {"time.dt", "s", "a step, or auto (the default): the largest stable step within time.dt_phase_error (docs/scenario.md)"},
    {"time.dt_phase_error", "rad", "time.dt: auto only: phase error per period at the wavemaker's highest frequency; default 1e-4"},
    {"time.end", "s", ""},
    {"time.integrator", "", "rk4 | abm4 (default abm4 with time.dt auto, else rk4)"},
    {"time.dphidt", "", "bvp | backward_difference"},
    {"time.corrector_reuse", "-", "abm4: the corrector solves on the predictor's matrices below this node displacement [chords]; 0 = off"},
    {"time.structure_substeps", "", "integer >= 1; > 1 needs abm4"},
    {"initial.type", "", "still | standing_wave | solitary_wave"},
    {"initial.amplitude", "m", ""},
    {"initial.mode", "-", ""},
    {"initial.x0", "m", ""},
    {"initial.statics", "", "true: start from the static equilibrium in still water (default when a body is free)"},
    {"bodies.#.name", "", "column prefix in bodies.csv"},
    {"bodies.#.shape", "", "circle | polygon"},
    {"bodies.#.radius", "m", "circle"},
    {"bodies.#.center", "m", "circle centre [x, y] in the body frame"},
    {"bodies.#.vertices", "m", "polygon [[x, y], ...] in the body frame, counter-clockwise"},
    {"bodies.#.nodes_per_segment", "-", "BEM nodes on each wetted segment (circle: on the arc)"},
    {"bodies.#.node_grading", "-", "polygon: exponent q of the node spacing toward the hull vertices, in [1, 3]; 1 = uniform"},
    {"bodies.#.green_water", "", "cut | stop: water over the deck edge or a thin run-up jet is cut off (an event), or stops the run"},
    {"bodies.#.jet_angle", "rad", "wedge angle below which a film thinner than the waterline spacing is a jet to cut; (0, pi/4]"},
    {"bodies.#.mass", "kg/m", "per unit width of the 2D tank"},
    {"bodies.#.inertia", "kg m^2/m", "about the centre of mass"},
    {"bodies.#.center_of_mass", "m", "[x, y] in the body frame"},
    {"bodies.#.position", "m", "[x, y] of the body frame origin in the tank at rest"},
    {"bodies.#.roll", "rad", "initial roll"},
    {"bodies.#.initial.dx", "m", "release offset"},
    {"bodies.#.initial.dy", "m", "release offset"},
    {"bodies.#.initial.droll", "rad", "release offset"},
    {"bodies.#.mooring.stiffness", "N/m", "soft horizontal mooring spring k, per metre of width; >= 0"},
    {"bodies.#.mooring.damping", "N s/m", "its dashpot c; >= 0"},
    {"bodies.#.mooring.point", "m", "[x, y] in the body frame where the line pulls; default [0, 0]"},
    {"bodies.#.damping.linear", "N s/m^2, N s/m^2, N m s/rad", "[sway, heave, roll] viscous damping on the centre of mass' velocity and the roll rate; >= 0"},
    {"bodies.#.damping.quadratic", "N s^2/m^3, N s^2/m^3, N m s^2/rad^2", "[sway, heave, roll] F = -q v |v|; >= 0"},
    {"bodies.#.damping.roll", "", "none | ikeda (roll terms from the section, added to the given ones)"},
    {"bodies.#.damping.bilge_radius", "m", "ikeda: round-bilge formula with this radius; default: a circle's radius, a polygon's sharp corners (barge formula)"},
    {"bodies.#.damping.frequency", "Hz", "ikeda: frequency of Kato's laminar friction; default: the lone hull's hydrostatic roll frequency"},
    {"bodies.#.damping.amplitude", "rad", "ikeda: roll amplitude of Kato's turbulent Reynolds number; default 0.1"},
    {"bodies.#.damping.viscosity", "m^2/s", "ikeda: kinematic viscosity of the water; default 1e-6"},
    {"bodies.#.motion.type", "", "free | fixed | heave | sway | roll"},
    {"bodies.#.motion.amplitude", "m or rad", "prescribed sine"},
    {"bodies.#.motion.frequency", "Hz", "prescribed sine"},
    {"bodies.#.motion.ramp", "s", "prescribed sine, quintic ramp"},
    {"bodies.#.motion.dofs", "", "free bodies: the free motions, a non-empty list of sway, heave, roll; default all"},
    {"bodies.#.motion.axis", "m", "rig: the axis point [x, y] in the body frame; default the centre of mass"},
    {"bodies.#.motion.rig_mass.sway", "kg/m", "rig: mass moving with the body in sway only; >= 0"},
    {"beams.#.name", "", "column prefix in joints.csv"},
    {"beams.#.from", "", "body name (the beam's root is welded to it)"},
    {"beams.#.to", "", "body name (welded to the last link)"},
    {"beams.#.from_point", "m", "[x, y] in the frame of `from`, on its section (within a quarter of its size)"},
    {"beams.#.to_point", "m", "[x, y] in the frame of `to`, on its section (within a quarter of its size)"},
    {"beams.#.links", "-", "number of rigid links, integer in [1, 10000]"},
    {"beams.#.link_mass", "kg/m", "per link"},
    {"beams.#.link_length", "m", "optional check: links x link_length = distance between the points"},
    {"beams.#.stiffness", "N m/rad", "rotational spring c of each joint"},
    {"beams.#.damping", "N m s", "rotational dashpot d of each joint"},
    {"beams.#.rigid", "", "true: weld every joint (rigid coupling)"},
    {"beams.#.wet_deck.offset", "m", "the cross-structure's underside below each link's axis (airgap.csv); >= 0"},
    {"beams.#.wet_deck.on_contact", "", "report | stop: a wet-deck contact is an event; stop ends the run (exit 3)"},
    {"gauges.#.name", "", ""},
    {"gauges.#.x", "m", ""},
    {"gauges.#.incident", "-", "true: record the paddle's linear incident wave at x, not the surface (an RAO reference)"},
    {"output.snapshot_every", "s", "0 = off"},
    {"output.output_every", "s", "0 = every step"},
    {"output.plots", "", ""},
    {"output.animation", "", "true: RUN/plots/tank.mp4 after the run (nwt animate), in the background"},
};


std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string::size_type a = 0, b;
  while ((b = s.find(sep, a)) != std::string::npos) parts.push_back(s.substr(a, b - a)), a = b + 1;
  parts.push_back(s.substr(a));
  return parts;
}
bool isIndex(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}
std::string parentOf(const std::string& p) {
  auto dot = p.rfind('.');
  return dot == std::string::npos ? "" : p.substr(0, dot);
}
std::string leafOf(const std::string& p) { return p.substr(p.rfind('.') + 1); }
/// "gauges.3.x" -> "gauges.#.x"
std::string normalize(const std::string& path) {
  std::string out;
  for (const auto& part : split(path, '.')) out += (out.empty() ? "" : ".") + (isIndex(part) ? "#" : part);
  return out;
}
std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

/// Every known path: the leaves of kKeys, all their prefixes, and `bodies`.
const std::vector<std::string>& knownPaths() {
  static const std::vector<std::string> paths = [] {
    std::vector<std::string> v = {"bodies", "beams"};
    for (const auto& k : kKeys)
      for (std::string p = k.path; !p.empty(); p = parentOf(p))
        if (std::find(v.begin(), v.end(), p) == v.end()) v.push_back(p);
    return v;
  }();
  return paths;
}
bool isKnown(const std::string& path) {
  const std::string n = normalize(path);
  return n == "bodies" || n.rfind("bodies.", 0) == 0 || n == "beams" || n.rfind("beams.", 0) == 0 ||
         std::find(knownPaths().begin(), knownPaths().end(), n) != knownPaths().end();
}
/// Allowed keys of the map at (normalized) `prefix`, "" = top level.
std::vector<std::string> childrenOf(const std::string& prefix) {
  std::vector<std::string> out;
  for (const auto& p : knownPaths())
    if (parentOf(p) == prefix && p != prefix) out.push_back(leafOf(p));
  return out;
}
const KeyInfo* info(const std::string& path) {
  const std::string n = normalize(path);
  for (const auto& k : kKeys)
    if (n == k.path) return &k;
  return nullptr;
}
std::string unitOf(const std::string& path) {
  const KeyInfo* k = info(path);
  return k ? k->unit : "";
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return row[b.size()];
}

/// The candidate nearest to `word`, or "" if none is near. Nearness: edit distance
/// of the whole dotted path, or of its last part (+2 if the parents differ), so
/// `density` at the top level finds `fluid.density`; a prefix (`freq`) counts as 1.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::size_t best = std::numeric_limits<std::size_t>::max();
  std::string pick;
  for (const auto& c : candidates) {
    std::size_t d = std::min(editDistance(word, c), editDistance(leafOf(word), leafOf(c)) +
                                                       (parentOf(word) == parentOf(c) ? 0 : 2));
    if (leafOf(word).size() >= 3 && leafOf(c).rfind(leafOf(word), 0) == 0) d = std::min<std::size_t>(d, 1);
    if (d < best) best = d, pick = c;
  }
  return best <= std::max<std::size_t>(2, leafOf(word).size() / 3) ? pick : "";
}

/// "; did you mean `tank.length`?" for the known path nearest to `path`, or "".
std::string didYouMean(const std::string& path) {
  std::string pick = nearest(normalize(path), knownPaths());
  if (pick.empty()) return "";
  for (const auto& part : split(path, '.'))  // put the list index back
    if (isIndex(part) && pick.find('#') != std::string::npos) pick.replace(pick.find('#'), 1, part);
  return fmt::format("; did you mean `{}`?", pick);
}

/// `v` as a person reads it in a message: 6 significant digits (1.025, not
/// 1.0250000000000004); YAML's spelling of infinity.
std::string str(double v) {
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  return fmt::format("{:.6g}", v);
}
std::string withUnit(const std::string& text, const std::string& unit) {
  return unit.empty() || unit == "-" ? text : text + " " + unit;
}
/// How a node reads in a message: its scalar text, or what it is.
std::string shown(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  if (n.IsMap()) return "(a map)";
  if (n.IsSequence()) return "(a list)";
  return "(empty)";
}
std::string expectNumber(const std::string& unit) {
  if (unit == "-") return "a number (dimensionless)";
  return "a number in " + unit;
}


YAML::Node nodeAt(const YAML::Node& root, const std::string& path) {
  YAML::Node cur = root;
  for (const auto& part : split(path, '.')) {
    YAML::Node next(YAML::NodeType::Undefined);
    if (isIndex(part) && cur.IsSequence() && part.size() <= 9 && std::stoul(part) < cur.size()) next = cur[std::stoul(part)];
    else if (cur.IsMap()) next = Reader::get(cur, part);
    if (!next.IsDefined()) break;
    cur.reset(next);
  }
  return cur;
}

YAML::Node scalar(double v) {  // the shortest text that reads back to v
  return YAML::Node(std::isinf(v) ? std::string(v > 0 ? ".inf" : "-.inf") : fmt::format("{}", v));
}

std::string besideScenario(const std::string& path, const std::string& origin) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  return (p.is_absolute() ? p : fs::absolute(fs::path(origin).parent_path() / p)).lexically_normal().string();
}

}  // namespace nwt::app::detail
