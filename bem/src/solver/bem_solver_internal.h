// Internal to bem/src (not installed): the quadrature rules and scratch buffers of
// BemSolver's assembly (bem_assembly.cpp), shared with its solves (bem_solver.cpp:
// GMRES's Krylov basis).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <vector>

#include "nwt/bem/solver/bem_solver.h"
#include "nwt/bem/geometry/quadrature.h"

namespace nwt::bem {
namespace detail {

constexpr double kInv2Pi = 0.15915494309189533577;
constexpr int kFarOrder = 4;      // Gauss points on well-separated elements (the row pass assumes 4)
constexpr int kNearOrder = 8;     // on sub-intervals of near-singular elements
constexpr int kSingOrder = 10;    // on elements holding the collocation point
constexpr double kFarRatio = 4.0; // distance / chord above which kFarOrder is used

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

// Scratch of one block of collocation rows (one per thread of the row loop).
struct RowScratch {
  static constexpr int kBlock = 8;  // rows per block: one AVX-512 vector of doubles
  using AB = Eigen::Array<double, kBlock, 1>;
  Eigen::ArrayXd gk, hk;  // [far point][row]: the far rule's G and H kernels
  Eigen::ArrayXd gn, hn;  // [node][row]: the far part of the block's rows
  std::array<std::vector<int>, kBlock> special;  // per row: elements with another rule
};

}  // namespace detail

struct BemSolver::Workspace {
  Eigen::ArrayXd fpx, fpy, fnx, fny, fwj, midx, midy, reach2;
  std::vector<Eigen::Matrix4d> fN;  // fN[e](a, g) = N_a at far point g
  std::vector<detail::NearRules> nearRules;
  std::vector<detail::SingularRule> sing0, sing1;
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
  std::vector<detail::RowScratch> rows;
  Eigen::MatrixXd V, Z;  // GMRES: Krylov basis and preconditioned directions
  void resize(int ne, int nn, int threads) {
    const int nf = detail::kFarOrder * ne;
    for (Eigen::ArrayXd* a : {&fpx, &fpy, &fnx, &fny, &fwj}) a->resize(nf);
    rows.resize(threads);
    for (detail::RowScratch& r : rows) {
      constexpr int B = detail::RowScratch::kBlock;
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
  // The steps of BemSolver::assemble (bem_assembly.cpp), after resize():
  /// Per element e in [e0, e1), once: the far rule (structure of arrays over all elements, for the
  /// vectorised row pass), the near rules, the singular rules at both ends, and the
  /// element's end and mid points (for the distance tests).
  void setElementRules(const BoundaryMesh& mesh, int e0, int e1);
  /// The per-node windows of the far rule (W, start, extra) from fN.
  void setFarWindows(const BoundaryMesh& mesh);
  /// setElementRules, setFarWindows, then every row of G (numLocations x numNodes) and
  /// the rows' dG/dn integrals added to H (numLocations x numLocations), all on
  /// `threads` threads (OpenMP; the rows in chunks of kBlocksPerChunk blocks, dealt out
  /// in turn, so that the costly rows beside the hulls fall to every thread).
  static constexpr int kBlocksPerChunk = 2;
  void assembleRows(const BoundaryMesh& mesh, BemSolver::Matrix& G, BemSolver::Matrix& H, int threads);

 private:
  using Sigma = Eigen::Array<double, detail::kSingOrder, 1>;
  /// Rows [blk B, blk B + B) of G and H (B = RowScratch::kBlock) with the scratch `sc`.
  /// qSing, wSing, lnSigma: gaussLegendre(kSingOrder), logWeights(kSingOrder), ln of qSing's nodes.
  void assembleBlock(const BoundaryMesh& mesh, int blk, detail::RowScratch& sc, BemSolver::Matrix& G,
                     BemSolver::Matrix& H, const QuadratureRule& qSing, const std::vector<double>& wSing,
                     const Sigma& lnSigma);
  /// The far rule's G and H kernels at every far point for the block's rows at (X, Y) [m].
  void farKernels(const detail::RowScratch::AB& X, const detail::RowScratch::AB& Y, detail::RowScratch& sc) const;
  /// Lists per row (nr rows from L0) the elements that need the near or singular rule,
  /// and zeroes their far kernels in that row's lane.
  void markSpecial(const BoundaryMesh& mesh, const detail::RowScratch::AB& X, const detail::RowScratch::AB& Y,
                   int L0, int nr, detail::RowScratch& sc) const;
  /// Far-point values -> nodal coefficients (sc.gn, sc.hn) of the block's rows.
  void gatherFar(int nn, detail::RowScratch& sc) const;
};

}  // namespace nwt::bem
