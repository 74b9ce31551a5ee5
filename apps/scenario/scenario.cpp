// Scenario loading: YAML -> --set overrides -> validation -> TankOptions + resolved tree.
#include "nwt/scenario/scenario.h"

#include "nwt/bem/tank.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/csv_table.h"
#include "nwt/bem/error.h"
#include "nwt/bem/wave_spectrum.h"
#include "nwt/bem/wavemaker.h"

namespace nwt::app {
namespace {

using bem::WavemakerType;
namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- schema: every leaf key (list index as '#'), its unit ("-" = dimensionless,
// "" = not a number) and a comment for the resolved YAML. Sections and the
// allowed children of each map are derived from this table; `bodies` is free-form.
struct KeyInfo {
  const char* path;
  const char* unit;
  const char* note;
};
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
    {"beach.enabled", "", ""},
    {"beach.length", "m", ""},
    {"beach.strength", "-", "nu_max / omega"},
    {"beach.left_length", "m", "damping zone at x = 0 too (wavemaker type none)"},
    {"absorber.start", "m", "paddle-side end x_a of the generating-absorbing zone, > 0"},
    {"absorber.length", "m", "length of the zone; 0 = none"},
    {"absorber.strength", "-", "nu_max / omega"},
    {"absorber.on", "s", "when the zone switches on; default after the ramp and the slowest front"},
    {"mesh.free_surface_spacing", "m", ""},
    {"mesh.body_spacing", "m", "initial free-surface spacing at the bodies' waterline points; 0 = off"},
    {"mesh.body_transition", "m", "distance over which body_spacing grows to free_surface_spacing"},
    {"mesh.wall_spacing", "m", ""},
    {"mesh.bottom_spacing", "m", ""},
    {"mesh.smoothing_every", "steps", "0 = off"},
    {"mesh.regrid_every", "steps", "free-surface regrid check every n steps; 0 = off (every step with regrid_ratio > 0)"},
    {"mesh.regrid_ratio", "-", "0 = regrid at every check; > 1: only where the spacing drifted beyond this ratio"},
    {"solver.linear", "", "auto | direct | iterative (GMRES on an earlier LU)"},
    {"solver.body_loads", "", "green_identity | pressure (how the hull loads are integrated)"},
    {"solver.tolerance", "-", "GMRES relative residual"},
    {"solver.max_iterations", "-", "GMRES iterations before a refactorisation"},
    {"time.dt", "s", ""},
    {"time.end", "s", ""},
    {"time.integrator", "", "rk4 | abm4"},
    {"time.dphidt", "", "bvp | backward_difference"},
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
    {"bodies.#.motion.type", "", "free | fixed | heave | sway | roll"},
    {"bodies.#.motion.amplitude", "m or rad", "prescribed sine"},
    {"bodies.#.motion.frequency", "Hz", "prescribed sine"},
    {"bodies.#.motion.ramp", "s", "prescribed sine, quintic ramp"},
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
    {"gauges.#.name", "", ""},
    {"gauges.#.x", "m", ""},
    {"gauges.#.incident", "-", "true: record the paddle's linear incident wave at x, not the surface (an RAO reference)"},
    {"output.snapshot_every", "s", "0 = off"},
    {"output.output_every", "s", "0 = every step"},
    {"output.plots", "", ""},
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

/// A number read from the tree, with where it came from (for messages).
struct Num {
  double v = 0.0;
  YAML::Node node;  ///< undefined when the default was used
  std::string path;
  bool given = false;
};

/// Typed, located access to the (already overridden) tree. `sets` maps a dotted
/// path to the `KEY=VALUE` text that wrote it, so messages name `--set` as origin.
class Reader {
 public:
  Reader(std::string file, std::map<std::string, std::string> sets)
      : file_(std::move(file)), sets_(std::move(sets)) {}

  std::string origin(const std::string& path, const YAML::Node& node) const {
    for (std::string p = path; !p.empty(); p = parentOf(p)) {
      auto it = sets_.find(p);
      if (it != sets_.end()) return fmt::format("{} (--set {})", file_, it->second);
    }
    if (node.IsDefined() && node.Mark().line >= 0)
      return fmt::format("{}:{}:{}", file_, node.Mark().line + 1, node.Mark().column + 1);
    return file_;
  }
  [[noreturn]] void fail(const std::string& path, const YAML::Node& at, const std::string& msg) const {
    throw InputError(path, origin(path, at) + ": " + msg);
  }
  /// Throws "<path> = <value>: expected <want>", located at the value (at the key if it is empty).
  [[noreturn]] void wrongType(const std::string& path, const YAML::Node& n, const std::string& want,
                              const YAML::Node& map = YAML::Node()) const {
    YAML::Node at = n;
    if (n.IsNull() && map.IsMap())
      for (const auto& kv : map)
        if (kv.first.Scalar() == leafOf(path)) at.reset(kv.first);
    fail(path, at, fmt::format("{} = {}: expected {}", path, shown(n), want));
  }
  [[noreturn]] void missing(const std::string& path, const YAML::Node& parent, const std::string& want,
                            const std::string& why = "") const {
    fail(path, parent, fmt::format("missing required key `{}` ({}){}", path, want, why));
  }
  /// Throws "<path> = <value> <unit>: <expected>" unless `ok`.
  void check(bool ok, const Num& n, const std::string& expected) const {
    if (ok) return;
    const std::string unit = unitOf(n.path);
    fail(n.path, n.node,
         fmt::format("{} = {}: {}", n.path, withUnit(n.given ? n.node.Scalar() : str(n.v), unit), expected));
  }

  /// map[key], or a valid undefined node (yaml-cpp's missing-key node throws on use).
  static YAML::Node get(const YAML::Node& map, const std::string& key) {
    if (map.IsMap())
      if (const YAML::Node n = static_cast<const YAML::Node&>(map)[key]; n.IsDefined()) return n;
    return YAML::Node(YAML::NodeType::Undefined);
  }

  /// Number at `path` (its last part is looked up in `map`); `def` empty = required.
  Num number(const YAML::Node& map, const std::string& path, std::optional<double> def,
             bool allow_inf = false) const {
    Num n{def.value_or(0.0), get(map, leafOf(path)), path, false};
    const std::string expected = expectNumber(unitOf(path)) + (allow_inf ? " or .inf" : "");
    if (!n.node.IsDefined()) {
      if (!def) missing(path, map, expected);
      return n;
    }
    n.given = true;
    if (!n.node.IsScalar() || !YAML::convert<double>::decode(n.node, n.v) || std::isnan(n.v))
      wrongType(path, n.node, expected, map);
    if (std::isinf(n.v) && !allow_inf) wrongType(path, n.node, "a finite " + expected.substr(2));
    return n;
  }
  Num integer(const YAML::Node& map, const std::string& path, int def) const {
    Num n{double(def), get(map, leafOf(path)), path, false};
    if (!n.node.IsDefined()) return n;
    n.given = true;
    int v = 0;
    if (!n.node.IsScalar() || !YAML::convert<int>::decode(n.node, v))
      wrongType(path, n.node, unitOf(path) == "-" ? "an integer" : "an integer number of " + unitOf(path), map);
    n.v = v;
    return n;
  }
  bool boolean(const YAML::Node& map, const std::string& path, bool def) const {
    const YAML::Node n = get(map, leafOf(path));
    bool v = def;
    if (n.IsDefined() && (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)))
      wrongType(path, n, "true or false", map);
    return v;
  }
  /// String at `path`; `def` empty = required.
  std::string string(const YAML::Node& map, const std::string& path,
                     std::optional<std::string> def) const {
    const YAML::Node n = get(map, leafOf(path));
    if (!n.IsDefined()) {
      if (!def) missing(path, map, "a text");
      return *def;
    }
    if (!n.IsScalar() || n.Scalar().empty()) wrongType(path, n, "a non-empty text", map);
    return n.Scalar();
  }
  template <class E>
  E choice(const YAML::Node& map, const std::string& path,
           const std::vector<std::pair<std::string, E>>& options, E def) const {
    const YAML::Node n = get(map, leafOf(path));
    if (!n.IsDefined()) return def;
    std::vector<std::string> names;
    for (const auto& [name, value] : options) {
      if (n.IsScalar() && n.Scalar() == name) return value;
      names.push_back(name);
    }
    const std::string near = n.IsScalar() ? nearest(n.Scalar(), names) : "";
    const std::string hint = near.empty() ? "" : fmt::format("; did you mean `{}`?", near);
    wrongType(path, n, "one of " + join(names, ", ") + hint, map);
  }

  /// Throws on a key the schema does not know, or a key given twice.
  void checkKeys(const YAML::Node& map, const std::string& path) const {
    if (!map.IsDefined() || map.IsNull()) return;
    const auto allowed = childrenOf(normalize(path));
    if (!map.IsMap()) wrongType(path, map, "a map of keys (" + join(allowed, ", ") + ")");
    std::map<std::string, int> seen;
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      const std::string full = path.empty() ? key : path + "." + key;
      if (!seen.emplace(key, kv.first.Mark().line + 1).second)
        fail(full, kv.first, fmt::format("duplicate key `{}` (first at line {})", full, seen[key]));
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        fail(full, kv.first, fmt::format("unknown key `{}`{}", full, didYouMean(full)));
    }
  }

