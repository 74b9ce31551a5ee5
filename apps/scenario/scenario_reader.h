// Internals of the scenario loader (apps/scenario/*.cpp, not installed): the schema
// of keys, the located reader of the tree, and the readers of its sections. The
// values' rules are the library's (bem): a reader takes types, required keys and the
// rules that only YAML has (unknown keys, keys of another signal), and hands the
// values to bem through Reader::library, which puts file:line on its InputError.
#pragma once

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nwt/bem/error.h"
#include "nwt/bem/tank_options.h"
#include "nwt/scenario/scenario.h"

namespace nwt::app::detail {

// ---- schema (scenario_schema.cpp): every leaf key (list index as '#'), its unit
// ("-" = dimensionless, "" = not a number) and a comment for the resolved YAML.
// Sections and the allowed children of each map are derived from this table.
struct KeyInfo {
  const char* path;
  const char* unit;
  const char* note;
};
extern const std::vector<KeyInfo> kKeys;

std::vector<std::string> split(const std::string& s, char sep);
bool isIndex(const std::string& s);
std::string parentOf(const std::string& p);
std::string leafOf(const std::string& p);
/// "gauges.3.x" -> "gauges.#.x"
std::string normalize(const std::string& path);
std::string join(const std::vector<std::string>& v, const char* sep);
/// Every known path: the leaves of kKeys, all their prefixes, `bodies` and `beams`.
const std::vector<std::string>& knownPaths();
bool isKnown(const std::string& path);
/// Allowed keys of the map at (normalized) `prefix`, "" = top level.
std::vector<std::string> childrenOf(const std::string& prefix);
const KeyInfo* info(const std::string& path);
std::string unitOf(const std::string& path);
/// The candidate nearest to `word`, or "" if none is near.
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);
/// "; did you mean `tank.length`?" for the known path nearest to `path`, or "".
std::string didYouMean(const std::string& path);
/// `v` as a person reads it in a message: 6 significant digits; YAML's infinity.
std::string str(double v);
std::string withUnit(const std::string& text, const std::string& unit);
/// How a node reads in a message: its scalar text, or what it is.
std::string shown(const YAML::Node& n);
std::string expectNumber(const std::string& unit);
/// The node at dotted `path` in `root` ("tank.bottom.2"), or its deepest defined
/// ancestor: where a message about that path points.
YAML::Node nodeAt(const YAML::Node& root, const std::string& path);
/// A number in the resolved tree: its shortest round-trip text.
YAML::Node scalar(double v);
/// `path` as written in the scenario, relative to the scenario file's folder, made absolute.
std::string besideScenario(const std::string& path, const std::string& origin);

template <class E>
std::string nameOf(const std::vector<std::pair<std::string, E>>& options, E e) {
  for (const auto& [name, value] : options)
    if (value == e) return name;
  return "";
}

inline const std::vector<std::pair<std::string, bem::WavemakerType>> kWavemakers = {
    {"flap", bem::WavemakerType::Flap}, {"piston", bem::WavemakerType::Piston}, {"none", bem::WavemakerType::None}};
inline const std::vector<std::pair<std::string, bem::WaveSignal>> kSignals = {
    {"regular", bem::WaveSignal::Regular}, {"irregular", bem::WaveSignal::Irregular},
    {"focused", bem::WaveSignal::Focused}, {"file", bem::WaveSignal::File},
    {"bichromatic", bem::WaveSignal::Bichromatic}};
inline const std::vector<std::pair<std::string, bem::Absorption>> kAbsorptions = {
    {"zone", bem::Absorption::Zone}, {"active", bem::Absorption::Active}, {"both", bem::Absorption::Both}};
inline const std::vector<std::pair<std::string, bem::SpectrumType>> kSpectra = {
    {"jonswap", bem::SpectrumType::Jonswap}, {"pierson_moskowitz", bem::SpectrumType::PiersonMoskowitz},
    {"file", bem::SpectrumType::Table}};
inline const std::vector<std::pair<std::string, bem::Integrator>> kIntegrators = {
    {"rk4", bem::Integrator::RK4}, {"abm4", bem::Integrator::ABM4}};
inline const std::vector<std::pair<std::string, bem::LinearSolver>> kLinearSolvers = {
    {"auto", bem::LinearSolver::Auto}, {"direct", bem::LinearSolver::Direct},
    {"iterative", bem::LinearSolver::Iterative}};
