// Where the time goes: process-wide cumulative wall-clock counters [s] of the BEM
// phases, read by `nwt run` (summary.json "timing_s", the end report) and the
// benchmarks. Single-threaded by design (the tank runs on one thread); reset with
// profile() = {}.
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
};

/// The process's counters.
Profile& profile();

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
