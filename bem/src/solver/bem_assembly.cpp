// BemSolver::assemble: the influence matrices G and H (near, singular and far rules,
// the far pass vectorised over blocks of rows) and the mixed matrix A.
#include "bem_solver_internal.h"

#include <algorithm>
#include <array>
#include <string>
#ifdef _OPENMP
#include <omp.h>
#endif
#include <chrono>
#include <cmath>
#include <vector>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/solver/profile.h"
#include "nwt/bem/geometry/quadrature.h"
#include "vector_log.h"

namespace nwt::bem {
using detail::kFarOrder;
using detail::kFarRatio;
using detail::kInv2Pi;
using detail::kNearOrder;
using detail::kSingOrder;
using detail::NearRules;
using detail::PointSet;
using detail::RowScratch;
using detail::SingularRule;

namespace {

double segmentDistance(const Eigen::Vector2d& x, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - x).norm();
}

using Mat = BemSolver::Matrix;

struct Accumulator {
  const BoundaryMesh& mesh;
  Mat& G;
  Mat& H;
  int row;
  const Eigen::Vector2d& x;
  const QuadratureRule& qs;        // gaussLegendre(kSingOrder), looked up once per assembly
  const std::vector<double>& wl;   // logWeights(kSingOrder)
  const Eigen::Array<double, kSingOrder, 1>& lnSigma;  // ln of qs's nodes

  void add(int e, const PointSet& ps) {
    using A8 = Eigen::Array<double, kNearOrder, 1>;
    const auto& E = mesh.element(e);
    const A8 rx = Eigen::Map<const A8>(ps.px) - x.x(), ry = Eigen::Map<const A8>(ps.py) - x.y();
    const A8 r2 = rx * rx + ry * ry;
    const A8 gk = (-0.5 * kInv2Pi) * detail::logBlock<kNearOrder>(r2) * Eigen::Map<const A8>(ps.wj);
    const A8 hk = (-kInv2Pi) * (rx * Eigen::Map<const A8>(ps.nx) + ry * Eigen::Map<const A8>(ps.ny)) / r2;
    for (int a = 0; a < E.np; ++a) {
      double gs = 0.0, hs = 0.0;
      for (int g = 0; g < kNearOrder; ++g) {
        gs += ps.N[g][a] * gk[g];
        hs += ps.N[g][a] * hk[g];
      }
      G(row, E.first + a) += gs;
      H(row, mesh.location(E.first + a)) += hs;
    }
  }

  // Regular Gauss over [sa, sb] of element e.
  void regular(int e, double sa, double sb, int order) {
    const auto& E = mesh.element(e);
    const QuadratureRule& q = gaussLegendre(order);
    const double h = sb - sa;
    for (int g = 0; g < order; ++g) {
      const auto P = mesh.evalElement(e, sa + q.x[g] * h);
      const Eigen::Vector2d r = P.p - x;
      const double r2 = r.squaredNorm();
      const double wJ = q.w[g] * h;
      const double gk = -0.5 * std::log(r2) * kInv2Pi * wJ * P.dp.norm();
      const double hk = -(r.x() * P.dp.y() - r.y() * P.dp.x()) / r2 * kInv2Pi * wJ;
      for (int a = 0; a < E.np; ++a) {
        G(row, E.first + a) += P.N[a] * gk;
        H(row, mesh.location(E.first + a)) += P.N[a] * hk;
      }
    }
  }

  // Subdivides [sa, sb] until each piece is farther than 1.5 times its chord from x.
  void adaptive(int e, double sa, double sb, int depth) {
    const Eigen::Vector2d pa = mesh.evalElement(e, sa).p, pb = mesh.evalElement(e, sb).p;
    const double len = (pb - pa).norm();
    if (depth >= 16 || segmentDistance(x, pa, pb) > 1.5 * len) {
      regular(e, sa, sb, kNearOrder);
      return;
    }
    const double sm = 0.5 * (sa + sb);
    adaptive(e, sa, sm, depth + 1);
    adaptive(e, sm, sb, depth + 1);
  }

