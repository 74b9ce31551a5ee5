// Where the time goes: cumulative wall-clock counters [s] and counts of the BEM
// phases of one BemSolver (BemSolver::getProfile), summed over a simulation's solvers
// by TankSimulation::getProfile and coupling::CoupledSimulation::getProfile; read by
// `nwt run` (summary.json "timing_s", "linear_solver", the end report) and the
// benchmarks. Two tanks in one process count apart.
#pragma once

#include <chrono>

namespace nwt::bem {

struct Profile {
  double assembly = 0.0;       ///< [s] influence matrices (BemSolver::assemble before the LU)
  double factorisation = 0.0;  ///< [s] the LU of the mixed matrix
  double solves = 0.0;         ///< [s] right-hand sides, LU solves and GMRES (BemSolver::solve)
  long assemblies = 0;         ///< number of assemblies
  long factorisations = 0;     ///< number of LU factorisations (<= assemblies with GMRES)
  long gmresColumns = 0;       ///< right-hand sides solved by GMRES
  long gmresIterations = 0;    ///< their GMRES iterations (matrix-vector products)
  long refinements = 0;        ///< block refinement steps on a stale LU (residuals computed)
  long reuses = 0;             ///< evaluations on an earlier evaluation's matrices (Tank::reevaluate)
  /// [s] the breaking crests' detection and bookkeeping (BreakingTracker::update, once a
  /// step; the eddy viscosity's terms inside the evaluations are not in it)
  double breaking = 0.0;

  /// Adds the times and counts of `other` (the solvers of one simulation).
  Profile& operator+=(const Profile& other) {
    assembly += other.assembly;
    factorisation += other.factorisation;
    solves += other.solves;
    assemblies += other.assemblies;
    factorisations += other.factorisations;
    gmresColumns += other.gmresColumns;
    gmresIterations += other.gmresIterations;
    refinements += other.refinements;
    reuses += other.reuses;
    breaking += other.breaking;
    return *this;
  }
};

/// Adds the wall time of its scope to `slot` [s].
class ScopedTimer {
 public:
  explicit ScopedTimer(double& slot) : slot_(slot), t0_(std::chrono::steady_clock::now()) {}
  ~ScopedTimer() { slot_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  double& slot_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace nwt::bem
