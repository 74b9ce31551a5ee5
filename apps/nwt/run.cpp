// nwt run: drives a TankSimulation and writes gauges.csv, tank.csv,
// snapshots/*.vtp + tank.pvd, summary.json and plots/.
#include "nwt/run.h"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "nwt/bem/analytic/harmonic_fit.h"
#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/error.h"
#include "nwt/bem/simulation.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/coupling/coupled_simulation.h"
#include "nwt/coupling/hydro_force.h"
#include "nwt/coupling/tank_hydro.h"
#include "nwt/structure.h"
#include "output/csv_writer.h"
#include "output/json_writer.h"
#include "output/vtk_writer.h"

namespace fs = std::filesystem;

namespace nwt::app {
namespace {

Snapshot makeSnapshot(const bem::TankEvaluation& ev) {
  Snapshot s;
  s.time = ev.t;
  const auto& m = ev.mesh;
  std::vector<double> phi, phin, p;
  std::vector<int> kind;
  for (int k = 0; k < m.numPieces(); ++k) {
    std::vector<int> line;
    for (int j = 0; j < m.pieceSize(k); ++j) {
      const int i = m.node(k, j);
      line.push_back(static_cast<int>(s.points.size()));
      s.points.push_back({m.position(i).x(), m.position(i).y()});
      phi.push_back(ev.phi(i));
      phin.push_back(ev.phin(i));
      p.push_back(ev.hasPressure ? ev.pressure(i) : 0.0);
      kind.push_back(static_cast<int>(m.piece(k).kind));
    }
    s.lines.push_back(std::move(line));
  }
  s.point_data = {{"phi", phi}, {"phi_n", phin}, {"pressure", p}};
  s.point_ints = {{"piece_kind", kind}};
  return s;
}

// First-harmonic wave height at a gauge over the window between the arrival of
// the steady train and the first reflection (or the end of the record).
nlohmann::json gaugeHeight(const bem::TankOptions& o, double xg, const std::vector<double>& t,
                           const std::vector<double>& eta) {
  nlohmann::json j;
  const auto& w = o.wavemaker;
  if (w.type == bem::WavemakerType::None || w.amplitude <= 0.0) return nullptr;
  const double omega = 2.0 * M_PI * w.frequency, h = o.tank.depth, g = o.fluid.gravity;
  const double k = bem::analytic::waveNumber(omega, h, g), cg = bem::analytic::groupSpeed(omega, h, g);
  const double T = 1.0 / w.frequency;
  const double t0 = w.ramp + xg / cg + T;
  double t1 = std::min(t.empty() ? 0.0 : t.back(), w.stop + xg / cg);
  if (!o.beach.enabled) t1 = std::min(t1, (2.0 * o.tank.length - xg) / cg);
  const double hs = w.type == bem::WavemakerType::Flap ? bem::analytic::bieselFlap(k, h, w.hinge_height)
                                                       : bem::analytic::bieselPiston(k, h);
  j["linear_height_m"] = hs * 2.0 * w.amplitude;
  j["window_s"] = {t0, t1};
  if (t1 - t0 < 2.0 * T) {
    j["height_m"] = nullptr;
    j["note"] = "record too short between the arrival of the train and its reflection";
    return j;
  }
  const auto fit = bem::analytic::fitFirstHarmonic(t, eta, omega, t0, t1);
  j["height_m"] = 2.0 * fit.amplitude;
  j["mean_m"] = fit.mean;
  return j;
}

class Progress {
 public:
  Progress(bool quiet, double end) : quiet_(quiet), tty_(isatty(STDERR_FILENO)), end_(end) {}
  void update(double t, long steps, double wall, double volErr) {
    if (quiet_) return;
    const double frac = t / end_, eta = frac > 0 ? wall * (1.0 - frac) / frac : 0.0;
    const std::string line = fmt::format("t = {:.2f}/{:.2f} s  steps {}  wall {:.1f} s  ETA {:.0f} s  "
                                         "{:.2f}x real time  volume error {:.1e}",
                                         t, end_, steps, wall, eta, wall > 0 ? t / wall : 0.0, volErr);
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
  double end_, nextLog_ = 0.0;
};

// One simulated system: the tank alone, or the tank with bodies through Simbody.
class Runner {
 public:
  virtual ~Runner() = default;
  virtual void step() = 0;
  virtual double time() const = 0;
  virtual long steps() const = 0;
  virtual long evaluations() const = 0;
  /// The evaluation at the current state, with the pressure.
  virtual const bem::TankEvaluation& evaluation() = 0;
  virtual bem::FreeSurfaceState surface() const = 0;
  /// Per body: x, y [m], roll [rad] of the body frame origin, fx, fy [N/m], mz [N m/m].
  virtual std::vector<double> bodyRow() { return {}; }
  /// Kinetic + potential energy of the bodies relative to the start [J/m].
  virtual double bodyEnergy() { return 0.0; }
};

class TankRunner : public Runner {
 public:
  explicit TankRunner(const bem::Tank& tank) : sim_(tank) {}
  void step() override { sim_.step(); }
  double time() const override { return sim_.time(); }
  long steps() const override { return sim_.steps(); }
  long evaluations() const override { return sim_.stepper().evaluations(); }
  const bem::TankEvaluation& evaluation() override { return sim_.current(true); }
  bem::FreeSurfaceState surface() const override { return sim_.state(); }

