// The BEM tank as the HydroModel of a HydroForce: at every force evaluation it
// lays the boundary for the current free surface and body poses, solves the Phi
// problem and the 1 + 3 nb dPhi/dt problems on one factorisation, and returns the
// free-surface derivatives and the loads F0, Ma (exact added mass).
#pragma once

#include <utility>

#include "nwt/bem/waves/breaking.h"
#include "nwt/bem/tank/tank.h"
#include "nwt/coupling/hydro_model.h"

namespace nwt::coupling {

class TankHydro : public HydroModel {
 public:
  /// How the added mass enters the equations of motion.
  enum class Coupling {
    Exact,    ///< F0 - Ma a with a the accelerations being solved for (no lag, no stability limit)
    Explicit,  ///< a partitioned explicit scheme: F0 - Ma a_prev with the previous evaluation's
               ///< accelerations and no added mass in the matrix; unstable once Ma > m (for comparison)
    SeedBackwardDifference  ///< the seed's scheme: the hull pressure from a backward difference of
                            ///< Phi at the hull points between evaluations at distinct times, no added
                            ///< mass in the matrix (for comparison; lags like Explicit)
  };
  /// `tank` must outlive this object. The initial free surface is cut by the
  /// bodies at `initialBodies` (InputError if they do not pierce it, overlap, ...).
  TankHydro(const bem::Tank& tank, const std::vector<bem::BodyState>& initialBodies);
  /// Starts from a given free surface (restarts, or a surface from another run).
  TankHydro(const bem::Tank& tank, bem::FreeSurfaceState initial);

  int getNumBodies() const override { return tank_.getNumBodies(); }
  int getFluidStateSize() const override { return 3 * initial_.size() + static_cast<int>(initial_.paddle.size()); }
  Eigen::VectorXd getInitialFluidState() const override { return initial_.pack(); }
  void evaluate(double t, const Eigen::VectorXd& z, const std::vector<bem::BodyState>& bodies,
                Eigen::VectorXd& zdot, bem::BodyLoads& loads) override;
  void setAccelerations(const Eigen::VectorXd& a) override;
  /// The next evaluate(), if at the time of the last one with the exact coupling,
  /// is bem::Tank::reevaluate on it (time.corrector_reuse of the tank's options).
  void offerBoundaryReuse() override { reuse_ = true; }
  /// Smooths the free surface of z every mesh.smoothing_every steps (bem::Tank::smooth),
  /// then regrids it when bem::regridIfDue says so (mesh.regrid_every, mesh.regrid_ratio
  /// of the tank's options); `carry` is the same smoothing and the regrid's bem::RegridMap.
  bool remapFluidState(long step, Eigen::VectorXd& z, FluidCarry& carry) override;
  /// The waterlines' treatment (bem::treatWaterlines, jet_cut.h: its events go to
  /// takeEvents(); RunError for a cut with bodies.N.green_water: stop), then the regrid.
  /// A treatment that changed z leaves `carry` empty: the integrator's history restarts
  /// (the cut moved and dropped nodes with no map of the old ones to the new); otherwise
  /// `carry` is the regrid's, as remapFluidState(step, z, carry).
  bool remapFluidState(long step, double t, Eigen::VectorXd& z, const std::vector<bem::BodyState>& bodies,
                       FluidCarry& carry) override;
  std::vector<int> getFluidSegments() const override { return initial_.segments; }
  bem::EventList takeEvents() override { return std::exchange(events_, {}); }
  bem::EventList getUnfinishedEvents() const override { return breaking_.unfinishedEvents(); }
  /// The breaking crests of the step's end state (bem::BreakingTracker::update on the
  /// last evaluation, which must be at (t, z)): their zones damp the next steps.
  void endStep(double t, const Eigen::VectorXd& z) override;
  /// The memory: the lagging couplings' (Explicit, the previous evaluation's
  /// accelerations (3 nb); SeedBackwardDifference, the hull Phi at the two latest
  /// distinct times; Exact, none), packed as [1, a] or [2, records, then per record t,
  /// bodies, per body n, (s, Phi) n times], then the breaking zones open
  /// (bem::BreakingTracker::pack, [3, ...]) when there are any; empty when neither.
  Eigen::VectorXd getMemory() const override;
  /// Throws InputError (key "restart") for a memory of another coupling or size.
  void setMemory(const Eigen::VectorXd& memory) override;
  const bem::BreakingTracker& getBreaking() const { return breaking_; }
  bem::BreakingTracker& updBreaking() { return breaking_; }

  /// The profile of the solver of its evaluation (every evaluate() and getLastEvaluation()).
  bem::Profile getProfile() const override {
    bem::Profile p = ev_.solver.getProfile();
    p.breaking += breaking_.getTime();
    return p;
  }
  void setNumThreads(int n) override { ev_.solver.setNumThreads(n); }

  const bem::Tank& getTank() const { return tank_; }
  /// The free surface of a fluid state z.
  bem::FreeSurfaceState calcSurface(const Eigen::VectorXd& z) const {
    return bem::FreeSurfaceState::unpack(z, initial_.segments);
  }
  /// The last evaluation (after a step: at the step's end state), with the
  /// pressure for the accelerations Simbody produced.
  const bem::TankEvaluation& getLastEvaluation();
  void setCoupling(Coupling c) { coupling_ = c; }

 private:
  const bem::Tank& tank_;
  bem::FreeSurfaceState initial_;
  bem::TankEvaluation ev_;
  bem::EventList events_;  // since the last takeEvents()
  bem::BreakingTracker breaking_;  // the breaking crests being damped (part of the memory)
  Eigen::VectorXd accel_;  // of the last evaluation, for its pressure (a cache)
  // The memory of the lagging couplings (getMemory: part of the stepping state).
  Eigen::VectorXd accelPrev_;                 // Explicit: a of the previous evaluation
  std::vector<bem::BodySurfacePhi> history_;  // Seed: hull Phi at the two latest distinct times
  Coupling coupling_ = Coupling::Exact;
  bool reuse_ = false;
};

}  // namespace nwt::coupling
