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
#include "nwt/bem/tank/run_settings.h"
#include "nwt/bem/tank/tank.h"
#include "nwt/bem/tank/time_step.h"
#include "nwt/bem/waves/wavemaker.h"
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
  m.smoothing_points = int(r.integer(mesh, "mesh.smoothing_points", m.smoothing_points).v);
  m.smoothing_taper = int(r.integer(mesh, "mesh.smoothing_taper", m.smoothing_taper).v);
  m.smoothing_contact_nodes = int(r.integer(mesh, "mesh.smoothing_contact_nodes", m.smoothing_contact_nodes).v);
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

/// Whether time.dt is `auto`, as it is when left out.
bool isAutoStep(const YAML::Node& time) {
  const YAML::Node dt = Reader::get(time, "dt");
  return !dt.IsDefined() || (dt.IsScalar() && dt.Scalar() == "auto");
}

/// time.* (end required), initial.* (but statics: readBodies) and gauges: the
/// tank's time and gauges, the run's end, sub-steps and gauge names.
void readTimeAndGauges(const Reader& r, const YAML::Node& root, bem::TankOptions& o, bem::RunSettings& run) {
  const YAML::Node time = Reader::get(root, "time"), init = Reader::get(root, "initial");
  auto& t = o.time;
  run.end = r.number(time, "time.end", std::nullopt).v;
  // The default pair is the fast one: ABM4 with `time.dt: auto` (time.dt left out); a
  // given step keeps RK4 unless the file asks (issue 32).
  t.integrator = r.choice(time, "time.integrator", kIntegrators, isAutoStep(time) ? bem::Integrator::ABM4 : t.integrator);
  t.dphidt = r.choice(time, "time.dphidt", kDphiDt, t.dphidt);
  t.corrector_reuse = r.number(time, "time.corrector_reuse", t.corrector_reuse).v;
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
  out.animation = r.boolean(output, "output.animation", out.animation);
}

/// Free-surface resolution advice for a wave of length `lambda` [m].
void adviseResolution(Scenario& s, double lambda, const char* what) {
  const double spacing = s.tank.mesh.free_surface_spacing;
  if (spacing * 10.0 > lambda)
    s.warnings.push_back(fmt::format(
        "free surface: {:.3g} nodes per wavelength (lambda = {:.3g} m{}, spacing {} m); at least 10 advised",
        lambda / spacing, lambda, what, str(spacing)));
}

/// The Courant-type advice's scales: c [m/s] the linear phase speed at the wavemaker's
/// frequency (0 when the wavemaker does not move or plays a file) and dx [m] the free
/// surface's smallest spacing (mesh.body_spacing with bodies, else free_surface_spacing).
struct CourantScale {
  double c = 0.0, dx = 0.0;
};
CourantScale courantScale(const bem::TankOptions& o, bool hasBodies) {
  const auto& w = o.wavemaker;
  CourantScale cs;
  cs.dx = o.mesh.body_spacing > 0.0 && hasBodies ? o.mesh.body_spacing : o.mesh.free_surface_spacing;
  if (bem::wavemakerMoves(w) && w.signal != bem::WaveSignal::File)
    cs.c = 2 * kPi * w.frequency / bem::analytic::waveNumber(2 * kPi * w.frequency, o.tank.depth, o.fluid.gravity);
  return cs;
}

/// Key time.dt: a step [s], or `auto` (also when left out): bem::calcAutoTimeStep on the free surface's
/// smallest spacing and the wavemaker's highest frequency with time.dt_phase_error
/// [rad] per period (default 1e-4), apart from the outputs (their rows are
/// interpolated between the steps); the Courant-type time is reported. After
/// readNumerics and readTimeAndGauges (the integrator).
void readTimeStep(const Reader& r, const YAML::Node& root, Scenario& s) {
  const YAML::Node time = Reader::get(root, "time");
  const bool autoDt = isAutoStep(time);
  const Num pe = r.number(time, "time.dt_phase_error", bem::AutoTimeStepInputs{}.phase_error);
  if (!autoDt) {
    s.tank.time.dt = r.number(time, "time.dt", std::nullopt).v;
    if (pe.given) r.fail(pe.path, pe.node, "time.dt_phase_error is the tolerance of `time.dt: auto`; time.dt is a number here");
    return;
  }
  const YAML::Node bodies = Reader::get(root, "bodies");
  const CourantScale cs = courantScale(s.tank, bodies.IsSequence() && bodies.size() > 0);
  bem::AutoTimeStepInputs in;
  in.method = s.tank.time.integrator;
  in.gravity = s.tank.fluid.gravity;
  in.dx_min = cs.dx;
  in.wave_speed = cs.c;
  in.phase_error = pe.v;
  in.duration = s.run.end;
  in.smoothing_every = s.tank.mesh.smoothing_every;
  in.smoothing_points = s.tank.mesh.smoothing_points;
  const bem::MeshOptions& m = s.tank.mesh;
  if (m.smoothing_contact_nodes > 0 && m.smoothing_points > 5 && bodies.IsSequence() && bodies.size() > 0)
    in.dx_wide = m.spacingAtNodes(0.5 * m.smoothing_contact_nodes);
  s.auto_dt = r.library([&] {
    in.f_top = bem::calcTopWaveFrequency(s.tank.wavemaker);
    return bem::calcAutoTimeStep(in);
  });
  s.tank.time.dt = s.auto_dt->dt;
}

