// nwt run: drives a TankSimulation (or a CoupledSimulation with bodies) and writes
// its outputs through a RunRecorder (gauges.csv, tank.csv, bodies.csv, joints.csv,
// snapshots/*.vtp + tank.pvd, summary.json), plots/, and checkpoints for restarts
// (docs/restart.md): periodically with --checkpoint-every, at the end, and on
// SIGINT / SIGTERM (then exit 130 / 143).
#include "nwt/run.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/profile.h"
#include "nwt/bem/regrid.h"
#include "nwt/bem/run_settings.h"
#include "nwt/bem/simulation.h"
#include "nwt/bem/wavemaker.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/coupling/coupled_simulation.h"
#include "nwt/coupling/hydro_force.h"
#include "nwt/coupling/tank_hydro.h"
#include "nwt/output/plots.h"
#include "nwt/runner.h"
#include "nwt/scenario/damping.h"
#include "nwt/scenario/statics.h"
#include "nwt/scenario/structure.h"
#include "nwt/output/atomic_file.h"
#include "nwt/output/checkpoint_file.h"
#include "nwt/output/coupled_recording.h"
#include "nwt/output/run_recorder.h"

namespace fs = std::filesystem;

namespace nwt::app {
namespace {

// --- signals: the handler only sets a flag; the step loop acts on it -------------
volatile std::sig_atomic_t g_signal = 0;
extern "C" void onSignal(int sig) { g_signal = sig; }

/// Catches SIGINT and SIGTERM while it lives (once each: SA_RESETHAND, so a second
/// Ctrl-C kills at once), restoring the previous handlers afterwards.
class SignalGuard {
 public:
  SignalGuard() {
    g_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESETHAND;
    sigaction(SIGINT, &sa, &oldInt_);
    sigaction(SIGTERM, &sa, &oldTerm_);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &oldInt_, nullptr);
    sigaction(SIGTERM, &oldTerm_, nullptr);
  }
  SignalGuard(const SignalGuard&) = delete;
  SignalGuard& operator=(const SignalGuard&) = delete;

 private:
  struct sigaction oldInt_ {}, oldTerm_ {};
};

class Progress {
 public:
  /// `report` (RunOptions::progress): called instead of the progress line.
  Progress(bool quiet, double start, double end, std::function<void(double, double)> report)
      : quiet_(quiet), tty_(isatty(STDERR_FILENO)), start_(start), end_(end), report_(std::move(report)) {}
  void update(double t, long steps, double wall, double volErr) {
    if (report_) return report_(t, end_);
    if (quiet_) return;
    const double frac = end_ > start_ ? (t - start_) / (end_ - start_) : 1.0;
    const double eta = frac > 0 ? std::max(0.0, wall * (1.0 - frac) / frac) : 0.0;
    const std::string line = fmt::format("t = {:.2f}/{:.2f} s  steps {}  wall {:.1f} s  ETA {:.0f} s  "
                                         "{:.2f}x real time  volume error {:.1e}",
                                         t, end_, steps, wall, eta, wall > 0 ? (t - start_) / wall : 0.0, volErr);
    if (tty_) {
      fmt::print(stderr, "\r{}", line);
    } else if (frac >= nextLog_ - 1e-12) {
      fmt::print(stderr, "{}\n", line);
      nextLog_ += 0.1;
    }
  }
  void done() {
    if (!quiet_ && tty_ && !report_) fmt::print(stderr, "\n");
  }

 private:
  bool quiet_, tty_;
  double start_, end_, nextLog_ = 0.0;
  std::function<void(double, double)> report_;
};

// --- checkpoint files and scenario comparison ------------------------------------

/// The checkpoint file a --restart / --initial-state argument names: a checkpoint
/// file, a LATEST pointer, a checkpoint/ folder or a run folder.
fs::path resolveCheckpoint(const std::string& arg, const char* option) {
  fs::path p(arg);
  if (fs::is_directory(p / "checkpoint")) p /= "checkpoint";
  if (fs::is_directory(p)) p /= "LATEST";
  if (p.filename() == "LATEST") {
    std::ifstream in(p);
    std::string name;
    if (!(in >> name))
      throw InputError(option, fmt::format("{} {}: no checkpoint pointer `{}` (a run writes "
                                           "OUT/checkpoint/LATEST)", option, arg, p.string()));
    p = p.parent_path() / name;
  }
  if (!fs::is_regular_file(p))
    throw InputError(option, fmt::format("{} {}: checkpoint file `{}` not found", option, arg, p.string()));
  return p;
}

void flatten(const YAML::Node& n, const std::string& key, std::map<std::string, std::string>& out) {
  if (n.IsMap()) {
    for (const auto& kv : n) flatten(kv.second, (key.empty() ? "" : key + ".") + kv.first.Scalar(), out);
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i) flatten(n[i], key + "." + std::to_string(i), out);
  } else {
    out[key] = n.IsScalar() ? n.Scalar() : "~";
  }
}

