// Model-test rigs through the CLI (issue 31, docs/scenario.md `bodies.N.motion`):
// bodies held fixed, alone or beside free ones, with every wavemaker signal; their
// statics and dry modes; restrained bodies (motion.dofs, axis, rig_mass): the bad keys,
// statics, modes, the rig's reaction at rest and heave alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "nwt_cli_util.h"

namespace fs = std::filesystem;

namespace {
const fs::path kWork = fs::path(NWT_BINARY_DIR) / "test_rig";
const std::string kData = std::string(NWT_SOURCE_DIR) + "/data/";
int nwt(const std::string& args) { return nwt_test::runNwt(kWork, args); }
std::string err() { return nwt_test::slurp(nwt_test::errPath(kWork)); }
std::string out() { return nwt_test::slurp(nwt_test::outPath(kWork)); }
const std::string kFixed = " --set 'bodies.0.motion={type: fixed}'";
const std::string kQuick = " --set time.end=0.2 --set output.plots=false --set output.snapshot_every=0 -q --force";

/// A short run of the floating box held fixed, with `extra` settings: exit 0, the box
/// at its pose in every row, and a heave load that carries its weight's buoyancy.
void expectFixedRun(const std::string& tag, const std::string& extra) {
  const fs::path o = kWork / tag;
  ASSERT_EQ(nwt("run " + kData + "floating_box.yaml" + kFixed + extra + kQuick + " --out '" + o.string() + "'"), 0)
      << tag << ": " << err();
  auto c = nwt_test::readColumns(o / "bodies.csv");
  ASSERT_GE(c["t"].size(), 10u) << tag;
  for (size_t i = 0; i < c["t"].size(); ++i) {
    EXPECT_EQ(c["box.x"][i], 4.0) << tag;
    EXPECT_EQ(c["box.y"][i], 0.0) << tag;
    EXPECT_EQ(c["box.roll"][i], 0.0) << tag;
    EXPECT_NEAR(c["box.fy"][i], 1000 * 9.81 * 0.04, 1.0) << tag;  // rho g A: 0.4 m x 0.1 m
  }
}
}  // namespace

// bodies.0.motion: fixed on the only body (before issue 31: exit 1, "SimTK Exception ...
// getElt(i): expected 0 <= i < 0"), with each wavemaker signal and the absorber.
TEST(FixedBodies, AloneRunsWithEveryWavemakerSignal) {
  const fs::path csv = kWork / "paddle.csv";
  fs::create_directories(kWork);
  {
    std::ofstream f(csv);
    f << "t,stroke\n";
    for (int i = 0; i <= 400; ++i) {
      const double t = 0.01 * i, s = std::sin(3.14159265358979 * t / 4);  // a quiet start
      f << t << "," << 0.01 * s * s * s * std::sin(2 * 3.14159265358979 * t) << "\n";
    }
  }
  expectFixedRun("regular", "");
  expectFixedRun("irregular", " --set wavemaker.signal=irregular --set wavemaker.hs=0.02 --set wavemaker.tp=1"
                              " --set wavemaker.wave_height=0");
  expectFixedRun("focused", " --set wavemaker.signal=focused --set wavemaker.tp=1 --set wavemaker.focus_x=4"
                            " --set wavemaker.focus_t=4 --set wavemaker.crest=0.02 --set wavemaker.wave_height=0");
  expectFixedRun("bichromatic", " --set wavemaker.signal=bichromatic --set 'wavemaker.frequencies=[0.9, 1.1]'"
                                " --set 'wavemaker.amplitudes=[0.01, 0.01]' --set wavemaker.wave_height=0");
  expectFixedRun("file", " --set wavemaker.signal=file --set 'wavemaker.file=" + csv.string() +
                             "' --set wavemaker.wave_height=0 --set wavemaker.ramp=0");
  expectFixedRun("piston_order2", " --set wavemaker.type=piston --set wavemaker.order=2");
  expectFixedRun("none", " --set wavemaker.type=none");
  expectFixedRun("absorber", " --set 'absorber={start: 0.6, length: 1.5}'");
  expectFixedRun("substeps", " --set time.structure_substeps=3 --set initial.statics=true");
}