 private:
  std::string file_;
  std::map<std::string, std::string> sets_;
};

/// Applies one `KEY=VALUE` override to `root`; records in `origins` the path it
/// wrote and every map it had to create.
void applySet(YAML::Node root, const std::string& set, std::map<std::string, std::string>& origins) {
  const auto eq = set.find('=');
  const std::string key = eq == std::string::npos ? set : set.substr(0, eq);
  const auto parts = split(key, '.');
  if (eq == std::string::npos || key.empty() ||
      std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); }))
    throw InputError(key, fmt::format("--set {}: expected KEY=VALUE with a dotted KEY, e.g. "
                                      "--set wavemaker.frequency=0.9",
                                      set));
  if (!isKnown(key))
    throw InputError(key, fmt::format("--set {}: unknown key `{}`{}", set, key, didYouMean(key)));
  YAML::Node value;
  try {
    value = YAML::Load(set.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw InputError(key, fmt::format("--set {}: the value is not valid YAML: {}", set, e.msg));
  }
  YAML::Node cur = root;
  std::string prefix;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    const bool last = i + 1 == parts.size();
    prefix += (prefix.empty() ? "" : ".") + p;
    if (isIndex(p)) {
      if (!cur.IsSequence())
        throw InputError(key, fmt::format("--set {}: `{}` is not a list", set, parentOf(prefix)));
      // At most 9 digits: std::stoul throws std::out_of_range beyond unsigned long.
      const std::size_t idx = p.size() <= 9 ? std::stoul(p) : cur.size();
      if (idx >= cur.size())
        throw InputError(key, fmt::format("--set {}: index {} is beyond the list `{}` of {} entries",
                                          set, p, parentOf(prefix), cur.size()));
      if (last) cur[idx] = value;
      else cur.reset(cur[idx]);
    } else {
      if (cur.IsDefined() && !cur.IsMap() && !cur.IsNull())
        throw InputError(key, fmt::format("--set {}: `{}` is not a map", set,
                                          prefix == p ? "the scenario" : parentOf(prefix)));
      const YAML::Node& ccur = cur;
      if (!last && !ccur[p]) origins[prefix] = set;
      if (last) cur[p] = value;
      else cur.reset(cur[p]);
    }
  }
  origins[key] = set;
}

/// A number in the resolved tree: its shortest round-trip text.
YAML::Node scalar(double v) {  // the shortest text that reads back to v
  return YAML::Node(std::isinf(v) ? std::string(v > 0 ? ".inf" : "-.inf") : fmt::format("{}", v));
}

template <class E>
std::string nameOf(const std::vector<std::pair<std::string, E>>& options, E e) {
  for (const auto& [name, value] : options)
    if (value == e) return name;
  return "";
}

const std::vector<std::pair<std::string, WavemakerType>> kWavemakers = {
    {"flap", WavemakerType::Flap}, {"piston", WavemakerType::Piston}, {"none", WavemakerType::None}};
const std::vector<std::pair<std::string, bem::WaveSignal>> kSignals = {
    {"regular", bem::WaveSignal::Regular}, {"irregular", bem::WaveSignal::Irregular},
    {"focused", bem::WaveSignal::Focused}, {"file", bem::WaveSignal::File},
    {"bichromatic", bem::WaveSignal::Bichromatic}};
const std::vector<std::pair<std::string, bem::SpectrumType>> kSpectra = {
    {"jonswap", bem::SpectrumType::Jonswap}, {"pierson_moskowitz", bem::SpectrumType::PiersonMoskowitz},
    {"file", bem::SpectrumType::Table}};
const std::vector<std::pair<std::string, bem::Integrator>> kIntegrators = {
    {"rk4", bem::Integrator::RK4}, {"abm4", bem::Integrator::ABM4}};
const std::vector<std::pair<std::string, bem::LinearSolver>> kLinearSolvers = {
    {"auto", bem::LinearSolver::Auto}, {"direct", bem::LinearSolver::Direct},
    {"iterative", bem::LinearSolver::Iterative}};
const std::vector<std::pair<std::string, bem::BodyLoadsMethod>> kBodyLoads = {
    {"green_identity", bem::BodyLoadsMethod::GreenIdentity}, {"pressure", bem::BodyLoadsMethod::PressureIntegral}};
const std::vector<std::pair<std::string, bem::DphiDtMethod>> kDphiDt = {
    {"bvp", bem::DphiDtMethod::BoundaryValueProblem},
    {"backward_difference", bem::DphiDtMethod::BackwardDifference}};
const std::vector<std::pair<std::string, bem::InitialSurface>> kInitial = {
    {"still", bem::InitialSurface::Still},
    {"standing_wave", bem::InitialSurface::StandingWave},
    {"solitary_wave", bem::InitialSurface::SolitaryWave}};

/// Free-surface resolution advice for a wave of length `lambda` [m].
void adviseResolution(Scenario& s, double lambda, const char* what) {
  const double spacing = s.tank.mesh.free_surface_spacing;
  if (spacing * 10.0 > lambda)
    s.warnings.push_back(fmt::format(
        "free surface: {:.3g} nodes per wavelength (lambda = {:.3g} m{}, spacing {} m); at least 10 advised",
        lambda / spacing, lambda, what, str(spacing)));
}

/// The keys of a signal other than regular (a regular scenario's tree stays as before).
void addSignalKeys(YAML::Node wm, const Scenario& s) {
  const auto& w = s.tank.wavemaker;
  using bem::WaveSignal;
  if (w.signal == WaveSignal::Regular) return;
  wm["signal"] = nameOf(kSignals, w.signal);
  if (w.signal == WaveSignal::File) {
    wm["file"] = w.table.source;
    return;
  }
  if (w.signal == WaveSignal::Bichromatic) {
    for (const double f : w.frequencies) wm["frequencies"].push_back(scalar(f));
    for (const double a : w.amplitudes) wm["amplitudes"].push_back(scalar(a));
    return;
  }
  const auto& sp = w.spectrum;
  wm["spectrum"] = nameOf(kSpectra, sp.type);
  if (sp.type == bem::SpectrumType::Table) wm["spectrum_file"] = sp.source;
  if (sp.type != bem::SpectrumType::Table && w.signal == WaveSignal::Irregular) wm["hs"] = scalar(sp.hs);
  wm["tp"] = scalar(sp.tp);
  if (sp.type == bem::SpectrumType::Jonswap) wm["gamma"] = scalar(sp.gamma);
  wm["components"] = w.components;
  wm["f_min"] = scalar(w.f_min);
  wm["f_max"] = scalar(w.f_max);
  if (w.signal == WaveSignal::Irregular) {
    wm["seed"] = static_cast<long long>(w.seed);
    wm["random_amplitudes"] = w.random_amplitudes;
  } else {
    wm["focus_x"] = scalar(w.focus_x);
    wm["focus_t"] = scalar(w.focus_t);
    wm["crest"] = scalar(w.crest);
  }
}