/// The first key (in sorted order) whose value differs between `a` (the checkpoint's
/// scenario) and `b`, among those `use` accepts, as "key = A in the checkpoint, B
/// here"; "" when none does.
template <class Pred>
std::string firstDifference(const Scenario& a, const Scenario& b, Pred use) {
  std::map<std::string, std::string> fa, fb;
  flatten(a.resolved, "", fa);
  flatten(b.resolved, "", fb);
  for (const auto& [k, v] : fa)
    if (use(k) && (!fb.count(k) || fb.at(k) != v))
      return fmt::format("{} = {} in the checkpoint, {} here", k, v, fb.count(k) ? fb.at(k) : "(absent)");
  for (const auto& [k, v] : fb)
    if (use(k) && !fa.count(k)) return fmt::format("{} = (absent) in the checkpoint, {} here", k, v);
  return "";
}

bool startsWith(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }

Scenario scenarioOf(const CheckpointFile& c) {
  return loadScenarioFromString(c.getString("scenario.yaml"), c.getString("scenario.path"));
}

/// Removes checkpoint files beyond the latest two, and (restart) those after `after` steps.
void pruneCheckpoints(const fs::path& dir, long after) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (startsWith(n, "ckpt_") && e.path().extension() == ".bin") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());  // zero-padded step numbers
  for (size_t i = 0; i < files.size(); ++i) {
    const long step = std::atol(files[i].stem().string().substr(5).c_str());
    if (i + 2 < files.size() || step > after) fs::remove(files[i]);
  }
}

/// The end report's line on the events (summary.json `events`), or nothing when none happened.
std::string eventsReport(const nlohmann::json& ev) {
  if (ev["total"].get<size_t>() == 0) return "";
  std::string kinds;
  for (const auto& [k, n] : ev["counts"].items())
    if (n.get<int>() > 0) kinds += fmt::format("{}{} {}", kinds.empty() ? "" : ", ", k, n.get<int>());
  return fmt::format("  events     {} ({}); fluid removed {:.3g} m^2, energy removed {:.3g} J/m (events.csv)\n",
                     ev["total"].get<size_t>(), kinds, ev["volume_removed_m2"].get<double>(),
                     ev["energy_removed_J_per_m"].get<double>());
}

std::string signalName(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : std::to_string(sig); }

}  // namespace

Scenario checkpointScenario(const std::string& path, const std::vector<std::string>& sets) {
  const CheckpointFile c = CheckpointFile::read(resolveCheckpoint(path, "--restart").string());
  return loadScenarioFromString(c.getString("scenario.yaml"), c.getString("scenario.path"), sets);
}