// A fixed body beside a free one: the free one floats, the fixed one stays; statics
// solves the free one only; the modes are the free body's three rigid ones.
TEST(FixedBodies, BesideAFreeBodyAndInStaticsAndModes) {
  const std::string two =
      " --set 'bodies=[{name: a, vertices: [[-0.2, -0.1], [0.2, -0.1], [0.2, 0.1], [-0.2, 0.1]], mass: 40,"
      " inertia: 0.6667, position: [3.0, 0], motion: {type: fixed}}, {name: b, vertices: [[-0.2, -0.1], [0.2, -0.1],"
      " [0.2, 0.1], [-0.2, 0.1]], mass: 30, inertia: 0.6, position: [5.0, 0]}]'";
  const fs::path o = kWork / "two";
  ASSERT_EQ(nwt("run " + kData + "floating_box.yaml" + two + kQuick + " --out '" + o.string() + "'"), 0) << err();
  auto c = nwt_test::readColumns(o / "bodies.csv");
  EXPECT_EQ(c["a.y"].back(), 0.0);
  EXPECT_NEAR(c["b.y"].front(), 0.1 * (1 - 30.0 / 40.0), 1e-9);  // statics: draft 75 mm
  ASSERT_EQ(nwt("statics " + kData + "floating_box.yaml" + two), 0) << err();
  EXPECT_NE(out().find("2 free coordinates"), std::string::npos) << out();
  ASSERT_EQ(nwt("modes " + kData + "floating_box.yaml" + two), 0) << err();
  EXPECT_EQ(out(), "0\n0\n0\n");
  // Alone: nothing is free.
  ASSERT_EQ(nwt("statics " + kData + "floating_box.yaml" + kFixed), 0) << err();
  EXPECT_NE(out().find("0 free coordinates"), std::string::npos) << out();
  ASSERT_EQ(nwt("modes " + kData + "floating_box.yaml" + kFixed), 0) << err();
  EXPECT_EQ(out(), "");
  EXPECT_NE(err().find("no degrees of freedom"), std::string::npos) << err();
}

namespace {
/// The floating box on a rig of `motion` (a YAML flow map), in still water.
const std::string kRigBox = R"(name: rig_box
tank: {length: 8.0, depth: 1.0}
wavemaker: {type: none, hinge_height: 0, frequency: 1, amplitude: 0, wave_height: 0, ramp: 2, stop: .inf}
mesh: {free_surface_spacing: 0.06, wall_spacing: 0.1, bottom_spacing: 0.25}
time: {dt: 0.02, end: 0.1, integrator: abm4}
gauges: []
output: {plots: false, snapshot_every: 0}
bodies:
  - name: box
    vertices: [[-0.2, -0.1], [0.2, -0.1], [0.2, 0.1], [-0.2, 0.1]]
    mass: MASS
    inertia: 0.6667
    position: [4.0, 0.0]
    motion:
      MOTION
)";
fs::path rigBox(const std::string& tag, const std::string& motion, double mass = 40.0) {
  std::string y = kRigBox;
  y.replace(y.find("MOTION"), 6, motion);
  y.replace(y.find("MASS"), 4, std::to_string(mass));
  const fs::path p = kWork / (tag + ".yaml");
  fs::create_directories(kWork);
  std::ofstream(p) << y;
  return p;
}
}  // namespace

