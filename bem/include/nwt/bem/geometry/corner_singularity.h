// Tangential derivatives of harmonic nodal functions on straight body faces, with the
// singularity of the body's convex corners taken out.
//
// Near a corner c between two straight Neumann faces, a (ending at c) and b (starting
// at c), of fluid angle beta > pi, a harmonic f with smooth Neumann data is
//   f = f(c) + G.(x - c) + A r^lambda cos(lambda theta) + O(r^min(2 lambda, 2)),
// lambda = pi / beta, r = |x - c|, theta = 0 on face b and beta on face a (cos = -1),
// G the regular gradient, fixed by the Neumann data of both faces at c. Its
// tangential derivative f_s ~ r^(lambda - 1) (r^-0.34 at the seed's 271-degree
// bilges) is what the cubic elements and the nodal splines do not represent: their
// integrals of f_s^2 converge like h^(2 lambda - 1) only. Here A is fitted per corner
// and column to the first two nodes of both faces, g = f -+ A r^lambda (on faces a and
// b; smooth enough for the spline) is differentiated by the piece's spline, and
//   f_s = g_s + A lambda r^(lambda - 1)      on both faces (s runs from a to b).
#pragma once

#include <Eigen/Core>

#include "nwt/bem/detail/isa_check.h"
#include <vector>

#include "nwt/bem/geometry/boundary.h"

namespace nwt::bem {

class CornerSingularities {
 public:
  /// Convex corners between consecutive straight pieces of the same body whose fluid
  /// angle exceeds pi by more than kMinExcess [rad].
  static constexpr double kMinExcess = 0.05;

  /// F: nodal values (numNodes x m), Fn: nodal Neumann data (numNodes x m, read on
  /// the corner double nodes). Columns are independent functions.
  CornerSingularities(const BoundaryMesh& mesh, const Eigen::MatrixXd& F, const Eigen::MatrixXd& Fn);

  int numCorners() const { return static_cast<int>(corners_.size()); }
  /// Whether piece k ends at a singular corner (derivative() applies on its elements).
  bool hasCorner(int k) const { return !ofPiece_[k].empty(); }
  int columns() const { return m_; }
  /// Fitted A [unit of f / m^lambda] and lambda of corner k, column j.
  double coefficient(int k, int j) const { return corners_[k].A(j); }
  double exponent(int k) const { return corners_[k].lambda; }

  /// f_s of every column (out[0..m)) at point pt of element e (pt from evalRule).
  void derivative(int e, const BoundaryMesh::Point& pt, double* out) const;

  /// Whether element e has a singular corner at an end; *atStart: at its s0 end.
  bool singularEnd(int e, bool* atStart) const;

  /// A rule for an element with a singular end: x = tau^3 (or 1 - tau^3), tau the
  /// n-point Gauss-Legendre abscissae on [0, 1], weights 3 tau^2 w; it integrates
  /// r^(lambda - 1) and r^(2 lambda - 2) times polynomials to about 1e-6 with n = 8.
  static void singularRule(bool atStart, int n, std::vector<double>& x, std::vector<double>& w);

  /// The points of the loads' rule on element e (pts: BoundaryMesh::kMaxBatch long),
  /// and its weights w (on [0, 1], sum 1): singularRule(8 points) at a singular end
  /// (when `corners`), else 6-point Gauss-Legendre. Returns the number of points.
  int elementRule(int e, bool corners, std::vector<double>& w, BoundaryMesh::Point* pts) const;

 private:
  struct Corner {
    int a = -1, b = -1;  ///< the pieces ending and starting at the corner
    Eigen::Vector2d c{0, 0};
    double lambda = 1.0;
    Eigen::VectorXd A;  ///< per column
  };
  const BoundaryMesh* mesh_;
  int m_;
  std::vector<Corner> corners_;
  std::vector<std::vector<int>> ofPiece_;  ///< corners at the ends of each piece
  Eigen::MatrixXd gs_;                     ///< numNodes x m: g_s on the pieces with corners
};

}  // namespace nwt::bem
