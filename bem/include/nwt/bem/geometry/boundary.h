// The discretised boundary of the fluid domain: pieces (free surface, bottom,
// walls, wavemaker, bodies) joined at double nodes.
//
// Conventions. The boundary is one closed contour, traversed counter-clockwise
// around the fluid (the fluid on the left), as a sequence of pieces; the last node
// of each piece and the first node of the next one sit at the same point (a double
// node, one "location"). The unit tangent t points along the traversal and the
// normal n = (t_y, -t_x) points out of the fluid. dt/ds = kappa_t n defines the
// curvature kappa_t [1/m] (0 on straight pieces).
//
// Interpolation. Each element spans two consecutive nodes of a piece. Phi and
// Phi_n vary along it as the cubic through four nodes of the same piece (the two
// ends and one neighbour on each side, shifted inwards at piece ends; Grilli's
// mid-interval interpolation), in the chord-length parameter s of the piece. The
// geometry is a not-a-knot cubic spline through the nodes on curved pieces (the
// free surface) and straight between nodes elsewhere.
#pragma once

#include <Eigen/Core>

#include "nwt/bem/detail/isa_check.h"
#include <vector>

#include "nwt/bem/geometry/spline.h"

namespace nwt::bem {

enum class PieceKind { FreeSurface = 0, Bottom = 1, Wall = 2, Wavemaker = 3, Body = 4 };

struct Piece {
  PieceKind kind = PieceKind::Wall;
  bool dirichlet = false;  ///< Phi known (free surface) rather than Phi_n
  bool curved = false;     ///< spline geometry through the nodes
  int tag = -1;            ///< free-surface segment index, or body index
  std::vector<Eigen::Vector2d> p;  ///< nodes [m], in traversal order, >= 2
};

class BoundaryMesh {
 public:
  struct Element {
    int piece = 0;
    int node0 = 0;         ///< global index of the element's first end node
    int first = 0;         ///< global index of the first interpolation node
    int np = 4;            ///< number of interpolation nodes (2..4)
    double s0 = 0, s1 = 0; ///< parameter range of the element [m]
    int loc0 = 0, loc1 = 0;  ///< locations of the end nodes
    double chord = 0;      ///< |p1 - p0| [m]
  };
  /// Geometry and basis at one point of an element.
  struct Point {
    Eigen::Vector2d p;   ///< position [m]
    Eigen::Vector2d dp;  ///< dp/ds [-]
    double N[4];         ///< basis values of the element's interpolation nodes
  };

  BoundaryMesh() = default;
  /// Builds the mesh; the pieces must close (NWT_ASSERT on gaps > 1e-9 m).
  explicit BoundaryMesh(std::vector<Piece> pieces);

  int numNodes() const { return static_cast<int>(pos_.size()); }
  int numLocations() const { return nloc_; }
  int numElements() const { return static_cast<int>(elems_.size()); }
  int numPieces() const { return static_cast<int>(pieces_.size()); }
  const Piece& piece(int k) const { return pieces_[k]; }
  /// Global index of node `local` of piece `k`.
  int node(int k, int local) const { return offset_[k] + local; }
  int pieceSize(int k) const { return static_cast<int>(pieces_[k].p.size()); }

  const Eigen::Vector2d& position(int i) const { return pos_[i]; }
  const Eigen::Vector2d& normal(int i) const { return nrm_[i]; }
  Eigen::Vector2d tangent(int i) const { return {-nrm_[i].y(), nrm_[i].x()}; }
  double curvature(int i) const { return kappa_[i]; }
  double param(int i) const { return s_[i]; }
  int pieceOf(int i) const { return pieceOf_[i]; }
  int location(int i) const { return loc_[i]; }
  bool dirichlet(int i) const { return pieces_[pieceOf_[i]].dirichlet; }
  /// Position of a location (collocation point).
  const Eigen::Vector2d& locationPosition(int L) const { return pos_[locNode_[L][0]]; }
  /// The nodes at a location (1 or 2).
  const std::vector<int>& locationNodes(int L) const { return locNode_[L]; }

  const Element& element(int e) const { return elems_[e]; }
  /// Geometry and basis at parameter s of element e.
  Point evalElement(int e, double s) const;
  /// The same at n parameters s[0..n-1] of element e (one set-up for all: the
  /// assembly's per-element rules).
  void evalElement(int e, const double* s, int n, Point* out) const;
  /// Most points evalRule() takes (and integrateProduct()'s highest order).
  static constexpr int kMaxBatch = 16;
  /// evalElement at the points s0 + x_g (s1 - s0) of the rule with abscissae
  /// x[0..n) on [0, 1] (n <= kMaxBatch): the Gauss points of element e.
  void evalRule(int e, const std::vector<double>& x, Point* out) const;
  /// Points of the standard rule, gaussLegendre(kRuleOrder), on every element.
  static constexpr int kRuleOrder = 6;
  /// evalRule(e, gaussLegendre(kRuleOrder).x, ...) of element e, evaluated once when
  /// the mesh is built: the kRuleOrder points shared by the hull loads, Green's
  /// identity and the tank's measurements (area, energies, wavemaker power).
  const Point* rulePoints(int e) const { return &rule_[static_cast<size_t>(kRuleOrder) * e]; }

  /// Derivatives of nodal values f along each piece with respect to arc length:
  /// f_s and (optionally) f_ss at every node, from a not-a-knot spline per piece.
  void tangentialDerivatives(const Eigen::VectorXd& f, Eigen::VectorXd* fs,
                             Eigen::VectorXd* fss) const;
  /// The same on the nodes of piece k only (fs, fss already of numNodes()).
  void tangentialDerivatives(int k, const Eigen::VectorXd& f, Eigen::VectorXd* fs,
                             Eigen::VectorXd* fss) const;

  /// Integral over the whole boundary of (interpolated a) * (interpolated b) ds,
  /// with an n-point Gauss rule on every element (n <= kMaxBatch). Pass b = nullptr
  /// for int a ds.
  double integrateProduct(const Eigen::VectorXd& a, const Eigen::VectorXd* b, int n = 6) const;
  /// Enclosed area [m^2] = int x n_x ds (the fluid volume per unit width).
  double area() const;
  /// int (y^2 / 2) n_y ds [m^3] = int y dA (for the potential energy).
  double firstMomentY() const;

 private:
  std::vector<Piece> pieces_;
  std::vector<int> offset_;
  std::vector<Eigen::Vector2d> pos_, nrm_;
  std::vector<double> s_, kappa_;
  std::vector<int> pieceOf_, loc_;
  std::vector<std::vector<int>> locNode_;
  int nloc_ = 0;
  std::vector<Element> elems_;
  std::vector<Point> rule_;  // kRuleOrder points per element (rulePoints)
  std::vector<CubicSpline> sx_, sy_;  // per piece (curved pieces only)
};

}  // namespace nwt::bem