// Bad rig keys: exit 2, nothing run, the key, the value with its unit and the line
// (line 15 is the motion line of kRigBox).
TEST(RigBodies, BadKeysExitTwoNamingKeyValueUnitAndLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{type: free, dofs: [sway, pitch]}", "bodies.0.motion.dofs.1 = pitch: expected one of sway, heave, roll"},
      {"{type: free, dofs: []}", "bodies.0.motion.dofs = []: expected a non-empty list"},
      {"{type: free, dofs: [roll, roll]}", "bodies.0.motion.dofs.1 = roll: expected a motion not listed before"},
      {"{type: free, dofs: [heave], axis: [0, -1.5]}", "bodies.0.motion.axis = [0, -1.5] m: the rig's axis point is "
                                                       "at (4, -1.5) m in the tank at rest, outside it"},
      {"{type: free, dofs: [roll], axis: [0, .nan]}", "bodies.0.motion.axis = [0, .nan] m: expected a pair of finite"},
      {"{type: free, axis: [0, 0.1]}", "the body is on no rig"},
      {"{type: free, rig_mass: {sway: -2}}", "bodies.0.motion.rig_mass.sway = -2 kg/m: must be >= 0"},
      {"{type: free, dofs: [heave], rig_mass: {sway: 2}}", "bodies.0.motion.rig_mass.sway = 2 kg/m: sway is held"},
      {"{type: fixed, dofs: [heave]}", "bodies.0.motion.dofs: only for motion.type free"},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const fs::path f = rigBox("bad" + std::to_string(i), cases[i].first);
    EXPECT_EQ(nwt("run " + f.string() + " -q --out '" + (kWork / "bad").string() + "'"), 2) << cases[i].first;
    EXPECT_NE(err().find(cases[i].second), std::string::npos) << cases[i].first << ": " << err();
    EXPECT_NE(err().find(f.string() + ":15:"), std::string::npos) << err();
    EXPECT_FALSE(fs::exists(kWork / "bad"));
  }
  const fs::path f = rigBox("dx", "{type: free, dofs: [heave, roll]}");
  EXPECT_EQ(nwt("check " + f.string() + " --set bodies.0.initial.dx=0.01"), 2);
  EXPECT_NE(err().find("bodies.0.initial.dx = 0.01 m: sway is held by the rig (bodies.0.motion.dofs)"), std::string::npos)
      << err();
}

// Statics and the dry modes count the rig's free motions (sway held in statics); at
// rest in still water the rig carries what the buoyancy does not: a 50 kg/m box held
// in heave at the 0.1 m draft of 40 kg/m gets ry = (50 - 40) g from the rig, rx = 0,
// and no moment (G on the centre line, upright by statics).
TEST(RigBodies, StaticsModesAndTheRigReactionAtRest) {
  const std::vector<std::pair<std::string, int>> cases = {
      {"{dofs: [heave]}", 1}, {"{dofs: [roll]}", 1}, {"{dofs: [sway]}", 0},
      {"{dofs: [sway, heave]}", 1}, {"{dofs: [heave, roll]}", 2}, {"{dofs: [sway, heave, roll], rig_mass: {sway: 5}}", 2}};
  for (const auto& [motion, free] : cases) {
    const fs::path f = rigBox("statics", motion);
    ASSERT_EQ(nwt("statics " + f.string()), 0) << motion << err();
    EXPECT_NE(out().find(std::to_string(free) + " free coordinates"), std::string::npos) << motion << out();
    ASSERT_EQ(nwt("modes " + f.string()), 0) << motion << err();
    const size_t dofs = std::count(motion.begin(), motion.end(), ',') + 1 - (motion.find("rig_mass") != std::string::npos);
    EXPECT_EQ(out(), [&] { std::string s; for (size_t i = 0; i < dofs; ++i) s += "0\n"; return s; }()) << motion;
  }
  const fs::path f = rigBox("heavy", "{dofs: [sway, roll]}", 50.0);
  const fs::path o = kWork / "heavy";
  ASSERT_EQ(nwt("run " + f.string() + " -q --force --out '" + o.string() + "'"), 0) << err();
  auto j = nwt_test::readColumns(o / "joints.csv");
  ASSERT_EQ(j.size(), 6u);
  for (size_t i = 0; i < j["t"].size(); ++i) {
    EXPECT_NEAR(j["box.rig.ry"][i], 10.0 * 9.81, 1e-6);
    EXPECT_NEAR(j["box.rig.rx"][i], 0.0, 1e-6);
    EXPECT_NEAR(j["box.rig.rmz"][i], 0.0, 1e-6);
    EXPECT_EQ(j["box.rig.moment"][i], -j["box.rig.rmz"][i]);
    EXPECT_NEAR(j["box.rig.angle"][i], 0.0, 1e-9);
  }
}