 private:
  bem::TankSimulation sim_;
};

class CoupledRunner : public Runner {
 public:
  CoupledRunner(const bem::Tank& tank, const Scenario& sc, const bem::TankOptions& o)
      : matter_(system_), forces_(system_) {
    structure_ = buildStructure(sc, matter_, forces_);
    hulls_ = structure_.hulls;
    std::vector<bem::BodyState> initial;
    for (const auto& b : sc.bodies) initial.push_back(b.initialState());
    SimTK::Force::Gravity(forces_, matter_, -SimTK::YAxis, o.fluid.gravity);
    hydro_ = std::make_unique<coupling::TankHydro>(tank, initial);
    force_ = std::make_unique<coupling::HydroForce>(system_, *hydro_, hulls_);
    SimTK::State s = system_.realizeTopology();
    sim_ = std::make_unique<coupling::CoupledSimulation>(system_, s, o.time.dt, o.time.integrator, *force_,
                                                         o.time.structure_substeps);
    E0_ = system_.calcEnergy(sim_->getState());
  }
  void step() override { sim_->step(); }
  double time() const override { return sim_->getTime(); }
  long steps() const override { return sim_->getNumSteps(); }
  long evaluations() const override { return sim_->getNumEvaluations(); }
  const bem::TankEvaluation& evaluation() override {
    sim_->realizeCurrent();
    return hydro_->lastEvaluation();
  }
  bem::FreeSurfaceState surface() const override {
    return hydro_->surface(force_->getFluidState(sim_->getState()));
  }
  std::vector<double> bodyRow() override {
    sim_->realizeCurrent();
    const SimTK::State& s = sim_->getState();
    const Eigen::VectorXd& F = force_->getLastAppliedLoads();
    std::vector<double> row;
    for (size_t k = 0; k < hulls_.size(); ++k) {
      const SimTK::Vec3 p = hulls_[k].getBodyOriginLocation(s);
      const SimTK::Mat33 R = hulls_[k].getBodyRotation(s);
      row.insert(row.end(), {p[0], p[1], std::atan2(R(1, 0), R(0, 0)), F(3 * k), F(3 * k + 1), F(3 * k + 2)});
    }
    linkRows(row);
    return row;
  }
  /// Links of every beam: x, y, roll (and zero loads) in bodies.csv.
  void linkRows(std::vector<double>& row) {
    const SimTK::State& s = sim_->getState();
    for (const auto& beam : structure_.beams)
      for (const auto& L : beam.links) {
        const SimTK::Vec3 p = L.getBodyOriginLocation(s);
        const SimTK::Mat33 R = L.getBodyRotation(s);
        row.insert(row.end(), {p[0], p[1], std::atan2(R(1, 0), R(0, 0)), 0.0, 0.0, 0.0});
      }
  }
  /// Per joint of every beam (root weld, pins, end weld): angle [rad], moment [N m]
  /// (Eq. 16 on pins, the weld's reaction moment on welds), and Simbody's reaction
  /// rx, ry [N], rmz [N m] on the outboard body at the joint, in the tank frame.
  std::vector<double> jointRows() {
    sim_->realizeCurrent();
    const SimTK::State& s = sim_->getState();
    std::vector<double> row;
    for (const auto& beam : structure_.beams) {
      const std::vector<SimTK::Vec3> R = bodies::beamReactions(s, beam);
      for (size_t j = 0; j < R.size(); ++j) {
        const int i = static_cast<int>(j);
        const bool pin = i >= 1 && i < beam.size();
        row.insert(row.end(), {pin ? bodies::jointAngle(s, beam, i) : 0.0,
                               pin ? bodies::jointMoment(s, beam, i) : -R[j][2], R[j][0], R[j][1], R[j][2]});
      }
    }
    return row;
  }
  double bodyEnergy() override {
    sim_->realizeCurrent();
    return system_.calcEnergy(sim_->getState()) - E0_;
  }

