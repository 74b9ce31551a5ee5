// BemSolver: the solves (LU, block refinement and GMRES on a stale LU), the thread
// count and the solver's profile counters; the assembly is in bem_assembly.cpp.
#include "bem_solver_internal.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "nwt/bem/error.h"
#include "nwt/bem/solver/profile.h"

namespace nwt::bem {

void checkNumThreads(int n) {
  if (n < 1) throw InputError("--threads", "threads = " + std::to_string(n) + " (expected an integer >= 1)");
}

void BemSolver::setNumThreads(int n) {
  checkNumThreads(n);
  threads_ = n;
}

void BemSolver::factorise() {
  Profile& prof = profile_;
  ScopedTimer timer(prof.factorisation);
  ++prof.factorisations;
  lu_.compute(A_);
  fresh_ = true;
}

bool BemSolver::refine(const Eigen::MatrixXd& b, Eigen::MatrixXd& x) {
  const Eigen::VectorXd bn = b.colwise().norm().transpose();
  x = lu_.solve(b);
  Eigen::MatrixXd r(b.rows(), b.cols());
  for (int k = 0;; ++k) {  // residual checks after 0 .. kRefinements corrections
    r = b;
    r.noalias() -= A_ * x;
    ++profile_.refinements;
    double worst = 0.0;  // the largest relative residual
    for (int j = 0; j < b.cols(); ++j) worst = std::max(worst, bn(j) > 0.0 ? r.col(j).norm() / bn(j) : 0.0);
    if (worst <= options_.tolerance) return true;
    // The residual shrinks by about its first ratio per step: beyond 1e-3 the
    // kRefinements steps cannot reach 1e-12, so leave it to GMRES (from this x).
    if (k == kRefinements || (k == 0 && worst > 1e-3)) return false;
    x += lu_.solve(r);
  }
}

bool BemSolver::gmres(const Eigen::VectorXd& b, Eigen::Ref<Eigen::VectorXd> x) {
  // Right-preconditioned GMRES (Saad & Schultz 1986) with modified Gram-Schmidt and
  // Givens rotations: A P^-1 u = r0, x = x0 + P^-1 u, P = the stale LU, from the
  // initial guess x0 in x; converged at ||b - A x|| <= tolerance ||b||.
  const int n = static_cast<int>(b.size()), m = options_.max_iterations;
  const double bnorm = b.norm();
  if (bnorm == 0.0) {
    x.setZero();
    return true;
  }
  const Eigen::VectorXd r0 = b - A_ * x;
  const double beta = r0.norm();
  if (beta <= options_.tolerance * bnorm) return true;
  Eigen::MatrixXd& V = work_->V;
  Eigen::MatrixXd& Z = work_->Z;
  V.resize(n, m + 1);
  Z.resize(n, m);
  Eigen::MatrixXd Hh = Eigen::MatrixXd::Zero(m + 1, m);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m + 1), cs(m), sn(m);
  g(0) = beta;
  V.col(0) = r0 / beta;
  Profile& prof = profile_;
  ++prof.gmresColumns;
  int k = 0;
  bool converged = false;
  while (k < m) {
    Z.col(k) = lu_.solve(V.col(k));
    V.col(k + 1).noalias() = A_ * Z.col(k);
    ++prof.gmresIterations;
    for (int i = 0; i <= k; ++i) {
      Hh(i, k) = V.col(i).dot(V.col(k + 1));
      V.col(k + 1) -= Hh(i, k) * V.col(i);
    }
    Hh(k + 1, k) = V.col(k + 1).norm();
    if (Hh(k + 1, k) > 0.0) V.col(k + 1) /= Hh(k + 1, k);
    for (int i = 0; i < k; ++i) {  // the earlier rotations on the new column
      const double a = Hh(i, k), c = Hh(i + 1, k);
      Hh(i, k) = cs(i) * a + sn(i) * c;
      Hh(i + 1, k) = -sn(i) * a + cs(i) * c;
    }
    const double r = std::hypot(Hh(k, k), Hh(k + 1, k));
    cs(k) = Hh(k, k) / r;
    sn(k) = Hh(k + 1, k) / r;
    Hh(k, k) = r;
    Hh(k + 1, k) = 0.0;
    g(k + 1) = -sn(k) * g(k);
    g(k) = cs(k) * g(k);
    ++k;
    if (std::abs(g(k)) <= options_.tolerance * bnorm) {
      converged = true;
      break;
    }
  }
  lastIterations_ = k;
  if (!converged) return false;
  const Eigen::VectorXd y = Hh.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
  x.noalias() += Z.leftCols(k) * y;
  // The recurrence's residual can drift from the true one: check it.
  return (A_ * x - b).norm() <= 10.0 * options_.tolerance * bnorm;
}