YAML::Node buildResolved(const Scenario& s, const YAML::Node& bodies, const YAML::Node& beams) {
  const auto& o = s.tank;
  const auto& w = o.wavemaker;
  YAML::Node r(YAML::NodeType::Map);
  r["name"] = s.name;
  r["fluid"]["density"] = scalar(o.fluid.density);
  r["fluid"]["gravity"] = scalar(o.fluid.gravity);
  r["tank"]["length"] = scalar(o.tank.length);
  r["tank"]["depth"] = scalar(o.tank.depth);
  if (!o.tank.bottom.empty()) {
    YAML::Node b(YAML::NodeType::Sequence);
    for (const auto& p : o.tank.bottom) {
      YAML::Node pt(YAML::NodeType::Sequence);
      pt.push_back(scalar(p.x));
      pt.push_back(scalar(p.depth));
      b.push_back(pt);
    }
    r["tank"]["bottom"] = b;
  }
  r["wavemaker"]["type"] = nameOf(kWavemakers, w.type);
  r["wavemaker"]["hinge_height"] = scalar(w.hinge_height);
  r["wavemaker"]["frequency"] = scalar(w.frequency);
  r["wavemaker"]["amplitude"] = scalar(w.wave_height > 0 ? 0.0 : w.amplitude);
  r["wavemaker"]["wave_height"] = scalar(w.wave_height);
  r["wavemaker"]["ramp"] = scalar(w.ramp);
  r["wavemaker"]["stop"] = scalar(w.stop);
  addSignalKeys(r["wavemaker"], s);
  if (w.order != 1) r["wavemaker"]["order"] = w.order;  // order 1 trees stay as before
  r["beach"]["enabled"] = o.beach.enabled;
  r["beach"]["length"] = scalar(o.beach.length);
  r["beach"]["strength"] = scalar(o.beach.strength);
  r["beach"]["left_length"] = scalar(o.beach.left_length);
  if (o.absorber.enabled()) {
    r["absorber"]["start"] = scalar(o.absorber.start);
    r["absorber"]["length"] = scalar(o.absorber.length);
    r["absorber"]["strength"] = scalar(o.absorber.strength);
    if (!std::isnan(o.absorber.on)) r["absorber"]["on"] = scalar(o.absorber.on);
  }
  r["mesh"]["free_surface_spacing"] = scalar(o.mesh.free_surface_spacing);
  r["mesh"]["wall_spacing"] = scalar(o.mesh.wall_spacing);
  r["mesh"]["bottom_spacing"] = scalar(o.mesh.bottom_spacing);
  r["mesh"]["body_spacing"] = scalar(o.mesh.body_spacing);
  r["mesh"]["body_transition"] = scalar(o.mesh.body_transition);
  r["mesh"]["smoothing_every"] = o.mesh.smoothing_every;
  r["mesh"]["regrid_every"] = o.mesh.regrid_every;
  r["mesh"]["regrid_ratio"] = scalar(o.mesh.regrid_ratio);
  r["solver"]["linear"] = nameOf(kLinearSolvers, o.solver.linear);
  r["solver"]["body_loads"] = nameOf(kBodyLoads, o.solver.body_loads);
  r["solver"]["tolerance"] = scalar(o.solver.tolerance);
  r["solver"]["max_iterations"] = o.solver.max_iterations;
  r["time"]["dt"] = scalar(o.time.dt);
  r["time"]["end"] = scalar(o.time.end);
  r["time"]["integrator"] = nameOf(kIntegrators, o.time.integrator);
  r["time"]["dphidt"] = nameOf(kDphiDt, o.time.dphidt);
  r["time"]["structure_substeps"] = o.time.structure_substeps;
  r["initial"]["type"] = nameOf(kInitial, o.initial.type);
  r["initial"]["amplitude"] = scalar(o.initial.amplitude);
  r["initial"]["mode"] = o.initial.mode;
  r["initial"]["x0"] = scalar(o.initial.x0);
  r["initial"]["statics"] = s.statics;
  r["gauges"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& g : o.gauges) {
    YAML::Node item;
    item["name"] = g.name;
    item["x"] = scalar(g.x);
    if (g.incident) item["incident"] = true;
    r["gauges"].push_back(item);
  }
  r["output"]["snapshot_every"] = scalar(s.output.snapshot_every);
  r["output"]["output_every"] = scalar(s.output.output_every);
  r["output"]["plots"] = s.output.plots;
  if (bodies.IsDefined()) r["bodies"] = YAML::Clone(bodies);
  if (beams.IsDefined()) r["beams"] = YAML::Clone(beams);
  return r;
}

/// The node at dotted `path` in `root` ("tank.bottom.2"), or its deepest defined
/// ancestor: where a message about that path points.
YAML::Node nodeAt(const YAML::Node& root, const std::string& path) {
  YAML::Node cur = root;
  for (const auto& part : split(path, '.')) {
    YAML::Node next(YAML::NodeType::Undefined);
    if (isIndex(part) && cur.IsSequence() && std::stoul(part) < cur.size()) next = cur[std::stoul(part)];
    else if (cur.IsMap()) next = Reader::get(cur, part);
    if (!next.IsDefined()) break;
    cur.reset(next);
  }
  return cur;
}

/// tank.bottom: a list of pairs [x, depth] of numbers in m (the rules: bem::bottomCorners).
std::vector<bem::BottomPoint> readBottom(const YAML::Node& tank, const Reader& r) {
  const YAML::Node n = Reader::get(tank, "bottom");
  std::vector<bem::BottomPoint> b;
  if (!n.IsDefined() || n.IsNull()) return b;
  if (!n.IsSequence()) r.wrongType("tank.bottom", n, "a list of pairs [x, depth] in m", tank);
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string path = fmt::format("tank.bottom.{}", i);
    const YAML::Node p = n[i];
    double x = 0.0, d = 0.0;
    if (!p.IsSequence() || p.size() != 2 || !p[0].IsScalar() || !p[1].IsScalar() ||
        !YAML::convert<double>::decode(p[0], x) || !YAML::convert<double>::decode(p[1], d) || std::isnan(x) ||
        std::isnan(d))
      r.wrongType(path, p, "a pair of numbers [x, depth] in m");
    b.push_back({x, d});
  }
  return b;
}

/// `path` as written in the scenario, relative to the scenario file's folder, made absolute.
std::string besideScenario(const std::string& path, const std::string& origin) {
  const fs::path p(path);
  return (p.is_absolute() ? p : fs::absolute(fs::path(origin).parent_path() / p)).lexically_normal().string();
}

