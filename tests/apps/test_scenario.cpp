// Scenario loader: data files, every error case (message names file:line:col,
// key, value and unit), --set overrides, wave height -> stroke, round trip.
#include "nwt/scenario/scenario.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/error.h"
#include "nwt/bem/tank/tank.h"

namespace fs = std::filesystem;
using nwt::app::loadScenario;
using nwt::app::loadScenarioFromString;
using nwt::app::Scenario;

namespace {

const std::string kBase = R"(name: t
tank:
  length: 10
  depth: 1
wavemaker:
  type: flap
  hinge_height: 0
  frequency: 1
  amplitude: 0.02
  wave_height: 0
  ramp: 2
  stop: .inf
time:
  dt: 0.01
  end: 5
gauges:
  - {name: g1, x: 2}
  - {name: g2, x: 4}
)";

/// kBase with the first occurrence of `from` replaced by `to`.
std::string with(const std::string& from, const std::string& to, std::string text = kBase) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return pos == std::string::npos ? text : text.replace(pos, from.size(), to);
}

/// Loads `text` (as "t.yaml") expecting an InputError for `key` whose message
/// contains every one of `parts`; returns the message.
std::string expectError(const std::string& text, const std::string& key,
                        std::initializer_list<std::string> parts,
                        const std::vector<std::string>& sets = {}) {
  try {
    loadScenarioFromString(text, "t.yaml", sets);
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    for (const auto& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << "\n  lacks: " << p;
    return e.what();
  }
  ADD_FAILURE() << "no InputError for key " << key;
  return "";
}

void expectSameOptions(const Scenario& a, const Scenario& b) {
  const auto &x = a.tank, &y = b.tank;
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(x.fluid.density, y.fluid.density);
  EXPECT_EQ(x.fluid.gravity, y.fluid.gravity);
  EXPECT_EQ(x.tank.length, y.tank.length);
  EXPECT_EQ(x.tank.depth, y.tank.depth);
  ASSERT_EQ(x.tank.bottom.size(), y.tank.bottom.size());
  for (std::size_t i = 0; i < x.tank.bottom.size(); ++i) {
    EXPECT_EQ(x.tank.bottom[i].x, y.tank.bottom[i].x);
    EXPECT_EQ(x.tank.bottom[i].depth, y.tank.bottom[i].depth);
  }
  EXPECT_EQ(x.wavemaker.type, y.wavemaker.type);
  EXPECT_EQ(x.wavemaker.hinge_height, y.wavemaker.hinge_height);
  EXPECT_EQ(x.wavemaker.frequency, y.wavemaker.frequency);
  EXPECT_EQ(x.wavemaker.amplitude, y.wavemaker.amplitude);
  EXPECT_EQ(x.wavemaker.wave_height, y.wavemaker.wave_height);
  EXPECT_EQ(x.wavemaker.ramp, y.wavemaker.ramp);
  EXPECT_EQ(x.wavemaker.stop, y.wavemaker.stop);
  EXPECT_EQ(x.wavemaker.signal, y.wavemaker.signal);
  EXPECT_EQ(x.wavemaker.spectrum.type, y.wavemaker.spectrum.type);
  EXPECT_EQ(x.wavemaker.spectrum.hs, y.wavemaker.spectrum.hs);
  EXPECT_EQ(x.wavemaker.spectrum.tp, y.wavemaker.spectrum.tp);
  EXPECT_EQ(x.wavemaker.spectrum.gamma, y.wavemaker.spectrum.gamma);
  EXPECT_EQ(x.wavemaker.spectrum.table_f, y.wavemaker.spectrum.table_f);
  EXPECT_EQ(x.wavemaker.spectrum.table_S, y.wavemaker.spectrum.table_S);
  EXPECT_EQ(x.wavemaker.components, y.wavemaker.components);
  EXPECT_EQ(x.wavemaker.f_min, y.wavemaker.f_min);
  EXPECT_EQ(x.wavemaker.f_max, y.wavemaker.f_max);
  EXPECT_EQ(x.wavemaker.seed, y.wavemaker.seed);
  EXPECT_EQ(x.wavemaker.random_amplitudes, y.wavemaker.random_amplitudes);
  EXPECT_EQ(x.wavemaker.frequencies, y.wavemaker.frequencies);
  EXPECT_EQ(x.wavemaker.amplitudes, y.wavemaker.amplitudes);
  EXPECT_EQ(x.wavemaker.order, y.wavemaker.order);
  EXPECT_EQ(x.wavemaker.focus_x, y.wavemaker.focus_x);
  EXPECT_EQ(x.wavemaker.focus_t, y.wavemaker.focus_t);
  EXPECT_EQ(x.wavemaker.crest, y.wavemaker.crest);
  EXPECT_EQ(x.wavemaker.table.t, y.wavemaker.table.t);
  EXPECT_EQ(x.wavemaker.table.value, y.wavemaker.table.value);
  EXPECT_EQ(x.beach.enabled, y.beach.enabled);
  EXPECT_EQ(x.beach.length, y.beach.length);
  EXPECT_EQ(x.beach.strength, y.beach.strength);
  EXPECT_EQ(x.mesh.free_surface_spacing, y.mesh.free_surface_spacing);
  EXPECT_EQ(x.mesh.wall_spacing, y.mesh.wall_spacing);
  EXPECT_EQ(x.mesh.bottom_spacing, y.mesh.bottom_spacing);
  EXPECT_EQ(x.mesh.smoothing_every, y.mesh.smoothing_every);
  EXPECT_EQ(x.mesh.smoothing_points, y.mesh.smoothing_points);
  EXPECT_EQ(x.mesh.smoothing_taper, y.mesh.smoothing_taper);
  EXPECT_EQ(x.mesh.regrid_every, y.mesh.regrid_every);
  EXPECT_EQ(x.mesh.regrid_ratio, y.mesh.regrid_ratio);
  EXPECT_EQ(x.time.dt, y.time.dt);
  EXPECT_EQ(a.run.end, b.run.end);
  EXPECT_EQ(a.run.structure_substeps, b.run.structure_substeps);
  EXPECT_EQ(x.time.integrator, y.time.integrator);
  EXPECT_EQ(x.time.dphidt, y.time.dphidt);
  EXPECT_EQ(x.initial.type, y.initial.type);
  EXPECT_EQ(x.initial.amplitude, y.initial.amplitude);
  EXPECT_EQ(x.initial.mode, y.initial.mode);
  EXPECT_EQ(x.initial.x0, y.initial.x0);
  ASSERT_EQ(x.gauges.size(), y.gauges.size());
  for (std::size_t i = 0; i < x.gauges.size(); ++i) {
    EXPECT_EQ(a.run.gauge_names.at(i), b.run.gauge_names.at(i));
    EXPECT_EQ(x.gauges[i].x, y.gauges[i].x);
  }
  EXPECT_EQ(a.output.snapshot_every, b.output.snapshot_every);
  EXPECT_EQ(a.output.output_every, b.output.output_every);
  EXPECT_EQ(a.output.plots, b.output.plots);
}

void expectRoundTrip(const Scenario& s) {
  const std::string text = nwt::app::resolvedYaml(s);
  SCOPED_TRACE(text);
  expectSameOptions(s, loadScenarioFromString(text, "resolved.yaml"));
}

}  // namespace

TEST(Scenario, EveryDataFileLoadsHasTheRequiredKeysAndRoundTrips) {
  const fs::path dir = fs::path(NWT_SOURCE_DIR) / "data";
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))  // sweep files (key `scenario`): test_sweep
      if (e.path().extension() == ".yaml" && !YAML::LoadFile(e.path().string())["scenario"]) files.push_back(e.path());
  if (files.empty()) GTEST_SKIP() << "no data/*.yaml yet";
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    const Scenario s = loadScenario(f.string());
    // The wave-tank issue requires these keys written out in every data file.
    const YAML::Node raw = YAML::LoadFile(f.string());
    for (const char* key : {"tank.length", "tank.depth", "wavemaker.type", "wavemaker.hinge_height",
                            "wavemaker.frequency", "wavemaker.amplitude", "wavemaker.wave_height",
                            "wavemaker.ramp", "wavemaker.stop", "time.dt", "time.end", "gauges"}) {
      const std::string k = key;
      const auto dot = k.find('.');
      const YAML::Node section = raw[k.substr(0, dot)];
      EXPECT_TRUE(section.IsDefined() && (dot == std::string::npos || section[k.substr(dot + 1)].IsDefined()))
          << "missing key " << key;
    }
    expectRoundTrip(s);
  }
}

