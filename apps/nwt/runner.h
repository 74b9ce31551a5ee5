// The simulated system of `nwt run` (and of the Python module's Simulation): the
// tank alone (TankRunner) or the tank with bodies and beams through Simbody
// (CoupledRunner), stepped one time step at a time through its bem::Driver, with
// the driver's stepping state as checkpoint records "sim.*" (docs/restart.md). Includes Simbody: files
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
#include "nwt/output/air_gap_recorder.h"
#include "nwt/output/checkpoint_file.h"
#include "nwt/output/coupled_recording.h"
#include "nwt/output/run_recorder.h"

namespace nwt::app {

// --- a driver's stepping state as checkpoint records "sim.*" -----------------------
/// Writes `s` as the records sim.kind, sim.t, sim.counts (steps, evaluations,
/// regrids), sim.y, sim.history(.k), sim.segments, and sim.model when it is not empty.
void saveSteppingState(CheckpointFile& c, const bem::SteppingState& s);
/// Reads saveSteppingState()'s records. Throws InputError (key "restart") for a
/// damaged record.
bem::SteppingState loadSteppingState(const CheckpointFile& c);

// One simulated system: the tank alone, or the tank with bodies through Simbody.
class Runner {
 public:
  virtual ~Runner() = default;
  /// The stepping (bem::TankSimulation or coupling::CoupledSimulation).
  virtual bem::Driver& driver() = 0;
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
  bem::Driver& driver() override { return sim_; }
  RecordedSystem& view() override { return *this; }
  double time() const override { return sim_.getTime(); }
  const bem::TankEvaluation& evaluation() override { return sim_.current(true); }
  bem::FreeSurfaceState surface() const override { return sim_.getSurface(); }
  bem::EventList takeEvents() override { return sim_.takeEvents(); }

 private:
  bem::TankSimulation sim_;
};

class CoupledRunner : public Runner {
 public:
  CoupledRunner(const bem::Tank& tank, const Scenario& sc, const bem::TankOptions& o);
  bem::Driver& driver() override { return *sim_; }
  RecordedSystem& view() override { return *view_; }
  double substepTime() const override { return sim_->getSubstepTime(); }
  const coupling::StaticsResult* statics() const override { return statics_ ? &*statics_ : nullptr; }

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
/// The joints.csv column groups of `sc`: the joints of every beam, then `<body>.rig` of
/// every body on a rig (BodyMotionOptions::onRig).
std::vector<std::string> recordedJoints(const Scenario& sc);
/// The wet deck of every beam of `sc` (beams.N.wet_deck; airgap.csv), in the order of its beams.
std::vector<WetDeckSpec> wetDecks(const Scenario& sc);

}  // namespace nwt::app
