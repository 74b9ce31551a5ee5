// One stepping interface for every run: the tank alone (bem::TankSimulation) and
// the tank with bodies through Simbody (coupling::CoupledSimulation), so that a
// program (nwt run, the Python module) steps, counts and checkpoints either one the
// same way, through one stepping state. Simbody-free: coupling implements it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nwt/bem/events.h"
#include "nwt/bem/profile.h"

namespace nwt::bem {

/// Everything that determines the rest of a run besides the model itself, for
/// checkpoints (docs/restart.md): restoring it with Driver::setSteppingState() on a
/// driver of the same system and options, and stepping on, gives bit for bit the
/// states of the uninterrupted run.
struct SteppingState {
  std::string kind;                      ///< Driver::getKind() of the driver that wrote it
  double t = 0.0;                        ///< time [s]
  long steps = 0;                        ///< steps taken so far
  long evaluations = 0;                  ///< fluid (BEM) evaluations so far
  long regrids = 0;                      ///< free-surface regrids so far (bem/regrid.h)
  /// The stepped vector: the tank's FreeSurfaceState::pack() = [x; y; phi] [m, m, m^2/s],
  /// or, coupled, Simbody's Y = [q; u; z] with z the fluid.
  Eigen::VectorXd y;
  std::vector<int> segments;             ///< node count of each free-surface segment
  std::vector<Eigen::VectorXd> history;  ///< integrator history, newest first (opaque; empty when none is known)
  /// The fluid model's memory between evaluations and steps (coupling::HydroModel::
  /// getMemory: the lagging comparison couplings of TankHydro; the breaking crests being
  /// damped, bem::BreakingTracker::pack, for the tank alone too); empty when it has none.
  Eigen::VectorXd model;
};

/// Steps a run one time step at a time.
class Driver {
 public:
  virtual ~Driver() = default;
  /// The kind of SteppingState it writes and reads: "tank" or "coupled".
  virtual const char* getKind() const = 0;
  /// Time [s].
  virtual double getTime() const = 0;
  /// The time step dt [s].
  virtual double getStepSize() const = 0;
  /// Steps taken so far.
  virtual long getNumSteps() const = 0;
  /// Fluid (BEM) evaluations so far.
  virtual long getNumEvaluations() const = 0;
  /// Steps after which the free surface was regridded, so far.
  virtual long getNumRegrids() const = 0;
  /// The BEM times and counts of this driver's solvers so far (profile.h).
  virtual Profile getProfile() const = 0;
  /// Threads of the BEM assembly of this driver's solvers (BemSolver::setNumThreads);
  /// throws InputError (key --threads) for n < 1.
  virtual void setNumThreads(int n) = 0;
  /// One step of dt. Throws RunError (the state stays at the last good step).
  virtual void step() = 0;
  /// The events (events.h) of the steps since the last call, in the order they
  /// happened, and forgets them. A recorder calls it after every step, so none is
  /// pending when a checkpoint is written; the default has none.
  virtual EventList takeEvents() { return {}; }
  /// The events still under way (a crest still breaking, with the energy it removed so
  /// far: breaking.h), which a run that ends now reports; the driver keeps them. The
  /// default has none.
  virtual EventList getUnfinishedEvents() const { return {}; }
  /// The stepping state, for a checkpoint.
  virtual SteppingState getSteppingState() const = 0;
  /// Restores a state from getSteppingState() of a driver of the same system and
  /// options. Throws InputError (key "restart") when it does not fit: another kind,
  /// another size of y, other segments, a history or model memory of the wrong size.
  virtual void setSteppingState(const SteppingState& s) = 0;
};

}  // namespace nwt::bem
