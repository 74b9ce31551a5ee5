#pragma once
// The free surface's smoothing filter (mesh.smoothing_every, smoothing_points,
// smoothing_taper): the binomial high-order filters of which Longuet-Higgins &
// Cokelet's 5-point filter (1976) is the first, applied along each free-surface
// segment by node index.
#include <Eigen/Core>
#include <vector>

namespace nwt::bem {

/// The filter of 2p + 1 points, p = (points - 1) / 2 in 2..6 (points 5, 7, .., 13):
///   f_j <- f_j - (-1)^p (delta^{2p} f)_j / 4^p,  delta^2 f_j = f_{j-1} - 2 f_j + f_{j+1},
/// with the response R(theta) = 1 - sin^{2p}(theta / 2) to a wave of theta = k h radians
/// a node: 0 for the two-node wave (theta = pi), 1 - (theta / 2)^{2p} + O(theta^{2p+2})
/// for a long one. points = 5: (-f_{j-2} + 4 f_{j-1} + 10 f_j + 4 f_{j+1} - f_{j+2}) / 16.
/// Its sum over the nodes it acts on changes only by boundary terms, so a wave that
/// vanishes within p + 1 nodes of both ends keeps its sum (its volume on a uniform grid).
struct SurfaceFilter {
  int points = 5;  ///< [nodes] 2p + 1 (mesh.smoothing_points)
  /// [nodes] mesh.smoothing_taper: T > 0 scales the filter's change of node j by
  /// min(1, d / T), d the nodes between j and the nearer segment end at a hull (an end
  /// at the paddle or a wall is not tapered); 0 = full strength up to the stencil's reach.
  int taper = 0;
  /// [nodes] mesh.smoothing_contact_nodes: N > 0 blends the filter, at a node d < N nodes
  /// from a hull's contact, to the 5-point one: F = (d / N) F_points + (1 - d / N) F_5
  /// (the 5-point alone within p nodes, where the wide stencil does not reach); 0 = none.
  int contact_nodes = 0;

  /// R(theta) [-] for theta [rad] in [0, pi].
  double response(double theta) const;
  /// Filters f (the nodes of `segments` in order, segment g running from body g - 1's
  /// contact to body g's, the first from the paddle and the last to the far wall): nodes
  /// j = p .. n - 1 - p of each segment of n >= 2p + 3 nodes (from 2 nodes of a hull's
  /// contact with contact_nodes > 0); the others are left.
  void apply(Eigen::Ref<Eigen::VectorXd> f, const std::vector<int>& segments) const;
};

}  // namespace nwt::bem