inline const std::vector<std::pair<std::string, bem::BodyLoadsMethod>> kBodyLoads = {
    {"green_identity", bem::BodyLoadsMethod::GreenIdentity}, {"pressure", bem::BodyLoadsMethod::PressureIntegral}};
inline const std::vector<std::pair<std::string, bem::DphiDtMethod>> kDphiDt = {
    {"bvp", bem::DphiDtMethod::BoundaryValueProblem},
    {"backward_difference", bem::DphiDtMethod::BackwardDifference}};
inline const std::vector<std::pair<std::string, bem::BreakingMode>> kBreaking = {
    {"model", bem::BreakingMode::Model}, {"stop", bem::BreakingMode::Stop}};
inline const std::vector<std::pair<std::string, bem::InitialSurface>> kInitial = {
    {"still", bem::InitialSurface::Still},
    {"standing_wave", bem::InitialSurface::StandingWave},
    {"solitary_wave", bem::InitialSurface::SolitaryWave}};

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
  /// `root`: the scenario's tree, where the keys of the library's errors are found.
  Reader(std::string file, std::map<std::string, std::string> sets, YAML::Node root)
      : file_(std::move(file)), sets_(std::move(sets)), root_(std::move(root)) {}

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

  double positive(const Num& n) const {
    check(n.v > 0, n, "must be > 0");
    return n.v;
  }
  double nonNegative(const Num& n) const {
    check(n.v >= 0, n, "must be >= 0");
    return n.v;
  }

  /// Records `name` (of the list entry at `path`, node `at`) in `names`; throws when
  /// an earlier entry has it (names are columns or references: unique).
  void unique(std::map<std::string, std::string>& names, const std::string& name, const YAML::Node& at,
              const std::string& path) const {
    if (!names.emplace(name, path).second)
      wrongType(path, at, fmt::format("a name not used before (duplicate of {})", names[name]));
  }

  /// Runs `f` (a call of the library, which holds the rules of the values) and
  /// rethrows its InputError located at the node of its key(): the key's value, or
  /// its nearest given ancestor (a section); the file alone when nothing of it is given.
  /// A message that does not begin with the key's section ("body `hull` must ...")
  /// gets the key in front ("bodies.0: body `hull` must ...").
  template <class F>
  decltype(auto) library(F&& f) const {
    try {
      return f();
    } catch (const InputError& e) {
      const YAML::Node at = nodeAt(root_, e.key());
      const std::string what = e.what(), section = e.key().substr(0, e.key().find('.'));
      fail(e.key(), at.is(root_) ? YAML::Node(YAML::NodeType::Undefined) : at,
           section.empty() || what.rfind(section, 0) == 0 ? what : e.key() + ": " + what);
    }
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
  YAML::Node root_;
};

// ---- the readers of the sections (each fills its part of the Scenario)
/// wavemaker.* (with the signal keys), beach.*, absorber.* (scenario_waves.cpp).
void readWaves(const Reader& r, const YAML::Node& root, Scenario& s);
/// bodies.* and initial.statics (scenario_bodies.cpp), after the tank's checks.
void readBodies(const Reader& r, const YAML::Node& root, Scenario& s);
/// bodies.N.motion.dofs, axis, rig_mass (scenario_rig.cpp) into `m`, whose type is read.
void readRig(const Reader& r, const YAML::Node& motion, const std::string& path, BodyMotionOptions& m);
/// The rules of a body on a rig (scenario_rig.cpp): no release offset on a held motion,
/// the axis point in the tank at rest.
void checkRigBody(const Reader& r, const YAML::Node& item, const std::string& path, const BodyOptions& b,
                  const bem::TankGeometryOptions& tank);
/// bodies.N.damping of body `b` read at `item` (scenario_damping.cpp), after its other keys.
void readDamping(const Reader& r, const YAML::Node& item, const std::string& path, BodyOptions& b,
                 const bem::FluidOptions& fluid);
/// beams.* (scenario_bodies.cpp), after readBodies.
void readBeams(const Reader& r, const YAML::Node& root, Scenario& s);
/// The full tree with defaults filled in (scenario_resolved.cpp).
YAML::Node buildResolved(const Scenario& s, const YAML::Node& bodies, const YAML::Node& beams);

}  // namespace nwt::app::detail
