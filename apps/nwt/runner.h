// The simulated system of `nwt run` (and of the Python module's Simulation): the
// tank alone (TankRunner) or the tank with bodies and beams through Simbody
// (CoupledRunner), stepped one time step at a time, with its integrator state as
// checkpoint records "sim.*" (Stepping; docs/restart.md). Includes Simbody: files
// including it need -UNDEBUG (linking nwt_coupling adds it).
#pragma once

#include <Simbody.h>

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nwt/bem/simulation.h"
#include "nwt/bem/tank.h"
#include "nwt/coupling/coupled_simulation.h"
#include "nwt/coupling/hydro_force.h"
#include "nwt/coupling/statics.h"
#include "nwt/coupling/tank_hydro.h"
#include "nwt/scenario/scenario.h"
#include "nwt/output/checkpoint_file.h"
#include "nwt/output/coupled_recording.h"
#include "nwt/output/run_recorder.h"

namespace nwt::app {

/// "1, 2, 3"
std::string joined(const std::vector<int>& v);

// --- the integrator state of either runner, as checkpoint records "sim.*" --------
struct Stepping {
  std::string kind;  // "tank" or "coupled"
  double t = 0.0;
  long steps = 0, evaluations = 0, regrids = 0;
  Eigen::VectorXd y;
  std::vector<Eigen::VectorXd> history;  // newest first
  std::vector<int> segments;             // free-surface node count per segment

  static std::vector<double> vec(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }
  static Eigen::VectorXd eig(const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  }
  void save(CheckpointFile& c) const;
  /// Throws InputError (key "restart") for a damaged record.
  static Stepping load(const CheckpointFile& c);
};

// One simulated system: the tank alone, or the tank with bodies through Simbody.
class Runner {
 public:
  virtual ~Runner() = default;
  virtual void step() = 0;
  virtual long steps() const = 0;
  virtual long evaluations() const = 0;
  /// Free-surface regrids so far.
  virtual long regrids() const = 0;
  virtual Stepping stepping() const = 0;
  /// Throws InputError when `s` is not of this system.
  virtual void setStepping(const Stepping& s) = 0;
  /// What the recorder reads.
  virtual RecordedSystem& view() = 0;
  /// Wall time [s] of the structure sub-steps so far (coupled runs).
  virtual double substepTime() const { return 0.0; }
  /// The static equilibrium the run started from (initial.statics), if any.
  virtual const coupling::StaticsResult* statics() const { return nullptr; }
};

class TankRunner : public Runner, public RecordedSystem {
 public:
  explicit TankRunner(const bem::Tank& tank) : sim_(tank) {}
  void step() override { sim_.step(); }
  double time() const override { return sim_.time(); }
  long steps() const override { return sim_.steps(); }
  long evaluations() const override { return sim_.stepper().evaluations(); }
  long regrids() const override { return sim_.regrids(); }
  const bem::TankEvaluation& evaluation() override { return sim_.current(true); }
  bem::FreeSurfaceState surface() const override { return sim_.state(); }
  RecordedSystem& view() override { return *this; }
  Stepping stepping() const override {
    const bem::TankSteppingState s = sim_.getSteppingState();
    return {"tank", s.t, s.steps, s.evaluations, s.regrids, s.y, s.history, s.segments};
  }
  void setStepping(const Stepping& s) override {
    sim_.setSteppingState({s.t, s.steps, s.evaluations, s.regrids, s.y, s.segments, s.history});
  }

 private:
  bem::TankSimulation sim_;
};

class CoupledRunner : public Runner {
 public:
  CoupledRunner(const bem::Tank& tank, const Scenario& sc, const bem::TankOptions& o);
  void step() override { sim_->step(); }
  long steps() const override { return sim_->getNumSteps(); }
  long evaluations() const override { return sim_->getNumEvaluations(); }
  long regrids() const override { return sim_->getNumRegrids(); }
  double substepTime() const override { return sim_->getSubstepTime(); }
  const coupling::StaticsResult* statics() const override { return statics_ ? &*statics_ : nullptr; }
  RecordedSystem& view() override { return *view_; }
  Stepping stepping() const override {
    const coupling::SteppingState s = sim_->getSteppingState();
    return {"coupled", s.t, s.steps, s.evaluations, s.regrids, s.y, s.history, view_->surface().segments};
  }
  void setStepping(const Stepping& s) override;

 private:
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::unique_ptr<coupling::TankHydro> hydro_;
  std::unique_ptr<coupling::HydroForce> force_;
  std::unique_ptr<coupling::CoupledSimulation> sim_;
  std::unique_ptr<CoupledRecording> view_;
  std::optional<coupling::StaticsResult> statics_;
};

/// The runner of `sc` in `tank` (built from sc.tank and sc.hullSections(), which
/// must outlive it): a TankRunner without bodies, else a CoupledRunner.
std::unique_ptr<Runner> makeRunner(const bem::Tank& tank, const Scenario& sc);

/// The bodies.csv column groups of `sc`: its bodies, then the links of every beam.
std::vector<std::string> recordedBodies(const Scenario& sc);
/// The joints.csv column groups of `sc`: the joints of every beam.
std::vector<std::string> recordedJoints(const Scenario& sc);

}  // namespace nwt::app