void BemSolver::solveMixed(Eigen::MatrixXd& b) {
  const int n = static_cast<int>(b.rows()), cols = static_cast<int>(b.cols());
  columns_ += cols;
  auto direct = [&] {  // LU solves, on a factorisation of this assembly's A
    if (!fresh_) factorise();
    b = lu_.solve(b).eval();
  };
  if (fresh_) return direct();
  // A stale LU: block refinement first (one LU solve and one product when it does
  // not converge at once), then a refactorisation or GMRES from its result.
  Eigen::MatrixXd x(n, cols);
  if (refine(b, x)) {
    b = x;
    return;
  }
  if (!decided_ && options_.linear == LinearSolver::Auto) {
    // Deterministic cost model (bem_solver.h): the columns this assembly will
    // probably see (as many as the previous one) by GMRES, or a refactorisation.
    decided_ = true;
    const double nn = static_cast<double>(n), c = std::max(cols, lastColumns_);
    const double iterate = c * std::max(1.0, lastIterations_) * 4.0 * nn * nn * kBlas2Penalty;
    const double refactor = 2.0 / 3.0 * nn * nn * nn + c * 2.0 * nn * nn;
    if (iterate >= refactor) return direct();
  }
  for (int j = 0; j < cols; ++j)
    if (!gmres(b.col(j), x.col(j))) return direct();  // the preconditioner is too old: refactorise
  b = x;
}

void BemSolver::addKnownProducts(const Matrix& A, const Eigen::MatrixXd& X,
                                 const std::vector<std::pair<int, int>>& runs, bool subtract, Eigen::MatrixXd& y) {
  // Most known values are exact zeros: Phi_n on fixed walls and the bottom, and the
  // added-mass modes psi_i (zero on the free surface, no flux off their own hull).
  // Skipped: the rows of X that are zero in every column, and, when some columns are
  // zero on every run, those columns. The sum is the same, without its zero terms.
  const int m = static_cast<int>(X.cols());
  auto zeroRow = [&](int i) { return (X.row(i).array() == 0.0).all(); };
  std::vector<int> cols;
  for (int j = 0; j < m; ++j)
    for (const auto& [a, len] : runs)
      if (!(X.col(j).segment(a, len).array() == 0.0).all()) {
        cols.push_back(j);
        break;
      }
  if (cols.empty()) return;
  const bool every = static_cast<int>(cols.size()) == m;
  for (const auto& [a, len] : runs) {
    for (int i = a, end = a + len; i < end;) {
      while (i < end && zeroRow(i)) ++i;
      int k = i;
      while (k < end && !zeroRow(k)) ++k;
      const auto Ak = A.middleCols(i, k - i);
      if (k > i && every) {
        if (subtract) y.noalias() -= Ak * X.middleRows(i, k - i);
        else y.noalias() += Ak * X.middleRows(i, k - i);
      } else if (k > i) {
        for (int c : cols) {
          if (subtract) y.col(c).noalias() -= Ak * X.col(c).segment(i, k - i);
          else y.col(c).noalias() += Ak * X.col(c).segment(i, k - i);
        }
      }
      i = k;
    }
  }
}

void BemSolver::solve(Eigen::MatrixXd& phi, Eigen::MatrixXd& phin) {
  // The time of a refactorisation inside is the factorisation's, not the solve's.
  Profile& prof = profile_;
  const double f0 = prof.factorisation;
  const auto t0 = std::chrono::steady_clock::now();
  struct Done {
    Profile& p;
    double f0;
    std::chrono::steady_clock::time_point t0;
    ~Done() { p.solves += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - (p.factorisation - f0); }
  } done{prof, f0, t0};
  NWT_ASSERT(mesh_ != nullptr, "solve before assemble");
  const BoundaryMesh& mesh = *mesh_;
  const int nl = mesh.numLocations(), nn = mesh.numNodes(), m = static_cast<int>(phi.cols());
  NWT_ASSERT(phi.rows() == nn && phin.rows() == nn && phin.cols() == m, "solve: sizes");
  Eigen::MatrixXd phiLocKnown = Eigen::MatrixXd::Zero(nl, m);
  for (int L = 0; L < nl; ++L)
    if (dirNode_(L) >= 0) phiLocKnown.row(L) = phi.row(dirNode_(L));
  // b = G Phi_n (Neumann nodes) - H Phi (Dirichlet locations), over the contiguous
  // column runs of the known values only, and of those only where they are not zero.
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(nl, m);
  addKnownProducts(G_, phin, neumannNodeRuns_, false, y);
  addKnownProducts(Hloc_, phiLocKnown, dirichletLocationRuns_, true, y);
  solveMixed(y);
  for (int L = 0; L < nl; ++L) {
    if (dirNode_(L) >= 0) {
      phin.row(dirNode_(L)) = y.row(L);
      for (int i : mesh.locationNodes(L)) phi.row(i) = phiLocKnown.row(L);
    } else {
      for (int i : mesh.locationNodes(L)) phi.row(i) = y.row(L);
    }
  }
}

void BemSolver::solve(Eigen::VectorXd& phi, Eigen::VectorXd& phin) {
  Eigen::MatrixXd P = phi, Q = phin;
  solve(P, Q);
  phi = P.col(0);
  phin = Q.col(0);
}

}  // namespace nwt::bem