TEST(Scenario, DefaultsAndValues) {
  const Scenario s = loadScenarioFromString("tank: {length: 8, depth: 0.5}\ntime: {dt: 0.02, end: 3}\n",
                                            "cases/still_water.yaml");
  EXPECT_EQ(s.name, "still_water");  // default: the file stem
  EXPECT_EQ(s.path, "cases/still_water.yaml");
  EXPECT_EQ(s.tank.tank.length, 8.0);
  EXPECT_EQ(s.tank.fluid.density, 1000.0);
  EXPECT_EQ(s.tank.fluid.gravity, 9.81);
  EXPECT_EQ(s.tank.wavemaker.type, nwt::bem::WavemakerType::Flap);
  EXPECT_EQ(s.tank.wavemaker.amplitude, 0.0);
  EXPECT_TRUE(std::isinf(s.tank.wavemaker.stop));
  EXPECT_EQ(s.tank.wavemaker.ramp, 2.0);
  EXPECT_EQ(s.tank.mesh.bottom_spacing, 0.1);
  EXPECT_EQ(s.tank.time.integrator, nwt::bem::Integrator::RK4);
  EXPECT_EQ(s.tank.time.dphidt, nwt::bem::DphiDtMethod::BoundaryValueProblem);
  EXPECT_TRUE(s.tank.gauges.empty());
  EXPECT_EQ(s.output.snapshot_every, 0.5);
  EXPECT_TRUE(s.output.plots);
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_EQ(s.resolved["fluid"]["density"].as<double>(), 1000.0);  // defaults filled in
  EXPECT_EQ(s.resolved["wavemaker"]["stop"].Scalar(), ".inf");
  expectRoundTrip(s);

  const Scenario b = loadScenarioFromString(kBase, "t.yaml");
  EXPECT_EQ(b.name, "t");
  ASSERT_EQ(b.tank.gauges.size(), 2u);
  EXPECT_EQ(b.run.gauge_names, (std::vector<std::string>{"g1", "g2"}));
  EXPECT_EQ(b.tank.gauges[1].x, 4.0);
  EXPECT_EQ(b.tank.wavemaker.amplitude, 0.02);
}

TEST(Scenario, ExactMessages) {
  EXPECT_EQ(expectError(with("depth: 1", "depth: -1"), "tank.depth", {}),
            "t.yaml:4:10: tank.depth = -1 m: must be > 0");
  EXPECT_EQ(expectError(with("length: 10", "lenght: 10"), "tank.lenght", {}),
            "t.yaml:3:3: unknown key `tank.lenght`; did you mean `tank.length`?");
}

TEST(Scenario, SyntaxAndStructureErrors) {
  expectError(with("depth: 1", "depth: [1, 2"), "", {"t.yaml:", "YAML syntax error"});
  expectError("", "", {"t.yaml: the scenario is empty"});
  expectError("- 1\n- 2\n", "", {"t.yaml: a scenario must be a map"});
  expectError(with("tank:\n  length: 10\n  depth: 1\n", "tank: 5\n"), "tank", {"t.yaml:2:7", "tank = 5: expected a map of keys"});
  expectError(with("depth: 1", "depth: 1\n  depth: 2"), "tank.depth", {"t.yaml:5:3", "duplicate key `tank.depth`"});
  expectError(with("name: t", "name: t\ndensity: 900"), "density",
              {"t.yaml:2:1", "unknown key `density`; did you mean `fluid.density`?"});
  expectError(with("{name: g2, x: 4}", "{name: g2, xx: 4}"), "gauges.1.xx",
              {"t.yaml:18:16", "did you mean `gauges.1.x`?"});
}

TEST(Scenario, TypeAndMissingErrors) {
  expectError(with("depth: 1", "depth: deep"), "tank.depth", {"t.yaml:4:10", "tank.depth = deep: expected a number in m"});
  expectError(with("depth: 1", "depth:"), "tank.depth", {"t.yaml:4:3", "tank.depth = (empty): expected a number in m"});
  expectError(with("end: 5", "end: .inf"), "time.end", {"t.yaml:15:8", "expected a finite number in s"});
  expectError(with("type: flap", "type: flapp"), "wavemaker.type",
              {"t.yaml:6:9", "wavemaker.type = flapp: expected one of flap, piston, none; did you mean `flap`?"});
  expectError(with("  length: 10\n", ""), "tank.length", {"t.yaml:3:3", "missing required key `tank.length` (a number in m)"});
  expectError(with("time:\n  dt: 0.01\n  end: 5\n", ""), "time.end", {"t.yaml: missing required key `time.end`"});
  expectError(with("stop: .inf", "stop: never"), "wavemaker.stop", {"t.yaml:12:9", "expected a number in s or .inf"});
  expectError(kBase + "mesh: {smoothing_every: 2.5}\n", "mesh.smoothing_every", {"expected an integer number of steps"});
  expectError(kBase + "mesh: {regrid_every: 2.5}\n", "mesh.regrid_every", {"expected an integer number of steps"});
  expectError(kBase + "mesh: {regrid_every: -1}\n", "mesh.regrid_every", {"t.yaml:", "must be >= 0"});
  expectError(kBase + "mesh: {regrid_ratio: 0.9}\n", "mesh.regrid_ratio", {"t.yaml:", "must be 0 (regrid at every check) or > 1"});
  expectError(kBase + "mesh: {regrid_ratio: .inf}\n", "mesh.regrid_ratio", {"expected a finite number"});
  expectError(kBase + "beach: {enabled: maybe}\n", "beach.enabled", {"beach.enabled = maybe: expected true or false"});
  expectError(with("gauges:\n  - {name: g1, x: 2}\n  - {name: g2, x: 4}\n", "gauges: 3\n"), "gauges", {"expected a list"});
  expectError(with("{name: g2, x: 4}", "{x: 4}"), "gauges.1.name", {"t.yaml:18:5", "missing required key `gauges.1.name`"});
}

TEST(Scenario, RangeErrors) {
  expectError(with("length: 10", "length: 0"), "tank.length", {"t.yaml:3:11", "tank.length = 0 m: must be > 0"});
  expectError(with("dt: 0.01", "dt: -0.01"), "time.dt", {"t.yaml:14:7", "time.dt = -0.01 s: must be in (0, time.end = 5 s]"});
  expectError(with("end: 5", "end: 0"), "time.end", {"t.yaml:15:8", "time.end = 0 s: must be > 0"});
  expectError(kBase + "fluid: {density: -1000}\n", "fluid.density", {"t.yaml:19:18", "fluid.density = -1000 kg/m^3: must be > 0"});
  expectError(kBase + "fluid: {gravity: 0}\n", "fluid.gravity", {"t.yaml:19:18", "fluid.gravity = 0 m/s^2: must be > 0"});
  for (const char* key : {"free_surface_spacing", "wall_spacing", "bottom_spacing"})
    expectError(kBase + "mesh: {" + key + ": 0}\n", std::string("mesh.") + key, {"t.yaml:19:", " = 0 m: must be in (0, "});
  expectError(with("hinge_height: 0", "hinge_height: 1"), "wavemaker.hinge_height",
              {"t.yaml:7:17", "wavemaker.hinge_height = 1 m: must be in [0, tank.depth = 1 m)"});
  expectError(with("hinge_height: 0", "hinge_height: -0.1"), "wavemaker.hinge_height", {"= -0.1 m: must be in [0,"});
  expectError(with("{name: g2, x: 4}", "{name: g2, x: 10.5}"), "gauges.1.x",
              {"t.yaml:18:19", "gauges.1.x = 10.5 m: must be in [0, tank.length = 10 m]"});
  expectError(with("{name: g2, x: 4}", "{name: g1, x: 4}"), "gauges.1.name",
              {"t.yaml:18:12", "gauges.1.name = g1: expected a name not used before (duplicate of gauges.0.name)"});
  expectError(with("amplitude: 0.02", "amplitude: -0.02"), "wavemaker.amplitude",
              {"t.yaml:9:14", "wavemaker.amplitude = -0.02 m: must be >= 0"});
  expectError(with("wave_height: 0", "wave_height: 0.05"), "wavemaker.wave_height",
              {"t.yaml:10:16", "wavemaker.wave_height = 0.05 m gives the amplitude 0.0165341 m, but "
                               "wavemaker.amplitude = 0.02 m: give wavemaker.amplitude or wavemaker.wave_height, not both > 0"});
  expectError(with("frequency: 1", "frequency: 0"), "wavemaker.frequency",
              {"t.yaml:8:14", "wavemaker.frequency = 0 Hz: must be > 0 when the wavemaker moves"});
  expectError(with("  frequency: 1\n", ""), "wavemaker.frequency", {"missing required key `wavemaker.frequency`"});
  expectError(kBase + "beach: {enabled: true, length: 10}\n", "beach.length",
              {"t.yaml:19:32", "beach.length = 10 m: must be in (0, tank.length = 10 m)"});
  expectError(kBase + "beach: {enabled: true}\n", "beach.length", {"missing required key `beach.length`"});
  expectError(kBase + "initial: {type: solitary_wave, amplitude: 0.1, x0: -1}\n", "initial.x0",
              {"t.yaml:19:52", "initial.x0 = -1 m: must be in [0, tank.length = 10 m]"});
  expectError(kBase + "initial: {type: solitary_wave}\n", "initial.amplitude", {"initial.amplitude = 0 m: must be in (0,"});
  expectError(kBase + "initial: {mode: 0}\n", "initial.mode", {"initial.mode = 0: must be >= 1"});
  expectError(kBase + "output: {snapshot_every: -1}\n", "output.snapshot_every", {"= -1 s: must be >= 0"});
  expectError(with("ramp: 2", "ramp: -2"), "wavemaker.ramp", {"t.yaml:11:9", "= -2 s: must be >= 0"});
  expectError(with("stop: .inf", "stop: 0"), "wavemaker.stop", {"= 0 s: must be > 0"});
  // At most 1e8 steps (time.end 5 s / 1e8 = 5e-8 s).
  expectError(with("dt: 0.01", "dt: 1e-9"), "time.dt", {"t.yaml:14:7", "time.dt = 1e-09 s: must be >= time.end / 1e8 = 5e-08 s (it gives 5e+09 steps)"});
  expectError(kBase + "solver: {tolerance: 0.1}\n", "solver.tolerance", {"t.yaml:19:21", "solver.tolerance = 0.1: must be in (0, 1e-3]"});
  expectError(kBase + "solver: {linear: lu}\n", "solver.linear", {"t.yaml:19:18", "solver.linear"});
  expectError(kBase + "mesh: {free_surface_spacing: 0.05, body_spacing: 0.1}\n", "mesh.body_spacing",
              {"t.yaml:19:50", "mesh.body_spacing = 0.1 m: must be 0 (off) or in [mesh.free_surface_spacing / 100, "
                               "mesh.free_surface_spacing] = [0.0005, 0.05] m"});
  expectError(kBase + "mesh: {body_transition: -1}\n", "mesh.body_transition",
              {"t.yaml:19:25", "mesh.body_transition = -1 m: must be > 0 and finite"});
}

