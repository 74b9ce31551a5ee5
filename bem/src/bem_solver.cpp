#include "nwt/bem/bem_solver.h"

#include <array>
#include <cmath>
#include <vector>

#include "nwt/bem/error.h"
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

using RowMat = BemSolver::RowMatrix;

// Gauss points of one rule on one element, computed once per assembly and reused by
// every collocation row: positions, n |dp/ds| w h (for dG/dn), |dp/ds| w h (for G)
// and the basis values of the element's interpolation nodes.
struct PointSet {
  std::vector<double> px, py, nx, ny, wj;
  std::vector<std::array<double, 4>> N;
  void add(const BoundaryMesh::Point& P, double wh) {
    px.push_back(P.p.x());
    py.push_back(P.p.y());
    nx.push_back(P.dp.y() * wh);
    ny.push_back(-P.dp.x() * wh);
    wj.push_back(P.dp.norm() * wh);
    N.push_back({P.N[0], P.N[1], P.N[2], P.N[3]});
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

struct Accumulator {
  const BoundaryMesh& mesh;
  RowMat& G;
  RowMat& H;
  int row;
  const Eigen::Vector2d& x;

  void add(int e, const PointSet& ps) {
    const auto& E = mesh.element(e);
    const int n = static_cast<int>(ps.px.size());
    for (int g = 0; g < n; ++g) {
      const double rx = ps.px[g] - x.x(), ry = ps.py[g] - x.y();
      const double r2 = rx * rx + ry * ry;
      const double gk = -0.5 * kInv2Pi * std::log(r2) * ps.wj[g];
      const double hk = -kInv2Pi * (rx * ps.nx[g] + ry * ps.ny[g]) / r2;
      for (int a = 0; a < E.np; ++a) {
        G(row, E.first + a) += ps.N[g][a] * gk;
        H(row, mesh.location(E.first + a)) += ps.N[g][a] * hk;
      }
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

  // The collocation point is the element end at s0 (atStart) or s1.
  void singular(int e, bool atStart, const SingularRule& rule) {
    const auto& E = mesh.element(e);
    const QuadratureRule& q = gaussLegendre(kSingOrder);
    const std::vector<double>& wl = logWeights(kSingOrder);
    const double h = E.s1 - E.s0, lnh = std::log(h);
    for (int g = 0; g < kSingOrder; ++g) {
      const double sigma = q.x[g];
      const auto& P = rule.P[g];
      const Eigen::Vector2d r = P.p - x;
      const double r2 = r.squaredNorm(), J = P.dp.norm();
      // ln r = ln sigma + ln h + ln(r / (sigma h))
      const double lnReg = lnh + 0.5 * std::log(r2) - std::log(sigma * h);
      const double gk = -kInv2Pi * h * J * (wl[g] + q.w[g] * lnReg);
      const double hk = -(r.x() * P.dp.y() - r.y() * P.dp.x()) / r2 * kInv2Pi * q.w[g] * h;
      for (int a = 0; a < E.np; ++a) {
        G(row, E.first + a) += P.N[a] * gk;
        H(row, mesh.location(E.first + a)) += P.N[a] * hk;
      }
    }
  }
};
}  // namespace

void BemSolver::assemble(const BoundaryMesh& mesh) {
  mesh_ = &mesh;
  const int nl = mesh.numLocations(), nn = mesh.numNodes();
  G_.setZero(nl, nn);
  Hloc_.setZero(nl, nl);
  const int ne = mesh.numElements();
  const int nf = kFarOrder * ne;

  // Per element, once: the far rule (structure of arrays over all elements, for the
  // vectorised row pass), the near rules, the singular rules at both ends, and the
  // element's end and mid points (for the distance tests).
  Eigen::ArrayXd fpx(nf), fpy(nf), fnx(nf), fny(nf), fwj(nf);
  std::vector<Eigen::Matrix4d> fN(ne);  // fN[e](a, g) = N_a at far point g
  std::vector<NearRules> nearRules(ne);
  std::vector<SingularRule> sing0(ne), sing1(ne);
  std::vector<std::array<Eigen::Vector2d, 3>> ends(ne);  // p(s0), p(sm), p(s1)
  Eigen::ArrayXd midx(ne), midy(ne), reach2(ne);
  std::vector<std::array<int, 4>> locs(ne);
  {
    const QuadratureRule& qf = gaussLegendre(kFarOrder);
    const QuadratureRule& qn = gaussLegendre(kNearOrder);
    const QuadratureRule& qs = gaussLegendre(kSingOrder);
    for (int e = 0; e < ne; ++e) {
      const auto& E = mesh.element(e);
      const double h = E.s1 - E.s0, sm = 0.5 * (E.s0 + E.s1);
      fN[e].setZero();
      for (int g = 0; g < kFarOrder; ++g) {
        const auto P = mesh.evalElement(e, E.s0 + qf.x[g] * h);
        const double wh = qf.w[g] * h;
        const int i = kFarOrder * e + g;
        fpx[i] = P.p.x();
        fpy[i] = P.p.y();
        fnx[i] = P.dp.y() * wh;
        fny[i] = -P.dp.x() * wh;
        fwj[i] = P.dp.norm() * wh;
        for (int a = 0; a < 4; ++a) fN[e](a, g) = P.N[a];
      }
      for (int g = 0; g < kNearOrder; ++g) {
        nearRules[e].whole.add(mesh.evalElement(e, E.s0 + qn.x[g] * h), qn.w[g] * h);
        nearRules[e].halves[0].add(mesh.evalElement(e, E.s0 + qn.x[g] * (sm - E.s0)), qn.w[g] * (sm - E.s0));
        nearRules[e].halves[1].add(mesh.evalElement(e, sm + qn.x[g] * (E.s1 - sm)), qn.w[g] * (E.s1 - sm));
      }
      for (int g = 0; g < kSingOrder; ++g) {
        sing0[e].P[g] = mesh.evalElement(e, E.s0 + qs.x[g] * h);
        sing1[e].P[g] = mesh.evalElement(e, E.s1 - qs.x[g] * h);
      }
      ends[e] = {mesh.evalElement(e, E.s0).p, mesh.evalElement(e, sm).p, mesh.evalElement(e, E.s1).p};
      const Eigen::Vector2d a = mesh.position(E.node0), b = mesh.position(E.node0 + 1);
      midx[e] = 0.5 * (a.x() + b.x());
      midy[e] = 0.5 * (a.y() + b.y());
      // Beyond this distance from the chord's midpoint the chord is surely farther than
      // kFarRatio chords (segment distance >= midpoint distance - chord / 2).
      reach2[e] = std::pow((kFarRatio + 0.5) * E.chord * (1.0 + 1e-12), 2);
      for (int a2 = 0; a2 < 4; ++a2) locs[e][a2] = a2 < E.np ? mesh.location(E.first + a2) : -1;
    }
  }

  Eigen::ArrayXd rx(nf), ry(nf), r2(nf), gk(nf), hk(nf), d2(ne);
  std::vector<int> special;
  for (int L = 0; L < nl; ++L) {
    const Eigen::Vector2d x = mesh.locationPosition(L);
    Accumulator acc{mesh, G_, Hloc_, L, x};
    // Far rule on every element, vectorised; the elements that need another rule are
    // zeroed before the scatter and done one by one below.
    rx = fpx - x.x();
    ry = fpy - x.y();
    r2 = rx * rx + ry * ry;
    gk = (-0.5 * kInv2Pi) * r2.log() * fwj;
    hk = (-kInv2Pi) * (rx * fnx + ry * fny) / r2;
    d2 = (midx - x.x()).square() + (midy - x.y()).square();
    special.clear();
    for (int e = 0; e < ne; ++e) {
      if (d2[e] > reach2[e]) continue;
      const auto& E = mesh.element(e);
      if (E.loc0 != L && E.loc1 != L &&
          segmentDistance(x, mesh.position(E.node0), mesh.position(E.node0 + 1)) > kFarRatio * E.chord)
        continue;
      special.push_back(e);
      gk.segment<kFarOrder>(kFarOrder * e).setZero();
      hk.segment<kFarOrder>(kFarOrder * e).setZero();
    }
    double* grow = &G_(L, 0);
    double* hrow = &Hloc_(L, 0);
    for (int e = 0; e < ne; ++e) {
      const auto& E = mesh.element(e);
      const Eigen::Vector4d g4 = fN[e] * Eigen::Map<const Eigen::Vector4d>(gk.data() + kFarOrder * e);
      const Eigen::Vector4d h4 = fN[e] * Eigen::Map<const Eigen::Vector4d>(hk.data() + kFarOrder * e);
      if (E.np == 4) {
        Eigen::Map<Eigen::Vector4d>(grow + E.first) += g4;
      } else {
        for (int a = 0; a < E.np; ++a) grow[E.first + a] += g4[a];
      }
      for (int a = 0; a < E.np; ++a) hrow[locs[e][a]] += h4[a];
    }
    for (int e : special) {
      const auto& E = mesh.element(e);
      if (E.loc0 == L) acc.singular(e, true, sing0[e]);
      else if (E.loc1 == L) acc.singular(e, false, sing1[e]);
      else acc.near(e, nearRules[e], ends[e].data());
    }
  }
  // c(x_L) from the rigid mode: c_L + sum_M Hint(L, M) = 0.
  c_.resize(nl);
  for (int L = 0; L < nl; ++L) {
    const double rowSum = Hloc_.row(L).sum();
    c_(L) = -rowSum;
    Hloc_(L, L) -= rowSum;
  }
  // Mixed matrix.
  dirNode_.setConstant(nl, -1);
  for (int L = 0; L < nl; ++L)
    for (int i : mesh.locationNodes(L))
      if (mesh.dirichlet(i)) {
        NWT_ASSERT(dirNode_(L) < 0, "two Dirichlet nodes share a location");
        dirNode_(L) = i;
      }
  Eigen::MatrixXd A(nl, nl);
  for (int M = 0; M < nl; ++M) {
    if (dirNode_(M) >= 0) A.col(M) = -G_.col(dirNode_(M));
    else A.col(M) = Hloc_.col(M);
  }
  lu_.compute(A);
}

void BemSolver::solve(Eigen::MatrixXd& phi, Eigen::MatrixXd& phin) const {
  NWT_ASSERT(mesh_ != nullptr, "solve before assemble");
  const BoundaryMesh& mesh = *mesh_;
  const int nl = mesh.numLocations(), nn = mesh.numNodes(), m = static_cast<int>(phi.cols());
  NWT_ASSERT(phi.rows() == nn && phin.rows() == nn && phin.cols() == m, "solve: sizes");
  Eigen::MatrixXd phinKnown = phin, phiLocKnown = Eigen::MatrixXd::Zero(nl, m);
  for (int i = 0; i < nn; ++i)
    if (mesh.dirichlet(i)) phinKnown.row(i).setZero();
  for (int L = 0; L < nl; ++L)
    if (dirNode_(L) >= 0) phiLocKnown.row(L) = phi.row(dirNode_(L));
  Eigen::MatrixXd b = G_ * phinKnown - Hloc_ * phiLocKnown;
  const Eigen::MatrixXd y = lu_.solve(b);
  for (int L = 0; L < nl; ++L) {
    if (dirNode_(L) >= 0) {
      phin.row(dirNode_(L)) = y.row(L);
      for (int i : mesh.locationNodes(L)) phi.row(i) = phiLocKnown.row(L);
    } else {
      for (int i : mesh.locationNodes(L)) phi.row(i) = y.row(L);
    }
  }
}

void BemSolver::solve(Eigen::VectorXd& phi, Eigen::VectorXd& phin) const {
  Eigen::MatrixXd P = phi, Q = phin;
  solve(P, Q);
  phi = P.col(0);
  phin = Q.col(0);
}

}  // namespace nwt::bem