int runScenario(const Scenario& sc, const RunOptions& ro) {
  const bem::TankOptions& o = sc.tank;
  if (!ro.restart.empty() && !ro.initial_state.empty())
    throw InputError("--initial-state", "--restart continues a run, --initial-state starts a new one: give one");
  bem::checkNumThreads(ro.threads);
  if (!(ro.checkpoint_every >= 0.0) || !std::isfinite(ro.checkpoint_every))
    throw InputError("--checkpoint-every",
                     fmt::format("--checkpoint-every = {} s: must be >= 0 (0 = only at the end)", ro.checkpoint_every));
  // Checkpoints to read, checked against this scenario before anything is written.
  std::optional<CheckpointFile> resume, initial;
  fs::path resumePath, initialPath;
  if (!ro.restart.empty()) {
    resumePath = resolveCheckpoint(ro.restart, "--restart");
    resume = CheckpointFile::read(resumePath.string());
    const std::string d = firstDifference(scenarioOf(*resume), sc, [](const std::string& k) {
      return k != "time.end" && !startsWith(k, "output.plots") && k != "output.animation";
    });
    if (!d.empty())
      throw InputError("--restart", fmt::format("--restart {}: the scenario differs from the checkpoint's ({}); "
                                                "only time.end and output.plots may change",
                                                ro.restart, d));
    if (!ro.out_dir.empty())
      throw InputError("--out", "--out with --restart: a restart continues in its run folder (the checkpoint's)");
  }
  if (!ro.initial_state.empty()) {
    initialPath = resolveCheckpoint(ro.initial_state, "--initial-state");
    initial = CheckpointFile::read(initialPath.string());
    // The state fits the same tank, fluid and structure; the rest (wavemaker, time,
    // mesh smoothing, beach, gauges, outputs) is the new scenario's.
    const std::string d = firstDifference(scenarioOf(*initial), sc, [](const std::string& k) {
      if (startsWith(k, "bodies.") && k.find(".initial") != std::string::npos) return false;  // the release offsets
      return startsWith(k, "tank.") || startsWith(k, "fluid.") || startsWith(k, "bodies") ||
             startsWith(k, "beams") || k == "mesh.free_surface_spacing" || k == "mesh.body_spacing" ||
             k == "mesh.body_transition";
    });
    if (!d.empty())
      throw InputError("--initial-state",
                       fmt::format("--initial-state {}: the checkpoint is of another tank or structure ({})",
                                   ro.initial_state, d));
  }

  const bem::Tank tank(o, sc.hullSections());  // validates before anything is written
  const std::unique_ptr<Runner> runner = makeRunner(tank, sc);
  Runner& sim = *runner;
  bem::Driver& driver = sim.driver();
  driver.setNumThreads(ro.threads);
  RecordedSystem& view = sim.view();
  if (resume) driver.setSteppingState(loadSteppingState(*resume));
  if (initial) {
    bem::SteppingState s = loadSteppingState(*initial);
    const bem::SteppingState mine = driver.getSteppingState();
    if (s.kind != mine.kind || s.y.size() != mine.y.size() || s.segments != mine.segments)
      throw InputError("--initial-state",
                       fmt::format("--initial-state {}: the checkpoint's state ({}, {} values, free-surface segments "
                                   "[{}]) does not fit this scenario's ({}, {} values, [{}])",
                                   ro.initial_state, s.kind, s.y.size(), bem::detail::joined(s.segments), mine.kind,
                                   mine.y.size(), bem::detail::joined(mine.segments)));
    // The wavemaker restarts from rest at t = 0: the checkpoint's must be at rest too.
    const Scenario old = scenarioOf(*initial);
    double Xold, Xnew, v, a;
    bem::Wavemaker(old.tank.wavemaker, old.tank.tank.depth, old.tank.fluid.gravity).displacement(s.t, Xold, v, a);
    bem::Wavemaker(o.wavemaker, o.tank.depth, o.fluid.gravity).displacement(0.0, Xnew, v, a);
    if (std::abs(Xold - Xnew) > 1e-6)
      throw InputError("--initial-state",
                       fmt::format("--initial-state {}: the checkpoint's wavemaker is displaced by {:.6g} m at its "
                                   "t = {} s, this scenario's starts at {:.6g} m; take a checkpoint after "
                                   "wavemaker.stop + wavemaker.ramp = {} s",
                                   ro.initial_state, Xold, s.t, Xnew,
                                   old.tank.wavemaker.stop + old.tank.wavemaker.ramp));
    s.t = 0.0;
    s.steps = s.evaluations = 0;
    s.history.clear();  // a fresh start of the integrator
    s.model.resize(0);  // and of the fluid model
    driver.setSteppingState(s);
  }

  // The output folder: the checkpoint's run folder for a restart, else new.
  fs::path out;
  if (resume) {
    out = resumePath.parent_path().parent_path();
    if (out.empty()) out = ".";
    pruneCheckpoints(resumePath.parent_path(), driver.getNumSteps());  // the killed run's later checkpoints
  } else {
    out = ro.out_dir.empty() ? fs::path("runs") / sc.name : fs::path(ro.out_dir);
    if (fs::exists(out)) {
      if (!ro.force)
        throw InputError("--out", fmt::format("output folder `{}` exists; use --force to overwrite it", out.string()));
      fs::remove_all(out);
    }
  }
  RecorderOptions ropt;
  ropt.scenario_name = sc.name;
  ropt.scenario_file = sc.path;
  ropt.output_every = sc.output.output_every;
  ropt.snapshot_every = sc.output.snapshot_every;
  ropt.bodies = recordedBodies(sc);
  ropt.joints = recordedJoints(sc);
  ropt.gauges = sc.run.gauge_names;
  for (const auto& b : sc.beams) ropt.beams.push_back(b.name);
  RunRecorder rec(tank, out, ropt, resume ? &*resume : nullptr);
  // The wet decks' air gap (airgap.csv, contacts as events): runs with beams.
  const std::unique_ptr<AirGapRecorder> airGap =
      sc.beams.empty() ? nullptr
                       : std::make_unique<AirGapRecorder>(tank, out, wetDecks(sc), sc.output.output_every,
                                                          resume ? &*resume : nullptr);
  const fs::path ckptDir = out / "checkpoint";
  fs::create_directories(ckptDir);

  const double dt = o.time.dt;
  const long nsteps = bem::calcNumSteps(sc.run.end, dt);
  const double ckEverySeconds = ro.checkpoint_every_set || !resume ? ro.checkpoint_every
                                                                   : resume->getDouble("run.checkpoint_every");
  const long ckEvery = ckEverySeconds > 0 ? std::max(1L, std::lround(ckEverySeconds / dt)) : 0;
  const double wallBefore = resume ? resume->getDouble("run.wall_s") : 0.0;
  Progress progress(ro.quiet, view.time(), sc.run.end, ro.progress);
  double outputTime = 0.0;  // [s] in the recorder (rows, snapshots, their evaluations)
  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [&] {
    return wallBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  std::string status = "completed", failure, lastCheckpoint;
  nlohmann::json failedAt;  // summary.json "failed_at": where and when a run went bad
  int code = 0;
  long checkpointStep = resume ? driver.getNumSteps() : -1;

  auto writeCheckpoint = [&] {
    CheckpointFile c;
    c.putString("format", "nwt checkpoint 1");
    c.putString("scenario.yaml", resolvedYaml(sc));
    c.putString("scenario.path", sc.path);
    saveSteppingState(c, driver.getSteppingState());
    rec.save(c);
    if (airGap) airGap->save(c);
    c.putDouble("run.checkpoint_every", ckEverySeconds);
    c.putDouble("run.wall_s", wall());
    const std::string name = fmt::format("ckpt_{:08d}.bin", driver.getNumSteps());
    c.write((ckptDir / name).string());
    writeFileAtomic((ckptDir / "LATEST").string(), name + "\n");
    pruneCheckpoints(ckptDir, driver.getNumSteps());
    lastCheckpoint = (ckptDir / name).string();
    checkpointStep = driver.getNumSteps();
  };

  {
    SignalGuard signals;
    try {
      if (!resume) {
        const bem::ScopedTimer t(outputTime);
        if (airGap) airGap->record(0, view, rec);
        rec.record(0, view);
        if (airGap) airGap->stopIfAsked();
        progress.update(view.time(), 0, wall(), rec.lastVolumeError());
      }
      for (long i = driver.getNumSteps() + 1; i <= nsteps && !g_signal; ++i) {
        driver.step();
        {
          const bem::ScopedTimer t(outputTime);
          if (airGap) airGap->record(i, view, rec);
          rec.record(i, view);
        }
        if (airGap) airGap->stopIfAsked();  // beams.N.wet_deck.on_contact: stop
        progress.update(view.time(), i, wall(), rec.lastVolumeError());
        if (ckEvery > 0 && i % ckEvery == 0) writeCheckpoint();
      }
      if (g_signal) {
        status = "interrupted";
        code = 128 + g_signal;
        failure = fmt::format("interrupted by {} at t = {:.4f} s", signalName(g_signal), view.time());
      }
      if (checkpointStep != driver.getNumSteps()) writeCheckpoint();  // the end state (or where the signal stopped it)
    } catch (const RunError& e) {
      status = "failed";
      const double tBad = std::isnan(e.time()) ? view.time() : e.time();
      failure = std::isnan(e.x()) ? fmt::format("run went bad at t = {:.4f} s: {}", tBad, e.what())
                                  : fmt::format("run went bad at t = {:.4f} s, x = {:.4f} m: {}", tBad, e.x(), e.what());
      failedAt = {{"t_s", tBad}, {"x_m", std::isnan(e.x()) ? nlohmann::json(nullptr) : nlohmann::json(e.x())},
                  {"message", e.what()}};
      code = 3;
      // A final snapshot and a checkpoint of the last good state (the step that failed was
      // undone), each on its own: a state that cannot be evaluated still gets its checkpoint.
      try {
        rec.recordLastGood(view);
      } catch (const std::exception&) {
      }
      try {
        writeCheckpoint();
      } catch (const std::exception&) {
      }
    }
  }
  progress.done();
  // The node counts from the last evaluation; after a failure the state left may not
  // evaluate (summary.json is still written, without them).
  const bem::TankEvaluation* ev = nullptr;
  try {
    ev = &view.evaluation();
  } catch (const RunError&) {
    if (code == 0) throw;
  }
  nlohmann::json extra;
  if (!failure.empty()) extra["error"] = failure;
  if (!failedAt.is_null()) extra["failed_at"] = failedAt;
  if (bem::regridEnabled(o.mesh)) extra["regrids"] = driver.getNumRegrids();
  extra["nodes"] = {{"free_surface", view.surface().size()},
                    {"total", ev ? nlohmann::json(ev->mesh.numNodes()) : nlohmann::json(nullptr)},
                    {"unknowns", ev ? nlohmann::json(ev->mesh.numLocations()) : nlohmann::json(nullptr)}};
  extra["wall_time_s"] = wall();
  extra["dt_s"] = o.time.dt;
  if (sc.auto_dt) {  // time.dt: auto, and the limits that chose it (bem/time_step.h)
    const bem::AutoTimeStep& a = *sc.auto_dt;
    auto limit = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
    extra["dt_auto"] = {{"stability_s", a.dt_stability},      {"accuracy_s", limit(a.dt_accuracy)},
                        {"courant_s", limit(a.dt_courant)},     {"omega_nyquist_rad_s", a.omega_nyquist},
                        {"phase_error_rad", a.phase_error}};
  }
  {  // where the time went [s]: BEM phases, structure sub-steps, outputs (incl. their evaluations)
    const bem::Profile p = driver.getProfile();
    const double sub = sim.substepTime(),
                 other = wall() - p.assembly - p.factorisation - p.solves - sub - outputTime - p.breaking;
    extra["timing_s"] = {{"assembly", p.assembly},   {"factorisation", p.factorisation},
                         {"solves", p.solves},       {"structure_substeps", sub},
                         {"output", outputTime},     {"breaking", p.breaking},
                         {"other", other},           {"assemblies", p.assemblies}};
    extra["linear_solver"] = {{"factorisations", p.factorisations}, {"gmres_columns", p.gmresColumns},
                              {"gmres_iterations", p.gmresIterations}, {"refinements", p.refinements},
                              {"reused_matrices", p.reuses}};
  }
  extra["checkpoint"] = lastCheckpoint.empty() ? nlohmann::json(nullptr) : nlohmann::json(lastCheckpoint);
  if (sim.statics()) extra["statics"] = staticsJson(*sim.statics());
  if (hasDamping(sc)) extra["damping"] = dampingJson(sc);
  if (resume) extra["restarted_from"] = resumePath.string();
  if (initial) extra["initial_state"] = initialPath.string();
  if (airGap) {
    airGap->finish(rec);
    extra["air_gap"] = airGap->summary();
  }
  // The events of a step that stopped the run (waves.breaking: stop), and those still under
  // way (a crest still breaking: the energy it removed so far); after the last checkpoint,
  // so that a restart, which cuts events.csv back to it, reports them when they end.
  for (const bem::Event& e : driver.takeEvents()) rec.addEvent(e);
  for (const bem::Event& e : driver.getUnfinishedEvents()) rec.addEvent(e);
  const nlohmann::json j = rec.finish(status, code, driver.getNumSteps(), driver.getNumEvaluations(), view.time(), extra);

  // The plots last: in a background process unless asked to wait (docs/benchmarks.md).
  const bool plotted = sc.output.plots && status == "completed";
  const PlotLaunch plots = plotted ? drawPlots(out.string(), ro.wait_plots) : PlotLaunch{};
  if (plotted && !plots.ok && !ro.quiet)
    fmt::print(stderr, "nwt: warning: plots not written (python3 with matplotlib needed)\n");
  // The film (output.animation) from the snapshots, in the background like the plots.
  const bool filmed = sc.output.animation && status == "completed" && sc.output.snapshot_every > 0;
  const PlotLaunch film = filmed ? drawAnimation(out.string(), ro.wait_plots) : PlotLaunch{};
  if (sc.output.animation && !ro.quiet && (filmed ? !film.ok : status == "completed"))
    fmt::print(stderr, "nwt: warning: no film: {}\n",
               filmed ? "nwt_animate.py did not run (python3 with matplotlib needed)"
                      : "output.animation needs snapshots (output.snapshot_every > 0)");
  if (code) fmt::print(stderr, "nwt: {}\n", failure);  // errors (and interruptions) print even with --quiet
  if (status == "interrupted")
    fmt::print(stderr, "nwt: checkpoint {}; continue with: nwt run --restart {}\n", lastCheckpoint,
               (ckptDir / "LATEST").string());
  if (!ro.quiet) {
    // The one-screen report.
    std::string r = fmt::format("nwt: run {} (exit code {})\n", status, code);
    r += fmt::format("  simulated  {:.3f} of {:.3f} s in {:.1f} s wall ({:.2f}x real time), {} steps, {} evaluations\n",
                     view.time(), sc.run.end, wall(), wall() > 0 ? view.time() / wall() : 0.0, driver.getNumSteps(),
                     driver.getNumEvaluations());
    {
      const nlohmann::json& tj = j["timing_s"];
      r += fmt::format("  wall time  assembly {:.1f} s, LU {:.1f} s, solves {:.1f} s, structure sub-steps {:.1f} s, "
                       "output {:.1f} s, other {:.1f} s\n",
                       tj["assembly"].get<double>(), tj["factorisation"].get<double>(), tj["solves"].get<double>(),
                       tj["structure_substeps"].get<double>(), tj["output"].get<double>(), tj["other"].get<double>());
    }
    if (sim.statics()) r += staticsReport(*sim.statics());
    r += dampingReport(sc);
    r += fmt::format("  volume     max |V - V0|/V0 = {:.2e}\n", j["volume_error_rel"].get<double>());
    r += fmt::format("  energy     max |E - E0 - W|/max|E| = {:.2e} (W: wavemaker work)", j["energy_balance_error_rel"].get<double>());
    if (!j["energy_drift_after_stop_rel"].is_null())
      r += fmt::format(", drift after the wavemaker stopped {:.2e}", j["energy_drift_after_stop_rel"].get<double>());
    r += "\n";
    r += eventsReport(j["events"]);
    if (airGap) r += airGap->report();
    for (std::size_t i = 0; i < o.gauges.size(); ++i) {
      const std::string& name = sc.run.gauge_names[i];
      const nlohmann::json& e = j["gauges"][name];
      r += fmt::format("  gauge {:<6} x = {:g} m: ", name, o.gauges[i].x);
      if (!e.contains("linear_height_m")) r += "no wavemaker motion\n";
      else if (e["height_m"].is_null())
        r += fmt::format("H = -- (record too short), linear {:.4g} m\n", e["linear_height_m"].get<double>());
      else {
        const double H = e["height_m"].get<double>(), Hl = e["linear_height_m"].get<double>();
        r += fmt::format("H = {:.4g} m, linear {:.4g} m ({:+.1f}%)\n", H, Hl, 100.0 * (H / Hl - 1.0));
      }
    }
    r += fmt::format("  results in {}/\n", out.string());
    for (const auto& f : rec.files()) r += fmt::format("    {}\n", (out / f).string());
    if (airGap) r += fmt::format("    {}\n", (out / "airgap.csv").string());
    r += fmt::format("    {}\n", (out / "summary.json").string());
    r += fmt::format("    {}/ (ParaView snapshots, listed in tank.pvd)\n", (out / "snapshots").string());
    if (plots.ok && ro.wait_plots) r += fmt::format("    {}/\n", (out / "plots").string());
    if (plots.ok && !ro.wait_plots)
      r += fmt::format("    {}/ (being drawn in the background by pid {}, a few seconds; log {})\n",
                       (out / "plots").string(), plots.pid, plots.log);
    if (film.ok)
      r += fmt::format("    {} (the film, tank.gif without ffmpeg{})\n", (out / "plots" / "tank.mp4").string(),
                       ro.wait_plots ? "" : fmt::format("; being made in the background by pid {}, log {}", film.pid,
                                                        (out / "plots" / "animate.log").string()));
    if (!lastCheckpoint.empty())
      r += fmt::format("    {} (restart: nwt run --restart {})\n", lastCheckpoint, (ckptDir / "LATEST").string());
    fmt::print(stderr, "{}", r);
  }
  return code;
}

}  // namespace nwt::app