TEST(Scenario, IdleWavemakerIgnoresItsMotionKeys) {
  // type none: amplitude and wave_height ignored; a still flap needs no frequency.
  const Scenario s = loadScenarioFromString(
      with("type: flap", "type: none", with("amplitude: 0.02", "amplitude: -1", with("frequency: 1", "frequency: 0"))),
      "t.yaml");
  EXPECT_EQ(s.tank.wavemaker.type, nwt::bem::WavemakerType::None);
  EXPECT_EQ(s.tank.wavemaker.amplitude, 0.0);
  const Scenario still = loadScenarioFromString(with("amplitude: 0.02", "amplitude: 0", with("frequency: 1", "frequency: 0")), "t.yaml");
  EXPECT_EQ(still.tank.wavemaker.frequency, 0.0);
  // ... but an enabled beach does (its damping scales with omega).
  expectError(with("type: flap", "type: none", with("frequency: 1", "frequency: 0")) + "beach: {enabled: true, length: 3}\n",
              "wavemaker.frequency", {"must be > 0 when beach.enabled"});
}

TEST(Scenario, MissingFile) {
  try {
    loadScenario("/nonexistent/dir/x.yaml");
    FAIL();
  } catch (const nwt::InputError& e) {
    EXPECT_STREQ(e.what(), "cannot open scenario file `/nonexistent/dir/x.yaml`: No such file or directory");
  }
}

TEST(Scenario, SetOverrides) {
  const Scenario s = loadScenarioFromString(
      kBase, "t.yaml", {"wavemaker.frequency=0.9", "gauges.1.x=4.5", "gauges.0.name=front", "beach.enabled=true",
                        "beach.length=2.5", "time.integrator=abm4", "bodies=[{name: hull, shape: circle, radius: 0.1, mass: 15.7, inertia: 0.08, position: [5.0, 0.0]}]"});
  EXPECT_EQ(s.tank.wavemaker.frequency, 0.9);
  EXPECT_EQ(s.tank.gauges[1].x, 4.5);
  EXPECT_EQ(s.run.gauge_names[0], "front");
  EXPECT_TRUE(s.tank.beach.enabled);
  EXPECT_EQ(s.tank.beach.length, 2.5);
  EXPECT_EQ(s.tank.time.integrator, nwt::bem::Integrator::ABM4);
  EXPECT_EQ(s.resolved["bodies"][0]["name"].Scalar(), "hull");
  ASSERT_EQ(s.bodies.size(), 1u);
  EXPECT_EQ(s.bodies[0].section.radius, 0.1);
  EXPECT_EQ(s.bodies[0].position.x(), 5.0);
  expectRoundTrip(s);
  // a later --set wins; a whole list can be replaced
  const Scenario t = loadScenarioFromString(kBase, "t.yaml", {"tank.depth=2", "tank.depth=3", "gauges=[]"});
  EXPECT_EQ(t.tank.tank.depth, 3.0);
  EXPECT_TRUE(t.tank.gauges.empty());

  expectError(kBase, "wavemaker.freq", {"--set wavemaker.freq=1: unknown key `wavemaker.freq`; did you mean `wavemaker.frequency`?"},
              {"wavemaker.freq=1"});
  expectError(kBase, "gauges.5.x", {"--set gauges.5.x=1: index 5 is beyond the list `gauges` of 2 entries"}, {"gauges.5.x=1"});
  expectError(kBase, "tank.depth", {"--set tank.depth: expected KEY=VALUE"}, {"tank.depth"});
  expectError(kBase, "tank.depth", {"the value is not valid YAML"}, {"tank.depth=[1"});
  // validation covers overridden values and names --set as their origin
  EXPECT_EQ(expectError(kBase, "tank.depth", {}, {"tank.depth=-1"}),
            "t.yaml (--set tank.depth=-1): tank.depth = -1 m: must be > 0");
  expectError(kBase, "gauges.1.x", {"t.yaml (--set gauges.1.x=12): gauges.1.x = 12 m"}, {"gauges.1.x=12"});
  expectError(kBase, "gauges.0.x", {"t.yaml (--set gauges=[{name: a, x: -1}]): gauges.0.x = -1 m"},
              {"gauges=[{name: a, x: -1}]"});
  expectError(kBase, "beach.length", {"t.yaml (--set beach.enabled=true): missing required key `beach.length`"},
              {"beach.enabled=true"});
}

TEST(Scenario, WaveHeightGivesTheBieselAmplitude) {
  // Piston, f = 0.5 Hz, h = 1 m, g = 9.81: omega^2 = g k tanh(k h) gives k = 1.20474 1/m;
  // H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh) = 1.16263, so H = 0.05 m needs
  // a = H / (2 H/S) = 0.0215030 m.
  const Scenario p = loadScenarioFromString(
      with("type: flap", "type: piston",
           with("frequency: 1", "frequency: 0.5", with("amplitude: 0.02", "amplitude: 0", with("wave_height: 0", "wave_height: 0.05")))),
      "t.yaml");
  EXPECT_NEAR(p.tank.wavemaker.amplitude, 0.0215030, 1e-6);
  EXPECT_EQ(p.tank.wavemaker.wave_height, 0.05);
  EXPECT_EQ(p.resolved["wavemaker"]["amplitude"].as<double>(), 0.0);  // "from the height", as in the file
  expectRoundTrip(p);

  // Flap hinged 0.2 m above the bottom: the same relation through bieselFlap.
  const Scenario f = loadScenarioFromString(
      with("hinge_height: 0", "hinge_height: 0.2", with("amplitude: 0.02", "amplitude: 0", with("wave_height: 0", "wave_height: 0.04"))),
      "t.yaml");
  namespace an = nwt::bem::analytic;
  const double k = an::waveNumber(2 * M_PI * 1.0, 1.0, 9.81);
  EXPECT_NEAR(f.tank.wavemaker.amplitude, 0.04 / (2 * an::bieselFlap(k, 1.0, 0.2)), 1e-12);
  expectRoundTrip(f);
}

TEST(Scenario, ResolutionWarning) {
  // f = 2 Hz in 1 m: lambda = 0.39 m, spacing 0.1 m -> 3.9 nodes per wavelength.
  const Scenario s = loadScenarioFromString(kBase + "mesh: {free_surface_spacing: 0.1}\n", "t.yaml",
                                            {"wavemaker.frequency=2"});
  ASSERT_EQ(s.warnings.size(), 2u);  // and the 2 Hz stroke is steep: k H / 2 = 0.604
  EXPECT_EQ(s.warnings[0], "free surface: 3.9 nodes per wavelength (lambda = 0.39 m, spacing 0.1 m); at least 10 advised");
  EXPECT_NE(s.warnings[1].find("linear wave steepness"), std::string::npos) << s.warnings[1];
  EXPECT_TRUE(loadScenarioFromString(kBase, "t.yaml").warnings.empty());
}

