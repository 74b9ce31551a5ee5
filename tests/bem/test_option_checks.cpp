// The library's option checks are the one set of rules (issue 18): every rule the
// scenario loader used to hold on its own is thrown by bem itself, with the key and
// the value with its unit (the loader only adds file:line: tests/apps/test_scenario.cpp).
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

#include "nwt/bem/solver/bem_solver.h"
#include "nwt/bem/error.h"
#include "nwt/bem/tank/run_settings.h"
#include "nwt/bem/tank/tank.h"
#include "nwt/bem/tank/time_stepper.h"
#include "nwt/bem/waves/wave_spectrum.h"

using namespace nwt::bem;

namespace {

/// A valid tank (the defaults: 10 m long, 1 m deep, a still flap) changed by `edit`.
TankOptions tankWith(const std::function<void(TankOptions&)>& edit) {
  TankOptions o;
  edit(o);
  return o;
}

/// Expects Tank(o) to throw InputError for `key` whose message contains `part`.
void expectRejected(const TankOptions& o, const std::string& key, const std::string& part) {
  try {
    Tank tank(o);
    ADD_FAILURE() << "no InputError for " << key;
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what() << "\n  lacks: " << part;
  }
}

}  // namespace

// solver.max_iterations: the loader allowed [1, 200], bem any value >= 1. The GMRES
// basis holds 2 m vectors of n doubles; past 200 a refactorisation is cheaper.
TEST(OptionChecks, SolverMaxIterationsInOneToTwoHundred) {
  EXPECT_NO_THROW(Tank(tankWith([](TankOptions& o) { o.solver.max_iterations = kMaxGmresIterations; })));
  expectRejected(tankWith([](TankOptions& o) { o.solver.max_iterations = 201; }), "solver.max_iterations",
                 "solver.max_iterations = 201: must be an integer in [1, 200]");
  expectRejected(tankWith([](TankOptions& o) { o.solver.max_iterations = 0; }), "solver.max_iterations", "[1, 200]");
  expectRejected(tankWith([](TankOptions& o) { o.solver.tolerance = 0.1; }), "solver.tolerance",
                 "solver.tolerance = 0.1: must be in (0, 1e-3]");
  SolverOptions s;
  s.max_iterations = 1000;
  EXPECT_THROW(checkSolverOptions(s), nwt::InputError);  // BemSolver::assemble's check
}

// beach.left_length: the loader checked it alone (< tank.length), bem added it to
// beach.length; both zones must fit, and a left zone needs an idle wavemaker.
TEST(OptionChecks, LeftBeachFitsWithTheRightOne) {
  auto beaches = [](double left, double right) {
    return tankWith([=](TankOptions& o) {
      o.wavemaker.type = WavemakerType::None;
      o.beach.enabled = true, o.beach.length = right, o.beach.left_length = left;
    });
  };
  EXPECT_NO_THROW(Tank(beaches(3.0, 6.0)));
  expectRejected(beaches(5.0, 6.0), "beach.left_length",
                 "beach.left_length = 5 m: the two zones must fit in the tank: beach.left_length + beach.length = 11 m "
                 "must be < tank.length = 10 m");
  expectRejected(beaches(-1.0, 6.0), "beach.left_length", "= -1 m: must be in [0, tank.length = 10 m)");
  TankOptions flap = beaches(3.0, 6.0);
  flap.wavemaker.type = WavemakerType::Flap;
  expectRejected(flap, "beach.left_length", "needs wavemaker.type none");
  TankOptions off = beaches(3.0, 6.0);
  off.beach.enabled = false;
  expectRejected(off, "beach.left_length", "needs beach.enabled: true");
  TankOptions still = beaches(3.0, 6.0);
  still.wavemaker.frequency = 0.0;  // the damping nu = strength 2 pi f would vanish
  expectRejected(still, "wavemaker.frequency", "wavemaker.frequency = 0 Hz: must be > 0 when beach.enabled");
}

