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
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "nwt/bem/error.h"
#include "nwt/bem/profile.h"
#include "nwt/bem/simulation.h"
#include "nwt/bem/wavemaker.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/coupling/coupled_simulation.h"
#include "nwt/coupling/hydro_force.h"
#include "nwt/coupling/tank_hydro.h"
#include "nwt/structure.h"
#include "output/atomic_file.h"
#include "output/checkpoint_file.h"
#include "output/coupled_recording.h"
#include "output/run_recorder.h"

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
  Progress(bool quiet, double start, double end)
      : quiet_(quiet), tty_(isatty(STDERR_FILENO)), start_(start), end_(end) {}
  void update(double t, long steps, double wall, double volErr) {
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
    if (!quiet_ && tty_) fmt::print(stderr, "\n");
  }

 private:
  bool quiet_, tty_;
  double start_, end_, nextLog_ = 0.0;
};

/// "1, 2, 3"
std::string joined(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s;
}

// --- the integrator state of either runner, as checkpoint records "sim.*" --------
struct Stepping {
  std::string kind;  // "tank" or "coupled"
  double t = 0.0;
  long steps = 0, evaluations = 0;
  Eigen::VectorXd y;
  std::vector<Eigen::VectorXd> history;  // newest first
  std::vector<int> segments;             // free-surface node count per segment

  static std::vector<double> vec(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }
  static Eigen::VectorXd eig(const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
  void save(CheckpointFile& c) const {
    c.putString("sim.kind", kind);
    c.putDouble("sim.t", t);
    c.putInts("sim.counts", {steps, evaluations});
    c.putDoubles("sim.y", vec(y));
    c.putInt("sim.history", static_cast<long long>(history.size()));
    for (size_t k = 0; k < history.size(); ++k) c.putDoubles(fmt::format("sim.history.{}", k), vec(history[k]));
    c.putInts("sim.segments", {segments.begin(), segments.end()});
  }
  static Stepping load(const CheckpointFile& c) {
    Stepping s;
    s.kind = c.getString("sim.kind");
    s.t = c.getDouble("sim.t");
    const auto& n = c.getInts("sim.counts");
    if (n.size() != 2) throw InputError("restart", "checkpoint record `sim.counts` is damaged");
    s.steps = static_cast<long>(n[0]);
    s.evaluations = static_cast<long>(n[1]);
    s.y = eig(c.getDoubles("sim.y"));
    for (long long k = 0; k < c.getInt("sim.history"); ++k)
      s.history.push_back(eig(c.getDoubles(fmt::format("sim.history.{}", k))));
    for (long long g : c.getInts("sim.segments")) s.segments.push_back(static_cast<int>(g));
    return s;
  }
};

// One simulated system: the tank alone, or the tank with bodies through Simbody.
class Runner {
 public:
  virtual ~Runner() = default;
  virtual void step() = 0;
  virtual long steps() const = 0;
  virtual long evaluations() const = 0;
  virtual Stepping stepping() const = 0;
  /// Throws InputError when `s` is not of this system.
  virtual void setStepping(const Stepping& s) = 0;
  /// What the recorder reads.
  virtual RecordedSystem& view() = 0;
  /// Wall time [s] of the structure sub-steps so far (coupled runs).
  virtual double substepTime() const { return 0.0; }
};

class TankRunner : public Runner, public RecordedSystem {
 public:
  explicit TankRunner(const bem::Tank& tank) : sim_(tank) {}
  void step() override { sim_.step(); }
  double time() const override { return sim_.time(); }
  long steps() const override { return sim_.steps(); }
  long evaluations() const override { return sim_.stepper().evaluations(); }
  const bem::TankEvaluation& evaluation() override { return sim_.current(true); }
  bem::FreeSurfaceState surface() const override { return sim_.state(); }
  RecordedSystem& view() override { return *this; }
  Stepping stepping() const override {
    const bem::TankSteppingState s = sim_.getSteppingState();
    return {"tank", s.t, s.steps, s.evaluations, s.y, s.history, s.segments};
  }
  void setStepping(const Stepping& s) override {
    sim_.setSteppingState({s.t, s.steps, s.evaluations, s.y, s.segments, s.history});
  }