  // The adaptive rule with its first two levels precomputed (same points, same result).
  void near(int e, const NearRules& r, const Eigen::Vector2d* ends) {
    const auto& E = mesh.element(e);
    if (segmentDistance(x, ends[0], ends[2]) > 1.5 * (ends[2] - ends[0]).norm()) {
      add(e, r.whole);
      return;
    }
    const double sm = 0.5 * (E.s0 + E.s1);
    for (int k = 0; k < 2; ++k) {
      if (segmentDistance(x, ends[k], ends[k + 1]) > 1.5 * (ends[k + 1] - ends[k]).norm()) add(e, r.halves[k]);
      else adaptive(e, k == 0 ? E.s0 : sm, k == 0 ? sm : E.s1, 1);
    }
  }

  // The collocation point is the element end at s0 (rule from sing0) or s1 (sing1).
  // ln r = ln sigma + (ln r - ln sigma): the first term by the log weights, the
  // regular rest, ln(r2) / 2 - ln sigma, by Gauss (sigma: the parameter from the end).
  void singular(int e, const SingularRule& rule) {
    using AS = Eigen::Array<double, kSingOrder, 1>;
    const auto& E = mesh.element(e);
    const QuadratureRule& q = qs;
    const double h = E.s1 - E.s0;
    AS r2, cross, J;
    for (int g = 0; g < kSingOrder; ++g) {
      const auto& P = rule.P[g];
      const Eigen::Vector2d r = P.p - x;
      r2[g] = r.squaredNorm();
      cross[g] = r.x() * P.dp.y() - r.y() * P.dp.x();
      J[g] = P.dp.norm();
    }
    AS lnr2;
    for (int g = 0; g < kSingOrder; ++g) lnr2[g] = std::log(r2[g]);
    const AS w = Eigen::Map<const AS>(q.w.data()), lnReg = 0.5 * lnr2 - lnSigma;
    const AS gk = (-kInv2Pi * h) * J * (Eigen::Map<const AS>(wl.data()) + w * lnReg);
    const AS hk = (-kInv2Pi * h) * cross / r2 * w;
    for (int g = 0; g < kSingOrder; ++g) {
      const auto& P = rule.P[g];
      for (int a = 0; a < E.np; ++a) {
        G(row, E.first + a) += P.N[a] * gk[g];
        H(row, mesh.location(E.first + a)) += P.N[a] * hk[g];
      }
    }
  }
};

}  // namespace

void checkSolverOptions(const SolverOptions& options) {
  if (!(options.tolerance > 0.0 && options.tolerance <= 1e-3))
    throw InputError("solver.tolerance",
                     detail::cat("solver.tolerance = ", options.tolerance, ": must be in (0, 1e-3] (a relative residual)"));
  if (!(options.max_iterations >= 1 && options.max_iterations <= kMaxGmresIterations))
    throw InputError("solver.max_iterations", detail::cat("solver.max_iterations = ", options.max_iterations,
                                                          ": must be an integer in [1, ", kMaxGmresIterations, "]"));
}

