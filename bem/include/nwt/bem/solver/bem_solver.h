// Direct BEM for Laplace's equation on a BoundaryMesh (seed Eq. 3-6):
//   c(x) Phi(x) + int Phi dG/dn ds = int Phi_n G ds,  G = (1/2 pi) ln(1/r),
// collocated at every location (double nodes share one collocation point and one
// equation). c(x) is computed from the constant-potential (rigid mode) identity
// c(x) = -int dG/dn ds, consistently with the discretisation. The log-singular
// integrals use product quadrature with exact log moments; near-singular ones are
// subdivided adaptively.
//
// Unknowns: Phi_n on Dirichlet nodes (free surface) and Phi at every location
// that has no Dirichlet node. A Neumann node that shares a location with a
// Dirichlet node takes its Phi (continuity of Phi at the double node).
#pragma once

#include <Eigen/Dense>

#include "nwt/bem/detail/isa_check.h"
#include <memory>
#include <utility>
#include <vector>

#include "nwt/bem/geometry/boundary.h"
#include "nwt/bem/solver/profile.h"
#include "nwt/bem/tank/tank_options.h"

namespace nwt::bem {

/// Most GMRES iterations before a refactorisation (SolverOptions::max_iterations).
/// The Krylov basis holds 2 m vectors of n doubles and m iterations cost 2 m n^2
/// flops: past m ~ n / 3 a fresh LU (2/3 n^3) is cheaper, and the stale-LU
/// preconditioner converges in a few iterations, so more than 200 only spends memory.
constexpr int kMaxGmresIterations = 200;

/// Throws InputError for solver.tolerance outside (0, 1e-3] or solver.max_iterations
/// outside [1, kMaxGmresIterations].
void checkSolverOptions(const SolverOptions& options);

/// Throws InputError (key --threads) for a thread count n < 1 (BemSolver::setNumThreads).
void checkNumThreads(int n);

class BemSolver {
 public:
  using Matrix = Eigen::MatrixXd;  // column-major
  /// Assembles the influence matrices of `mesh` and the mixed matrix A. With
  /// LinearSolver::Direct, or when there is no earlier factorisation of the same
  /// size, A is factorised now (PartialPivLU); otherwise the LU of an earlier
  /// assembly of this solver is kept as the preconditioner of solve(). The mesh must
  /// outlive the solver's use of it. Throws InputError (checkSolverOptions).
  void assemble(const BoundaryMesh& mesh, const SolverOptions& options = {});

  /// Solves for the unknowns of m right-hand sides at once. `phi` and `phin` are
  /// numNodes x m: Phi is read on Dirichlet nodes and Phi_n on Neumann nodes; the
  /// rest is written.
  ///
  /// With a factorisation of this assembly's A: LU solves. With an earlier one (the
  /// preconditioner P): first up to kRefinements steps of iterative refinement of all
  /// columns at once, X <- X + P^-1 (B - A X) from X = P^-1 B, which converge at once
  /// when A is within about 1e-4 of P, and stop after the first residual when it is
  /// above 1e-3 of B; then, if the residual is not yet below the tolerance,
  /// right-preconditioned GMRES on each column from that X, until
  /// ||A x - b|| <= tolerance ||b||. LinearSolver::Iterative always tries GMRES;
  /// Auto does so from kAutoMinUnknowns unknowns up and when, at the first solve of
  /// an assembly, the estimated cost (in LU flops) of
  ///   columns (as on the previous assembly) x iterations (as in the last GMRES)
  ///   x 4 N^2 (an LU solve and a product) x kBlas2Penalty
  /// is below a refactorisation's, 2/3 N^3 + 2 N^2 per column. When GMRES has not
  /// converged after max_iterations, or Auto finds refactorising cheaper, A is
  /// factorised and every column is solved directly: the result always meets the
  /// tolerance, or is a direct solve.
  void solve(Eigen::MatrixXd& phi, Eigen::MatrixXd& phin);
  void solve(Eigen::VectorXd& phi, Eigen::VectorXd& phin);

  const Matrix& G() const { return G_; }     ///< numLocations x numNodes
  const Matrix& H() const { return Hloc_; }  ///< numLocations x numLocations, c on the diagonal
  /// Threads of this solver's assembly row loop (OpenMP); default 1 (the
  /// benchmarks' one-core figures). Throws InputError (key --threads) for n < 1.
  /// Without OpenMP at build time the loop runs on one thread whatever n is.
  void setNumThreads(int n);
  int getNumThreads() const { return threads_; }

  /// The times and counts of this solver's assemblies, factorisations and solves.
  const Profile& getProfile() const { return profile_; }
  /// Counts one evaluation solved on this assembly again (Profile::reuses).
  void countReuse() { ++profile_.reuses; }
  /// Sets the counters back to zero.
  void resetProfile() { profile_ = {}; }

  /// c(x) at each location (the rigid-mode diagonal), for tests.
  const Eigen::VectorXd& c() const { return c_; }

  /// Matrix-vector work runs this many times slower per flop than the blocked LU
  /// (measured on the catamaran, N = 274: 7.5 against 32 GFlop/s).
  static constexpr double kBlas2Penalty = 4.0;
  /// LinearSolver::Auto factorises every assembly below this many unknowns: there the
  /// LU is a small part of a step, and direct solves keep restarts bit-for-bit
  /// identical (GMRES makes a restarted run agree to the tolerance only).
  static constexpr int kAutoMinUnknowns = 400;
  /// Steps of block iterative refinement on a stale LU before GMRES takes over.
  static constexpr int kRefinements = 3;

 private:
  /// y += (or -=, `subtract`) A(:, runs) X(runs, :): the known values' part of the
  /// right-hand side, without the rows and columns of X that are exactly zero.
  static void addKnownProducts(const Matrix& A, const Eigen::MatrixXd& X,
                               const std::vector<std::pair<int, int>>& runs, bool subtract, Eigen::MatrixXd& y);
  // x = A^-1 b for the columns of b: LU solves, or GMRES on the stale LU.
  void solveMixed(Eigen::MatrixXd& b);
  // GMRES on one column; false when max_iterations were not enough.
  bool gmres(const Eigen::VectorXd& b, Eigen::Ref<Eigen::VectorXd> x);
  void factorise();
  int threads_ = 1;
  Profile profile_;
  SolverOptions options_;
  bool fresh_ = false;       // lu_ is the factorisation of this assembly's A_
  double lastIterations_ = 3;  // GMRES iterations per column in the last iterative solve
  int columns_ = 0;            // columns solved on this assembly so far
  int lastColumns_ = 1;        // columns solved on the previous assembly
  bool decided_ = false;       // Auto chose between GMRES and a refactorisation for this assembly
  // Block refinement on the stale LU; true when every column meets the tolerance.
  bool refine(const Eigen::MatrixXd& b, Eigen::MatrixXd& x);
  struct Workspace;  // per-element rules and row buffers, kept between assemblies
  std::shared_ptr<Workspace> work_;  // scratch only: copies may share it
  Eigen::MatrixXd A_;                 // the mixed matrix (kept: no reallocation per assembly)
  const BoundaryMesh* mesh_ = nullptr;
  Matrix G_, Hloc_;
  Eigen::VectorXd c_;
  Eigen::VectorXi dirNode_;  // per location: the Dirichlet node, or -1
  std::vector<std::pair<int, int>> neumannNodeRuns_, dirichletLocationRuns_;  // (first, count)
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace nwt::bem
