#include "nwt/bem/geometry/boundary.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bem/geometry/quadrature.h"

namespace nwt::bem {

BoundaryMesh::BoundaryMesh(std::vector<Piece> pieces) : pieces_(std::move(pieces)) {
  const int np = numPieces();
  NWT_ASSERT(np >= 1, "empty boundary");
  offset_.resize(np);
  sx_.resize(np);
  sy_.resize(np);
  int total = 0;
  for (int k = 0; k < np; ++k) {
    NWT_ASSERT(pieces_[k].p.size() >= 2, "a boundary piece needs >= 2 nodes");
    offset_[k] = total;
    total += pieceSize(k);
  }
  pos_.resize(total);
  nrm_.resize(total);
  s_.resize(total);
  kappa_.assign(total, 0.0);
  pieceOf_.resize(total);
  loc_.resize(total);

  for (int k = 0; k < np; ++k) {
    const Piece& P = pieces_[k];
    const int n = pieceSize(k);
    std::vector<double> s(n, 0.0), x(n), y(n);
    for (int j = 0; j < n; ++j) {
      if (j > 0) {
        const double d = (P.p[j] - P.p[j - 1]).norm();
        NWT_ASSERT(d > 0.0, "coincident nodes inside a boundary piece");
        s[j] = s[j - 1] + d;
      }
      x[j] = P.p[j].x();
      y[j] = P.p[j].y();
      const int i = offset_[k] + j;
      pos_[i] = P.p[j];
      s_[i] = s[j];
      pieceOf_[i] = k;
    }
    if (P.curved) {
      sx_[k].fit(s, x);
      sy_[k].fit(s, y);
      for (int j = 0; j < n; ++j) {
        const int iv = std::min(j, n - 2);
        const double xp = sx_[k].eval(iv, s[j], 1), yp = sy_[k].eval(iv, s[j], 1);
        const double xpp = sx_[k].eval(iv, s[j], 2), ypp = sy_[k].eval(iv, s[j], 2);
        const double J = std::hypot(xp, yp);
        nrm_[offset_[k] + j] = Eigen::Vector2d(yp, -xp) / J;
        kappa_[offset_[k] + j] = -(xp * ypp - yp * xpp) / (J * J * J);
      }
    } else {
      for (int j = 0; j < n; ++j) {
        const int a = std::max(j - 1, 0), b = std::min(j + 1, n - 1);
        Eigen::Vector2d t = (j == 0 || j == n - 1) ? (P.p[b] - P.p[a]).normalized()
                                                   : ((P.p[j] - P.p[a]).normalized() +
                                                      (P.p[b] - P.p[j]).normalized())
                                                         .normalized();
        nrm_[offset_[k] + j] = Eigen::Vector2d(t.y(), -t.x());
      }
    }
  }

  // Locations: the first node of each piece joins the last node of the previous one.
  nloc_ = 0;
  for (int k = 0; k < np; ++k) {
    for (int j = 0; j < pieceSize(k); ++j) {
      const int i = offset_[k] + j;
      if (j == 0 && k > 0) {
        const int prev = i - 1;
        NWT_ASSERT((pos_[prev] - pos_[i]).norm() < 1e-9, "boundary pieces do not join");
        loc_[i] = loc_[prev];
      } else {
        loc_[i] = nloc_++;
      }
    }
  }
  {  // close the contour: the last node joins the first
    const int last = total - 1;
    NWT_ASSERT((pos_[last] - pos_[0]).norm() < 1e-9, "boundary contour is not closed");
    const int dropped = loc_[last];
    loc_[last] = loc_[0];
    NWT_ASSERT(dropped == nloc_ - 1, "location bookkeeping");
    --nloc_;
  }
  locNode_.assign(nloc_, {});
  for (int i = 0; i < total; ++i) locNode_[loc_[i]].push_back(i);

  for (int k = 0; k < np; ++k) {
    const int n = pieceSize(k);
    const int npi = std::min(4, n);
    for (int j = 0; j + 1 < n; ++j) {
      Element e;
      e.piece = k;
      e.node0 = offset_[k] + j;
      e.first = offset_[k] + std::clamp(j - 1, 0, n - npi);
      e.np = npi;
      e.s0 = s_[e.node0];
      e.s1 = s_[e.node0 + 1];
      e.loc0 = loc_[e.node0];
      e.loc1 = loc_[e.node0 + 1];
      e.chord = (pos_[e.node0 + 1] - pos_[e.node0]).norm();
      elems_.push_back(e);
    }
  }
  const QuadratureRule& q = gaussLegendre(kRuleOrder);
  rule_.resize(static_cast<size_t>(kRuleOrder) * elems_.size());
  for (int e = 0; e < numElements(); ++e) evalRule(e, q.x, &rule_[static_cast<size_t>(kRuleOrder) * e]);
}

BoundaryMesh::Point BoundaryMesh::evalElement(int e, double s) const {
  const Element& E = elems_[e];
  Point out;
  const int k = E.piece;
  if (pieces_[k].curved) {
    const int iv = E.node0 - offset_[k];
    out.p = {sx_[k].eval(iv, s, 0), sy_[k].eval(iv, s, 0)};
    out.dp = {sx_[k].eval(iv, s, 1), sy_[k].eval(iv, s, 1)};
  } else {
    const Eigen::Vector2d& a = pos_[E.node0];
    const Eigen::Vector2d& b = pos_[E.node0 + 1];
    const double h = E.s1 - E.s0;
    out.dp = (b - a) / h;
    out.p = a + (s - E.s0) * out.dp;
  }
  for (int a = 0; a < E.np; ++a) {
    double v = 1.0;
    const double sa = s_[E.first + a];
    for (int b = 0; b < E.np; ++b)
      if (b != a) v *= (s - s_[E.first + b]) / (sa - s_[E.first + b]);
    out.N[a] = v;
  }
  for (int a = E.np; a < 4; ++a) out.N[a] = 0.0;
  return out;
}

void BoundaryMesh::evalElement(int e, const double* s, int n, Point* out) const {
  const Element& E = elems_[e];
  const int k = E.piece;
  double inv[4], sn[4];
  for (int a = 0; a < E.np; ++a) {
    sn[a] = s_[E.first + a];
    double d = 1.0;
    for (int b = 0; b < E.np; ++b)
      if (b != a) d *= sn[a] - s_[E.first + b];
    inv[a] = 1.0 / d;
  }
  const Eigen::Vector2d& pa = pos_[E.node0];
  const Eigen::Vector2d& pb = pos_[E.node0 + 1];
  const Eigen::Vector2d dpLin = (pb - pa) / (E.s1 - E.s0);
  const int iv = E.node0 - offset_[k];
  for (int j = 0; j < n; ++j) {
    Point& P = out[j];
    const double sj = s[j];
    if (pieces_[k].curved) {
      sx_[k].eval01(iv, sj, P.p.x(), P.dp.x());
      sy_[k].eval01(iv, sj, P.p.y(), P.dp.y());
    } else {
      P.dp = dpLin;
      P.p = pa + (sj - E.s0) * dpLin;
    }
    for (int a = 0; a < E.np; ++a) {
      double v = inv[a];
      for (int b = 0; b < E.np; ++b)
        if (b != a) v *= sj - sn[b];
      P.N[a] = v;
    }
    for (int a = E.np; a < 4; ++a) P.N[a] = 0.0;
  }
}

void BoundaryMesh::evalRule(int e, const std::vector<double>& x, Point* out) const {
  const int n = static_cast<int>(x.size());
  NWT_ASSERT(n <= kMaxBatch, "evalRule: more points than kMaxBatch");
  const Element& E = elems_[e];
  double sp[kMaxBatch];
  for (int g = 0; g < n; ++g) sp[g] = E.s0 + x[g] * (E.s1 - E.s0);
  evalElement(e, sp, n, out);  // one basis set-up for the element's points
}

void BoundaryMesh::tangentialDerivatives(const Eigen::VectorXd& f, Eigen::VectorXd* fs,
                                         Eigen::VectorXd* fss) const {
  NWT_ASSERT(f.size() == numNodes(), "nodal vector size");
  if (fs) fs->resize(numNodes());
  if (fss) fss->resize(numNodes());
  for (int k = 0; k < numPieces(); ++k) tangentialDerivatives(k, f, fs, fss);
}

void BoundaryMesh::tangentialDerivatives(int k, const Eigen::VectorXd& f, Eigen::VectorXd* fs,
                                         Eigen::VectorXd* fss) const {
  NWT_ASSERT(f.size() == numNodes() && (!fs || fs->size() == numNodes()) && (!fss || fss->size() == numNodes()),
             "nodal vector size");
  const int n = pieceSize(k), o = offset_[k];
  std::vector<double> s(s_.begin() + o, s_.begin() + o + n), v(f.data() + o, f.data() + o + n);
  CubicSpline sp(s, v);
  for (int j = 0; j < n; ++j) {
    const int iv = std::min(j, n - 2);
    const double f1 = sp.eval(iv, s[j], 1), f2 = sp.eval(iv, s[j], 2);
    double J = 1.0, JJp = 0.0;  // |p'| and p'.p''
    if (pieces_[k].curved) {
      const double xp = sx_[k].eval(iv, s[j], 1), yp = sy_[k].eval(iv, s[j], 1);
      const double xpp = sx_[k].eval(iv, s[j], 2), ypp = sy_[k].eval(iv, s[j], 2);
      J = std::hypot(xp, yp);
      JJp = xp * xpp + yp * ypp;
    }
    if (fs) (*fs)(o + j) = f1 / J;
    if (fss) (*fss)(o + j) = (f2 - f1 * JJp / (J * J)) / (J * J);
  }
}

double BoundaryMesh::integrateProduct(const Eigen::VectorXd& a, const Eigen::VectorXd* b,
                                      int n) const {
  const QuadratureRule& q = gaussLegendre(n);
  double sum = 0.0;
  Point buf[kMaxBatch];
  for (int e = 0; e < numElements(); ++e) {
    const Element& E = elems_[e];
    const double h = E.s1 - E.s0;
    const Point* pts = buf;
    if (n == kRuleOrder) pts = rulePoints(e);
    else evalRule(e, q.x, buf);
    for (int g = 0; g < n; ++g) {
      const Point& P = pts[g];
      double va = 0.0, vb = 0.0;
      for (int c = 0; c < E.np; ++c) {
        va += P.N[c] * a(E.first + c);
        if (b) vb += P.N[c] * (*b)(E.first + c);
      }
      sum += q.w[g] * h * P.dp.norm() * va * (b ? vb : 1.0);
    }
  }
  return sum;
}

double BoundaryMesh::area() const {
  const QuadratureRule& q = gaussLegendre(kRuleOrder);
  double sum = 0.0;
  for (int e = 0; e < numElements(); ++e) {
    const Element& E = elems_[e];
    const double h = E.s1 - E.s0;
    const Point* pts = rulePoints(e);
    for (int g = 0; g < kRuleOrder; ++g) {
      const Point& P = pts[g];
      sum += q.w[g] * h * P.p.x() * P.dp.y();
    }
  }
  return sum;
}

double BoundaryMesh::firstMomentY() const {
  const QuadratureRule& q = gaussLegendre(kRuleOrder);
  double sum = 0.0;
  for (int e = 0; e < numElements(); ++e) {
    const Element& E = elems_[e];
    const double h = E.s1 - E.s0;
    const Point* pts = rulePoints(e);
    for (int g = 0; g < kRuleOrder; ++g) {
      const Point& P = pts[g];
      sum -= q.w[g] * h * 0.5 * P.p.y() * P.p.y() * P.dp.x();
    }
  }
  return sum;
}

}  // namespace nwt::bem