 private:
  bem::TankSimulation sim_;
};

class CoupledRunner : public Runner {
 public:
  CoupledRunner(const bem::Tank& tank, const Scenario& sc, const bem::TankOptions& o)
      : matter_(system_), forces_(system_) {
    const Structure structure = buildStructure(sc, matter_, forces_);
    std::vector<double> linkLength;
    for (const auto& b : sc.beams) linkLength.push_back(b.link_length);
    std::vector<bem::BodyState> initial;
    for (const auto& b : sc.bodies) initial.push_back(b.initialState());
    SimTK::Force::Gravity(forces_, matter_, -SimTK::YAxis, o.fluid.gravity);
    hydro_ = std::make_unique<coupling::TankHydro>(tank, initial);
    force_ = std::make_unique<coupling::HydroForce>(system_, *hydro_, structure.hulls);
    SimTK::State s = system_.realizeTopology();
    sim_ = std::make_unique<coupling::CoupledSimulation>(system_, s, o.time.dt, o.time.integrator, *force_,
                                                         o.time.structure_substeps);
    view_ = std::make_unique<CoupledRecording>(system_, *sim_, *hydro_, *force_, structure.hulls, structure.beams,
                                               linkLength);
  }
  void step() override { sim_->step(); }
  long steps() const override { return sim_->getNumSteps(); }
  long evaluations() const override { return sim_->getNumEvaluations(); }
  double substepTime() const override { return sim_->getSubstepTime(); }
  RecordedSystem& view() override { return *view_; }
  Stepping stepping() const override {
    const coupling::SteppingState s = sim_->getSteppingState();
    return {"coupled", s.t, s.steps, s.evaluations, s.y, s.history, view_->surface().segments};
  }
  void setStepping(const Stepping& s) override {
    const std::vector<int> segments = view_->surface().segments;
    if (s.segments != segments)
      throw InputError("restart", fmt::format("the checkpoint's free surface has segments of [{}] nodes, this "
                                              "tank [{}]", joined(s.segments), joined(segments)));
    sim_->setSteppingState({s.t, s.steps, s.evaluations, s.y, s.history});
  }

 private:
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::unique_ptr<coupling::TankHydro> hydro_;
  std::unique_ptr<coupling::HydroForce> force_;
  std::unique_ptr<coupling::CoupledSimulation> sim_;
  std::unique_ptr<CoupledRecording> view_;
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
      return k != "time.end" && !startsWith(k, "output.plots");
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

  std::vector<bem::HullSection> sections;
  for (const auto& b : sc.bodies) sections.push_back(b.section);
  const bem::Tank tank(o, sections);  // validates before anything is written
  std::unique_ptr<Runner> runner;
  if (sc.bodies.empty()) runner = std::make_unique<TankRunner>(tank);
  else runner = std::make_unique<CoupledRunner>(tank, sc, o);
  Runner& sim = *runner;
  RecordedSystem& view = sim.view();
  if (resume) sim.setStepping(Stepping::load(*resume));
  if (initial) {
    Stepping s = Stepping::load(*initial);
    const Stepping mine = sim.stepping();
    if (s.kind != mine.kind || s.y.size() != mine.y.size() || s.segments != mine.segments)
      throw InputError("--initial-state",
                       fmt::format("--initial-state {}: the checkpoint's state ({}, {} values, free-surface segments "
                                   "[{}]) does not fit this scenario's ({}, {} values, [{}])",
                                   ro.initial_state, s.kind, s.y.size(), joined(s.segments), mine.kind,
                                   mine.y.size(), joined(mine.segments)));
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
    sim.setStepping(s);
  }