void BemSolver::Workspace::setElementRules(const BoundaryMesh& mesh, int e0, int e1) {
  const QuadratureRule& qf = gaussLegendre(kFarOrder);
  const QuadratureRule& qn = gaussLegendre(kNearOrder);
  const QuadratureRule& qs = gaussLegendre(kSingOrder);
  constexpr int kPts = kFarOrder + 3 * kNearOrder + 2 * kSingOrder + 3;
  double sp[kPts];
  BoundaryMesh::Point P[kPts];
  for (int e = e0; e < e1; ++e) {
    const auto& E = mesh.element(e);
    const double h = E.s1 - E.s0, sm = 0.5 * (E.s0 + E.s1);
    // Parameters of every point of every rule: far, near (whole, halves), singular
    // (from s0, from s1), and the ends and middle.
    int j = 0;
    for (int g = 0; g < kFarOrder; ++g) sp[j++] = E.s0 + qf.x[g] * h;
    for (int g = 0; g < kNearOrder; ++g) sp[j++] = E.s0 + qn.x[g] * h;
    for (int g = 0; g < kNearOrder; ++g) sp[j++] = E.s0 + qn.x[g] * (sm - E.s0);
    for (int g = 0; g < kNearOrder; ++g) sp[j++] = sm + qn.x[g] * (E.s1 - sm);
    for (int g = 0; g < kSingOrder; ++g) sp[j++] = E.s0 + qs.x[g] * h;
    for (int g = 0; g < kSingOrder; ++g) sp[j++] = E.s1 - qs.x[g] * h;
    sp[j++] = E.s0;
    sp[j++] = sm;
    sp[j++] = E.s1;
    mesh.evalElement(e, sp, kPts, P);
    j = 0;
    fN[e].setZero();
    for (int g = 0; g < kFarOrder; ++g, ++j) {
      const double wh = qf.w[g] * h;
      const int i = kFarOrder * e + g;
      fpx[i] = P[j].p.x();
      fpy[i] = P[j].p.y();
      fnx[i] = P[j].dp.y() * wh;
      fny[i] = -P[j].dp.x() * wh;
      fwj[i] = P[j].dp.norm() * wh;
      for (int a = 0; a < 4; ++a) fN[e](a, g) = P[j].N[a];
    }
    for (int g = 0; g < kNearOrder; ++g, ++j) nearRules[e].whole.set(g, P[j], qn.w[g] * h);
    for (int g = 0; g < kNearOrder; ++g, ++j) nearRules[e].halves[0].set(g, P[j], qn.w[g] * (sm - E.s0));
    for (int g = 0; g < kNearOrder; ++g, ++j) nearRules[e].halves[1].set(g, P[j], qn.w[g] * (E.s1 - sm));
    for (int g = 0; g < kSingOrder; ++g, ++j) sing0[e].P[g] = P[j];
    for (int g = 0; g < kSingOrder; ++g, ++j) sing1[e].P[g] = P[j];
    ends[e] = {P[j].p, P[j + 1].p, P[j + 2].p};
    const Eigen::Vector2d a = mesh.position(E.node0), b = mesh.position(E.node0 + 1);
    midx[e] = 0.5 * (a.x() + b.x());
    midy[e] = 0.5 * (a.y() + b.y());
    // Beyond this distance from the chord's midpoint the chord is surely farther than
    // kFarRatio chords (segment distance >= midpoint distance - chord / 2).
    reach2[e] = std::pow((kFarRatio + 0.5) * E.chord * (1.0 + 1e-12), 2);
  }
}

void BemSolver::Workspace::setFarWindows(const BoundaryMesh& mesh) {
  const int ne = mesh.numElements();
  // The per-node windows of the far rule.
  for (int e = 0; e < ne; ++e) {
    const auto& E = mesh.element(e);
    for (int a = 0; a < E.np; ++a) {
      const int i = E.first + a;
      if (start[i] < 0) start[i] = kFarOrder * e;  // elements come in order along each piece
      const int k0 = kFarOrder * e - start[i];
      for (int g = 0; g < kFarOrder; ++g) {
        if (k0 + g < kWindow) W(i, k0 + g) = fN[e](a, g);
        else extra.push_back({i, kFarOrder * e + g, fN[e](a, g)});
      }
    }
  }
}

void BemSolver::Workspace::assembleRows(const BoundaryMesh& mesh, BemSolver::Matrix& G, BemSolver::Matrix& H,
                                        int threads) {
  const int nl = mesh.numLocations();
  const QuadratureRule& qSing = gaussLegendre(kSingOrder);
  const std::vector<double>& wSing = logWeights(kSingOrder);
  const Eigen::Array<double, kSingOrder, 1> lnSigma = Eigen::Map<const Eigen::Array<double, kSingOrder, 1>>(qSing.x.data()).log();
  // The rows are independent (each writes its own row of G and H): split them over
  // the threads of setNumThreads() (OpenMP; one thread by default).
  // Rows in blocks of kBlock collocation points: the far pass is vectorised across
  // the block's rows (one SIMD lane per row), so that the gather to the nodes is
  // plain lane-wise multiply-adds and the block's G and H entries are contiguous
  // column segments (column-major G and H).
  // The element rules first, in one contiguous range of elements per thread, then the
  // far windows on one thread (they are built in element order).
  const int ne = mesh.numElements();
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
#ifdef _OPENMP
  const int t = omp_get_thread_num(), nt = omp_get_num_threads();
#else
  const int t = 0, nt = 1;
#endif
  RowScratch& sc = rows[t];
  setElementRules(mesh, static_cast<int>(long(ne) * t / nt), static_cast<int>(long(ne) * (t + 1) / nt));
#pragma omp barrier
#pragma omp single
  setFarWindows(mesh);
  constexpr int B = RowScratch::kBlock;
  const int nblocks = (nl + B - 1) / B;
#pragma omp for schedule(static, kBlocksPerChunk)
  for (int blk = 0; blk < nblocks; ++blk) assembleBlock(mesh, blk, sc, G, H, qSing, wSing, lnSigma);
  }
}

