#include "nwt/bem/bem_solver.h"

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
#include "nwt/bem/profile.h"
#include "nwt/bem/quadrature.h"

namespace nwt::bem {
namespace {
constexpr double kInv2Pi = 0.15915494309189533577;
constexpr int kFarOrder = 4;      // Gauss points on well-separated elements (the row pass assumes 4)
constexpr int kNearOrder = 8;     // on sub-intervals of near-singular elements
constexpr int kSingOrder = 10;    // on elements holding the collocation point
constexpr double kFarRatio = 4.0; // distance / chord above which kFarOrder is used

double segmentDistance(const Eigen::Vector2d& x, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - x).norm();
}

using Mat = BemSolver::Matrix;

// Gauss points of one rule on one element, computed once per assembly and reused by
// every collocation row: positions, n |dp/ds| w h (for dG/dn), |dp/ds| w h (for G)
// and the basis values of the element's interpolation nodes.
struct PointSet {
  double px[kNearOrder], py[kNearOrder], nx[kNearOrder], ny[kNearOrder], wj[kNearOrder];
  double N[kNearOrder][4];
  void set(int g, const BoundaryMesh::Point& P, double wh) {
    px[g] = P.p.x();
    py[g] = P.p.y();
    nx[g] = P.dp.y() * wh;
    ny[g] = -P.dp.x() * wh;
    wj[g] = P.dp.norm() * wh;
    for (int a = 0; a < 4; ++a) N[g][a] = P.N[a];
  }
};

// Regular rules of one element: the whole element with kNearOrder points, and its
// two halves with kNearOrder points each (the first level of the adaptive rule).
struct NearRules {
  PointSet whole, halves[2];
};

// The singular rule at either end: the points of the log product rule.
struct SingularRule {
  BoundaryMesh::Point P[kSingOrder];
};
static_assert(kSingOrder <= 16, "singular rule buffer");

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
    const A8 gk = (-0.5 * kInv2Pi) * r2.log() * Eigen::Map<const A8>(ps.wj);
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

// Scratch of one block of collocation rows (one per thread of the row loop).
struct RowScratch {
  static constexpr int kBlock = 8;  // rows per block: one AVX-512 vector of doubles
  using AB = Eigen::Array<double, kBlock, 1>;
  Eigen::ArrayXd gk, hk;  // [far point][row]: the far rule's G and H kernels
  Eigen::ArrayXd gn, hn;  // [node][row]: the far part of the block's rows
  std::array<std::vector<int>, kBlock> special;  // per row: elements with another rule
};

struct BemSolver::Workspace {
  Eigen::ArrayXd fpx, fpy, fnx, fny, fwj, midx, midy, reach2;
  std::vector<Eigen::Matrix4d> fN;  // fN[e](a, g) = N_a at far point g
  std::vector<NearRules> nearRules;
  std::vector<SingularRule> sing0, sing1;
  std::vector<std::array<Eigen::Vector2d, 3>> ends;  // p(s0), p(sm), p(s1)
  // Far rule gathered per node: node i takes sum_k W(i, k) gk[start[i] + k], the
  // window holding the far points of every element whose interpolation uses node i
  // (at most kWindow / kFarOrder elements, consecutive in the piece).
  static constexpr int kWindow = 16;
  Eigen::Matrix<double, Eigen::Dynamic, kWindow, Eigen::RowMajor> W;
  std::vector<int> start;
  // The few far points beyond a node's window (nodes near the ends of a piece, whose
  // one-sided stencils reach a fifth element): node, far point, weight.
  struct Extra {
    int node, k;
    double w;
  };
  std::vector<Extra> extra;
  std::vector<RowScratch> rows;
  Eigen::MatrixXd V, Z;  // GMRES: Krylov basis and preconditioned directions
  void resize(int ne, int nn, int threads) {
    const int nf = kFarOrder * ne;
    for (Eigen::ArrayXd* a : {&fpx, &fpy, &fnx, &fny, &fwj}) a->resize(nf);
    rows.resize(threads);
    for (RowScratch& r : rows) {
      constexpr int B = RowScratch::kBlock;
      // The far pass writes [0, B nf); the tail stays zero (windows may reach past the
      // last element): no need to clear the whole array at every assembly.
      for (Eigen::ArrayXd* a : {&r.gk, &r.hk}) {
        a->conservativeResize(B * (nf + kWindow));
        a->tail(B * kWindow).setZero();
      }
      r.gn.resize(B * nn);
      r.hn.resize(B * nn);
      for (auto& v : r.special) v.reserve(64);
    }
    W.setZero(nn, kWindow);
    start.assign(nn, -1);
    extra.clear();
    for (Eigen::ArrayXd* a : {&midx, &midy, &reach2}) a->resize(ne);
    fN.resize(ne);
    nearRules.resize(ne);
    sing0.resize(ne);
    sing1.resize(ne);
    ends.resize(ne);
  }
};

int BemSolver::numThreads_ = 1;

void BemSolver::setNumThreads(int n) {
  if (n < 1) throw InputError("--threads", "threads = " + std::to_string(n) + " (expected an integer >= 1)");
  numThreads_ = n;
}

Profile& profile() {
  static Profile p;
  return p;
}

void BemSolver::assemble(const BoundaryMesh& mesh, const SolverOptions& options) {
  if (!(options.tolerance > 0.0 && options.tolerance <= 1e-3))
    throw InputError("solver.tolerance", "solver.tolerance = " + detail::cat(options.tolerance) +
                                              " (expected a relative residual in (0, 1e-3])");
  if (options.max_iterations < 1)
    throw InputError("solver.max_iterations", "solver.max_iterations = " + std::to_string(options.max_iterations) +
                                                  " (expected an integer >= 1)");
  options_ = options;
  Profile& prof = profile();
  ++prof.assemblies;
  const auto t0 = std::chrono::steady_clock::now();
  mesh_ = &mesh;
  const int nl = mesh.numLocations(), nn = mesh.numNodes();
  G_.resize(nl, nn);  // every entry is written by the row loop
  Hloc_.setZero(nl, nl);
  const int ne = mesh.numElements();

  // Per element, once: the far rule (structure of arrays over all elements, for the
  // vectorised row pass), the near rules, the singular rules at both ends, and the
  // element's end and mid points (for the distance tests). Kept between assemblies
  // (the mesh size rarely changes), so that no large block is allocated per call.
  if (!work_) work_ = std::make_shared<Workspace>();
  Workspace& w = *work_;
  const int threads = std::max(1, numThreads_);
  w.resize(ne, nn, threads);
  auto& fpx = w.fpx;
  auto& fpy = w.fpy;
  auto& fnx = w.fnx;
  auto& fny = w.fny;
  auto& fwj = w.fwj;
  auto& fN = w.fN;
  auto& nearRules = w.nearRules;
  auto& sing0 = w.sing0;
  auto& sing1 = w.sing1;
  auto& ends = w.ends;
  auto& midx = w.midx;
  auto& midy = w.midy;
  auto& reach2 = w.reach2;
  {
    const QuadratureRule& qf = gaussLegendre(kFarOrder);
    const QuadratureRule& qn = gaussLegendre(kNearOrder);
    const QuadratureRule& qs = gaussLegendre(kSingOrder);
    constexpr int kPts = kFarOrder + 3 * kNearOrder + 2 * kSingOrder + 3;
    double sp[kPts];
    BoundaryMesh::Point P[kPts];
    for (int e = 0; e < ne; ++e) {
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

  const int nf = kFarOrder * ne;
  // The per-node windows of the far rule.
  for (int e = 0; e < ne; ++e) {
    const auto& E = mesh.element(e);
    for (int a = 0; a < E.np; ++a) {
      const int i = E.first + a;
      if (w.start[i] < 0) w.start[i] = kFarOrder * e;  // elements come in order along each piece
      const int k0 = kFarOrder * e - w.start[i];
      for (int g = 0; g < kFarOrder; ++g) {
        if (k0 + g < Workspace::kWindow) w.W(i, k0 + g) = fN[e](a, g);
        else w.extra.push_back({i, kFarOrder * e + g, fN[e](a, g)});
      }
    }
  }
  const QuadratureRule& qSing = gaussLegendre(kSingOrder);
  const std::vector<double>& wSing = logWeights(kSingOrder);
  const Eigen::Array<double, kSingOrder, 1> lnSigma = Eigen::Map<const Eigen::Array<double, kSingOrder, 1>>(qSing.x.data()).log();
  // The rows are independent (each writes its own row of G and H): split them over
  // the threads of setNumThreads() (OpenMP; one thread by default).
  // Rows in blocks of kBlock collocation points: the far pass is vectorised across
  // the block's rows (one SIMD lane per row), so that the gather to the nodes is
  // plain lane-wise multiply-adds and the block's G and H entries are contiguous
  // column segments (column-major G and H).
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
#ifdef _OPENMP
  RowScratch& sc = w.rows[omp_get_thread_num()];
#else
  RowScratch& sc = w.rows[0];
#endif
  using AB = RowScratch::AB;
  constexpr int B = RowScratch::kBlock;
  const int nblocks = (nl + B - 1) / B;
#pragma omp for schedule(static)
  for (int blk = 0; blk < nblocks; ++blk) {
    const int L0 = blk * B, nr = std::min(B, nl - L0);
    AB X, Y;
    for (int r = 0; r < B; ++r) {  // a short last block repeats its last row
      const Eigen::Vector2d& x = mesh.locationPosition(L0 + std::min(r, nr - 1));
      X[r] = x.x();
      Y[r] = x.y();
    }
    // Far rule at every far point for the block's rows.
    double* gk = sc.gk.data();
    double* hk = sc.hk.data();
    for (int k = 0; k < nf; ++k) {
      const AB rx = fpx[k] - X, ry = fpy[k] - Y;
      const AB r2 = rx * rx + ry * ry;
      Eigen::Map<AB>(gk + B * k) = ((-0.5 * kInv2Pi) * fwj[k]) * r2.log();
      Eigen::Map<AB>(hk + B * k) = (-kInv2Pi) * (rx * fnx[k] + ry * fny[k]) / r2;
    }
    // Elements that need the near or singular rule for a row: zeroed in that row's
    // lane before the gather and done one by one below.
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
    // Far-point values -> nodal coefficients: one contiguous window per node (a
    // gather: no scatter, no store-to-load aliasing between overlapping elements).
    double* gn = sc.gn.data();
    double* hn = sc.hn.data();
    for (int i = 0; i < nn; ++i) {
      const int k = w.start[i];
      AB g = AB::Zero(), h = AB::Zero();
      for (int j = 0; j < Workspace::kWindow; ++j) {
        const double wij = w.W(i, j);
        g += wij * Eigen::Map<const AB>(gk + B * (k + j));
        h += wij * Eigen::Map<const AB>(hk + B * (k + j));
      }
      Eigen::Map<AB>(gn + B * i) = g;
      Eigen::Map<AB>(hn + B * i) = h;
    }
    for (const Workspace::Extra& x : w.extra) {
      Eigen::Map<AB>(gn + B * x.node) += x.w * Eigen::Map<const AB>(gk + B * x.k);
      Eigen::Map<AB>(hn + B * x.node) += x.w * Eigen::Map<const AB>(hk + B * x.k);
    }
    if (nr == B) {
      for (int i = 0; i < nn; ++i) {
        G_.col(i).segment<B>(L0) = Eigen::Map<const Eigen::Matrix<double, B, 1>>(gn + B * i);
        Hloc_.col(mesh.location(i)).segment<B>(L0) += Eigen::Map<const Eigen::Matrix<double, B, 1>>(hn + B * i);
      }
    } else {
      for (int i = 0; i < nn; ++i) {
        G_.col(i).segment(L0, nr) = Eigen::Map<const Eigen::VectorXd>(gn + B * i, nr);
        Hloc_.col(mesh.location(i)).segment(L0, nr) += Eigen::Map<const Eigen::VectorXd>(hn + B * i, nr);
      }
    }
    for (int r = 0; r < nr; ++r) {
      const int L = L0 + r;
      const Eigen::Vector2d x = mesh.locationPosition(L);
      Accumulator acc{mesh, G_, Hloc_, L, x, qSing, wSing, lnSigma};
      for (int e : sc.special[r]) {
        const auto& E = mesh.element(e);
        if (E.loc0 == L) acc.singular(e, sing0[e]);
        else if (E.loc1 == L) acc.singular(e, sing1[e]);
        else acc.near(e, nearRules[e], ends[e].data());
      }
    }
  }
  }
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

void BemSolver::factorise() {
  Profile& prof = profile();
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
    ++profile().refinements;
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
  Profile& prof = profile();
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

void BemSolver::solve(Eigen::MatrixXd& phi, Eigen::MatrixXd& phin) {
  // The time of a refactorisation inside is the factorisation's, not the solve's.
  Profile& prof = profile();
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
  // column runs of the known values only: half the work of the full products.
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(nl, m);
  for (const auto& [a, len] : neumannNodeRuns_) y.noalias() += G_.middleCols(a, len) * phin.middleRows(a, len);
  for (const auto& [a, len] : dirichletLocationRuns_)
    y.noalias() -= Hloc_.middleCols(a, len) * phiLocKnown.middleRows(a, len);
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