// The run's rules (RunSettings, checked by checkRunSettings against the tank's options,
// with the messages the Tank gave when time.end was a TankOptions field): time.end,
// time.dt against it, the structure's sub-steps, one name per gauge.
TEST(OptionChecks, RunSettings) {
  auto expectRunRejected = [](const RunSettings& run, const TankOptions& o, const std::string& key,
                              const std::string& part) {
    try {
      checkRunSettings(run, o);
      ADD_FAILURE() << "no InputError for " << key;
    } catch (const nwt::InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what() << "\n  lacks: " << part;
    }
  };
  const RunSettings run;  // 10 s, no sub-steps, no gauges
  EXPECT_NO_THROW(checkRunSettings(run, TankOptions{}));
  expectRunRejected(run, tankWith([](TankOptions& o) { o.time.dt = 20.0; }), "time.dt",
                    "time.dt = 20 s: must be in (0, time.end = 10 s]");
  expectRunRejected(run, tankWith([](TankOptions& o) { o.time.dt = -0.01; }), "time.dt", "must be in (0, time.end = 10 s]");
  expectRunRejected(run, tankWith([](TankOptions& o) { o.time.dt = 1e-8; }), "time.dt",
                    "must be >= time.end / 1e8 = 1e-07 s (it gives 1e+09 steps)");
  RunSettings never = run;
  never.end = std::numeric_limits<double>::infinity();
  expectRunRejected(never, TankOptions{}, "time.end", "time.end = inf s: must be > 0");
  never.end = 0.0;
  expectRunRejected(never, TankOptions{}, "time.end", "time.end = 0 s: must be > 0");
  RunSettings sub = run;
  sub.structure_substeps = 3;
  expectRunRejected(sub, TankOptions{}, "time.structure_substeps", "needs time.integrator: abm4");
  EXPECT_NO_THROW(checkRunSettings(sub, tankWith([](TankOptions& o) { o.time.integrator = Integrator::ABM4; })));
  EXPECT_NO_THROW(checkStructureSubsteps(3, Integrator::ABM4));
  EXPECT_THROW(checkStructureSubsteps(0, Integrator::ABM4), nwt::InputError);
  const TankOptions gauged = tankWith([](TankOptions& o) { o.gauges = {{2.0}, {3.0}}; });
  RunSettings named = run;
  named.gauge_names = {"g2"};
  expectRunRejected(named, gauged, "gauges", "1 names (RunSettings::gauge_names) for 2 gauges");
  named.gauge_names.push_back("g3");
  EXPECT_NO_THROW(checkRunSettings(named, gauged));
  // The model alone runs to any end: a 20 s step is a valid tank.
  EXPECT_NO_THROW(Tank(tankWith([](TankOptions& o) { o.time.dt = 20.0; })));
}

// The rules that lived only in the loader: time, mesh, initial surface, wavemaker.
TEST(OptionChecks, FormerLoaderOnlyRules) {
  expectRejected(tankWith([](TankOptions& o) { o.time.dt = 0.0; }), "time.dt", "time.dt = 0 s: must be > 0");
  expectRejected(tankWith([](TankOptions& o) { o.mesh.free_surface_spacing = 11.0; }), "mesh.free_surface_spacing",
                 "mesh.free_surface_spacing = 11 m: must be in (0, tank.length = 10 m]");
  expectRejected(tankWith([](TankOptions& o) { o.mesh.wall_spacing = 1.5; }), "mesh.wall_spacing",
                 "must be in (0, tank.depth = 1 m]");
  expectRejected(tankWith([](TankOptions& o) { o.mesh.smoothing_every = -1; }), "mesh.smoothing_every",
                 "mesh.smoothing_every = -1 steps: must be >= 0");
  expectRejected(tankWith([](TankOptions& o) { o.mesh.smoothing_points = 6; }), "mesh.smoothing_points",
                 "mesh.smoothing_points = 6 nodes: must be 5, 7, 9, 11 or 13");
  expectRejected(tankWith([](TankOptions& o) { o.mesh.smoothing_points = 15; }), "mesh.smoothing_points",
                 "must be 5, 7, 9, 11 or 13");
  expectRejected(tankWith([](TankOptions& o) { o.mesh.smoothing_taper = -1; }), "mesh.smoothing_taper",
                 "mesh.smoothing_taper = -1 nodes: must be >= 0");
  expectRejected(tankWith([](TankOptions& o) { o.initial.mode = 0; }), "initial.mode", "initial.mode = 0: must be >= 1");
  expectRejected(tankWith([](TankOptions& o) { o.initial.amplitude = 1.0; }), "initial.amplitude",
                 "initial.amplitude = 1 m: must be in [0, tank.depth = 1 m)");
  expectRejected(tankWith([](TankOptions& o) { o.initial.type = InitialSurface::SolitaryWave; }), "initial.amplitude",
                 "must be in (0, tank.depth = 1 m)");
  expectRejected(tankWith([](TankOptions& o) { o.initial.x0 = 11.0; }), "initial.x0", "must be in [0, tank.length = 10 m]");
  expectRejected(tankWith([](TankOptions& o) { o.wavemaker.stop = 0.0; }), "wavemaker.stop",
                 "wavemaker.stop = 0 s: must be > 0 (.inf = never)");
  expectRejected(tankWith([](TankOptions& o) { o.wavemaker.frequency = -1.0; }), "wavemaker.frequency", "must be >= 0");
  // A piston has no hinge: its hinge_height is not used, so not checked.
  EXPECT_NO_THROW(Tank(tankWith([](TankOptions& o) {
    o.wavemaker.type = WavemakerType::Piston;
    o.wavemaker.hinge_height = 5.0;
  })));
  expectRejected(tankWith([](TankOptions& o) { o.wavemaker.hinge_height = 1.0; }), "wavemaker.hinge_height",
                 "wavemaker.hinge_height = 1 m: must be in [0, tank.depth = 1 m)");
}