/// Non-fatal advice on the validated options: resolution, steepness, Courant number, beach.
void advise(Scenario& s) {
  const auto& o = s.tank;
  const auto& w = o.wavemaker;
  const auto& ini = o.initial;
  const double h = o.tank.depth, L = o.tank.length;
  const bool moving = bem::wavemakerMoves(w), regular = w.signal == bem::WaveSignal::Regular;
  const bool spectral = w.signal == bem::WaveSignal::Irregular || w.signal == bem::WaveSignal::Focused;
  const CourantScale cs = courantScale(o, !s.bodies.empty());
  if (moving && w.signal != bem::WaveSignal::File) {
    const double k = bem::analytic::waveNumber(2 * kPi * w.frequency, h, o.fluid.gravity);
    const double lambda = 2 * kPi / k;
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
    if (w.signal == bem::WaveSignal::Irregular && w.spectrum.hs > 0.0 && w.spectrum.tp > 0.0) {
      // Sea-state steepness S_p = 2 pi Hs / (g Tp^2); 1/15 is the limit of DNV-RP-C205
      // (2010, §3.5.5) for Tp <= 8 s, beyond which no stationary sea exists.
      const double sp = 2 * kPi * w.spectrum.hs / (o.fluid.gravity * w.spectrum.tp * w.spectrum.tp);
      if (sp > 1.0 / 15.0)
        s.warnings.push_back(fmt::format(
            "wavemaker: sea-state steepness S_p = 2 pi Hs / (g Tp^2) = {:.3g} (Hs = {} m, Tp = {} s) is beyond the "
            "limiting 1/15 = 0.0667 of DNV-RP-C205: no stationary sea is this steep; its crests break all along the "
            "tank (waves.breaking)",
            sp, str(w.spectrum.hs), str(w.spectrum.tp)));
    }
    if (spectral) {
      const double kmax = bem::analytic::waveNumber(2 * kPi * w.f_max, h, o.fluid.gravity);
      adviseResolution(s, 2 * kPi / kmax, ", at wavemaker.f_max");
    }
    // Courant-type limit of the free surface: the wave crosses one node spacing per step at most.
    // Not with time.dt: auto, which states the Courant number and keeps the step within
    // the measured limits (the Courant number does not set the stability, docs/scenario.md).
    const double courant = cs.c * o.time.dt / cs.dx;
    if (courant > 1.0 && !s.auto_dt)
      s.warnings.push_back(fmt::format(
          "time.dt = {} s: Courant number c dt / dx = {:.3g} > 1 (c = {:.3g} m/s, dx = {} m); a smaller step is advised",
          str(o.time.dt), courant, cs.c, str(cs.dx)));
    if (o.beach.enabled && o.beach.length < lambda)
      s.warnings.push_back(fmt::format(
          "beach.length = {} m is shorter than one wavelength ({:.3g} m): expect reflection from the far wall",
          str(o.beach.length), lambda));
  }
  if (ini.type == bem::InitialSurface::StandingWave) adviseResolution(s, 2 * L / ini.mode, ", standing wave");
  // Linear stability of the mesh's shortest wave (bem/tank/time_step.h).
  const double omegaN = bem::calcShortestWaveFrequency(o.fluid.gravity, cs.dx);
  const double bound = bem::getOscillatorStepBound(o.time.integrator);
  if (omegaN * o.time.dt > bound)
    s.warnings.push_back(fmt::format(
        "time.dt = {} s: omega dt = {:.3g} for the mesh's shortest wave (omega = sqrt(g pi / dx) = {:.3g} rad/s, "
        "dx = {} m) is beyond {} for {}; the free surface may go unstable (time.dt: auto keeps it within)",
        str(o.time.dt), omegaN * o.time.dt, omegaN, str(cs.dx), str(bound), nameOf(kIntegrators, o.time.integrator)));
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
  readOutput(r, root, s.output);
  readTimeStep(r, root, s);
  // The library's rules of every value read so far, located at the key they name: the
  // run's (time.end against time.dt first), then the tank's; the Tank derives a regular
  // wave's stroke from wave_height (Biesel).
  r.library([&] { bem::checkRunSettings(s.run, s.tank); });
  s.tank.wavemaker = r.library([&] { return bem::Tank(s.tank); }).getOptions().wavemaker;
  readBodies(r, root, s);
  readBeams(r, root, s);
  advise(s);
  s.resolved = buildResolved(s, Reader::get(root, "bodies"), Reader::get(root, "beams"));
  return s;
}

}  // namespace

std::string describeAutoTimeStep(const Scenario& s) {
  if (!s.auto_dt) return "";
  const bem::AutoTimeStep& a = *s.auto_dt;
  auto limit = [](double v) { return std::isfinite(v) ? fmt::format("{:.4g} s", v) : std::string("none"); };
  return fmt::format(
      "time.dt: auto = {} s: the least of stability {} (omega dt <= {} for the mesh's shortest wave, omega = {:.4g} "
      "rad/s), accuracy {} (phase error {} rad per period at the wavemaker's highest frequency) and growth {} (the "
      "mesh's waves grow at most e^{} over time.end, mesh.smoothing_every {}), to 3 digits; Courant number c dt / dx = {}",
      str(a.dt), limit(a.dt_stability), str(bem::getOscillatorStepBound(s.tank.time.integrator)), a.omega_nyquist,
      limit(a.dt_accuracy), str(a.phase_error), limit(a.dt_growth), str(bem::kMeshWaveGrowthLog),
      s.tank.mesh.smoothing_every,
      std::isfinite(a.dt_courant) ? fmt::format("{:.3g}", a.dt / a.dt_courant) : std::string("none"));
}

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