/// The spectrum, band and seed or focus keys of an irregular or focused signal.
void parseSpectrum(const Reader& r, const YAML::Node& wm, Scenario& s, const std::string& origin) {
  using bem::WaveSignal;
  auto& w = s.tank.wavemaker;
  const double L = s.tank.tank.length, h = s.tank.tank.depth;
  auto& sp = w.spectrum;
  sp.type = r.choice(wm, "wavemaker.spectrum", kSpectra, bem::SpectrumType::Jonswap);
  const bool table = sp.type == bem::SpectrumType::Table;
  const Num hs = r.number(wm, "wavemaker.hs", 0.0);
  const Num tp = r.number(wm, "wavemaker.tp", table ? std::optional<double>(0.0) : std::nullopt);
  const Num gamma = r.number(wm, "wavemaker.gamma", 3.3);
  if (table) {
    r.check(!hs.given, hs, "not used with wavemaker.spectrum: file (the table sets the sea)");
    r.check(tp.v >= 0, tp, "must be >= 0 (0 = the table's peak)");
    const std::string file = besideScenario(r.string(wm, "wavemaker.spectrum_file", std::nullopt), origin);
    try {
      bem::readSpectrumCsv(file, sp);
    } catch (const InputError& e) {
      r.fail("wavemaker.spectrum_file", Reader::get(wm, "spectrum_file"), e.what());
    }
  } else {
    if (w.signal == WaveSignal::Irregular && !hs.given) r.missing("wavemaker.hs", wm, "a number in m", " for an irregular sea");
    if (w.signal == WaveSignal::Irregular) r.check(hs.v > 0 && hs.v < h, hs, fmt::format("must be in (0, tank.depth = {} m)", str(h)));
    r.check(tp.v > 0, tp, "must be > 0");
    const YAML::Node f = Reader::get(wm, "spectrum_file");
    if (f.IsDefined()) r.fail("wavemaker.spectrum_file", f, "wavemaker.spectrum_file needs wavemaker.spectrum: file");
  }
  r.check(!gamma.given || sp.type == bem::SpectrumType::Jonswap, gamma, "used with wavemaker.spectrum: jonswap only");
  r.check(gamma.v >= 1 && gamma.v <= 20, gamma, "must be in [1, 20]");
  sp.hs = hs.v, sp.tp = tp.v, sp.gamma = gamma.v;
  const Num n = r.integer(wm, "wavemaker.components", 200);
  r.check(n.v >= 1 && n.v <= 100000, n, "must be an integer in [1, 100000]");
  w.components = int(n.v);
  const Num fmin = r.number(wm, "wavemaker.f_min", 0.0), fmax = r.number(wm, "wavemaker.f_max", 0.0);
  r.check(!fmin.given || fmin.v > 0, fmin, "must be > 0");
  r.check(!fmax.given || fmax.v > 0, fmax, "must be > 0");
  w.f_min = fmin.v, w.f_max = fmax.v;
  try {  // the band with its defaults filled in, checked by bem
    bem::SpectrumOptions shape = sp;
    if (!(shape.hs > 0)) shape.hs = 1.0;  // focused: the shape only (the height is `crest`)
    const bem::WaveSpectrum spectrum(shape);
    const bem::ComponentBand band = bem::componentBand(w, spectrum);
    w.f_min = band.f_min, w.f_max = band.f_max;
    if (sp.tp == 0.0) sp.tp = 1.0 / spectrum.peakFrequency();
  } catch (const InputError& e) {
    const YAML::Node at = Reader::get(wm, leafOf(e.key()));
    r.fail(e.key(), at.IsDefined() ? at : wm, e.what());
  }
  if (w.signal == WaveSignal::Irregular) {
    const Num seed = r.integer(wm, "wavemaker.seed", 0);
    r.check(seed.v >= 0, seed, "must be an integer >= 0");
    w.seed = static_cast<std::uint64_t>(seed.v);
    w.random_amplitudes = r.boolean(wm, "wavemaker.random_amplitudes", false);
  } else {
    const Num fx = r.number(wm, "wavemaker.focus_x", std::nullopt), ft = r.number(wm, "wavemaker.focus_t", std::nullopt);
    const Num crest = r.number(wm, "wavemaker.crest", std::nullopt);
    r.check(fx.v >= 0 && fx.v <= L, fx, fmt::format("must be in [0, tank.length = {} m]", str(L)));
    r.check(ft.v > w.ramp, ft, fmt::format("must be > wavemaker.ramp = {} s (the group must not be ramped)", str(w.ramp)));
    r.check(crest.v > 0 && crest.v < h, crest, fmt::format("must be in (0, tank.depth = {} m)", str(h)));
    w.focus_x = fx.v, w.focus_t = ft.v, w.crest = crest.v;
  }
}

/// A required list of numbers in `unit` (bichromatic: frequencies, amplitudes); bem checks the values.
std::vector<double> numberList(const Reader& r, const YAML::Node& wm, const std::string& path, const char* unit) {
  const YAML::Node n = Reader::get(wm, leafOf(path));
  const std::string want = fmt::format("a list of numbers in {}", unit);
  if (!n.IsDefined()) r.missing(path, wm, want, " for a bichromatic sea");
  if (!n.IsSequence() || n.size() == 0) r.wrongType(path, n, want, wm);
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double x = 0.0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], x)) r.wrongType(path, n, want, wm);
    v.push_back(x);
  }
  return v;
}

/// The signal keys under `wavemaker.` (docs/scenario.md): each only with the signals
/// that use it; a table file read beside the scenario; bem checks the rest.
void parseSignal(const Reader& r, const YAML::Node& wm, Scenario& s, const std::string& origin) {
  using bem::WaveSignal;
  auto& w = s.tank.wavemaker;
  const double h = s.tank.tank.depth;
  w.signal = r.choice(wm, "wavemaker.signal", kSignals, WaveSignal::Regular);
  const bool spectral = w.signal == WaveSignal::Irregular || w.signal == WaveSignal::Focused;
  const std::string sig = nameOf(kSignals, w.signal);
  // Which signals use which key: a key given for another signal is an error, not ignored.
  const std::vector<std::pair<const char*, std::vector<WaveSignal>>> users = {
      {"amplitude", {WaveSignal::Regular}}, {"wave_height", {WaveSignal::Regular}},
      {"spectrum", {WaveSignal::Irregular, WaveSignal::Focused}}, {"hs", {WaveSignal::Irregular}},
      {"tp", {WaveSignal::Irregular, WaveSignal::Focused}}, {"gamma", {WaveSignal::Irregular, WaveSignal::Focused}},
      {"spectrum_file", {WaveSignal::Irregular, WaveSignal::Focused}},
      {"components", {WaveSignal::Irregular, WaveSignal::Focused}},
      {"f_min", {WaveSignal::Irregular, WaveSignal::Focused}}, {"f_max", {WaveSignal::Irregular, WaveSignal::Focused}},
      {"seed", {WaveSignal::Irregular}}, {"random_amplitudes", {WaveSignal::Irregular}},
      {"focus_x", {WaveSignal::Focused}}, {"focus_t", {WaveSignal::Focused}}, {"crest", {WaveSignal::Focused}},
      {"file", {WaveSignal::File}}, {"frequencies", {WaveSignal::Bichromatic}},
      {"amplitudes", {WaveSignal::Bichromatic}}};
  for (const auto& [key, sigs] : users) {
    const YAML::Node n = Reader::get(wm, key);
    if (!n.IsDefined() || std::find(sigs.begin(), sigs.end(), w.signal) != sigs.end()) continue;
    double v = 1.0;  // amplitude: 0 and wave_height: 0 say "no regular wave": allowed
    if (sigs.front() == WaveSignal::Regular && n.IsScalar() && YAML::convert<double>::decode(n, v) && v == 0.0) continue;
    std::vector<std::string> names;
    for (auto v : sigs) names.push_back(nameOf(kSignals, v));
    r.fail(std::string("wavemaker.") + key, n,
           fmt::format("wavemaker.{} is used with wavemaker.signal {} only, not {}", key, join(names, " or "), sig));
  }
  if (w.signal == WaveSignal::File) {
    const YAML::Node n = Reader::get(wm, "file");
    const std::string file = besideScenario(r.string(wm, "wavemaker.file", std::nullopt), origin);
    try {
      w.table = bem::readPaddleCsv(file);
    } catch (const InputError& e) {
      r.fail("wavemaker.file", n, e.what());
    }
  }
  if (spectral) parseSpectrum(r, wm, s, origin);
  if (w.signal == WaveSignal::Bichromatic) {
    w.frequencies = numberList(r, wm, "wavemaker.frequencies", "Hz");
    w.amplitudes = numberList(r, wm, "wavemaker.amplitudes", "m");
  }
  try {  // the signal as bem builds it: the file's samples, the band
    const bem::Wavemaker check(w, h, s.tank.fluid.gravity);
  } catch (const InputError& e) {
    const YAML::Node at = Reader::get(wm, leafOf(e.key()));
    r.fail(e.key(), at.IsDefined() ? at : wm, e.what());
  }
}

/// absorber.*: read here, checked by bem::WaveAbsorber (the library's rules) when parse
/// builds the Tank, which reports its InputError at the key's line.
void parseAbsorber(const YAML::Node& n, const Reader& r, bem::TankOptions& o) {
  if (!n.IsDefined() || n.IsNull()) return;
  o.absorber.start = r.number(n, "absorber.start", std::nullopt).v;
  o.absorber.length = r.number(n, "absorber.length", std::nullopt).v;
  o.absorber.strength = r.number(n, "absorber.strength", 1.0).v;
  o.absorber.on = r.number(n, "absorber.on", std::numeric_limits<double>::quiet_NaN()).v;
}