TEST(Scenario, ResolvedYamlRoundTripsEverything) {
  const std::string text = kBase + R"(fluid: {density: 1025, gravity: 9.80665}
beach: {enabled: true, length: 3.3, strength: 0.7}
mesh: {free_surface_spacing: 0.04, wall_spacing: 0.03, bottom_spacing: 0.2, smoothing_every: 5, regrid_every: 10, regrid_ratio: 1.5}
initial: {type: standing_wave, amplitude: 0.01, mode: 2, x0: 1.5}
output: {snapshot_every: 0.25, output_every: 0.05, plots: false}
)";
  const Scenario s = loadScenarioFromString(with("stop: .inf", "stop: 30", text), "t.yaml", {"time.dphidt=backward_difference"});
  const std::string yaml = nwt::app::resolvedYaml(s);
  EXPECT_NE(yaml.find("depth: 1  # [m]"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("# flap | piston | none"), std::string::npos) << yaml;
  expectRoundTrip(s);
  const Scenario again = loadScenarioFromString(yaml, "r.yaml");
  EXPECT_EQ(nwt::app::resolvedYaml(again).substr(yaml.find('\n')), yaml.substr(yaml.find('\n')));  // a fixed point
}

// Bodies round-trip through the resolved YAML, and their placement is checked.
TEST(Scenario, BodiesRoundTripAndArePlaced) {
  const std::string text = kBase + R"(bodies:
  - name: hull
    shape: polygon
    vertices: [[-0.2, -0.1], [0.2, -0.1], [0.2, 0.1], [-0.2, 0.1]]
    mass: 40
    inertia: 0.67
    position: [5.0, 0.0]
    initial: {dy: 0.01}
    node_grading: 1.5
)";
  const Scenario s = loadScenarioFromString(text, "t.yaml");
  ASSERT_EQ(s.bodies.size(), 1u);
  EXPECT_EQ(s.bodies[0].mass, 40.0);
  EXPECT_EQ(s.bodies[0].section.node_grading, 1.5);
  EXPECT_EQ(s.hullSections()[0].node_grading, 1.5);
  EXPECT_EQ(s.bodies[0].release.y(), 0.01);
  const Scenario again = loadScenarioFromString(nwt::app::resolvedYaml(s), "r.yaml");
  EXPECT_EQ(again.bodies[0].section.vertices_B, s.bodies[0].section.vertices_B);
  EXPECT_EQ(again.bodies[0].section.node_grading, 1.5);
  EXPECT_EQ(again.resolved["bodies"][0]["mass"].as<double>(), 40.0);
  // out of the water, self-intersecting, unknown key with a hint
  auto message = [&](const std::vector<std::string>& sets) {
    try {
      loadScenarioFromString(text, "t.yaml", sets);
    } catch (const nwt::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({"bodies.0.position=[5.0, 0.5]"}).find("body `hull` must pierce the still water surface exactly "
                                                          "twice (found 0 crossings of y = 0): lower it, or check"),
            std::string::npos)
      << message({"bodies.0.position=[5.0, 0.5]"});
  EXPECT_NE(message({"bodies.0.vertices=[[-0.2, -0.1], [0.2, -0.1], [0.2, 0.1], [-0.1, -0.2], [-0.2, 0.1]]"}).find("intersect"), std::string::npos);
  EXPECT_NE(message({"bodies.0.mass=0"}).find("bodies.0.mass = 0 kg/m"), std::string::npos);
  EXPECT_NE(message({"bodies.0.node_grading=0.5"}).find("bodies.0.node_grading = 0.5: must be in [1, 3]"), std::string::npos);
  // at the file line; a circle's nodes are uniform
  expectError(kBase + "bodies: [{shape: polygon, vertices: [[-0.2, -0.1], [0.2, -0.1], [0.2, 0.1], [-0.2, 0.1]], "
                      "mass: 40, inertia: 0.67, position: [5.0, 0.0], node_grading: 3.5}]\n",
              "bodies.0.node_grading", {"t.yaml:", "bodies.0.node_grading = 3.5: must be in [1, 3]"});
  expectError(kBase + "bodies: [{shape: circle, radius: 0.1, mass: 15.7, inertia: 0.08, position: [5.0, 0.0], "
                      "node_grading: 2}]\n",
              "bodies.0.node_grading", {"bodies.0.node_grading = 2: a circle's nodes are uniform"});
}

// bodies.N.mooring (soft horizontal line): read, and its bad values at the line.
TEST(Scenario, Mooring) {
  const std::string body = "bodies: [{shape: circle, radius: 0.1, mass: 15.7, inertia: 0.08, position: [5.0, 0.0], ";
  const Scenario sc = loadScenarioFromString(kBase + body + "mooring: {stiffness: 20, damping: 3, point: [0.05, -0.02]}}]\n", "t.yaml");
  EXPECT_EQ(sc.bodies[0].mooring.stiffness, 20.0);
  EXPECT_EQ(sc.bodies[0].mooring.damping, 3.0);
  EXPECT_EQ(sc.bodies[0].mooring.point_B, Eigen::Vector2d(0.05, -0.02));
  EXPECT_FALSE(loadScenarioFromString(kBase + body + "}]\n", "t.yaml").bodies[0].mooring.enabled());
  expectError(kBase + body + "mooring: {stiffness: -20}}]\n", "bodies.0.mooring.stiffness",
              {"t.yaml:19:", "bodies.0.mooring.stiffness = -20 N/m: must be >= 0"});
  expectError(kBase + body + "mooring: {stiffness: 0}}]\n", "bodies.0.mooring", {"t.yaml:19:", "would do nothing"});
  expectError(kBase + body + "mooring: {stifness: 20}}]\n", "bodies.0.mooring.stifness", {"t.yaml:19:"});
  expectError(kBase + body + "mooring: {stiffness: 20}, motion: {type: fixed}}]\n", "bodies.0.mooring",
              {"t.yaml:19:", "is not free"});
}

// beams.N.wet_deck (the air gap's underside) and output.animation: defaults, values, the
// resolved tree, and bad values at their line.
TEST(Scenario, WetDeckAndAnimation) {
  const std::string two = "bodies: [{name: a, shape: circle, radius: 0.1, mass: 15.7, inertia: 0.08, position: [4.5, 0.0]},"
                          " {name: b, shape: circle, radius: 0.1, mass: 15.7, inertia: 0.08, position: [5.5, 0.0]}]\n";
  const std::string beam = "beams: [{from: a, to: b";
  const Scenario plain = loadScenarioFromString(kBase + two + beam + "}]\n", "t.yaml");
  EXPECT_EQ(plain.beams[0].wet_deck.offset, 0.0);
  EXPECT_FALSE(plain.beams[0].wet_deck.stop_on_contact);
  EXPECT_FALSE(plain.output.animation);
  EXPECT_FALSE(plain.resolved["beams"][0]["wet_deck"].IsDefined());  // beams as given
  EXPECT_EQ(plain.resolved["output"]["animation"].as<bool>(), false);
  const Scenario sc = loadScenarioFromString(
      kBase + two + beam + ", wet_deck: {offset: 0.05, on_contact: stop}}]\n", "t.yaml", {"output.animation=true"});
  EXPECT_EQ(sc.beams[0].wet_deck.offset, 0.05);
  EXPECT_TRUE(sc.beams[0].wet_deck.stop_on_contact);
  EXPECT_TRUE(sc.output.animation);
  const Scenario again = loadScenarioFromString(nwt::app::resolvedYaml(sc), "r.yaml");
  EXPECT_EQ(again.beams[0].wet_deck.offset, 0.05);
  EXPECT_TRUE(again.beams[0].wet_deck.stop_on_contact);
  EXPECT_TRUE(again.output.animation);
  expectError(kBase + two + beam + ", wet_deck: {offset: -0.1}}]\n", "beams.0.wet_deck.offset",
              {"t.yaml:20:", "beams.0.wet_deck.offset = -0.1 m: must be >= 0"});
  expectError(kBase + two + beam + ", wet_deck: {on_contact: halt}}]\n", "beams.0.wet_deck.on_contact",
              {"t.yaml:20:", "expected one of report, stop"});
  expectError(kBase + two + beam + ", wet_deck: {ofset: 0.1}}]\n", "beams.0.wet_deck.ofset",
              {"t.yaml:20:", "did you mean `beams.0.wet_deck.offset`?"});
  expectError(kBase + two + beam + ", wet_deck: 0.1}]\n", "beams.0.wet_deck", {"t.yaml:20:", "a map (offset, on_contact)"});
}