  // The output folder: the checkpoint's run folder for a restart, else new.
  fs::path out;
  if (resume) {
    out = resumePath.parent_path().parent_path();
    if (out.empty()) out = ".";
    pruneCheckpoints(resumePath.parent_path(), sim.steps());  // the killed run's later checkpoints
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
  for (const auto& b : sc.bodies) ropt.bodies.push_back(b.name);
  for (const auto& b : sc.beams) {
    const auto links = beamLinkNames(b.name, b.links), joints = beamJointNames(b.name, b.links);
    ropt.bodies.insert(ropt.bodies.end(), links.begin(), links.end());
    ropt.joints.insert(ropt.joints.end(), joints.begin(), joints.end());
  }
  RunRecorder rec(tank, out, ropt, resume ? &*resume : nullptr);
  const fs::path ckptDir = out / "checkpoint";
  fs::create_directories(ckptDir);

  const double dt = o.time.dt;
  const long nsteps = std::lround(o.time.end / dt);
  const double ckEverySeconds = ro.checkpoint_every_set || !resume ? ro.checkpoint_every
                                                                   : resume->getDouble("run.checkpoint_every");
  const long ckEvery = ckEverySeconds > 0 ? std::max(1L, std::lround(ckEverySeconds / dt)) : 0;
  const double wallBefore = resume ? resume->getDouble("run.wall_s") : 0.0;
  Progress progress(ro.quiet, view.time(), o.time.end);
  double outputTime = 0.0;  // [s] in the recorder (rows, snapshots, their evaluations)
  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [&] {
    return wallBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  std::string status = "completed", failure, lastCheckpoint;
  int code = 0;
  long checkpointStep = resume ? sim.steps() : -1;

  auto writeCheckpoint = [&] {
    CheckpointFile c;
    c.putString("format", "nwt checkpoint 1");
    c.putString("scenario.yaml", resolvedYaml(sc));
    c.putString("scenario.path", sc.path);
    sim.stepping().save(c);
    rec.save(c);
    c.putDouble("run.checkpoint_every", ckEverySeconds);
    c.putDouble("run.wall_s", wall());
    const std::string name = fmt::format("ckpt_{:08d}.bin", sim.steps());
    c.write((ckptDir / name).string());
    writeFileAtomic((ckptDir / "LATEST").string(), name + "\n");
    pruneCheckpoints(ckptDir, sim.steps());
    lastCheckpoint = (ckptDir / name).string();
    checkpointStep = sim.steps();
  };

  {
    SignalGuard signals;
    try {
      if (!resume) {
        const bem::ScopedTimer t(outputTime);
        rec.record(0, view);
        progress.update(view.time(), 0, wall(), rec.lastVolumeError());
      }
      for (long i = sim.steps() + 1; i <= nsteps && !g_signal; ++i) {
        sim.step();
        {
          const bem::ScopedTimer t(outputTime);
          rec.record(i, view);
        }
        progress.update(view.time(), i, wall(), rec.lastVolumeError());
        if (ckEvery > 0 && i % ckEvery == 0) writeCheckpoint();
      }
      if (g_signal) {
        status = "interrupted";
        code = 128 + g_signal;
        failure = fmt::format("interrupted by {} at t = {:.4f} s", signalName(g_signal), view.time());
      }
      if (checkpointStep != sim.steps()) writeCheckpoint();  // the end state (or where the signal stopped it)
    } catch (const RunError& e) {
      status = "failed";
      failure = fmt::format("run went bad at t = {:.4f} s: {}", std::isnan(e.time()) ? view.time() : e.time(), e.what());
      code = 3;
      try {  // final snapshot and a checkpoint of the last good state (the step that failed was undone)
        rec.recordLastGood(view);
        writeCheckpoint();
      } catch (const std::exception&) {
      }
    }
  }
  progress.done();
  const bem::TankEvaluation& ev = view.evaluation();
  nlohmann::json extra;
  if (!failure.empty()) extra["error"] = failure;
  extra["nodes"] = {{"free_surface", view.surface().size()}, {"total", ev.mesh.numNodes()},
                    {"unknowns", ev.mesh.numLocations()}};
  extra["wall_time_s"] = wall();
  {  // where the time went [s]: BEM phases, structure sub-steps, outputs (incl. their evaluations)
    const bem::Profile& p = bem::profile();
    const double sub = sim.substepTime(), other = wall() - p.assembly - p.factorisation - p.solves - sub - outputTime;
    extra["timing_s"] = {{"assembly", p.assembly},   {"factorisation", p.factorisation},
                         {"solves", p.solves},       {"structure_substeps", sub},
                         {"output", outputTime},     {"other", other},
                         {"assemblies", p.assemblies}};
    extra["linear_solver"] = {{"factorisations", p.factorisations}, {"gmres_columns", p.gmresColumns},
                              {"gmres_iterations", p.gmresIterations}, {"refinements", p.refinements}};
  }
  extra["checkpoint"] = lastCheckpoint.empty() ? nlohmann::json(nullptr) : nlohmann::json(lastCheckpoint);
  if (resume) extra["restarted_from"] = resumePath.string();
  if (initial) extra["initial_state"] = initialPath.string();
  const nlohmann::json j = rec.finish(status, code, sim.steps(), sim.evaluations(), view.time(), extra);

  const bool plotted = sc.output.plots && status == "completed";
  if (plotted) {
    // Installed: <prefix>/share/multihull-nwt/nwt_plot.py beside <prefix>/bin/nwt; else the source tree.
    std::string script = (fs::read_symlink("/proc/self/exe").parent_path().parent_path() / "share" /
                          "multihull-nwt" / "nwt_plot.py").string();
    if (!fs::exists(script)) script = std::string(NWT_SOURCE_DIR) + "/apps/plots/nwt_plot.py";
    if (fs::exists(script)) {
      // Debian's matplotlib lives with /usr/bin/python3; prefer it over a python3 earlier on PATH.
      const std::string py = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
      const std::string cmd = fmt::format("{} '{}' '{}' > /dev/null 2>&1", py, script, out.string());
      if (std::system(cmd.c_str()) != 0 && !ro.quiet)
        fmt::print(stderr, "nwt: warning: plots not written (python3 with matplotlib needed)\n");
    }
  }
  if (code) fmt::print(stderr, "nwt: {}\n", failure);  // errors (and interruptions) print even with --quiet
  if (status == "interrupted")
    fmt::print(stderr, "nwt: checkpoint {}; continue with: nwt run --restart {}\n", lastCheckpoint,
               (ckptDir / "LATEST").string());
  if (!ro.quiet) {
    // The one-screen report.
    std::string r = fmt::format("nwt: run {} (exit code {})\n", status, code);
    r += fmt::format("  simulated  {:.3f} of {:.3f} s in {:.1f} s wall ({:.2f}x real time), {} steps, {} evaluations\n",
                     view.time(), o.time.end, wall(), wall() > 0 ? view.time() / wall() : 0.0, sim.steps(),
                     sim.evaluations());
    {
      const nlohmann::json& tj = j["timing_s"];
      r += fmt::format("  wall time  assembly {:.1f} s, LU {:.1f} s, solves {:.1f} s, structure sub-steps {:.1f} s, "
                       "output {:.1f} s, other {:.1f} s\n",
                       tj["assembly"].get<double>(), tj["factorisation"].get<double>(), tj["solves"].get<double>(),
                       tj["structure_substeps"].get<double>(), tj["output"].get<double>(), tj["other"].get<double>());
    }
    r += fmt::format("  volume     max |V - V0|/V0 = {:.2e}\n", j["volume_error_rel"].get<double>());
    r += fmt::format("  energy     max |E - E0 - W|/max|E| = {:.2e} (W: wavemaker work)", j["energy_balance_error_rel"].get<double>());
    if (!j["energy_drift_after_stop_rel"].is_null())
      r += fmt::format(", drift after the wavemaker stopped {:.2e}", j["energy_drift_after_stop_rel"].get<double>());
    r += "\n";
    for (const auto& g : o.gauges) {
      const nlohmann::json& e = j["gauges"][g.name];
      r += fmt::format("  gauge {:<6} x = {:g} m: ", g.name, g.x);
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
    r += fmt::format("    {}\n", (out / "summary.json").string());
    r += fmt::format("    {}/ (ParaView snapshots, listed in tank.pvd)\n", (out / "snapshots").string());
    if (plotted && fs::exists(out / "plots")) r += fmt::format("    {}/\n", (out / "plots").string());
    if (!lastCheckpoint.empty())
      r += fmt::format("    {} (restart: nwt run --restart {})\n", lastCheckpoint, (ckptDir / "LATEST").string());
    fmt::print(stderr, "{}", r);
  }
  return code;
}

}  // namespace nwt::app
