// The resolved scenario: the full tree with defaults filled in, and its YAML text
// with units and choices as comments (nwt check).
#include "scenario_reader.h"

namespace nwt::app {
namespace detail {
namespace {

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

}  // namespace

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
  // Written where it is not zone, or where its default depends on the bodies (then a
  // reloaded tree, a checkpoint's, gets the same); trees without bodies stay as before.
  if (w.absorption != bem::Absorption::Zone || (bodies.IsSequence() && bodies.size() > 0))
    r["wavemaker"]["absorption"] = nameOf(kAbsorptions, w.absorption);
  r["beach"]["enabled"] = o.beach.enabled;
  r["beach"]["length"] = scalar(o.beach.length);
  r["beach"]["strength"] = scalar(o.beach.strength);
  r["beach"]["left_length"] = scalar(o.beach.left_length);
  if (o.breaking.mode != bem::BreakingMode::Model)  // the default's trees stay as before
    r["waves"]["breaking"] = nameOf(kBreaking, o.breaking.mode);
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
  r["mesh"]["smoothing_points"] = o.mesh.smoothing_points;
  r["mesh"]["smoothing_taper"] = o.mesh.smoothing_taper;
  r["mesh"]["smoothing_contact_nodes"] = o.mesh.smoothing_contact_nodes;
  r["mesh"]["regrid_every"] = o.mesh.regrid_every;
  r["mesh"]["regrid_ratio"] = scalar(o.mesh.regrid_ratio);
  r["solver"]["linear"] = nameOf(kLinearSolvers, o.solver.linear);
  r["solver"]["body_loads"] = nameOf(kBodyLoads, o.solver.body_loads);
  r["solver"]["tolerance"] = scalar(o.solver.tolerance);
  r["solver"]["max_iterations"] = o.solver.max_iterations;
  r["time"]["dt"] = scalar(o.time.dt);
  r["time"]["end"] = scalar(s.run.end);
  r["time"]["integrator"] = nameOf(kIntegrators, o.time.integrator);
  r["time"]["dphidt"] = nameOf(kDphiDt, o.time.dphidt);
  r["time"]["corrector_reuse"] = scalar(o.time.corrector_reuse);
  r["time"]["structure_substeps"] = s.run.structure_substeps;
  r["initial"]["type"] = nameOf(kInitial, o.initial.type);
  r["initial"]["amplitude"] = scalar(o.initial.amplitude);
  r["initial"]["mode"] = o.initial.mode;
  r["initial"]["x0"] = scalar(o.initial.x0);
  r["initial"]["statics"] = s.statics;
  r["gauges"] = YAML::Node(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < o.gauges.size(); ++i) {
    const bem::GaugeOptions& g = o.gauges[i];
    YAML::Node item;
    item["name"] = s.run.gauge_names[i];
    item["x"] = scalar(g.x);
    if (g.incident) item["incident"] = true;
    r["gauges"].push_back(item);
  }
  r["output"]["snapshot_every"] = scalar(s.output.snapshot_every);
  r["output"]["output_every"] = scalar(s.output.output_every);
  r["output"]["plots"] = s.output.plots;
  r["output"]["animation"] = s.output.animation;
  if (bodies.IsDefined()) r["bodies"] = YAML::Clone(bodies);
  if (beams.IsDefined()) r["beams"] = YAML::Clone(beams);
  return r;
}


}  // namespace detail

namespace {
using namespace detail;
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