// bodies.N.damping: the given coefficients, Ikeda's roll terms (a circle: round bilge about its
// centre of mass, the frequency given or the lone hull's hydrostatic one), and every bad value
// at its line with its unit.
TEST(Scenario, Damping) {
  const std::string body = "bodies: [{shape: circle, radius: 0.1, mass: 15.7, inertia: 0.08, position: [5.0, 0.0], "
                           "center_of_mass: [0, -0.03], ";
  const Scenario sc = loadScenarioFromString(
      kBase + body + "damping: {linear: [1, 2, 0.5], quadratic: [0, 30, 4.5]}}]\n", "t.yaml");
  const auto& d = sc.bodies[0].damping;
  EXPECT_TRUE(d.enabled());
  EXPECT_EQ(d.totalLinear(), Eigen::Vector3d(1, 2, 0.5));
  EXPECT_EQ(d.totalQuadratic(), Eigen::Vector3d(0, 30, 4.5));
  EXPECT_FALSE(d.ikeda);
  EXPECT_FALSE(loadScenarioFromString(kBase + body + "}]\n", "t.yaml").bodies[0].damping.enabled());
  // roll: ikeda adds its terms to the given roll ones; frequency in Hz.
  const Scenario ik = loadScenarioFromString(
      kBase + body + "damping: {linear: [0, 0, 0.5], roll: ikeda, frequency: 1.5, viscosity: 1.1e-6}}]\n", "t.yaml");
  const auto& k = ik.bodies[0].damping;
  ASSERT_TRUE(k.ikeda);
  EXPECT_EQ(k.ikeda->eddy_method, "round_bilge");
  EXPECT_NEAR(k.ikeda_options.frequency, 2 * M_PI * 1.5, 1e-12);
  EXPECT_EQ(k.ikeda_options.viscosity, 1.1e-6);
  EXPECT_NEAR(k.ikeda->section.OG, 0.03, 1e-15);
  EXPECT_DOUBLE_EQ(k.totalLinear()(2), 0.5 + k.ikeda->B1());
  EXPECT_DOUBLE_EQ(k.totalQuadratic()(2), k.ikeda->B2());
  expectRoundTrip(ik);
  // Without a frequency: sqrt(K44 / I) of the upright hull, K44 = rho g (b^3/12 + A (y_B - y_G))
  // = rho g (0.2^3/12 - (pi 0.01 / 2)(4 0.1 / 3 pi - 0.03)) for the half-immersed circle.
  const Scenario dflt = loadScenarioFromString(kBase + body + "damping: {roll: ikeda}}]\n", "t.yaml");
  const double k44 = 9810.0 * (0.008 / 12.0 - 0.5 * M_PI * 0.01 * (0.4 / (3 * M_PI) - 0.03));
  EXPECT_NEAR(dflt.bodies[0].damping.ikeda_options.frequency, std::sqrt(k44 / 0.08), 2e-3 * std::sqrt(k44 / 0.08));
  const struct {
    const char* damping;  // the body's damping map, its key and a part of the message
    const char* key;
    const char* message;
  } bad[] = {
      {"{quadratic: [0, 0, -3]}", "bodies.0.damping.quadratic.2",
       "bodies.0.damping.quadratic.2 (roll) = -3 N m s^2/rad^2: must be >= 0"},
      {"{linear: [1, 2]}", "bodies.0.damping.linear",
       "expected a list of 3 numbers [sway N s/m^2, heave N s/m^2, roll N m s/rad]"},
      {"{linear: [0, 0, 0]}", "bodies.0.damping", "would do nothing"},
      {"{roll: ikeda, frequency: -1}", "bodies.0.damping.frequency", "bodies.0.damping.frequency = -1 Hz: must be > 0"},
      {"{roll: ikedaa}", "bodies.0.damping.roll", "expected one of none, ikeda; did you mean `ikeda`?"},
      {"{linear: [1, 0, 0], viscosity: 1e-6}", "bodies.0.damping.viscosity", "is an input of `roll: ikeda`"},
      {"{roll: ikeda, bilge_radius: 0.5}", "bodies.0.damping.roll", "bilge radius R = 0.5 m"},
      {"{linear: [1, 0, 0]}, motion: {type: fixed}", "bodies.0.damping", "is not free"},
      {"{linar: [1, 0, 0]}", "bodies.0.damping.linar", "did you mean `bodies.0.damping.linear`?"},
  };
  for (const auto& c : bad)
    expectError(kBase + body + "damping: " + c.damping + "}]\n", c.key, {"t.yaml:19:", c.message});
  // The centre of mass at the keel: no Ikeda (the axis must be above the keel).
  expectError(kBase + "bodies: [{shape: circle, radius: 0.1, mass: 15.7, inertia: 0.08, position: [5.0, 0.0], "
                      "center_of_mass: [0, -0.1], damping: {roll: ikeda, frequency: 1}}]\n",
              "bodies.0.damping.roll", {"t.yaml:19:", "the roll axis below the waterline"});
  // On a roll rig, Ikeda's terms are about the axle (OG its depth: 0.02 m above the waterline,
  // -0.02), and Kato's default frequency uses the inertia about it, I_G + m |GA|^2.
  const Scenario rig = loadScenarioFromString(
      kBase + body + "motion: {type: free, dofs: [roll], axis: [0, 0.02]}, damping: {roll: ikeda}}]\n", "t.yaml");
  EXPECT_NEAR(rig.bodies[0].damping.ikeda->section.OG, -0.02, 1e-15);
  EXPECT_NEAR(rig.bodies[0].damping.ikeda_options.frequency, std::sqrt(k44 / (0.08 + 15.7 * 0.05 * 0.05)),
              2e-3 * std::sqrt(k44 / 0.08));
}

// Warnings with numbers: a stroke beyond the linear range, a step beyond the
// Courant-type limit, a beach shorter than one wavelength (kBase: 1 Hz in 1 m of
// water, lambda = 1.56 m, c = 1.56 m/s).
TEST(Scenario, WarningsGiveTheirNumbers) {
  auto warnings = [](const std::vector<std::string>& sets) {
    std::string all;
    for (const auto& w : loadScenarioFromString(kBase, "t.yaml", sets).warnings) all += w + "\n";
    return all;
  };
  EXPECT_EQ(warnings({}), "");
  const std::string steep = warnings({"wavemaker.amplitude=0.1"});
  EXPECT_NE(steep.find("linear wave steepness k H / 2 = "), std::string::npos) << steep;
  const std::string courant = warnings({"time.dt=0.05"});
  EXPECT_NE(courant.find("Courant number c dt / dx = "), std::string::npos) << courant;
  const std::string unstable = warnings({"time.dt=0.2"});  // RK4: omega_N dt = 3.5 > 2.4
  EXPECT_NE(unstable.find("for the mesh's shortest wave"), std::string::npos) << unstable;
  const std::string beach = warnings({"beach.enabled=true", "beach.length=1.0"});
  EXPECT_NE(beach.find("beach.length = 1 m is shorter than one wavelength (1.56 m)"), std::string::npos) << beach;
  // An irregular sea: S_p = 2 pi Hs / (g Tp^2) = 2 pi 0.11 / 9.81 = 0.0705 > 1/15 at Tp = 1 s;
  // Hs = 0.08 m gives 0.0512, within the limit.
  auto sea = [&](const std::string& hs) {
    return warnings({"wavemaker.signal=irregular", "wavemaker.amplitude=0", "wavemaker.spectrum=jonswap", "wavemaker.hs=" + hs,
                     "wavemaker.tp=1.0", "wavemaker.components=50", "wavemaker.f_min=0.5", "wavemaker.f_max=2.0"});
  };
  const std::string oversteep = sea("0.11");
  EXPECT_NE(oversteep.find("sea-state steepness S_p = 2 pi Hs / (g Tp^2) = 0.0705 (Hs = 0.11 m, Tp = 1 s)"),
            std::string::npos)
      << oversteep;
  EXPECT_EQ(sea("0.08").find("sea-state steepness"), std::string::npos);
}