// Heave alone on the symmetric heave decay of data/heave_decay.yaml: the free circle
// neither sways nor rolls, so its heave record is the free one (to the digits written);
// the rig's sway force and moment vanish by symmetry.
TEST(RigBodies, HeaveAloneIsTheSymmetricFreeHeave) {
  const std::string run = "run " + kData + "heave_decay.yaml --set time.end=0.15 --set output.plots=false "
                          "--set output.snapshot_every=0 -q --force --out '";
  ASSERT_EQ(nwt(run + (kWork / "free").string() + "'"), 0) << err();
  ASSERT_EQ(nwt(run + (kWork / "heave").string() + "' --set 'bodies.0.motion={dofs: [heave]}'"), 0) << err();
  auto a = nwt_test::readColumns(kWork / "free" / "bodies.csv");
  auto b = nwt_test::readColumns(kWork / "heave" / "bodies.csv");
  auto j = nwt_test::readColumns(kWork / "heave" / "joints.csv");
  ASSERT_EQ(a["t"].size(), b["t"].size());
  EXPECT_LT(b["cylinder.y"].back(), 0.5 * b["cylinder.y"].front());  // it falls from 5 mm
  for (size_t i = 0; i < a["t"].size(); ++i) {
    EXPECT_NEAR(a["cylinder.y"][i], b["cylinder.y"][i], 1e-12);
    EXPECT_EQ(b["cylinder.x"][i], 2.0);
    EXPECT_EQ(b["cylinder.roll"][i], 0.0);
    EXPECT_NEAR(j["cylinder.rig.rx"][i], 0.0, 1e-9);
    EXPECT_EQ(j["cylinder.rig.ry"][i], 0.0);
    EXPECT_NEAR(j["cylinder.rig.rmz"][i], 0.0, 1e-9);
  }
}

// The sway rig mass M moves with the body in sway only. Dry modes with a mooring of
// k = 100 N/m: sway at sqrt(k / (m + M)) / 2 pi = 0.22508 Hz for m = 40, M = 10 kg/m (not
// sqrt(k / m) / 2 pi = 0.2516 Hz), heave a rigid mode. In the tank, released 2 cm off in
// sway, the rig drives the carriage: its force on the body is rx = -M x'' (x'' by central
// differences of bodies.csv's x), while with heave free it carries no vertical force.
TEST(RigBodies, SwayRigMassMovesInSwayOnly) {
  const std::string rig = " --set 'bodies.0.motion={dofs: [sway, heave], rig_mass: {sway: 10}}'"
                          " --set 'bodies.0.mooring={stiffness: 100}'";
  ASSERT_EQ(nwt("modes " + kData + "floating_box.yaml" + rig), 0) << err();
  EXPECT_EQ(out().substr(0, 2), "0\n");
  EXPECT_NEAR(std::stod(out().substr(2)), std::sqrt(100.0 / 50.0) / (2 * M_PI), 1e-5);
  const fs::path o = kWork / "rig_mass";
  ASSERT_EQ(nwt("run " + kData + "floating_box.yaml" + rig +
                " --set wavemaker.type=none --set bodies.0.initial.dx=0.02 --set time.end=1 --set time.dt=0.01 "
                "--set output.plots=false --set output.snapshot_every=0 -q --force --out '" + o.string() + "'"),
            0)
      << err();
  auto b = nwt_test::readColumns(o / "bodies.csv"), j = nwt_test::readColumns(o / "joints.csv");
  const auto &t = b["t"], &x = b["box.x"];
  ASSERT_GT(t.size(), 50u);
  double most = 0;
  for (size_t i = 1; i + 1 < t.size(); ++i) most = std::max(most, std::abs(j["box.rig.rx"][i]));
  EXPECT_GT(most, 0.05);  // the carriage is driven
  for (size_t i = 10; i + 1 < t.size(); ++i) {
    const double h = t[i + 1] - t[i], acc = (x[i + 1] - 2 * x[i] + x[i - 1]) / (h * h);
    EXPECT_NEAR(j["box.rig.rx"][i], -10.0 * acc, 0.01 * most) << t[i];
    EXPECT_NEAR(j["box.rig.ry"][i], 0.0, 1e-12);
  }
}
