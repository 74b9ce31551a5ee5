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
#include <memory>

#include "nwt/bem/boundary.h"

namespace nwt::bem {

class BemSolver {
 public:
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  /// Assembles the influence matrices of `mesh` and factorises the mixed matrix.
  /// The mesh must outlive the solver's use of it.
  void assemble(const BoundaryMesh& mesh);

  /// Solves for the unknowns of m right-hand sides at once. `phi` and `phin` are
  /// numNodes x m: Phi is read on Dirichlet nodes and Phi_n on Neumann nodes; the
  /// rest is written. Reuses the factorisation of assemble().
  void solve(Eigen::MatrixXd& phi, Eigen::MatrixXd& phin) const;
  void solve(Eigen::VectorXd& phi, Eigen::VectorXd& phin) const;

  const RowMatrix& G() const { return G_; }     ///< numLocations x numNodes
  const RowMatrix& H() const { return Hloc_; }  ///< numLocations x numLocations, c on the diagonal
  /// Threads of the assembly's row loop (OpenMP), process-wide; default 1 (the
  /// benchmarks' one-core figures). Throws InputError for n < 1. Without OpenMP at
  /// build time the loop runs on one thread whatever n is.
  static void setNumThreads(int n);
  static int numThreads() { return numThreads_; }

  /// c(x) at each location (the rigid-mode diagonal), for tests.
  const Eigen::VectorXd& c() const { return c_; }

 private:
  static int numThreads_;
  struct Workspace;  // per-element rules and row buffers, kept between assemblies
  std::shared_ptr<Workspace> work_;  // scratch only: copies may share it
  Eigen::MatrixXd A_;                 // the mixed matrix (kept: no reallocation per assembly)
  const BoundaryMesh* mesh_ = nullptr;
  RowMatrix G_, Hloc_;
  Eigen::VectorXd c_;
  Eigen::VectorXi dirNode_;  // per location: the Dirichlet node, or -1
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

}  // namespace nwt::bem