// Inputs the fuzzer (tests/fuzz, docs/robustness.md) made crash the loader or the
// tank, now InputErrors: a list index beyond unsigned long in --set (std::stoul
// threw std::out_of_range), a node count beyond int (undefined behaviour in Tank).
TEST(Scenario, FuzzFindingsAreInputErrors) {
  expectError(kBase, "gauges.99999999999999999999.x",
              {"--set gauges.99999999999999999999.x=1: index 99999999999999999999 is beyond the list `gauges` of 2 entries"},
              {"gauges.99999999999999999999.x=1"});
  expectError(kBase + "mesh: {free_surface_spacing: 1e-6}\n", "mesh.free_surface_spacing",
              {"t.yaml:19:30", "mesh.free_surface_spacing = 1e-06 m: must be >= tank.length = 10 m / 100000 (it gives 1e+07 nodes"});
  expectError(with("length: 10", "length: 1e12"), "mesh.bottom_spacing", {"mesh.bottom_spacing = 0.1 m: must be >= tank.length = 1e+12 m / 100000"},
              {"mesh.free_surface_spacing=1e12"});
  expectError(kBase + "bodies: [{shape: circle, radius: 0.1, mass: 15.7, inertia: 0.08, position: [5.0, 0.0], "
                      "nodes_per_segment: 1000000}]\n",
              "bodies.0.nodes_per_segment", {"bodies.0.nodes_per_segment = 1000000: must be in [4, 100000]"});
  // The same limits in the tank itself (the C++ API).
  nwt::bem::TankOptions o;
  o.tank.length = 1e12;
  try {
    nwt::bem::Tank tank(o);
    ADD_FAILURE() << "no InputError";
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), "mesh.free_surface_spacing") << e.what();
  }
}

// tank.bottom (issue 16): read, tank.depth from its first point, round trip, and
// every bad profile located at its line (the rules are bem::bottomCorners' and Tank's).
TEST(Scenario, BottomProfile) {
  const std::string bar = "depth: 1\n  bottom: [[0, 1], [4, 1], [6, 0.5], [10, 0.5]]";
  const Scenario s = loadScenarioFromString(with("depth: 1", bar), "t.yaml");
  ASSERT_EQ(s.tank.tank.bottom.size(), 4u);
  EXPECT_EQ(s.tank.tank.bottom[2].x, 6.0);
  EXPECT_EQ(s.tank.tank.bottom[2].depth, 0.5);
  expectRoundTrip(s);
  // tank.depth omitted: the first point's depth
  const Scenario t = loadScenarioFromString(with("depth: 1", "bottom: [[0, 0.9], [10, 0.5]]"), "t.yaml");
  EXPECT_EQ(t.tank.tank.depth, 0.9);
  EXPECT_EQ(nwt::bem::Tank(t.tank).getStillVolume(), 7.0);
  // no bottom: the resolved YAML has no tank.bottom (outputs unchanged)
  EXPECT_EQ(nwt::app::resolvedYaml(loadScenarioFromString(kBase, "t.yaml")).find("bottom:"), std::string::npos);

  auto bad = [&](const std::string& profile, const std::string& key, std::initializer_list<std::string> parts) {
    return expectError(with("depth: 1", "depth: 1\n  bottom: " + profile), key, parts);
  };
  bad("[[0, 1], [6, 0.5], [4, 0.5], [10, 1]]", "tank.bottom.2", {"t.yaml:5:", "tank.bottom.2 = [4, 0.5] m", "increasing"});
  bad("[[0.5, 1], [10, 1]]", "tank.bottom.0", {"t.yaml:5:", "at x = 0 m"});
  bad("[[0, 1], [9, 1]]", "tank.bottom.1", {"t.yaml:5:", "tank.length = 10 m"});
  bad("[[0, 1], [5, 0], [10, 1]]", "tank.bottom.1", {"t.yaml:5:", "[5, 0] m", "> 0"});
  bad("[[0, 1], [5, -0.2], [10, 1]]", "tank.bottom.1", {"below the still water"});
  bad("[[0, 0.8], [10, 1]]", "tank.depth", {"t.yaml:4:", "tank.depth = 1 m: must equal the depth of tank.bottom.0 = 0.8 m"});
  bad("[[0, 1]]", "tank.bottom", {"t.yaml:5:", "at least 2"});
  bad("[[0, 1], [10]]", "tank.bottom.1", {"t.yaml:5:", "tank.bottom.1 = (a list): expected a pair of numbers [x, depth] in m"});
  bad("[[0, 1], [10, deep]]", "tank.bottom.1", {"expected a pair of numbers"});
  bad("5", "tank.bottom", {"expected a list of pairs [x, depth] in m"});
  // a gauge over a depth the mesh cannot resolve (0.05 m < the 0.1 m bottom elements)
  bad("[[0, 1], [4, 0.05], [10, 1]]", "gauges.1.x", {"t.yaml:", "gauges.1.x = 4 m: the depth there, 0.05 m", "cannot resolve"});
  // a piston whose reach covers the first kink
  expectError(with("type: flap", "type: piston", with("depth: 1", "depth: 1\n  bottom: [[0, 1], [0.1, 1], [5, 0.5], [10, 0.5]]")),
              "tank.bottom", {"t.yaml:5:", "beyond the piston's reach"});
  // standing waves assume a flat bottom
  expectError(with("depth: 1", bar) + "initial: {type: standing_wave, amplitude: 0.01}\n", "tank.bottom",
              {"t.yaml:5:", "assume a flat bottom"});
}

namespace {
const std::string kIrregular = with("  amplitude: 0.02\n", "  amplitude: 0\n  signal: irregular\n  hs: 0.03\n  tp: 1.2\n  seed: 7\n");
fs::path tableFile(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p;
}
}  // namespace

// The signal keys (docs/scenario.md): defaults filled in (band 0.5/tp .. 3/tp, 200
// components, gamma 3.3, the beach's frequency from tp), round trip through resolvedYaml.
TEST(Scenario, SignalKeysDefaultsAndRoundTrip) {
  const Scenario s = loadScenarioFromString(kIrregular, "t.yaml");
  const auto& w = s.tank.wavemaker;
  EXPECT_EQ(w.signal, nwt::bem::WaveSignal::Irregular);
  EXPECT_EQ(w.spectrum.type, nwt::bem::SpectrumType::Jonswap);
  EXPECT_EQ(w.spectrum.gamma, 3.3);
  EXPECT_EQ(w.components, 200);
  EXPECT_DOUBLE_EQ(w.f_min, 0.5 / 1.2);
  EXPECT_DOUBLE_EQ(w.f_max, 3 / 1.2);
  EXPECT_EQ(w.seed, 7u);
  EXPECT_EQ(w.frequency, 1.0);  // given: kept for the beach
  expectRoundTrip(s);
  const std::string text = nwt::app::resolvedYaml(s);
  for (const char* k : {"signal: irregular", "spectrum: jonswap", "hs: 0.03", "tp: 1.2", "gamma: 3.3", "seed: 7"})
    EXPECT_NE(text.find(k), std::string::npos) << k << " not in\n" << text;
  const Scenario f = loadScenarioFromString(
      with("  amplitude: 0.02\n", "  amplitude: 0\n  signal: focused\n  spectrum: pierson_moskowitz\n  tp: 1.2\n"
                                  "  focus_x: 5\n  focus_t: 20\n  crest: 0.02\n  components: 50\n"),
      "t.yaml");
  EXPECT_EQ(f.tank.wavemaker.crest, 0.02);
  expectRoundTrip(f);
  // A regular scenario's resolved tree has no signal keys (today's output unchanged).
  EXPECT_EQ(nwt::app::resolvedYaml(loadScenarioFromString(kBase, "t.yaml")).find("signal"), std::string::npos);
  // spectrum: file and signal: file, beside the scenario file; written back absolute.
  const fs::path spec = tableFile("nwt_scenario_spectrum.csv", "f,S\n0.3,0\n0.8,0.0002\n2.0,0\n");
  const fs::path pad = tableFile("nwt_scenario_paddle.csv", "t,stroke\n0,0\n0.1,0.0001\n0.2,0.0008\n0.3,0.0027\n");
  const std::string origin = (fs::temp_directory_path() / "t.yaml").string();
  const Scenario st = loadScenarioFromString(
      with("  amplitude: 0.02\n", "  amplitude: 0\n  signal: irregular\n  spectrum: file\n  spectrum_file: "
                                  "nwt_scenario_spectrum.csv\n"),
      origin);
  EXPECT_EQ(st.tank.wavemaker.spectrum.table_f.size(), 3u);
  EXPECT_DOUBLE_EQ(st.tank.wavemaker.spectrum.tp, 1 / 0.8);  // from the table's peak
  expectRoundTrip(st);
  const Scenario sf = loadScenarioFromString(
      with("  amplitude: 0.02\n", "  amplitude: 0\n  signal: file\n  file: nwt_scenario_paddle.csv\n"), origin);
  EXPECT_EQ(sf.tank.wavemaker.table.source, pad.string());
  expectRoundTrip(sf);
}