 private:
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::vector<SimTK::MobilizedBody> hulls_;
  Structure structure_;
  std::unique_ptr<coupling::TankHydro> hydro_;
  std::unique_ptr<coupling::HydroForce> force_;
  std::unique_ptr<coupling::CoupledSimulation> sim_;
  double E0_ = 0.0;
};

}  // namespace

int runScenario(const Scenario& sc, const RunOptions& ro) {
  const bem::TankOptions& o = sc.tank;
  std::vector<bem::HullSection> sections;
  for (const auto& b : sc.bodies) sections.push_back(b.section);
  const bem::Tank tank(o, sections);  // validates before anything is written
  std::unique_ptr<Runner> runner;
  if (sc.bodies.empty()) runner = std::make_unique<TankRunner>(tank);
  else runner = std::make_unique<CoupledRunner>(tank, sc, o);
  Runner& sim = *runner;
  const fs::path out = ro.out_dir.empty() ? fs::path("runs") / sc.name : fs::path(ro.out_dir);
  if (fs::exists(out)) {
    if (!ro.force)
      throw InputError("--out", fmt::format("output folder `{}` exists; use --force to overwrite it", out.string()));
    fs::remove_all(out);
  }
  fs::create_directories(out / "snapshots");

  std::vector<std::string> gcols{"t"};
  for (const auto& g : o.gauges) gcols.push_back(g.name);
  CsvWriter gauges((out / "gauges.csv").string(), gcols);
  CsvWriter tankCsv((out / "tank.csv").string(),
                    {"t", "volume", "volume_error", "kinetic", "potential", "energy", "wavemaker_work",
                     "wavemaker_x", "wavemaker_fx", "wavemaker_fy", "wavemaker_moment"});
  PvdIndex pvd((out / "tank.pvd").string());
  std::unique_ptr<CsvWriter> bodiesCsv;
  if (!sc.bodies.empty()) {
    std::vector<std::string> cols{"t"};
    std::vector<std::string> names;
    for (const auto& b : sc.bodies) names.push_back(b.name);
    for (const auto& b : sc.beams)
      for (int l = 1; l <= b.links; ++l) names.push_back(fmt::format("{}.link{}", b.name, l));
    for (const auto& n : names)
      for (const char* c : {".x", ".y", ".roll", ".fx", ".fy", ".mz"}) cols.push_back(n + c);
    bodiesCsv = std::make_unique<CsvWriter>((out / "bodies.csv").string(), cols);
  }
  std::unique_ptr<CsvWriter> jointsCsv;
  if (!sc.beams.empty()) {
    std::vector<std::string> cols{"t"};
    for (const auto& b : sc.beams) {
      std::vector<std::string> joints{b.name + ".root"};
      for (int i = 1; i < b.links; ++i) joints.push_back(fmt::format("{}.j{}", b.name, i));
      joints.push_back(b.name + ".end");
      for (const auto& j : joints)
        for (const char* c : {".angle", ".moment", ".rx", ".ry", ".rmz"}) cols.push_back(j + c);
    }
    jointsCsv = std::make_unique<CsvWriter>((out / "joints.csv").string(), cols);
  }

  const double dt = o.time.dt;
  const long nsteps = std::lround(o.time.end / dt);
  const long outEvery = std::max(1L, std::lround(sc.output.output_every / dt));
  const long snapEvery = sc.output.snapshot_every > 0 ? std::max(1L, std::lround(sc.output.snapshot_every / dt)) : 0;
  std::vector<double> tRec;
  std::vector<std::vector<double>> etaRec(o.gauges.size());
  double V0 = 0, maxVolErr = 0, work = 0, lastPower = 0, maxE = 0, maxBalanceErr = 0;
  double E0 = 0, Estop = NAN, maxStopDrift = 0;
  const bool moving = o.wavemaker.type != bem::WavemakerType::None && o.wavemaker.amplitude > 0.0;
  const double tQuiet = moving ? o.wavemaker.stop + o.wavemaker.ramp : 0.0;
  int snapCount = 0;
  Progress progress(ro.quiet, o.time.end);
  const auto wall0 = std::chrono::steady_clock::now();
  auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  std::string status = "completed", failure;
  int code = 0;

  auto record = [&](long step) {
    const bem::TankEvaluation& ev = sim.evaluation();
    const bem::TankMeasurements m = tank.measure(ev);
    const bem::FreeSurfaceState s = sim.surface();
    if (step == 0) V0 = m.volume;
    else work += 0.5 * dt * (lastPower + m.wavemakerPower);  // trapezoid, every step
    lastPower = m.wavemakerPower;
    const double volErr = (m.volume - V0) / V0, E = m.kinetic + m.potential + sim.bodyEnergy();
    if (step == 0) E0 = E;
    maxVolErr = std::max(maxVolErr, std::abs(volErr));
    maxE = std::max(maxE, std::abs(E));
    maxBalanceErr = std::max(maxBalanceErr, std::abs(E - E0 - work));
    if (sim.time() >= tQuiet - 1e-9) {
      if (std::isnan(Estop)) Estop = E;
      maxStopDrift = std::max(maxStopDrift, std::abs(E - Estop));
    }
    if (step % outEvery == 0) {
      std::vector<double> row{sim.time()};
      for (size_t g = 0; g < o.gauges.size(); ++g) {
        const double eta = tank.elevation(s, o.gauges[g].x);
        row.push_back(eta);
        etaRec[g].push_back(eta);
      }
      tRec.push_back(sim.time());
      gauges.writeRow(row);
      if (bodiesCsv) {
        std::vector<double> brow{sim.time()};
        const std::vector<double> b = sim.bodyRow();
        brow.insert(brow.end(), b.begin(), b.end());
        bodiesCsv->writeRow(brow);
      }
      if (jointsCsv) {
        std::vector<double> jrow{sim.time()};
        const std::vector<double> j = static_cast<CoupledRunner&>(sim).jointRows();
        jrow.insert(jrow.end(), j.begin(), j.end());
        jointsCsv->writeRow(jrow);
      }
      tankCsv.writeRow({sim.time(), m.volume, volErr, m.kinetic, m.potential, E, work, s.x(0),
                        m.wavemakerForce.x(), m.wavemakerForce.y(), m.wavemakerMoment});
    }
    if (snapEvery > 0 && step % snapEvery == 0) {
      const std::string file = fmt::format("snapshots/tank_{:06d}.vtp", snapCount++);
      writeVtp((out / file).string(), makeSnapshot(ev));
      pvd.add(sim.time(), file);
    }
    progress.update(sim.time(), step, wall(), volErr);
  };

  try {
    record(0);
    for (long i = 1; i <= nsteps; ++i) {
      sim.step();
      record(i);
    }
  } catch (const RunError& e) {
    status = "failed";
    failure = fmt::format("run went bad at t = {:.4f} s: {}", std::isnan(e.time()) ? sim.time() : e.time(), e.what());
    code = 3;
    try {  // final snapshot of the last good state
      const std::string file = fmt::format("snapshots/tank_{:06d}_last_good.vtp", snapCount++);
      writeVtp((out / file).string(), makeSnapshot(sim.evaluation()));
      pvd.add(sim.time(), file);
    } catch (const std::exception&) {
    }
  }
  progress.done();
  gauges.close();
  tankCsv.close();
  if (bodiesCsv) bodiesCsv->close();
  if (jointsCsv) jointsCsv->close();

  const bem::TankEvaluation& ev = sim.evaluation();
  nlohmann::json j;
  j["scenario"] = sc.name;
  j["scenario_file"] = sc.path;
  j["status"] = status;
  if (!failure.empty()) j["error"] = failure;
  j["exit_code"] = code;
  j["nodes"] = {{"free_surface", sim.surface().size()}, {"total", ev.mesh.numNodes()},
                {"unknowns", ev.mesh.numLocations()}};
  j["steps"] = sim.steps();
  j["evaluations"] = sim.evaluations();
  j["simulated_time_s"] = sim.time();
  j["wall_time_s"] = wall();
  j["volume_error_rel"] = maxVolErr;
  j["energy_balance_error_rel"] = maxE > 0 ? maxBalanceErr / maxE : 0.0;
  j["energy_drift_after_stop_rel"] = std::isnan(Estop) || Estop == 0 ? nlohmann::json(nullptr)
                                                                     : nlohmann::json(maxStopDrift / std::abs(Estop));
  j["wavemaker_amplitude_m"] = o.wavemaker.amplitude;
  nlohmann::json gj = nlohmann::json::object();
  for (size_t g = 0; g < o.gauges.size(); ++g) {
    nlohmann::json e = gaugeHeight(o, o.gauges[g].x, tRec, etaRec[g]);
    if (e.is_null()) e = nlohmann::json::object();
    e["x_m"] = o.gauges[g].x;
    gj[o.gauges[g].name] = e;
  }
  j["gauges"] = gj;
  writeJsonAtomic((out / "summary.json").string(), j);

  if (sc.output.plots) {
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
  if (code) fmt::print(stderr, "nwt: {}\n", failure);  // errors print even with --quiet
  if (!ro.quiet) {
    fmt::print(stderr, "nwt: {} {} steps, {:.2f} s simulated in {:.1f} s wall; volume error {:.1e}\n", status,
               sim.steps(), sim.time(), wall(), maxVolErr);
    fmt::print(stderr, "nwt: results in {}/ (gauges.csv, tank.csv, summary.json, tank.pvd, plots/)\n",
               out.string());
  }
  return code;
}

}  // namespace nwt::app