// The spectral signals: the band's edges, the sea's height within the depth, the
// focused group's place and time.
TEST(OptionChecks, SpectralSignalRules) {
  auto sea = [](WaveSignal signal) {
    return tankWith([=](TankOptions& o) {
      o.wavemaker.signal = signal;
      o.wavemaker.spectrum.hs = 0.03, o.wavemaker.spectrum.tp = 1.2;
      o.wavemaker.components = 20;
      o.wavemaker.crest = 0.02, o.wavemaker.focus_x = 5.0, o.wavemaker.focus_t = 20.0;
    });
  };
  EXPECT_NO_THROW(Tank(sea(WaveSignal::Irregular)));
  EXPECT_NO_THROW(Tank(sea(WaveSignal::Focused)));
  TankOptions o = sea(WaveSignal::Irregular);
  o.wavemaker.f_min = -0.1;  // was silently the default band edge
  expectRejected(o, "wavemaker.f_min", "wavemaker.f_min = -0.1 Hz: must be > 0");
  o = sea(WaveSignal::Irregular);
  o.wavemaker.spectrum.hs = 1.5;
  expectRejected(o, "wavemaker.hs", "wavemaker.hs = 1.5 m: must be in (0, tank.depth = 1 m)");
  o = sea(WaveSignal::Focused);
  o.wavemaker.focus_x = 12.0;
  expectRejected(o, "wavemaker.focus_x", "wavemaker.focus_x = 12 m: must be in [0, tank.length = 10 m]");
  o = sea(WaveSignal::Focused);
  o.wavemaker.focus_t = 1.0;
  expectRejected(o, "wavemaker.focus_t", "wavemaker.focus_t = 1 s: must be > wavemaker.ramp = 2 s");
  o = sea(WaveSignal::Focused);
  o.wavemaker.crest = 0.0;
  expectRejected(o, "wavemaker.crest", "wavemaker.crest = 0 m: must be in (0, tank.depth = 1 m)");
  SpectrumOptions table;
  table.type = SpectrumType::Table;
  table.table_f = {0.3, 0.8, 2.0}, table.table_S = {0.0, 2e-4, 0.0};
  table.tp = -1.0;
  EXPECT_THROW(WaveSpectrum{table}, nwt::InputError);
}

// Tank takes wave_height for a regular wave (issue 18, item 2): the stroke follows,
// and the piston's reach over a bottom kink is checked with that stroke.
TEST(OptionChecks, WaveHeightGivesTheStrokeInTheTank) {
  TankOptions o = tankWith([](TankOptions& o) {
    o.wavemaker.type = WavemakerType::Piston;
    o.wavemaker.frequency = 0.5, o.wavemaker.wave_height = 0.05;
  });
  EXPECT_NEAR(Tank(o).getOptions().wavemaker.amplitude, 0.0215030, 1e-6);  // test_scenario: Biesel by hand
  o.tank.bottom = {{0.0, 1.0}, {0.11, 1.0}, {10.0, 0.5}};  // kink at 0.11 m < 0.0215 + 0.1 m
  expectRejected(o, "tank.bottom", "beyond the piston's reach");
}