void BemSolver::Workspace::assembleBlock(const BoundaryMesh& mesh, int blk, RowScratch& sc, BemSolver::Matrix& G,
                                         BemSolver::Matrix& H, const QuadratureRule& qSing,
                                         const std::vector<double>& wSing, const Sigma& lnSigma) {
  using AB = RowScratch::AB;
  constexpr int B = RowScratch::kBlock;
  const int nl = mesh.numLocations(), nn = mesh.numNodes();
  const int L0 = blk * B, nr = std::min(B, nl - L0);
  AB X, Y;
  for (int r = 0; r < B; ++r) {  // a short last block repeats its last row
    const Eigen::Vector2d& x = mesh.locationPosition(L0 + std::min(r, nr - 1));
    X[r] = x.x();
    Y[r] = x.y();
  }
  // Far rule at every far point for the block's rows.
  farKernels(X, Y, sc);
  // Elements that need the near or singular rule for a row: zeroed in that row's
  // lane before the gather and done one by one below.
  markSpecial(mesh, X, Y, L0, nr, sc);
  // Far-point values -> nodal coefficients: one contiguous window per node (a
  // gather: no scatter, no store-to-load aliasing between overlapping elements).
  gatherFar(nn, sc);
  const double* gn = sc.gn.data();
  const double* hn = sc.hn.data();
  if (nr == B) {
    for (int i = 0; i < nn; ++i) {
      G.col(i).segment<B>(L0) = Eigen::Map<const Eigen::Matrix<double, B, 1>>(gn + B * i);
      H.col(mesh.location(i)).segment<B>(L0) += Eigen::Map<const Eigen::Matrix<double, B, 1>>(hn + B * i);
    }
  } else {
    for (int i = 0; i < nn; ++i) {
      G.col(i).segment(L0, nr) = Eigen::Map<const Eigen::VectorXd>(gn + B * i, nr);
      H.col(mesh.location(i)).segment(L0, nr) += Eigen::Map<const Eigen::VectorXd>(hn + B * i, nr);
    }
  }
  for (int r = 0; r < nr; ++r) {
    const int L = L0 + r;
    const Eigen::Vector2d x = mesh.locationPosition(L);
    Accumulator acc{mesh, G, H, L, x, qSing, wSing, lnSigma};
    for (int e : sc.special[r]) {
      const auto& E = mesh.element(e);
      if (E.loc0 == L) acc.singular(e, sing0[e]);
      else if (E.loc1 == L) acc.singular(e, sing1[e]);
      else acc.near(e, nearRules[e], ends[e].data());
    }
  }
}

void BemSolver::Workspace::farKernels(const RowScratch::AB& X, const RowScratch::AB& Y, RowScratch& sc) const {
  using AB = RowScratch::AB;
  constexpr int B = RowScratch::kBlock;
  const int nf = static_cast<int>(fpx.size());
  double* gk = sc.gk.data();
  double* hk = sc.hk.data();
  for (int k = 0; k < nf; ++k) {
    const AB rx = fpx[k] - X, ry = fpy[k] - Y;
    const AB r2 = rx * rx + ry * ry;
    Eigen::Map<AB>(gk + B * k) = ((-0.5 * kInv2Pi) * fwj[k]) * detail::logBlock<B>(r2);
    Eigen::Map<AB>(hk + B * k) = (-kInv2Pi) * (rx * fnx[k] + ry * fny[k]) / r2;
  }
}

void BemSolver::Workspace::markSpecial(const BoundaryMesh& mesh, const RowScratch::AB& X, const RowScratch::AB& Y,
                                       int L0, int nr, RowScratch& sc) const {
  using AB = RowScratch::AB;
  constexpr int B = RowScratch::kBlock;
  const int ne = mesh.numElements();
  double* gk = sc.gk.data();
  double* hk = sc.hk.data();
  for (int r = 0; r < nr; ++r) sc.special[r].clear();
  for (int e = 0; e < ne; ++e) {
    const AB d2 = (midx[e] - X).square() + (midy[e] - Y).square();
    if ((d2 > reach2[e]).all()) continue;
    const auto& E = mesh.element(e);
    for (int r = 0; r < nr; ++r) {
      if (d2[r] > reach2[e]) continue;
      const int L = L0 + r;
      if (E.loc0 != L && E.loc1 != L &&
          segmentDistance(Eigen::Vector2d(X[r], Y[r]), mesh.position(E.node0), mesh.position(E.node0 + 1)) >
              kFarRatio * E.chord)
        continue;
      sc.special[r].push_back(e);
      for (int g = 0; g < kFarOrder; ++g) {
        gk[B * (kFarOrder * e + g) + r] = 0.0;
        hk[B * (kFarOrder * e + g) + r] = 0.0;
      }
    }
  }
}