TEST(Scenario, SignalKeyErrors) {
  expectError(with("  ramp: 2\n", "  ramp: 2\n  signal: irregul\n"), "wavemaker.signal",
              {"t.yaml:12:", "did you mean `irregular`"});
  expectError(with("  ramp: 2\n", "  ramp: 2\n  hs: 0.03\n"), "wavemaker.hs",
              {"t.yaml:12:", "used with wavemaker.signal irregular only, not regular"});
  expectError(with("  seed: 7\n", "  seed: 7\n  crest: 0.1\n", kIrregular), "wavemaker.crest",
              {"t.yaml:14:", "focused only, not irregular"});
  expectError(with("  amplitude: 0\n", "  amplitude: 0.01\n", kIrregular), "wavemaker.amplitude",
              {"t.yaml:9:", "regular only"});
  expectError(with("  hs: 0.03\n", "  hs: -1\n", kIrregular), "wavemaker.hs", {"t.yaml:11:", "-1 m: must be > 0"});
  expectError(with("  hs: 0.03\n", "", kIrregular), "wavemaker.hs", {"missing required key `wavemaker.hs`"});
  expectError(with("  tp: 1.2\n", "  tp: 0\n", kIrregular), "wavemaker.tp", {"t.yaml:12:", "must be > 0"});
  expectError(with("  seed: 7\n", "  seed: 7\n  gamma: 0.5\n", kIrregular), "wavemaker.gamma",
              {"t.yaml:14:", "must be in [1, 20]"});
  expectError(with("  seed: 7\n", "  seed: -3\n", kIrregular), "wavemaker.seed", {"t.yaml:13:", "integer >= 0"});
  expectError(with("  seed: 7\n", "  seed: 1.5\n", kIrregular), "wavemaker.seed", {"t.yaml:13:", "an integer"});
  expectError(with("  seed: 7\n", "  seed: 7\n  components: 0\n", kIrregular), "wavemaker.components",
              {"t.yaml:14:", "[1, 100000]"});
  expectError(with("  seed: 7\n", "  seed: 7\n  f_min: 3\n", kIrregular), "wavemaker.f_max",
              {"must be finite and > wavemaker.f_min = 3 Hz"});
  expectError(with("  seed: 7\n", "  seed: 7\n  random_amplitudes: maybe\n", kIrregular),
              "wavemaker.random_amplitudes", {"t.yaml:14:", "true or false"});
  expectError(with("  amplitude: 0.02\n", "  amplitude: 0\n  signal: file\n"), "wavemaker.file", {"missing required key"});
  const fs::path bad = tableFile("nwt_scenario_bad.csv", "t,stroke\n0,0\n0.1,0.0001\n0.05,0.0008\n0.3,0.0027\n");
  expectError(with("  amplitude: 0.02\n", "  amplitude: 0\n  signal: file\n  file: " + bad.string() + "\n"),
              "wavemaker.file", {"t.yaml:11:", bad.string() + ":4: t = 0.05 s after t = 0.1 s"});
  expectError(with("  amplitude: 0.02\n", "  amplitude: 0\n  signal: focused\n  tp: 1.2\n  focus_x: 50\n"
                                          "  focus_t: 20\n  crest: 0.02\n"),
              "wavemaker.focus_x", {"t.yaml:12:", "must be in [0, tank.length = 10 m]"});
  expectError(with("  amplitude: 0.02\n", "  amplitude: 0\n  signal: focused\n  tp: 1.2\n  focus_x: 5\n"
                                          "  focus_t: 1\n  crest: 0.02\n"),
              "wavemaker.focus_t", {"t.yaml:13:", "must be > wavemaker.ramp = 2 s"});
}

// wavemaker.order (issue 15): 1 or 2, for a flap or a piston; resolved only when 2.
TEST(Scenario, WavemakerOrder) {
  const std::string two = with("stop: .inf", "stop: .inf\n  order: 2");
  expectError(with("stop: .inf", "stop: .inf\n  order: 3"), "wavemaker.order", {"t.yaml:13:10", "must be 1 or 2"});
  EXPECT_EQ(loadScenarioFromString(two, "t.yaml").tank.wavemaker.order, 2);
  const Scenario s = loadScenarioFromString(with("type: flap", "type: piston", two), "t.yaml");
  EXPECT_EQ(s.tank.wavemaker.order, 2);
  EXPECT_EQ(loadScenarioFromString(kBase, "t.yaml").tank.wavemaker.order, 1);
}

// wavemaker.absorption (issue 31): zone | active | both; the default is active with bodies
// in the waves of a paddle with a linear target (both with an absorber section), else zone;
// a bad value, no target, a zone with active or none with both: exit 2 at the line.
TEST(Scenario, WavemakerAbsorption) {
  using nwt::bem::Absorption;
  const std::string body = "bodies: [{shape: polygon, vertices: [[-0.2, -0.1], [0.2, -0.1], [0.2, 0.1], [-0.2, 0.1]], "
                           "mass: 40, inertia: 0.67, position: [5.0, 0.0]}]\n";
  auto absorption = [](const std::string& text) { return loadScenarioFromString(text, "t.yaml").tank.wavemaker.absorption; };
  EXPECT_EQ(absorption(kBase), Absorption::Zone);
  EXPECT_EQ(absorption(kBase + body), Absorption::Active);
  EXPECT_EQ(absorption(kBase + body + "absorber: {}\n"), Absorption::Both);
  EXPECT_EQ(absorption(with("amplitude: 0.02", "amplitude: 0") + body), Absorption::Zone);  // the paddle does not move
  EXPECT_EQ(absorption(with("stop: .inf", "stop: .inf\n  absorption: zone") + body), Absorption::Zone);
  EXPECT_EQ(absorption(with("stop: .inf", "stop: .inf\n  absorption: active")), Absorption::Active);
  // the zone's defaults with a section: from one depth, 3 wavelengths of 1 Hz in 1 m, strength 0.3
  const auto zone = loadScenarioFromString(kBase + "absorber: {}\n", "t.yaml").tank.absorber;
  EXPECT_EQ(zone.start, 1.0);
  EXPECT_NEAR(zone.length, 3 * 2 * M_PI / nwt::bem::analytic::waveNumber(2 * M_PI, 1.0, 9.81), 1e-12);
  EXPECT_EQ(zone.strength, 0.3);
  const Scenario both = loadScenarioFromString(kBase + body + "absorber: {}\n", "t.yaml");
  EXPECT_EQ(loadScenarioFromString(nwt::app::resolvedYaml(both), "r.yaml").tank.wavemaker.absorption, Absorption::Both);
  expectError(with("stop: .inf", "stop: .inf\n  absorption: activ"), "wavemaker.absorption",
              {"t.yaml:13:", "one of zone, active, both", "did you mean `active`?"});
  expectError(with("stop: .inf", "stop: .inf\n  absorption: both"), "wavemaker.absorption",
              {"t.yaml:13:", "needs an absorbing zone"});
  expectError(with("stop: .inf", "stop: .inf\n  absorption: active") + "absorber: {start: 1, length: 2}\n",
              "wavemaker.absorption", {"t.yaml:13:", "use `both`"});
  expectError(with("type: flap", "type: none", with("stop: .inf", "stop: .inf\n  absorption: active")),
              "wavemaker.absorption", {"t.yaml:", "has none"});
}

// signal: bichromatic (issue 15): two lists of the same length; its keys only with it.
TEST(Scenario, Bichromatic) {
  const std::string bi = with("stop: .inf", "stop: .inf\n  signal: bichromatic\n  frequencies: [0.5, 0.8]\n  amplitudes: [0.01, 0.02]",
                              with("amplitude: 0.02", "amplitude: 0"));
  const Scenario s = loadScenarioFromString(bi, "t.yaml");
  EXPECT_EQ(s.tank.wavemaker.signal, nwt::bem::WaveSignal::Bichromatic);
  EXPECT_EQ(s.tank.wavemaker.frequencies, (std::vector<double>{0.5, 0.8}));
  EXPECT_EQ(s.tank.wavemaker.amplitudes, (std::vector<double>{0.01, 0.02}));
  const Scenario back = loadScenarioFromString(nwt::app::resolvedYaml(s), "resolved.yaml");  // nwt check's tree
  EXPECT_EQ(back.tank.wavemaker.frequencies, s.tank.wavemaker.frequencies);
  EXPECT_EQ(back.tank.wavemaker.amplitudes, s.tank.wavemaker.amplitudes);
  const std::string two = with("type: flap", "type: piston", with("stop: .inf", "stop: .inf\n  order: 2"));
  EXPECT_EQ(loadScenarioFromString(nwt::app::resolvedYaml(loadScenarioFromString(two, "t.yaml")), "r.yaml").tank.wavemaker.order, 2);
  expectError(with("[0.01, 0.02]", "[0.01]", bi), "wavemaker.amplitudes", {"t.yaml:15:", "one amplitude [m] per frequency"});
  expectError(with("[0.5, 0.8]", "[0.5, -0.8]", bi), "wavemaker.frequencies", {"t.yaml:14:16", "must be finite, > 0"});
  expectError(with("[0.5, 0.8]", "fast", bi), "wavemaker.frequencies", {"t.yaml:14:16", "expected a list of numbers in Hz"});
  expectError(with("  amplitudes: [0.01, 0.02]", "", bi), "wavemaker.amplitudes", {"missing required key"});
}

