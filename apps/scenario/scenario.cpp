// Scenario loading: YAML -> --set overrides -> the sections' readers -> the
// library's checks (bem::Tank) -> TankOptions, bodies, beams + the resolved tree.
#include "nwt/scenario/scenario.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/run_settings.h"
#include "nwt/bem/tank.h"
#include "nwt/bem/wavemaker.h"
#include "scenario_reader.h"

namespace nwt::app {
namespace {

using namespace detail;
constexpr double kPi = 3.14159265358979323846;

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

/// fluid.* and tank.*: tank.depth defaults to the depth of the bottom's first point.
void readTank(const Reader& r, const YAML::Node& root, bem::TankOptions& o) {
  const YAML::Node fluid = Reader::get(root, "fluid"), tank = Reader::get(root, "tank");
  o.fluid.density = r.number(fluid, "fluid.density", o.fluid.density).v;
  o.fluid.gravity = r.number(fluid, "fluid.gravity", o.fluid.gravity).v;
  o.tank.length = r.number(tank, "tank.length", std::nullopt).v;
  o.tank.bottom = readBottom(tank, r);
  const bool flat = o.tank.bottom.empty();
  o.tank.depth = r.number(tank, "tank.depth", flat ? std::nullopt : std::optional(o.tank.bottom[0].depth)).v;
}

/// mesh.* and solver.*.
void readNumerics(const Reader& r, const YAML::Node& root, bem::TankOptions& o) {
  const YAML::Node mesh = Reader::get(root, "mesh"), solver = Reader::get(root, "solver");
  auto& m = o.mesh;
  m.free_surface_spacing = r.number(mesh, "mesh.free_surface_spacing", m.free_surface_spacing).v;
  m.wall_spacing = r.number(mesh, "mesh.wall_spacing", m.wall_spacing).v;
  m.bottom_spacing = r.number(mesh, "mesh.bottom_spacing", m.bottom_spacing).v;
  m.smoothing_every = int(r.integer(mesh, "mesh.smoothing_every", m.smoothing_every).v);
  m.regrid_every = int(r.integer(mesh, "mesh.regrid_every", m.regrid_every).v);
  m.regrid_ratio = r.number(mesh, "mesh.regrid_ratio", m.regrid_ratio).v;
  m.body_spacing = r.number(mesh, "mesh.body_spacing", m.body_spacing).v;
  m.body_transition = r.number(mesh, "mesh.body_transition", m.body_transition).v;
  auto& v = o.solver;
  v.linear = r.choice(solver, "solver.linear", kLinearSolvers, v.linear);
  v.body_loads = r.choice(solver, "solver.body_loads", kBodyLoads, v.body_loads);
  v.tolerance = r.number(solver, "solver.tolerance", v.tolerance).v;
  v.max_iterations = int(r.integer(solver, "solver.max_iterations", v.max_iterations).v);
}

/// time.* (end and dt required), initial.* (but statics: readBodies) and gauges: the
/// tank's time and gauges, the run's end, sub-steps and gauge names.
void readTimeAndGauges(const Reader& r, const YAML::Node& root, bem::TankOptions& o, bem::RunSettings& run) {
  const YAML::Node time = Reader::get(root, "time"), init = Reader::get(root, "initial");
  auto& t = o.time;
  run.end = r.number(time, "time.end", std::nullopt).v;
  t.dt = r.number(time, "time.dt", std::nullopt).v;
  t.integrator = r.choice(time, "time.integrator", kIntegrators, t.integrator);
  t.dphidt = r.choice(time, "time.dphidt", kDphiDt, t.dphidt);
  run.structure_substeps = int(r.integer(time, "time.structure_substeps", run.structure_substeps).v);
  auto& ini = o.initial;
  ini.type = r.choice(init, "initial.type", kInitial, ini.type);
  ini.amplitude = r.number(init, "initial.amplitude", ini.amplitude).v;
  ini.mode = int(r.integer(init, "initial.mode", ini.mode).v);
  ini.x0 = r.number(init, "initial.x0", ini.x0).v;
  const YAML::Node gauges = Reader::get(root, "gauges");
  if (!gauges.IsDefined() || gauges.IsNull()) return;
  if (!gauges.IsSequence()) r.wrongType("gauges", gauges, "a list of {name, x}, e.g. [{name: g1, x: 2.0}]");
  std::map<std::string, std::string> names;
  for (std::size_t i = 0; i < gauges.size(); ++i) {
    const std::string path = fmt::format("gauges.{}", i);
    const YAML::Node item = gauges[i];
    if (!item.IsMap()) r.wrongType(path, item, "a map {name, x}");
    r.checkKeys(item, path);
    bem::GaugeOptions g;
    run.gauge_names.push_back(r.string(item, path + ".name", std::nullopt));
    r.unique(names, run.gauge_names.back(), Reader::get(item, "name"), path + ".name");
    g.x = r.number(item, path + ".x", std::nullopt).v;
    g.incident = r.boolean(item, path + ".incident", bem::GaugeOptions{}.incident);
    o.gauges.push_back(g);
  }
}

/// output.*: the app's options (no library holds them).
void readOutput(const Reader& r, const YAML::Node& root, OutputOptions& out) {
  const YAML::Node output = Reader::get(root, "output");
  out.snapshot_every = r.nonNegative(r.number(output, "output.snapshot_every", out.snapshot_every));
  out.output_every = r.nonNegative(r.number(output, "output.output_every", out.output_every));
  out.plots = r.boolean(output, "output.plots", out.plots);
}

/// Free-surface resolution advice for a wave of length `lambda` [m].
void adviseResolution(Scenario& s, double lambda, const char* what) {
  const double spacing = s.tank.mesh.free_surface_spacing;
  if (spacing * 10.0 > lambda)
    s.warnings.push_back(fmt::format(
        "free surface: {:.3g} nodes per wavelength (lambda = {:.3g} m{}, spacing {} m); at least 10 advised",
        lambda / spacing, lambda, what, str(spacing)));
}

/// Non-fatal advice on the validated options: resolution, steepness, Courant number, beach.
void advise(Scenario& s) {
  const auto& o = s.tank;
  const auto& w = o.wavemaker;
  const auto& ini = o.initial;
  const double h = o.tank.depth, L = o.tank.length;
  const bool moving = bem::wavemakerMoves(w), regular = w.signal == bem::WaveSignal::Regular;
  const bool spectral = w.signal == bem::WaveSignal::Irregular || w.signal == bem::WaveSignal::Focused;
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
}

Scenario parse(const YAML::Node& root, const Reader& r, const std::string& origin) {
  Scenario s;
  s.path = origin;
  r.checkKeys(root, "");
  for (const auto& section : childrenOf(""))
    if (section != "name" && section != "bodies" && section != "gauges" && section != "beams") r.checkKeys(Reader::get(root, section), section);
  s.name = r.string(root, "name", std::filesystem::path(origin).stem().string());
  if (s.name == "." || s.name == ".." || s.name.find_first_of("/\\") != std::string::npos)
    r.wrongType("name", Reader::get(root, "name"), "a name without `/` (it names the output folder)");
  readTank(r, root, s.tank);
  readWaves(r, root, s);
  readNumerics(r, root, s.tank);
  readTimeAndGauges(r, root, s.tank, s.run);
  // The library's rules of every value read so far, located at the key they name: the
  // run's (time.end against time.dt first), then the tank's; the Tank derives a regular
  // wave's stroke from wave_height (Biesel).
  r.library([&] { bem::checkRunSettings(s.run, s.tank); });
  s.tank.wavemaker = r.library([&] { return bem::Tank(s.tank); }).getOptions().wavemaker;
  readBodies(r, root, s);
  readBeams(r, root, s);
  readOutput(r, root, s.output);
  advise(s);
  s.resolved = buildResolved(s, Reader::get(root, "bodies"), Reader::get(root, "beams"));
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
  return parse(root, Reader(origin, origins, root), origin);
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
}  // namespace nwt::app
