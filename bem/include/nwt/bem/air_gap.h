// The air gap: the least vertical clearance between the free surface and a wet deck's
// underside (a multihull's cross-structure), where it occurs and how fast the two
// close there, from the free surface's cubic splines and the surface velocities of an
// evaluation (docs/scenario.md, "Air gap and wet-deck contact"). Geometry only: the
// deck is not a boundary of the tank, the water passes through it.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "nwt/bem/tank.h"

namespace nwt::bem {

/// A straight material line of a rigid body (a beam link, its underside), tank frame W:
/// its end points p0, p1 [m] and their velocities v0, v1 [m/s]. A rigid body's velocity
/// field is affine, so the point p0 + s (p1 - p0) moves at v0 + s (v1 - v0), s in [0, 1].
struct RigidPiece {
  Eigen::Vector2d p0{0, 0}, p1{0, 0}, v0{0, 0}, v1{0, 0};
};

/// The underside of a chain of pieces (a beam's links, each along its axis): every
/// piece moved by `offset` [m] along its normal n, the unit normal with n_y >= 0
/// pointing away from the underside, to q = p - offset n, and the moved points' velocities
/// those of the same rigid body, v_q = v_p + w e_z x (q - p), w = ((p1 - p0) x (v1 - v0)) /
/// |p1 - p0|^2 [rad/s]. offset = 0 returns the pieces as they are. Throws InputError
/// (key "wet_deck.offset") for a non-finite offset; aborts (NWT_ASSERT) on a piece of
/// zero length.
std::vector<RigidPiece> calcUnderside(const std::vector<RigidPiece>& axes, double offset);

/// The air gap of one deck at one time.
struct AirGap {
  /// min over the surface points (X, Y) under the deck of y_d(X) - Y [m], y_d(X) the
  /// deck's lowest height above X; NaN when no free-surface point lies under the deck.
  double clearance = NAN;
  double x = NAN;         ///< X where the least clearance is [m]
  /// eta_t - y_d,t at x [m/s]: the rates of the surface and of the deck at fixed x,
  /// eta_t = y_t - x_t Y'(c) / X'(c) from the nodes' velocities (x_t, y_t) on the
  /// surface's spline, y_d,t = v_y - v_x (dy/dx) of the deck's piece; positive when the
  /// surface and the deck close. At an interior minimum it is -d(clearance)/dt.
  double velocity = NAN;
  /// The length along x [m] of the surface under the deck with a clearance <= 0 (0 when none).
  double wetted = 0.0;
};

/// The air gap between `deck`, a chain of pieces (consecutive pieces joined by a straight
/// piece where their ends differ), and the free-surface segments first..last of `s` (the
/// segments between two hulls: segment k lies between body k-1 and body k). Each segment
/// is the tank's parametric cubic spline X(c), Y(c) over the chord length c of its nodes
/// (as in Tank::calcElevation), its nodes' velocities (the first 2 s.size() values of `dstate`,
/// Tank::evaluate's d/dt of FreeSurfaceState::pack()) splined over the same c. The
/// clearance is sampled at 8 points per spline interval and its least sample refined by
/// golden-section search to 1e-12 of the segment's chord; the wetted length's ends are
/// refined by bisection. Aborts (NWT_ASSERT) when dstate does not fit s or a segment
/// index is out of range.
AirGap calcAirGap(const FreeSurfaceState& s, const Eigen::VectorXd& dstate, int first, int last,
                  const std::vector<RigidPiece>& deck);

}  // namespace nwt::bem
