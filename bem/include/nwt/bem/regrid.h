// Free-surface regridding: the mixed Eulerian-Lagrangian nodes are fluid particles,
// which drift (Stokes drift, crowding at the hulls) until neighbours cross. A regrid
// redistributes each free-surface segment's nodes along the segment's cubic splines
// (CubicSpline: x(c), y(c) over the chord length c, Phi(s) over the arc length) so that their
// arc-length spacing follows the initial layout's law again (gradedNodes), keeping
// the node count and the two end nodes (on the walls, the wavemaker and the hulls'
// waterlines). Design and cost: docs/architecture.md, "Regridding".
#pragma once

#include <Eigen/Core>
#include <vector>

#include "nwt/bem/tank_options.h"

namespace nwt::bem {

struct FreeSurfaceState;

/// Node positions from a to b (ends included, a < b, in any length unit [m]) at equal
/// steps of the node coordinate N(x) = int_a^x dx' / h(x'), with the spacing law
///   h(x) = body_spacing + (free_surface_spacing - body_spacing) min(d(x) / body_transition, 1),
/// d(x) the distance to the nearest end that sits at a body (bodyAtA, bodyAtB); uniform
/// when mesh.body_spacing = 0 or no end is at a body. N is tabulated by the midpoint
/// rule on 4096 intervals. `n` > 0: exactly n nodes (n >= 2); n = 0: as many as the
/// law gives, ceil(N(b)) + 1, but at least `minNodes`. This is the initial layout
/// (Tank::initialState) and the target of a regrid.
std::vector<double> gradedNodes(double a, double b, bool bodyAtA, bool bodyAtB, const MeshOptions& mesh,
                                int minNodes, int n = 0);

/// Arc length [m] at every node of free-surface segment g of `s`, from its first node,
/// along the cubic splines x(c), y(c) over the chord length c (8-point Gauss-Legendre
/// per interval).
std::vector<double> segmentArcLength(const FreeSurfaceState& s, int g);

/// Drift of segment g's spacing from its target [-]: max over the intervals of
/// max(r, 1/r), r = (arc-length spacing) / (the spacing gradedNodes gives for the same
/// node count over the same arc length). 1 on the target layout.
double spacingDrift(const FreeSurfaceState& s, int g, const MeshOptions& mesh);

/// Where a regrid put the new nodes of each segment it regridded, in the old nodes'
/// chord-length parameter: so that a vector of per-node values of the old nodes (the
/// integrator's history of their velocities) can be carried to the new ones. The nodes
/// are fluid particles, so a new node is the particle of the old labels at c*, and its
/// velocity at an earlier step is the old nodes' velocities interpolated at c*.
struct RegridMap {
  struct Segment {
    int offset = 0;             ///< first node of the segment in the state
    std::vector<double> c, cn;  ///< the old nodes' chord parameter [m] and the new nodes' c* [m]
  };
  std::vector<Segment> segments;
  int size = 0;  ///< nodes of the whole surface (FreeSurfaceState::size)
  bool empty() const { return segments.empty(); }
  /// Carries `v`, laid out like FreeSurfaceState::pack() ([x; y; phi] of the old nodes,
  /// 3 size values), to the new nodes: on each regridded segment the interior entries
  /// of each third become the cubic spline over the old c at the new c* (O(h^4), as the
  /// regrid itself); the end nodes and the other segments keep theirs bit for bit. Values
  /// after the 3 size node values (FreeSurfaceState::paddle, the active absorber's states:
  /// not per node) are left as they are.
  void apply(Eigen::Ref<Eigen::VectorXd> v) const;
};

/// Redistributes the interior nodes of segment g along its splines to the arc-length
/// positions s* of gradedNodes (same count, ends kept bit for bit): x, y are the
/// splines x(c), y(c) at the chord parameter c where the arc length s(c) = s* (Newton
/// on s(c), safeguarded by bisection, to 1e-13 of the arc length), Phi the cubic spline
/// Phi(s) over the nodes' arc lengths at s*. Error O(h^4) in both (test_regrid).
/// The end nodes of the segments next to a body count as at a body (grading).
/// Returns the segment's entry of the RegridMap (the old c and the new nodes' c*).
RegridMap::Segment regridSegment(FreeSurfaceState& s, int g, const MeshOptions& mesh);

/// True when mesh.regrid_every or mesh.regrid_ratio turns regridding on.
inline bool regridEnabled(const MeshOptions& mesh) { return mesh.regrid_every > 0 || mesh.regrid_ratio > 0.0; }

/// The regrid schedule after step number `steps` (>= 1): a check is due every
/// mesh.regrid_every steps (every step when regrid_every = 0 and regrid_ratio > 0;
/// never when both are 0). At a check every segment is regridded when regrid_ratio = 0,
/// else only the segments whose spacingDrift exceeds regrid_ratio. Depends only on
/// `steps` and `s`, so restarts repeat it. A surface with non-finite values or crossed
/// nodes is left alone (the next Tank::evaluate throws RunError with the place).
/// Returns the number of segments regridded; with `map`, fills it (RegridMap) for them.
int regridIfDue(long steps, FreeSurfaceState& s, const MeshOptions& mesh, RegridMap* map = nullptr);

}  // namespace nwt::bem