Scenario parse(const YAML::Node& root, const Reader& r, const std::string& origin) {
  Scenario s;
  s.path = origin;
  auto& o = s.tank;
  r.checkKeys(root, "");
  for (const auto& section : childrenOf(""))
    if (section != "name" && section != "bodies" && section != "gauges" && section != "beams") r.checkKeys(Reader::get(root, section), section);
  auto sec = [&](const char* name) { return Reader::get(root, name); };
  auto positive = [&](const Num& n) { r.check(n.v > 0, n, "must be > 0"); return n.v; };
  auto nonNegative = [&](const Num& n) { r.check(n.v >= 0, n, "must be >= 0"); return n.v; };

  s.name = r.string(root, "name", std::filesystem::path(origin).stem().string());
  if (s.name == "." || s.name == ".." || s.name.find_first_of("/\\") != std::string::npos)
    r.wrongType("name", Reader::get(root, "name"), "a name without `/` (it names the output folder)");

  const YAML::Node fluid = sec("fluid"), tank = sec("tank"), wm = sec("wavemaker"),
                   beach = sec("beach"), mesh = sec("mesh"), solver = sec("solver"), time = sec("time"),
                   init = sec("initial"), output = sec("output");
  o.fluid.density = positive(r.number(fluid, "fluid.density", 1000.0));
  o.fluid.gravity = positive(r.number(fluid, "fluid.gravity", 9.81));
  const double L = o.tank.length = positive(r.number(tank, "tank.length", std::nullopt));
  o.tank.bottom = readBottom(tank, r);
  // tank.depth: the depth at the wavemaker, from the profile's first point when omitted
  const Num depth = r.number(tank, "tank.depth",
                             o.tank.bottom.empty() ? std::nullopt : std::optional<double>(o.tank.bottom[0].depth));
  if (depth.given) positive(depth);
  o.tank.depth = depth.v;
  try {
    bem::bottomCorners(o.tank);
  } catch (const InputError& e) {
    r.fail(e.key(), nodeAt(root, e.key()), e.what());
  }
  const double h = o.tank.depth;
  const std::string inL = fmt::format("[0, tank.length = {} m]", str(L));

  // Wavemaker: amplitude given and > 0 -> used; else wave_height > 0 -> derived.
  auto& w = o.wavemaker;
  w.type = r.choice(wm, "wavemaker.type", kWavemakers, WavemakerType::Flap);
  const Num hinge = r.number(wm, "wavemaker.hinge_height", 0.0);
  const Num freq = r.number(wm, "wavemaker.frequency", 1.0);
  const Num amp = r.number(wm, "wavemaker.amplitude", 0.0);
  const Num height = r.number(wm, "wavemaker.wave_height", 0.0);
  w.ramp = nonNegative(r.number(wm, "wavemaker.ramp", 2.0));
  const Num stop = r.number(wm, "wavemaker.stop", kInf, true);
  r.check(stop.v > 0, stop, "must be > 0 (.inf = never)");
  w.stop = stop.v;
  const bool active = w.type != WavemakerType::None;
  if (active) {
    nonNegative(amp), nonNegative(height);
    r.check(!(amp.v > 0 && height.v > 0), height,
            fmt::format("give wavemaker.amplitude (= {} m) or wavemaker.wave_height, not both > 0; "
                        "set the other to 0",
                        str(amp.v)));
  }
  if (w.type == WavemakerType::Flap)
    r.check(hinge.v >= 0 && hinge.v < h, hinge, fmt::format("must be in [0, tank.depth = {} m)", str(h)));
  w.hinge_height = hinge.v;
  w.amplitude = active ? amp.v : 0.0;
  w.wave_height = active ? height.v : 0.0;
  const Num order = r.integer(wm, "wavemaker.order", 1);
  r.check(order.v == 1 || order.v == 2, order, "must be 1 or 2");
  w.order = active ? int(order.v) : 1;
  if (active) parseSignal(r, wm, s, origin);
  const bool moving = bem::wavemakerMoves(w);
  const bool regular = w.signal == bem::WaveSignal::Regular;

  o.beach.enabled = r.boolean(beach, "beach.enabled", false);
  const Num beach_length = r.number(beach, "beach.length", 0.0);
  const Num strength = r.number(beach, "beach.strength", 1.0);
  if (o.beach.enabled) {
    if (!beach_length.given) r.missing("beach.length", beach, "a number in m", " when beach.enabled");
    r.check(beach_length.v > 0 && beach_length.v < L, beach_length,
            fmt::format("must be in (0, tank.length = {} m)", str(L)));
    positive(strength);
  }
  o.beach.length = beach_length.v;
  o.beach.strength = strength.v;
  const Num left_length = r.number(beach, "beach.left_length", 0.0);
  r.check(left_length.v >= 0 && left_length.v < L, left_length,
          fmt::format("must be in [0, tank.length = {} m)", str(L)));
  if (left_length.v > 0 && w.type != bem::WavemakerType::None)
    r.check(false, left_length, "a left beach needs wavemaker.type none (it would absorb the generated waves)");
  if (left_length.v > 0 && !o.beach.enabled)
    r.check(false, left_length, "needs beach.enabled: true");
  o.beach.left_length = left_length.v;

  const bool spectral = w.signal == bem::WaveSignal::Irregular || w.signal == bem::WaveSignal::Focused;
  if (spectral && !freq.given) {
    w.frequency = 1.0 / w.spectrum.tp;  // the beach's damping scale: the spectrum's peak
  } else if ((moving && regular) || o.beach.enabled) {
    const char* why = moving && regular ? " when the wavemaker moves" : " when beach.enabled (damping ~ 2 pi f)";
    if (!freq.given) r.missing("wavemaker.frequency", wm, "a number in Hz", why);
    r.check(freq.v > 0, freq, std::string("must be > 0") + why);
  } else {
    nonNegative(freq);
  }
  if (!spectral || freq.given) w.frequency = freq.v;

  auto spacing = [&](const char* path, double def, double max, const char* of) {
    const Num n = r.number(mesh, path, def);
    r.check(n.v > 0 && n.v <= max, n, fmt::format("must be in (0, {} = {} m]", of, str(max)));
    const double most = bem::MeshOptions::kMaxNodesPerLine;
    r.check(max / n.v <= most, n,
            fmt::format("must be >= {} = {} m / {:.0f} (it gives {:.3g} nodes along it)", of, str(max), most,
                        max / n.v));
    return n.v;
  };
  o.mesh.free_surface_spacing = spacing("mesh.free_surface_spacing", 0.05, L, "tank.length");
  o.mesh.wall_spacing = spacing("mesh.wall_spacing", 0.05, h, "tank.depth");
  o.mesh.bottom_spacing = spacing("mesh.bottom_spacing", 0.1, L, "tank.length");
  o.mesh.smoothing_every = int(nonNegative(r.integer(mesh, "mesh.smoothing_every", 0)));
  o.mesh.regrid_every = int(nonNegative(r.integer(mesh, "mesh.regrid_every", 0)));
  const Num regridRatio = r.number(mesh, "mesh.regrid_ratio", 0.0);
  r.check(regridRatio.v == 0.0 || regridRatio.v > 1.0, regridRatio, "must be 0 (regrid at every check) or > 1");
  o.mesh.regrid_ratio = regridRatio.v;
  const Num bodySpacing = r.number(mesh, "mesh.body_spacing", 0.0);
  const double fs = o.mesh.free_surface_spacing;
  r.check(bodySpacing.v == 0.0 || (bodySpacing.v >= fs / 100.0 && bodySpacing.v <= fs), bodySpacing,
          fmt::format("must be 0 (off) or in [mesh.free_surface_spacing / 100, mesh.free_surface_spacing] = [{}, {}] m",
                      str(fs / 100.0), str(fs)));
  o.mesh.body_spacing = bodySpacing.v;
  const Num transition = r.number(mesh, "mesh.body_transition", 0.5);
  r.check(transition.v > 0.0 && std::isfinite(transition.v), transition, "must be > 0 and finite");
  o.mesh.body_transition = transition.v;

  o.solver.linear = r.choice(solver, "solver.linear", kLinearSolvers, bem::LinearSolver::Auto);
  o.solver.body_loads =
      r.choice(solver, "solver.body_loads", kBodyLoads, bem::BodyLoadsMethod::GreenIdentity);
  const Num tol = r.number(solver, "solver.tolerance", 1e-12);
  r.check(tol.v > 0 && tol.v <= 1e-3, tol, "must be in (0, 1e-3]");
  o.solver.tolerance = tol.v;
  const Num maxIt = r.integer(solver, "solver.max_iterations", 12);
  r.check(maxIt.v >= 1 && maxIt.v <= 200, maxIt, "must be an integer in [1, 200]");
  o.solver.max_iterations = int(maxIt.v);

  o.time.end = positive(r.number(time, "time.end", std::nullopt));
  const Num dt = r.number(time, "time.dt", std::nullopt);
  r.check(dt.v > 0 && dt.v <= o.time.end, dt, fmt::format("must be in (0, time.end = {} s]", str(o.time.end)));
  // time.end / dt steps: at most 1e8 (a 1e-8 s step or a 1e6 s run is a typo; the
  // step counter and the output rows stay in range).
  r.check(o.time.end / dt.v <= 1e8, dt,
          fmt::format("must be >= time.end / 1e8 = {} s (it gives {:.3g} steps)", str(o.time.end / 1e8), o.time.end / dt.v));
  o.time.dt = dt.v;
  o.time.integrator = r.choice(time, "time.integrator", kIntegrators, bem::Integrator::RK4);
  o.time.dphidt = r.choice(time, "time.dphidt", kDphiDt, bem::DphiDtMethod::BoundaryValueProblem);
  const Num sub = r.integer(time, "time.structure_substeps", 1);
  r.check(sub.v >= 1, sub, "must be an integer >= 1");
  r.check(sub.v == 1 || o.time.integrator == bem::Integrator::ABM4, sub,
          "needs time.integrator: abm4 (RK4 steps the structure with the fluid)");
  o.time.structure_substeps = int(sub.v);

  auto& ini = o.initial;
  ini.type = r.choice(init, "initial.type", kInitial, bem::InitialSurface::Still);
  const Num a0 = r.number(init, "initial.amplitude", 0.0);
  if (ini.type == bem::InitialSurface::SolitaryWave)
    r.check(a0.v > 0 && a0.v < h, a0, fmt::format("must be in (0, tank.depth = {} m)", str(h)));
  else
    r.check(a0.v >= 0 && a0.v < h, a0, fmt::format("must be in [0, tank.depth = {} m)", str(h)));
  ini.amplitude = a0.v;
  const Num mode = r.integer(init, "initial.mode", 1);
  r.check(mode.v >= 1, mode, "must be >= 1");
  ini.mode = int(mode.v);
  const Num x0 = r.number(init, "initial.x0", 0.0);
  r.check(x0.v >= 0 && x0.v <= L, x0, "must be in " + inL);
  ini.x0 = x0.v;

  const YAML::Node gauges = sec("gauges");
  if (gauges.IsDefined() && !gauges.IsNull()) {
    if (!gauges.IsSequence()) r.wrongType("gauges", gauges, "a list of {name, x}, e.g. [{name: g1, x: 2.0}]");
    std::map<std::string, std::string> names;
    for (std::size_t i = 0; i < gauges.size(); ++i) {
      const std::string path = fmt::format("gauges.{}", i);
      const YAML::Node item = gauges[i];
      if (!item.IsMap()) r.wrongType(path, item, "a map {name, x}");
      r.checkKeys(item, path);
      bem::GaugeOptions g;
      g.name = r.string(item, path + ".name", std::nullopt);
      if (!names.emplace(g.name, path + ".name").second)
        r.wrongType(path + ".name", Reader::get(item, "name"),
                    fmt::format("a name not used before (duplicate of {})", names[g.name]));
      const Num x = r.number(item, path + ".x", std::nullopt);
      r.check(x.v >= 0 && x.v <= L, x, "must be in " + inL);
      g.x = x.v;
      g.incident = r.boolean(item, path + ".incident", bem::GaugeOptions{}.incident);
      o.gauges.push_back(g);
    }
  }

  // A regular wave's stroke from wave_height by the paddle's transfer function for the
  // depth at the paddle (bem: the same function the Wavemaker uses).
  if (moving && regular) w.amplitude = bem::regularAmplitude(w, h, o.fluid.gravity);
  parseAbsorber(sec("absorber"), r, o);
  // The rules that join the bottom to the wavemaker, the mesh, the gauges and the
  // absorber (bem::Tank's constructor), located at the key they name.
  try {
    bem::Tank{o};
  } catch (const InputError& e) {
    r.fail(e.key(), nodeAt(root, e.key()), e.what());
  }

  const YAML::Node bodies = sec("bodies");
  if (bodies.IsDefined() && !bodies.IsNull()) {
    if (!bodies.IsSequence()) r.wrongType("bodies", bodies, "a list of bodies");
    std::map<std::string, std::string> names;
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const std::string path = fmt::format("bodies.{}", i);
      const YAML::Node item = bodies[i];
      if (!item.IsMap()) r.wrongType(path, item, "a map (name, shape, mass, ...)");
      r.checkKeys(item, path);
      BodyOptions b;
      b.name = r.string(item, path + ".name", fmt::format("body{}", i));
      if (!names.emplace(b.name, path + ".name").second)
        r.wrongType(path + ".name", Reader::get(item, "name"),
                    fmt::format("a name not used before (duplicate of {})", names[b.name]));
      auto vec2 = [&](const std::string& key, Eigen::Vector2d def) {
        const YAML::Node n = Reader::get(item, key);
        if (!n.IsDefined() || n.IsNull()) return def;
        if (!n.IsSequence() || n.size() != 2 || !n[0].IsScalar() || !n[1].IsScalar())
          r.wrongType(path + "." + key, n, "a pair [x, y] in m");
        try {
          return Eigen::Vector2d(n[0].as<double>(), n[1].as<double>());
        } catch (const YAML::Exception&) {
          r.wrongType(path + "." + key, n, "a pair of numbers [x, y] in m");
        }
      };
      const std::string shape = r.string(item, path + ".shape", std::string("polygon"));
      const Num nodes = r.integer(item, path + ".nodes_per_segment", 9);
      r.check(nodes.v >= 4 && nodes.v <= bem::MeshOptions::kMaxNodesPerLine, nodes,
              fmt::format("must be in [4, {:.0f}]", bem::MeshOptions::kMaxNodesPerLine));
      // HullSection checks the geometry (self-intersection, orientation): report at the body.
      auto hull = [&](auto make) {
        try {
          return make();
        } catch (const InputError& e) {
          r.fail(path, item, fmt::format("{}: {}", path, e.what()));
        }
      };
      const Num grading = r.number(item, path + ".node_grading", 1.0);
      r.check(grading.v >= 1.0 && grading.v <= bem::HullSection::kMaxNodeGrading, grading,
              fmt::format("must be in [1, {:g}] (1 = uniform spacing)", bem::HullSection::kMaxNodeGrading));
      r.check(shape != "circle" || grading.v == 1.0, grading, "a circle's nodes are uniform: polygon hulls only");
      if (shape == "circle") {
        const Num radius = r.number(item, path + ".radius", std::nullopt);
        positive(radius);
        const Eigen::Vector2d c = vec2("center", {0, 0});
        b.section = hull([&] { return bem::HullSection::circle(radius.v, int(nodes.v), c); });
      } else if (shape == "polygon") {
        const YAML::Node v = Reader::get(item, "vertices");
        if (!v.IsDefined()) r.missing(path + ".vertices", item, "a list of [x, y] in m", " for a polygon");
        if (!v.IsSequence() || v.size() < 3) r.wrongType(path + ".vertices", v, "a list of >= 3 pairs [x, y] in m");
        std::vector<Eigen::Vector2d> pts;
        for (std::size_t j = 0; j < v.size(); ++j) {
          if (!v[j].IsSequence() || v[j].size() != 2) r.wrongType(fmt::format("{}.vertices.{}", path, j), v[j], "a pair [x, y] in m");
          try {
            pts.emplace_back(v[j][0].as<double>(), v[j][1].as<double>());
          } catch (const YAML::Exception&) {
            r.wrongType(fmt::format("{}.vertices.{}", path, j), v[j], "a pair of numbers [x, y] in m");
          }
        }
        b.section = hull([&] { return bem::HullSection::polygon(pts, int(nodes.v)); });
        b.section.node_grading = grading.v;
      } else {
        r.wrongType(path + ".shape", Reader::get(item, "shape"), "circle or polygon");
      }
      b.section.name = b.name;  // bem's messages name the hull
      const YAML::Node motion = Reader::get(item, "motion");
      if (motion.IsDefined()) r.checkKeys(motion, path + ".motion");
      const std::string mtype = r.string(motion, path + ".motion.type", std::string("free"));
      static const std::map<std::string, BodyMotionOptions::Type> kTypes = {
          {"free", BodyMotionOptions::Type::Free},   {"fixed", BodyMotionOptions::Type::Fixed},
          {"heave", BodyMotionOptions::Type::Heave}, {"sway", BodyMotionOptions::Type::Sway},
          {"roll", BodyMotionOptions::Type::Roll}};
      if (!kTypes.count(mtype)) r.wrongType(path + ".motion.type", Reader::get(motion, "type"), "free | fixed | heave | sway | roll");
      b.motion.type = kTypes.at(mtype);
      const bool prescribed = b.motion.type != BodyMotionOptions::Type::Free && b.motion.type != BodyMotionOptions::Type::Fixed;
      b.motion.amplitude = nonNegative(r.number(motion, path + ".motion.amplitude", prescribed ? std::nullopt : std::optional<double>(0.0)));
      const Num mf = r.number(motion, path + ".motion.frequency", prescribed ? std::nullopt : std::optional<double>(1.0));
      b.motion.frequency = positive(mf);
      b.motion.ramp = nonNegative(r.number(motion, path + ".motion.ramp", 2.0));
      const bool needsMass = b.motion.type == BodyMotionOptions::Type::Free;
      b.mass = positive(r.number(item, path + ".mass", needsMass ? std::nullopt : std::optional<double>(1.0)));
      b.inertia = positive(r.number(item, path + ".inertia", needsMass ? std::nullopt : std::optional<double>(1.0)));
      b.com_B = vec2("center_of_mass", {0, 0});
      b.position = vec2("position", {0, 0});
      b.roll = r.number(item, path + ".roll", 0.0).v;
      const YAML::Node init = Reader::get(item, "initial");
      if (init.IsDefined()) r.checkKeys(init, path + ".initial");
      b.release = {r.number(init, path + ".initial.dx", 0.0).v, r.number(init, path + ".initial.dy", 0.0).v,
                   r.number(init, path + ".initial.droll", 0.0).v};
      const YAML::Node moor = Reader::get(item, "mooring");
      if (moor.IsDefined() && !moor.IsNull()) {
        if (!moor.IsMap()) r.wrongType(path + ".mooring", moor, "a map (stiffness, damping, point)");
        r.checkKeys(moor, path + ".mooring");
        b.mooring.stiffness = nonNegative(r.number(moor, path + ".mooring.stiffness", 0.0));
        b.mooring.damping = nonNegative(r.number(moor, path + ".mooring.damping", 0.0));
        const YAML::Node pt = Reader::get(moor, "point");
        if (pt.IsDefined() && !pt.IsNull()) {
          if (!pt.IsSequence() || pt.size() != 2 || !pt[0].IsScalar() || !pt[1].IsScalar())
            r.wrongType(path + ".mooring.point", pt, "a pair [x, y] in m");
          try {
            b.mooring.point_B = Eigen::Vector2d(pt[0].as<double>(), pt[1].as<double>());
          } catch (const YAML::Exception&) {
            r.wrongType(path + ".mooring.point", pt, "a pair of numbers [x, y] in m");
          }
        }
        if (!b.mooring.enabled())
          r.fail(path + ".mooring", moor, fmt::format("{}.mooring: stiffness and damping are both 0 N/m, N s/m: "
                                                       "the mooring would do nothing (leave it out, or give a stiffness)", path));
        if (b.motion.type != BodyMotionOptions::Type::Free)
          r.fail(path + ".mooring", moor, fmt::format("{}.mooring: body `{}` is not free (motion.type); a mooring acts "
                                                       "on a free body only", path, b.name));
      }
      s.bodies.push_back(std::move(b));
    }
    // Placement: each body pierces the surface, none overlaps another, a wall or the bottom.
    try {
      bem::Tank(o, s.hullSections()).initialState(s.initialStates());
    } catch (const InputError& e) {
      const std::string key = e.key().rfind("bodies.", 0) == 0 ? e.key() : "bodies";
      const YAML::Node at = key.size() > 7 ? bodies[std::stoul(key.substr(7))] : bodies;
      r.fail(key, at, fmt::format("{}: {}", key, e.what()));
    }
  }

  // Statics: default on when a body is free (docs/statics.md).
  const bool anyFree = std::any_of(s.bodies.begin(), s.bodies.end(),
                                   [](const BodyOptions& b) { return b.motion.type == BodyMotionOptions::Type::Free; });
  s.statics = r.boolean(init, "initial.statics", anyFree);

  const YAML::Node beams = sec("beams");
  if (beams.IsDefined() && !beams.IsNull()) {
    if (!beams.IsSequence()) r.wrongType("beams", beams, "a list of beams");
    std::vector<int> carried(s.bodies.size(), -1);
    for (std::size_t i = 0; i < beams.size(); ++i) {
      const std::string path = fmt::format("beams.{}", i);
      const YAML::Node item = beams[i];
      if (!item.IsMap()) r.wrongType(path, item, "a map (name, from, to, links, ...)");
      r.checkKeys(item, path);
      BeamSpec b;
      b.name = r.string(item, path + ".name", fmt::format("beam{}", i));
      auto body = [&](const char* key) {
        const std::string n = r.string(item, path + "." + key, std::nullopt);
        for (std::size_t k = 0; k < s.bodies.size(); ++k)
          if (s.bodies[k].name == n) return int(k);
        r.wrongType(path + "." + key, Reader::get(item, key), "the name of a body in `bodies`");
      };
      b.from = body("from");
      b.to = body("to");
      auto vec2 = [&](const char* key) {
        const YAML::Node n = Reader::get(item, key);
        if (!n.IsDefined() || n.IsNull()) return Eigen::Vector2d(0, 0);
        try {
          if (n.IsSequence() && n.size() == 2) return Eigen::Vector2d(n[0].as<double>(), n[1].as<double>());
        } catch (const YAML::Exception&) {
        }
        r.wrongType(path + "." + key, n, "a pair of numbers [x, y] in m");
      };
      b.from_point = vec2("from_point");
      b.to_point = vec2("to_point");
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
      const Num links = r.integer(item, path + ".links", 7);
      // A Simbody body per link: 1e4 links is far beyond any beam (the seed: 7) and
      // keeps a typo from building a model of millions of bodies.
      r.check(links.v >= 1 && links.v <= 10000, links, "must be an integer in [1, 10000]");
      b.links = int(links.v);
      b.link_mass = positive(r.number(item, path + ".link_mass", 0.9));
      b.stiffness = nonNegative(r.number(item, path + ".stiffness", 67.71));
      b.damping = nonNegative(r.number(item, path + ".damping", 0.1));
      b.rigid = r.boolean(item, path + ".rigid", false);
      if (b.from == b.to) r.fail(path + ".to", Reader::get(item, "to"), path + ".to: a beam needs two different bodies");
      if (carried[b.to] >= 0)
        r.fail(path + ".to", Reader::get(item, "to"),
               fmt::format("{}.to: body `{}` already hangs on beam {} (closed loops of beams are not supported)", path,
                           s.bodies[b.to].name, carried[b.to]));
      if (s.bodies[b.to].motion.type != BodyMotionOptions::Type::Free)
        r.fail(path + ".to", Reader::get(item, "to"),
               fmt::format("{}.to: body `{}` is carried by the beam, so its motion must be free", path, s.bodies[b.to].name));
      if (s.statics && s.bodies[b.to].release != Eigen::Vector3d::Zero())
        r.fail(path + ".to", Reader::get(item, "to"),
               fmt::format("{}.to: body `{}` hangs on the beam, so with initial.statics its release offsets "
                           "(bodies.{}.initial) cannot move it alone: release the beam's root body",
                           path, s.bodies[b.to].name, b.to));
      carried[b.to] = int(i);
      // The beam is straight in the pose it is built in: its length follows from the end points.
      auto world = [&](int k, const Eigen::Vector2d& p_B) { return s.structurePose(k).toWorld(p_B); };
      const double dist = (world(b.to, b.to_point) - world(b.from, b.from_point)).norm();
      const Num given = r.number(item, path + ".link_length", 0.0);
      if (given.given)
        r.check(std::abs(given.v * b.links - dist) < 1e-6 * std::max(1.0, dist), given,
                fmt::format("must equal the distance between the beam's end points on its bodies, {:.6g} m, over {} "
                            "links = {:.6g} m: the ends are not on their hulls",
                            dist, b.links, dist / b.links));
      if (!(dist > 0)) r.fail(path, item, path + ": the beam's end points coincide");
      b.link_length = dist / b.links;
      s.beams.push_back(b);
    }
    // The beams must hang off a body that is not itself further down the same chain.
    for (std::size_t i = 0; i < s.beams.size(); ++i)
      for (int k = s.beams[i].from, hops = 0; carried[k] >= 0; k = s.beams[carried[k]].from)
        if (++hops > int(s.beams.size()))
          r.fail("beams", beams, "beams: the beams form a closed loop (not supported)");
  }

  s.output.snapshot_every = nonNegative(r.number(output, "output.snapshot_every", 0.5));
  s.output.output_every = nonNegative(r.number(output, "output.output_every", 0.0));
  s.output.plots = r.boolean(output, "output.plots", true);

  if (moving && w.signal != bem::WaveSignal::File) {
    const double k = bem::analytic::waveNumber(2 * kPi * w.frequency, h, o.fluid.gravity);
    const double lambda = 2 * kPi / k, c = 2 * kPi * w.frequency / k;
    adviseResolution(s, lambda, "");
    // Linear range: the linear wave steepness k H / 2 (H by Biesel for the stroke;
    // irregular: Hs at the peak; focused: the linear crest at the peak).
    const double H = regular ? 2 * w.amplitude * bem::paddleTransfer(w, k, h)
                     : w.signal == bem::WaveSignal::Irregular ? w.spectrum.hs
                     : w.signal == bem::WaveSignal::Focused  ? 2 * w.crest
                     : w.signal == bem::WaveSignal::Bichromatic
                         ? 2 * std::accumulate(w.amplitudes.begin(), w.amplitudes.end(), 0.0)
                         : 0.0;
    const double ka = k * H / 2;
    if (ka > 0.2)  // 45% of the breaking steepness H / lambda = 1/7 (k H / 2 = 0.45)
      s.warnings.push_back(fmt::format(
          "wavemaker: linear wave steepness k H / 2 = {:.3g} (H = {:.3g} m, lambda = {:.3g} m) is beyond the linear "
          "range (0.2): expect nonlinear waves, a height below Biesel's, and possibly breaking",
          ka, H, lambda));
    if (spectral) {
      const double kmax = bem::analytic::waveNumber(2 * kPi * w.f_max, h, o.fluid.gravity);
      adviseResolution(s, 2 * kPi / kmax, ", at wavemaker.f_max");
    }
    // Courant-type limit of the free surface: the wave crosses one node spacing per step at most.
    const double dxMin = o.mesh.body_spacing > 0.0 && !s.bodies.empty() ? o.mesh.body_spacing : o.mesh.free_surface_spacing;
    const double courant = c * o.time.dt / dxMin;
    if (courant > 1.0)
      s.warnings.push_back(fmt::format(
          "time.dt = {} s: Courant number c dt / dx = {:.3g} > 1 (c = {:.3g} m/s, dx = {} m); a smaller step is advised",
          str(o.time.dt), courant, c, str(dxMin)));
    if (o.beach.enabled && o.beach.length < lambda)
      s.warnings.push_back(fmt::format(
          "beach.length = {} m is shorter than one wavelength ({:.3g} m): expect reflection from the far wall",
          str(o.beach.length), lambda));
  }
  if (ini.type == bem::InitialSurface::StandingWave) adviseResolution(s, 2 * L / ini.mode, ", standing wave");

  s.resolved = buildResolved(s, sec("bodies"), sec("beams"));
  return s;
}

}  // namespace

