// The contact of the free surface with a hull (or a wall) under large relative
// motion: the velocity of the free-surface end node that slides on it, and the
// hull's exact outline in its body frame (closest point, inside test, the first
// crossing of a segment, the deck edges), which the after-step treatment of the
// waterlines (jet_cut.h) works on. Design: docs/architecture.md, "The waterline".
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "nwt/bem/detail/isa_check.h"
#include <vector>

#include "nwt/bem/geometry/body.h"

namespace nwt::bem {

struct FreeSurfaceState;
struct TankEvaluation;

/// Below this sine of the fluid's wedge angle at a contact, |n_w x n_fs|, the contact
/// velocity is the hull side's alone (calcContactVelocity); above kContactBlendHigh
/// the 2x2 system's alone; a quintic smoothstep in between. sin 10 deg, sin 25 deg.
constexpr double kContactBlendLow = 0.17364817766693033;
constexpr double kContactBlendHigh = 0.42261826174069944;

/// |n_w x n_fs| [-]: the sine of the wedge angle between a wall and the free surface at
/// their double node, from the two nodes' unit normals.
inline double contactSine(const Eigen::Vector2d& n_w, const Eigen::Vector2d& n_fs) {
  return std::abs(n_w.x() * n_fs.y() - n_w.y() * n_fs.x());
}

/// The velocity [m/s] of a free-surface end node that slides on a wall or hull.
///
/// Two estimates of the fluid velocity u at the double node:
///  - the 2x2 system n_w . u = Phi_n(wall node), n_fs . u = Phi_n(surface node), with
///    n_w, n_fs the normals of the two nodes (out of the fluid): the seed's, exact in
///    the limit but singular as the wedge angle alpha between the surface and the wall
///    goes to 0 (a thin run-up film) or to pi (an air wedge under a flat bottom), where
///    its along-wall component is (...) / sin(alpha);
///  - the wall side's own u = Phi_s(wall node) t_w + Phi_n(wall node) n_w, with t_w the
///    wall piece's tangent and Phi_s the derivative of Phi along it: well posed at any
///    angle (the "contact moved with the fluid velocity along the hull").
/// Returns w u_2x2 + (1 - w) u_wall with w = S((sin alpha - kContactBlendLow) /
/// (kContactBlendHigh - kContactBlendLow)), S the quintic smoothstep, sin alpha =
/// |n_w x n_fs| (contactSine). For sin alpha >= kContactBlendHigh it is the 2x2 solution
/// (Tank::evaluate computes that one itself, as before, and calls this below it only).
Eigen::Vector2d calcContactVelocity(const Eigen::Vector2d& n_w, const Eigen::Vector2d& t_w, double phin_w,
                                    double phis_w, const Eigen::Vector2d& n_fs, double phin_fs);

/// After Tank::evaluate's state derivative (the 2x2 system at every segment end): at each
/// free-surface end node on a hull (not the wavemaker's or the far wall's contact, which
/// keep the 2x2 system: a tank without bodies is unchanged) whose contactSine is below
/// kContactBlendHigh, the velocity
/// becomes calcContactVelocity's and the derivative of x, y and Phi (Dx/Dt = u,
/// Dy/Dt = v - ..., DPhi/Dt = ... + |u|^2 / 2 - ...) follows the change of u; other nodes
/// are left bit for bit.
void blendContactVelocities(const FreeSurfaceState& s, TankEvaluation& ev);

/// A hull section's exact outline in its body frame B [m]: the polygon's edges or the
/// circle, with a contour coordinate s [m], the arc length counter-clockwise from
/// vertex 0 (polygon) or from the point at angle 0 (circle), in [0, length()).
class HullOutline {
 public:
  explicit HullOutline(const HullSection& hull);

  /// The closest point of the outline to q (in B).
  struct Foot {
    Eigen::Vector2d p{0, 0};  ///< the point [m]
    double s = 0;             ///< its contour coordinate [m]
    double dist = 0;          ///< |q - p| [m]
  };
  Foot closest(const Eigen::Vector2d& q) const;
  /// Whether q lies strictly inside the section (even-odd rule; circle: |q - c| < r).
  bool inside(const Eigen::Vector2d& q) const;
  /// The crossing of the segment a -> b with the outline nearest to a: its fraction u
  /// in [0, 1] along the segment and its contour coordinate s. False when none.
  bool firstCrossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double& u, double& s) const;
  /// The point at contour coordinate s [m] (any real s, taken modulo length()).
  Eigen::Vector2d at(double s) const;
  double length() const { return length_; }
  /// The outline from contour coordinate s0 to s1 [m] going counter-clockwise (dir = +1)
  /// or clockwise (dir = -1): the two end points and the polygon vertices between
  /// (a circle: points 2 degrees apart).
  std::vector<Eigen::Vector2d> path(double s0, double s1, int dir) const;
  /// The deck edge on side `side` (+1: the right, x+, -1: the left): the end of the
  /// section's top (the vertices at its highest y in B, within 1e-9 of its size) with the
  /// largest x (right) or the smallest (left); a circle's top point on both sides.
  /// Its contour coordinate [m].
  double deckEdge(int side) const { return side > 0 ? deckRight_ : deckLeft_; }
  /// The top's y in B [m].
  double deckLevel() const { return top_; }
  /// Whether the contour coordinate s lies on the deck: strictly inside the arc from
  /// the right deck edge counter-clockwise to the left one (empty for a single top point).
  bool onDeck(double s) const;
  /// The deck's length [m]: the arc from the right deck edge counter-clockwise to the left
  /// one (0 for a single top point, a circle's).
  double deckSpan() const;
  /// The signed arc from a to b [m] along the shorter way (counter-clockwise positive).
  double arcBetween(double a, double b) const;

 private:
  bool circle_ = false;
  Eigen::Vector2d c_{0, 0};
  double r_ = 0;
  std::vector<Eigen::Vector2d> v_;  // polygon vertices (counter-clockwise)
  std::vector<double> s_;           // contour coordinate of each vertex
  double length_ = 0, top_ = 0, deckRight_ = 0, deckLeft_ = 0;
};

}  // namespace nwt::bem