// One set of rules (issue 18): the loader reads, bem checks, and every rejection of
// bem's has the file:line of the key it names. Where the two disagreed, bem's rule
// (tests/bem/test_option_checks.cpp) is the one that holds here too.
TEST(Scenario, TheLibrarysRulesAtTheirLine) {
  // solver.max_iterations: [1, 200] (bem::kMaxGmresIterations)
  expectError(kBase + "solver: {max_iterations: 201}\n", "solver.max_iterations",
              {"t.yaml:19:26", "solver.max_iterations = 201: must be an integer in [1, 200]"});
  EXPECT_EQ(loadScenarioFromString(kBase + "solver: {max_iterations: 200}\n", "t.yaml").tank.solver.max_iterations, 200);
  // beach.left_length: with beach.length the two zones must fit in the tank
  const std::string idle = with("type: flap", "type: none");
  EXPECT_EQ(loadScenarioFromString(idle + "beach: {enabled: true, length: 6, left_length: 3}\n", "t.yaml").tank.beach.left_length, 3.0);
  expectError(idle + "beach: {enabled: true, length: 6, left_length: 5}\n", "beach.left_length",
              {"t.yaml:19:48", "beach.left_length = 5 m: the two zones must fit in the tank"});
  expectError(kBase + "beach: {enabled: true, length: 6, left_length: 3}\n", "beach.left_length",
              {"t.yaml:19:48", "needs wavemaker.type none"});
  // a piston's hinge is not used, so not checked (the flap's is: RangeErrors)
  EXPECT_EQ(loadScenarioFromString(with("type: flap", "type: piston", with("hinge_height: 0", "hinge_height: 3")), "t.yaml")
                .tank.wavemaker.hinge_height, 3.0);
  // the library's own keys: a mesh finer than the node limit, a negative band edge
  expectError(kBase + "mesh: {smoothing_every: -2}\n", "mesh.smoothing_every", {"t.yaml:19:25", "must be >= 0"});
  expectError(kBase + "mesh: {smoothing_points: 8}\n", "mesh.smoothing_points",
              {"t.yaml:19:26", "mesh.smoothing_points = 8 nodes: must be 5, 7, 9, 11 or 13"});
  expectError(with("  seed: 7\n", "  seed: 7\n  f_min: -0.2\n", kIrregular), "wavemaker.f_min",
              {"t.yaml:14:10", "wavemaker.f_min = -0.2 Hz: must be > 0"});
  expectError(kBase, "time.structure_substeps", {"t.yaml (--set time.structure_substeps=2):", "needs time.integrator: abm4"},
              {"time.structure_substeps=2"});
  // a default that breaks a rule is reported at its section (or the file) with its key
  expectError(kBase + "initial: {type: solitary_wave}\n", "initial.amplitude", {"t.yaml:19:10", "initial.amplitude = 0 m"});
}

// The default pair is the fast one: time.dt left out is `auto`, and with `auto` (left out
// or given) the integrator defaults to ABM4; a given step keeps RK4; a given integrator
// wins. The resolved tree states both, so a rerun of it is the same run.
TEST(Scenario, TheDefaultStepIsTheFastPair) {
  const std::string noDt = with("  dt: 0.01\n", "");
  const Scenario s = loadScenarioFromString(noDt, "t.yaml");
  ASSERT_TRUE(s.auto_dt.has_value());
  EXPECT_EQ(s.tank.time.dt, s.auto_dt->dt);
  EXPECT_EQ(s.tank.time.integrator, nwt::bem::Integrator::ABM4);
  EXPECT_EQ(loadScenarioFromString(kBase, "t.yaml", {"time.dt=auto"}).tank.time.integrator, nwt::bem::Integrator::ABM4);
  EXPECT_EQ(loadScenarioFromString(kBase, "t.yaml").tank.time.integrator, nwt::bem::Integrator::RK4);
  EXPECT_EQ(loadScenarioFromString(noDt, "t.yaml", {"time.integrator=rk4"}).tank.time.integrator,
            nwt::bem::Integrator::RK4);
  const Scenario again = loadScenarioFromString(resolvedYaml(s), "resolved.yaml");
  EXPECT_EQ(again.tank.time.dt, s.tank.time.dt);
  EXPECT_EQ(again.tank.time.integrator, nwt::bem::Integrator::ABM4);
}

// time.dt: auto: the lesser of the two limits (bem/tank/time_step.h) to three digits, the
// same whatever the outputs, stated once in the resolved tree (a number: the same run
// again), and its tolerance only with it.
TEST(Scenario, AutoTimeStep) {
  const Scenario s = loadScenarioFromString(kBase, "t.yaml", {"time.dt=auto", "output.output_every=0.1"});
  ASSERT_TRUE(s.auto_dt.has_value());
  const nwt::bem::AutoTimeStep& a = *s.auto_dt;
  EXPECT_EQ(s.tank.time.dt, a.dt);
  const double least = std::min(a.dt_stability, a.dt_accuracy);
  EXPECT_LE(a.dt, least);
  EXPECT_GT(a.dt * 1.01, least) << "not the limit to three digits";
  EXPECT_TRUE(std::isfinite(a.dt_accuracy) && std::isfinite(a.dt_courant));  // 1 Hz flap
  for (const char* out : {"output.output_every=0.03", "output.snapshot_every=0.07", "output.output_every=0"})
    EXPECT_EQ(loadScenarioFromString(kBase, "t.yaml", {"time.dt=auto", out}).tank.time.dt, a.dt) << out;
  EXPECT_NE(describeAutoTimeStep(s).find("time.dt: auto = "), std::string::npos) << describeAutoTimeStep(s);
  EXPECT_EQ(describeAutoTimeStep(loadScenarioFromString(kBase, "t.yaml")), "");
  const Scenario again = loadScenarioFromString(resolvedYaml(s), "resolved.yaml");
  EXPECT_FALSE(again.auto_dt.has_value());
  EXPECT_EQ(again.tank.time.dt, s.tank.time.dt);
  // A tighter tolerance, a shorter step.
  const Scenario tight =
      loadScenarioFromString(kBase, "t.yaml", {"time.dt=auto", "time.dt_phase_error=1e-7", "output.output_every=0.1"});
  EXPECT_LT(tight.auto_dt->dt_accuracy, a.dt_accuracy);
  expectError(kBase, "time.dt_phase_error", {"t.yaml (--set time.dt_phase_error=1e-3)", "time.dt: auto"},
              {"time.dt_phase_error=1e-3"});
  expectError(kBase, "time.dt_phase_error", {"time.dt_phase_error = 0 rad"}, {"time.dt=auto", "time.dt_phase_error=0"});
  expectError(kBase, "time.dt", {"time.dt = fast"}, {"time.dt=fast"});
}

// waves.breaking (issue 30): model (the default, not in the resolved tree) or stop; a bad
// value names the key, the value, its line and the choices.
TEST(Scenario, WavesBreaking) {
  EXPECT_EQ(loadScenarioFromString(kBase, "t.yaml").tank.breaking.mode, nwt::bem::BreakingMode::Model);
  EXPECT_FALSE(loadScenarioFromString(kBase, "t.yaml").resolved["waves"].IsDefined());
  const std::string stop = kBase + "waves:\n  breaking: stop\n";
  const Scenario s = loadScenarioFromString(stop, "t.yaml");
  EXPECT_EQ(s.tank.breaking.mode, nwt::bem::BreakingMode::Stop);
  const std::string yaml = nwt::app::resolvedYaml(s);
  EXPECT_NE(yaml.find("breaking: stop"), std::string::npos) << yaml;
  EXPECT_EQ(loadScenarioFromString(yaml, "r.yaml").tank.breaking.mode, nwt::bem::BreakingMode::Stop);
  EXPECT_EQ(loadScenarioFromString(kBase + "waves:\n  breaking: model\n", "t.yaml").tank.breaking.mode,
            nwt::bem::BreakingMode::Model);
  expectError(kBase + "waves:\n  breaking: stopp\n", "waves.breaking",
              {"t.yaml:20:13", "stopp", "one of model, stop", "did you mean `stop`?"});
  expectError(kBase + "waves:\n  breaking: [model]\n", "waves.breaking", {"t.yaml:20:13", "one of model, stop"});
  expectError(kBase + "waves:\n  breaking_model: stop\n", "waves.breaking_model", {"t.yaml:20:3", "unknown key"});
  expectError(stop, "waves.breaking", {"--set waves.breaking=off", "one of model, stop"}, {"waves.breaking=off"});
}