Scenario loadScenarioFromString(const std::string& yaml_text, const std::string& origin,
                                const std::vector<std::string>& sets) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError("", fmt::format("{}:{}:{}: YAML syntax error: {}", origin, e.mark.line + 1,
                                     e.mark.column + 1, e.msg));
  }
  if (!root.IsDefined() || root.IsNull())
    throw InputError("", fmt::format("{}: the scenario is empty (required: tank.length, tank.depth, "
                                     "time.dt, time.end)",
                                     origin));
  if (!root.IsMap())
    throw InputError("", fmt::format("{}: a scenario must be a map of keys (name, tank, wavemaker, ...)",
                                     origin));
  std::map<std::string, std::string> origins;
  for (const auto& set : sets) applySet(root, set, origins);
  return parse(root, Reader(origin, origins), origin);
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& sets) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError("", fmt::format("cannot open scenario file `{}`: Is a directory", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("", fmt::format("cannot open scenario file `{}`: {}", path, std::strerror(errno)));
  std::ostringstream text;
  text << in.rdbuf();
  return loadScenarioFromString(text.str(), path, sets);
}

namespace {
std::string commentFor(const std::string& path, const Scenario& s) {
  const KeyInfo* k = info(path);
  if (!k) return "";
  std::string c = *k->unit ? fmt::format("[{}]", k->unit) : "";
  const std::string note = path == "wavemaker.amplitude" && s.tank.wavemaker.wave_height > 0
                               ? fmt::format("0 = from wave_height: {:.6g} m (Biesel)", s.tank.wavemaker.amplitude)
                               : k->note;
  return note.empty() ? c : c.empty() ? note : c + " " + note;
}
void emit(YAML::Emitter& e, const YAML::Node& n, const std::string& path, const Scenario& s) {
  if (n.IsMap() && path != "bodies" && path != "beams") {
    e << YAML::BeginMap;
    for (const auto& kv : n) {
      const std::string key = kv.first.Scalar();
      e << YAML::Key << key << YAML::Value;
      emit(e, kv.second, path.empty() ? key : path + "." + key, s);
    }
    e << YAML::EndMap;
  } else if (n.IsSequence() && n.size() > 0 && path != "bodies" && path != "beams" && path != "tank.bottom") {
    e << YAML::BeginSeq;
    for (std::size_t i = 0; i < n.size(); ++i) emit(e, n[i], fmt::format("{}.{}", path, i), s);
    e << YAML::EndSeq;
  } else {
    if (n.IsSequence()) e << YAML::Flow;
    e << n;
    const std::string c = commentFor(path, s);
    if (!c.empty()) e << YAML::Comment(c);
  }
}
}  // namespace

std::string resolvedYaml(const Scenario& s) {
  YAML::Emitter e;
  e.SetIndent(2);
  e << YAML::Comment(fmt::format("scenario `{}` resolved from {} (defaults filled in)", s.name, s.path));
  e << YAML::Newline;
  emit(e, s.resolved, "", s);
  return std::string(e.c_str()) + "\n";
}

}  // namespace nwt::app
