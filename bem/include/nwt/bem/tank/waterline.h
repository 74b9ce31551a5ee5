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

/// A waterline point closer than kVertexSnap h [-] to a polygon hull's vertex, h the
/// waterline spacing (mesh.body_spacing, else mesh.free_surface_spacing), is put at the
/// vertex (Tank::projectOnHull): the contact passing a vertex within a step (a deck edge
/// immersed, a bilge emerging) would otherwise leave a hull piece of a fraction of a
/// millimetre between them whose nodes_per_segment nodes make Phi_s on it, and the
/// contact's velocity, meaningless (measured: 2.8 m/s along a 1.2 mm piece of hull 1's deck
/// in the survival case Hs 0.14 m, Tp 1.8 s at t = 20.72 s, the run stopped 3 ms later).
/// h / 8: below the waterline elements' resolution, and under the h / 4 by which an
/// overtopping contact is put onto the deck (jet_cut.h), which stays a piece of its own.
/// Only a corner snaps (isPolygonCorner): a vertex on a straight side splits its edge but
/// the outline does not turn there, no singular flow, and the snap only moved the
/// boundary's contact up to h / 8 off the state's node, the volume and energy with it
/// (data/bilge_heave_decay.yaml: its waterline passing the side's vertices took the energy
/// balance from 8.37e-4 to 2.83e-3 of its largest, docs/validation.md).
constexpr double kVertexSnap = 0.125;

/// Whether a boundary turns from its edge `in` to the next one `out` (any lengths [m]):
/// they are not parallel, |in x out| > 1e-12 |in| |out|. A corner of a hull's polygon
/// (isPolygonCorner), and a kink of the tank bottom (a bottom point where it is not one is
/// dropped, tank_checks.cpp).
bool isKink(const Eigen::Vector2d& in, const Eigen::Vector2d& out);

/// Whether the outline turns at vertex i of the closed polygon v (isKink of its edges in
/// and out): the corners kVertexSnap acts at.
bool isPolygonCorner(const std::vector<Eigen::Vector2d>& v, int i);

/// A contact within kHeldAtEdge h [-] of its deck edge (h the waterline spacing) is at the
/// edge and held there (isAtDeckEdge, pinContactsAtDeckEdges). The after-step treatment puts
/// a contact that reached the edge exactly on it; held, it moves with the body point's
/// velocity and stays near the edge (at a step's end within 1e-14 m, measured; at the
/// integrator's intermediate states off it by the scheme's error on the body's motion). A
/// contact arriving within a step lands anywhere along its step's travel (|u| dt ~ 1 cm), so
/// that the chance of its being taken as held is about kHeldAtEdge h / (|u| dt). Measured on
/// the 600 s survival run restarted at 210 s (docs/validation.md): 1e-6 h and 1e-4 h give the
/// same run to 225 s, byte for byte; 1e-8 h (2e-10 m) drops held contacts at intermediate
/// states and stops at 217.35 s; kContactDrift h (4e-4 m) took an arriving corrector for a
/// held contact (0.37 mm off the edge) at 217.37 s.
constexpr double kHeldAtEdge = 1e-6;

/// The free-surface node pairs next to a hull contact, counted from it, whose x may come
/// out of order within a step when the surface folds along the face (Tank::isContactFold);
/// the after-step treatment cuts them (jet_cut.h).
constexpr int kContactFoldPairs = 3;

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

/// After blendContactVelocities and pinContactsAtDeckEdges: the contact (end node j of
/// free-surface segment seg, on a hull) moves with du [m/s] more than the 2x2 system's
/// velocity, which satisfies the surface's kinematic condition n_fs . u = Phi_n there; the
/// area [m^2/s] that du sweeps beyond the flux, dA = (dA/dp_0) . du (the gradient of the
/// boundary's spline area, calcSplineMoments, at the contact), is given back through the
/// next K = kContactFoldPairs surface nodes (the contact's neighbourhood of Tank::isContactFold),
/// each moved by the same normal velocity V_n = -dA / sum_k (dA/dp_k) . n_k, with
/// DPhi/Dt += V_n Phi_n (the node moving with u + V_n n). Without it the blend lost volume
/// wherever a layer on a deck met it at a thin wedge (-1.2e-5 m^2 a step in the green-water
/// test's prescribed roll, docs/validation.md "Known fault").
void compensateContactSweep(const FreeSurfaceState& s, TankEvaluation& ev, int seg, int j, const Eigen::Vector2d& du);

/// After blendContactVelocities: a free-surface end node at its hull's deck edge on that
/// side (a polygon's; the node's own position in the state within kHeldAtEdge h of the
/// edge, isAtDeckEdge, h [m] the waterline spacing) is held at the edge, moving with the body, while the
/// water there does not fall away from it ((u - v) . t_down <= 0, u the fluid's velocity at
/// the node, v the body's at the edge, t_down the face's direction down from the edge): the
/// contact line pinned at a sharp edge (Gibbs' inequality: an edge holds a contact line over
/// a range of angles, Oliver, Huh & Mason 1977), the free surface leaving it at whatever
/// angle the flow gives (Zhao, Faltinsen & Aarsnes 1996 let the surface separate from a
/// knuckle in water entry, tangentially; here the angle is not imposed). The node's
/// Dx/Dt = v and DPhi/Dt = Phi_t + v . grad Phi = -g y - |u|^2 / 2 + v . u. Sliding with u
/// instead, the contact ran up the face's extension above the edge while the boundary kept
/// it at the vertex, with DPhi/Dt = -g y + |u|^2 / 2 feeding its own growth: 7 m/s, then
/// 26 m/s within one step at hull 1's inboard deck edge in the survival case Hs 0.14 m,
/// Tp 1.8 s at t = 28.28 s. The water goes over the edge in the after-step treatment
/// (jet_cut.h: once the surface next to the pinned contact rises above the deck level).
/// A contact that reaches the edge within a step is not held in that step's evaluations,
/// though the boundary has it at the edge (Tank::projectOnHull); the after-step treatment
/// puts it on the edge, and the hold starts with the next step, after the integrator's
/// restart: a right-hand side that changes inside a step of a multistep method spoils the
/// step (Gear & Osterby 1984, ACM TOMS 10, 23-44: locate the change, restart there).
/// Held from the step's predictor on, the contact arriving at hull 1's weather deck edge in
/// the 600 s survival run (Hs 0.11 m, Tp 1.4 s) at t = 217.37 s had the pinned DPhi/Dt
/// (-|u|^2 / 2 with the corner's |u| = 3.8 m/s) in its corrector, which put it 7.6 mm below
/// the edge, sliding, with its Phi 0.015 m^2/s under its neighbour's: it ran down the face at
/// 1.7 m/s, then 6.7 m/s, and the nodes crossed at 217.383 s (docs/validation.md).
/// u_fs (the fluid's velocity) is left as it is.
void pinContactsAtDeckEdges(const std::vector<HullSection>& hulls, double h, const FreeSurfaceState& s,
                            TankEvaluation& ev);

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
  /// closest(q), but a vertex when the closest point lies within tol [m] of it: the
  /// waterline point the boundary has (Tank::projectOnHull with tol = kVertexSnap h).
  Foot snapped(const Eigen::Vector2d& q, double tol) const;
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

/// Whether the point p_B [m] (in B) is at the deck edge on `side` (HullOutline::deckEdge) of
/// an outline with a deck: within kHeldAtEdge h of it, h [m] the waterline spacing. A contact there is held (pinContactsAtDeckEdges).
bool isAtDeckEdge(const HullOutline& O, const Eigen::Vector2d& p_B, int side, double h);

}  // namespace nwt::bem
