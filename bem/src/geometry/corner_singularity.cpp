#include "nwt/bem/geometry/corner_singularity.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bem/geometry/quadrature.h"

namespace nwt::bem {
namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

CornerSingularities::CornerSingularities(const BoundaryMesh& mesh, const Eigen::MatrixXd& F,
                                         const Eigen::MatrixXd& Fn)
    : mesh_(&mesh), m_(static_cast<int>(F.cols())) {
  const BoundaryMesh& M = mesh;
  NWT_ASSERT(F.rows() == M.numNodes() && Fn.rows() == M.numNodes() && Fn.cols() == F.cols(), "corner data size");
  ofPiece_.assign(M.numPieces(), {});
  auto straightBody = [&](int k) { return M.piece(k).kind == PieceKind::Body && !M.piece(k).curved; };
  for (int k = 0; k + 1 < M.numPieces(); ++k) {
    if (!straightBody(k) || !straightBody(k + 1) || M.piece(k).tag != M.piece(k + 1).tag) continue;
    const int ia = M.node(k, M.pieceSize(k) - 1), ib = M.node(k + 1, 0);
    const Eigen::Vector2d &ta = M.tangent(ia), &tb = M.tangent(ib);
    // The traversal turns by delta at c; the fluid (on the left) spans beta = pi - delta.
    const double delta = std::atan2(cross(ta, tb), ta.dot(tb)), beta = M_PI - delta;
    if (beta < M_PI + kMinExcess) continue;
    Corner C;
    C.a = k;
    C.b = k + 1;
    C.c = M.position(ib);
    C.lambda = M_PI / beta;
    C.A.setZero(m_);
    Eigen::Matrix2d Nm;
    Nm.row(0) = M.normal(ia).transpose();
    Nm.row(1) = M.normal(ib).transpose();
    const Eigen::PartialPivLU<Eigen::Matrix2d> lu(Nm);
    // Fit to the first two nodes after c on each face (sign -1 on face a).
    std::vector<std::pair<int, double>> fit;
    for (int j = 1; j <= 2; ++j) {
      if (j < M.pieceSize(k + 1)) fit.push_back({M.node(k + 1, j), 1.0});
      if (j < M.pieceSize(k)) fit.push_back({M.node(k, M.pieceSize(k) - 1 - j), -1.0});
    }
    for (int col = 0; col < m_; ++col) {
      const Eigen::Vector2d G = lu.solve(Eigen::Vector2d(Fn(ia, col), Fn(ib, col)));
      double num = 0.0, den = 0.0;
      for (const auto& [i, sgn] : fit) {
        const Eigen::Vector2d d = M.position(i) - C.c;
        const double rl = std::pow(d.norm(), C.lambda);
        num += sgn * (F(i, col) - F(ib, col) - G.dot(d)) * rl;
        den += rl * rl;
      }
      C.A(col) = den > 0.0 ? num / den : 0.0;
    }
    ofPiece_[k].push_back(numCorners());
    ofPiece_[k + 1].push_back(numCorners());
    corners_.push_back(std::move(C));
  }
  // g = f minus the singular parts on the faces, differentiated by the piece's spline.
  gs_.setZero(M.numNodes(), m_);
  Eigen::VectorXd g(M.numNodes()), gs(M.numNodes());
  std::vector<double> rl;  // sgn r^lambda of each node of the piece, per corner of it
  for (int k = 0; k < M.numPieces(); ++k) {
    if (ofPiece_[k].empty()) continue;
    const int n = M.pieceSize(k), nc = static_cast<int>(ofPiece_[k].size());
    rl.resize(static_cast<size_t>(n) * nc);
    for (int j = 0; j < n; ++j)
      for (int c = 0; c < nc; ++c) {
        const Corner& C = corners_[ofPiece_[k][c]];
        rl[j * nc + c] = (C.b == k ? 1.0 : -1.0) * std::pow((M.position(M.node(k, j)) - C.c).norm(), C.lambda);
      }
    for (int col = 0; col < m_; ++col) {
      g = F.col(col);
      for (int j = 0; j < n; ++j)
        for (int c = 0; c < nc; ++c) g(M.node(k, j)) -= corners_[ofPiece_[k][c]].A(col) * rl[j * nc + c];
      M.tangentialDerivatives(k, g, &gs, nullptr);
      for (int j = 0; j < M.pieceSize(k); ++j) gs_(M.node(k, j), col) = gs(M.node(k, j));
    }
  }
}

void CornerSingularities::derivative(int e, const BoundaryMesh::Point& pt, double* out) const {
  const auto& E = mesh_->element(e);
  NWT_ASSERT(!ofPiece_[E.piece].empty(), "CornerSingularities::derivative on a piece without a corner");
  for (int col = 0; col < m_; ++col) {
    double v = 0.0;
    for (int a = 0; a < E.np; ++a) v += pt.N[a] * gs_(E.first + a, col);
    out[col] = v;
  }
  for (int ci : ofPiece_[E.piece]) {
    const Corner& C = corners_[ci];
    const double r = (pt.p - C.c).norm();
    NWT_ASSERT(r > 0.0, "derivative at a corner");
    const double f = C.lambda * std::pow(r, C.lambda - 1.0);
    for (int col = 0; col < m_; ++col) out[col] += C.A(col) * f;
  }
}

bool CornerSingularities::singularEnd(int e, bool* atStart) const {
  const auto& E = mesh_->element(e);
  const int k = E.piece;
  for (int ci : ofPiece_[k]) {
    const Corner& C = corners_[ci];
    if (C.b == k && E.node0 == mesh_->node(k, 0)) {
      *atStart = true;
      return true;
    }
    if (C.a == k && E.node0 + 1 == mesh_->node(k, mesh_->pieceSize(k) - 1)) {
      *atStart = false;
      return true;
    }
  }
  return false;
}

void CornerSingularities::singularRule(bool atStart, int n, std::vector<double>& x, std::vector<double>& w) {
  const QuadratureRule& q = gaussLegendre(n);
  x.resize(n);
  w.resize(n);
  for (int g = 0; g < n; ++g) {
    const double t = q.x[g];
    x[g] = atStart ? t * t * t : 1.0 - t * t * t;
    w[g] = 3.0 * t * t * q.w[g];
  }
}

int CornerSingularities::elementRule(int e, bool corners, std::vector<double>& w, BoundaryMesh::Point* pts) const {
  bool atStart = false;
  if (corners && singularEnd(e, &atStart)) {
    std::vector<double> x;
    singularRule(atStart, 8, x, w);
    mesh_->evalRule(e, x, pts);
    return static_cast<int>(x.size());
  }
  constexpr int n = BoundaryMesh::kRuleOrder;  // the mesh's own points of gaussLegendre(n)
  w = gaussLegendre(n).w;
  std::copy(mesh_->rulePoints(e), mesh_->rulePoints(e) + n, pts);
  return n;
}

}  // namespace nwt::bem
