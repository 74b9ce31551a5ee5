// Rigid bodies in the tank (bem side): hull sections and their motion.
//
// Frames: each body has a frame B; p_WB is the position of B's origin in the tank
// frame W and theta the rotation of B relative to W (counter-clockwise positive,
// about z). Hull geometry is given in B. Body loads are reported at B's origin,
// expressed in W: [fx, fy, mz] (N/m, N/m, N m/m), per unit width of the tank.
#pragma once

#include <Eigen/Core>

#include "nwt/bem/detail/isa_check.h"
#include <string>
#include <vector>

namespace nwt::bem {

/// A hull cross-section in its body frame B.
struct HullSection {
  enum class Shape { Polygon, Circle };
  Shape shape = Shape::Polygon;
  /// The hull's name in messages (the scenario's `bodies.#.name`); empty: "body k".
  std::string name;
  /// Polygon vertices in B [m], counter-clockwise, not repeated at the end (>= 3).
  std::vector<Eigen::Vector2d> vertices_B;
  Eigen::Vector2d center_B{0, 0};  ///< circle centre in B [m]
  double radius = 0.0;             ///< circle radius [m]
  /// Nodes on each wetted polygon segment (ends included), or on the wetted arc of
  /// a circle. >= 4.
  int nodes_per_segment = 9;
  /// Polygon hulls: exponent q [-] of the node spacing on each wetted segment, graded
  /// toward its hull vertices, where Phi ~ r^(pi/beta) is not smooth (beta the fluid
  /// angle: at a convex vertex the velocity is singular, at a concave one its
  /// derivative); the waterline ends are not graded. With u = j / (n - 1), node j of n
  /// sits at the fraction
  ///   s = u^q / (u^q + (1 - u)^q)   between two vertices,
  ///   s = 1 - (1 - u)^q             from a waterline point to a vertex (mirrored the other way).
  /// 1 = uniform. Tank throws InputError outside [1, kMaxNodeGrading], or for q != 1 on a circle.
  double node_grading = 1.0;
  static constexpr double kMaxNodeGrading = 3.0;
  /// What the after-step treatment of the waterlines (jet_cut.h) does when the water
  /// climbs over this hull's deck edge or a thin run-up jet forms on one of its faces:
  /// Cut: cut it off, count the volume removed (an Overtopping or JetCut event) and go on;
  /// Stop: stop the run (RunError naming the event).
  enum class GreenWater { Cut, Stop };
  GreenWater green_water = GreenWater::Cut;
  /// The wedge angle [rad] between the free surface and a face below which a run-up film
  /// thinner than the waterline spacing is a jet to cut (jet_cut.h); in (0, pi/4].
  double jet_angle = 30.0 * 3.14159265358979323846 / 180.0;
  /// The fraction s in [0, 1] of node j of n along a segment (node_grading above);
  /// gradeStart / gradeEnd: whether the segment's start / end is a hull vertex.
  double nodeFraction(int j, int n, bool gradeStart, bool gradeEnd) const;

  static HullSection circle(double radius, int nodes, Eigen::Vector2d center_B = {0, 0});
  /// A coordinate along the hull contour [m] of the point p_B (in B) on it: arc length
  /// counter-clockwise from the top-most vertex (polygon) or from the top of the circle,
  /// so that it is continuous over the wetted part. Material: fixed to the hull.
  double contourCoordinate(const Eigen::Vector2d& p_B) const;
  static HullSection polygon(std::vector<Eigen::Vector2d> vertices_B, int nodes_per_segment);

  /// Distance [m] from the point p_B (in B) to the section: 0 on or inside its outline
  /// (polygon or circle), else the distance to the nearest point of the outline.
  double distanceOutside(const Eigen::Vector2d& p_B) const;
  /// How far [m] outside the outline a beam or another body may be attached (a deck
  /// pillar, a bracket): a quarter of the section's size, the larger side of its
  /// bounding box (for a circle, its diameter). The seed's hull (0.6 m x 0.692 m): 0.173 m.
  double attachmentTolerance() const;
  /// "body `name`" or, unnamed, "body k".
  std::string label(int k) const;
  /// Throws InputError(key) when p_B (in B) is more than attachmentTolerance() outside the
  /// outline: "<who> = [x, y] m is d m outside the section of body `name` (in its frame; at
  /// most tol m, a quarter of its size): move it onto the hull". `unnamed` labels a section
  /// without a name (e.g. "body A").
  void requireAttachment(const Eigen::Vector2d& p_B, const std::string& who, const std::string& key,
                         const std::string& unnamed) const;
  /// Area [m^2] and centroid in B of the part of the section below y_W = level for a
  /// pose (p_WB, theta); for hydrostatics and initial equilibrium.
  void calcSubmerged(const Eigen::Vector2d& p_WB, double theta, double level, double& area,
                     Eigen::Vector2d& centroid_W) const;
  /// The part of the section below y_W = level for a pose (p_WB, theta), as a polygon in W
  /// (counter-clockwise; its edges on the level close it), the outline clipped to the
  /// half-plane y <= level. A circle is the regular polygon of `circle_vertices` vertices.
  /// Empty when the section is above the level.
  std::vector<Eigen::Vector2d> submergedOutline(const Eigen::Vector2d& p_WB, double theta, double level,
                                                int circle_vertices = 720) const;
};

/// Phi on the wetted surface of every body at one time, by contour coordinate (for the
/// seed's backward-differenced dPhi/dt).
struct BodySurfacePhi {
  double t = 0.0;                                       ///< [s]
  std::vector<std::vector<std::pair<double, double>>> s_phi;  ///< per body: (coordinate [m], Phi [m^2/s]), sorted
};

/// Pose and velocity of a body frame B in W at one instant.
struct BodyState {
  Eigen::Vector2d p_WB{0, 0};  ///< [m]
  double theta = 0.0;          ///< [rad]
  Eigen::Vector2d v_WB{0, 0};  ///< velocity of B's origin [m/s]
  double omega = 0.0;          ///< angular velocity [rad/s]
  /// Position in W of a point given in B.
  Eigen::Vector2d toWorld(const Eigen::Vector2d& p_B) const;
  /// Position in B of a point given in W (inverse of toWorld).
  Eigen::Vector2d toBody(const Eigen::Vector2d& r_W) const;
  /// Velocity in W of the body point at position r_W.
  Eigen::Vector2d velocityAt(const Eigen::Vector2d& r_W) const {
    const Eigen::Vector2d d = r_W - p_WB;
    return v_WB + omega * Eigen::Vector2d(-d.y(), d.x());
  }
};

/// Hydrodynamic loads of all bodies at one evaluation, with the exact added mass:
/// the load on body k is  F0_k - sum_j Ma_kj a_j,  a_j = [a_x, a_y, alpha] of body
/// j's origin B in W ([m/s^2, m/s^2, rad/s^2]); loads [fx, fy, mz] at B in W.
struct BodyLoads {
  Eigen::VectorXd F0;  ///< 3 nb: pressure load at zero body acceleration [N/m, N/m, N m/m]
  Eigen::MatrixXd Ma;  ///< 3 nb x 3 nb added-mass matrix [kg/m, kg m/m, kg m^2/m]
};

}  // namespace nwt::bem