void BemSolver::Workspace::gatherFar(int nn, RowScratch& sc) const {
  using AB = RowScratch::AB;
  constexpr int B = RowScratch::kBlock;
  const double* gk = sc.gk.data();
  const double* hk = sc.hk.data();
  double* gn = sc.gn.data();
  double* hn = sc.hn.data();
  for (int i = 0; i < nn; ++i) {
    const int k = start[i];
    AB g = AB::Zero(), h = AB::Zero();
    for (int j = 0; j < kWindow; ++j) {
      const double wij = W(i, j);
      g += wij * Eigen::Map<const AB>(gk + B * (k + j));
      h += wij * Eigen::Map<const AB>(hk + B * (k + j));
    }
    Eigen::Map<AB>(gn + B * i) = g;
    Eigen::Map<AB>(hn + B * i) = h;
  }
  for (const Extra& x : extra) {
    Eigen::Map<AB>(gn + B * x.node) += x.w * Eigen::Map<const AB>(gk + B * x.k);
    Eigen::Map<AB>(hn + B * x.node) += x.w * Eigen::Map<const AB>(hk + B * x.k);
  }
}

void BemSolver::assemble(const BoundaryMesh& mesh, const SolverOptions& options) {
  checkSolverOptions(options);
  options_ = options;
  Profile& prof = profile_;
  ++prof.assemblies;
  const auto t0 = std::chrono::steady_clock::now();
  mesh_ = &mesh;
  const int nl = mesh.numLocations(), nn = mesh.numNodes();
  G_.resize(nl, nn);  // every entry is written by the row loop
  Hloc_.setZero(nl, nl);
  const int ne = mesh.numElements();

  // The per-element rules are kept between assemblies (the mesh size rarely changes),
  // so that no large block is allocated per call.
  if (!work_) work_ = std::make_shared<Workspace>();
  Workspace& w = *work_;
  const int threads = std::max(1, threads_);
  w.resize(ne, nn, threads);
  w.assembleRows(mesh, G_, Hloc_, threads);
  // c(x_L) from the rigid mode: c_L + sum_M Hint(L, M) = 0.
  c_ = -Hloc_.rowwise().sum();
  Hloc_.diagonal() += c_;
  // Mixed matrix.
  dirNode_.setConstant(nl, -1);
  for (int L = 0; L < nl; ++L)
    for (int i : mesh.locationNodes(L))
      if (mesh.dirichlet(i)) {
        NWT_ASSERT(dirNode_(L) < 0, "two Dirichlet nodes share a location");
        dirNode_(L) = i;
      }
  // Contiguous runs of Neumann nodes and of Dirichlet locations (solve()'s products).
  auto runs = [](int n, auto pick) {
    std::vector<std::pair<int, int>> r;
    for (int i = 0; i < n; ++i) {
      if (!pick(i)) continue;
      if (!r.empty() && r.back().first + r.back().second == i) ++r.back().second;
      else r.push_back({i, 1});
    }
    return r;
  };
  neumannNodeRuns_ = runs(nn, [&](int i) { return !mesh.dirichlet(i); });
  dirichletLocationRuns_ = runs(nl, [&](int L) { return dirNode_(L) >= 0; });
  A_.resize(nl, nl);
  for (int M = 0; M < nl; ++M) {
    if (dirNode_(M) >= 0) A_.col(M) = -G_.col(dirNode_(M));
    else A_.col(M) = Hloc_.col(M);
  }
  const auto t1 = std::chrono::steady_clock::now();
  prof.assembly += std::chrono::duration<double>(t1 - t0).count();
  fresh_ = false;
  decided_ = false;
  if (columns_ > 0) lastColumns_ = columns_;
  columns_ = 0;
  if (options_.linear == LinearSolver::Direct || lu_.rows() != nl ||
      (options_.linear == LinearSolver::Auto && nl < kAutoMinUnknowns))
    factorise();
}

}  // namespace nwt::bem
