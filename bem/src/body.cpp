#include "nwt/bem/body.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"

namespace nwt::bem {

Eigen::Vector2d BodyState::toWorld(const Eigen::Vector2d& p_B) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return p_WB + Eigen::Vector2d(c * p_B.x() - s * p_B.y(), s * p_B.x() + c * p_B.y());
}

Eigen::Vector2d BodyState::toBody(const Eigen::Vector2d& r_W) const {
  const double c = std::cos(theta), s = std::sin(theta);
  const Eigen::Vector2d d = r_W - p_WB;
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

HullSection HullSection::circle(double radius, int nodes, Eigen::Vector2d center_B) {
  if (!(radius > 0.0)) throw InputError("radius", detail::cat("radius = ", radius, " m: must be > 0"));
  HullSection h;
  h.shape = Shape::Circle;
  h.radius = radius;
  h.center_B = center_B;
  h.nodes_per_segment = nodes;
  return h;
}

double HullSection::nodeFraction(int j, int n, bool gradeStart, bool gradeEnd) const {
  NWT_ASSERT(n >= 2 && j >= 0 && j < n, "node index on a segment");
  const double u = j / (n - 1.0), q = node_grading;
  if (j == 0 || j == n - 1 || q == 1.0) return u;
  if (gradeStart && gradeEnd) {
    const double a = std::pow(u, q), b = std::pow(1.0 - u, q);
    return a / (a + b);
  }
  if (gradeStart) return std::pow(u, q);
  if (gradeEnd) return 1.0 - std::pow(1.0 - u, q);
  return u;
}

HullSection HullSection::polygon(std::vector<Eigen::Vector2d> vertices_B, int nodes_per_segment) {
  HullSection h;
  h.shape = Shape::Polygon;
  h.vertices_B = std::move(vertices_B);
  h.nodes_per_segment = nodes_per_segment;
  const int n = static_cast<int>(h.vertices_B.size());
  if (n < 3) throw InputError("vertices", detail::cat("a hull polygon needs >= 3 vertices, got ", n));
  double a2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const auto& p = h.vertices_B[i];
    const auto& q = h.vertices_B[(i + 1) % n];
    a2 += p.x() * q.y() - q.x() * p.y();
  }
  if (!(a2 > 0.0))
    throw InputError("vertices", detail::cat("hull polygon area ", a2 / 2, " m^2: the vertices must run counter-clockwise"));
  // self-intersection: no two non-adjacent edges may cross
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  for (int i = 0; i < n; ++i)
    for (int j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      const auto &p = h.vertices_B[i], &p2 = h.vertices_B[(i + 1) % n];
      const auto &q = h.vertices_B[j], &q2 = h.vertices_B[(j + 1) % n];
      const double d1 = cross(p2 - p, q - p), d2 = cross(p2 - p, q2 - p);
      const double d3 = cross(q2 - q, p - q), d4 = cross(q2 - q, p2 - q);
      if (d1 * d2 < 0.0 && d3 * d4 < 0.0)
        throw InputError("vertices", detail::cat("hull polygon edges ", i, " and ", j, " intersect"));
    }
  return h;
}

double HullSection::contourCoordinate(const Eigen::Vector2d& p) const {
  if (shape == Shape::Circle) {
    double a = std::atan2(p.y() - center_B.y(), p.x() - center_B.x());
    if (a > M_PI / 2) a -= 2.0 * M_PI;  // cut at the top: continuous over the lower half
    return (M_PI / 2 - a) * radius;     // counter-clockwise from the top... measured clockwise
  }
  const int n = static_cast<int>(vertices_B.size());
  int top = 0;
  for (int i = 1; i < n; ++i)
    if (vertices_B[i].y() > vertices_B[top].y()) top = i;
  double best = INFINITY, s = 0.0, at = 0.0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector2d& a = vertices_B[(top + k) % n];
    const Eigen::Vector2d& b = vertices_B[(top + k + 1) % n];
    const double len = (b - a).norm();
    const double u = std::clamp((p - a).dot(b - a) / (len * len), 0.0, 1.0);
    const double d = (a + u * (b - a) - p).norm();
    if (d < best) best = d, at = s + u * len;
    s += len;
  }
  return at;
}

double HullSection::distanceOutside(const Eigen::Vector2d& p) const {
  if (shape == Shape::Circle) return std::max(0.0, (p - center_B).norm() - radius);
  const int n = static_cast<int>(vertices_B.size());
  bool inside = false;  // even-odd rule: crossings of the ray from p towards +x
  double best = INFINITY;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = vertices_B[i];
    const Eigen::Vector2d& b = vertices_B[(i + 1) % n];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      inside = !inside;
    const double len2 = (b - a).squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (a + u * (b - a) - p).norm());
  }
  return inside ? 0.0 : best;
}

double HullSection::attachmentTolerance() const {
  if (shape == Shape::Circle) return 0.25 * 2.0 * radius;
  if (vertices_B.empty()) return 0.0;
  Eigen::Vector2d lo = vertices_B.front(), hi = lo;
  for (const auto& v : vertices_B) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  return 0.25 * (hi - lo).maxCoeff();
}

std::string HullSection::label(int k) const {
  return name.empty() ? detail::cat("body ", k) : detail::cat("body `", name, "`");
}

void HullSection::requireAttachment(const Eigen::Vector2d& p_B, const std::string& who, const std::string& key,
                                    const std::string& unnamed) const {
  const double d = distanceOutside(p_B), tol = attachmentTolerance();
  if (!(d <= tol))
    throw InputError(key, detail::cat(who, " = [", p_B.x(), ", ", p_B.y(), "] m is ", d, " m outside the section of ",
                                      name.empty() ? unnamed : detail::cat("body `", name, "`"), " (in its frame; at most ",
                                      tol, " m, a quarter of its size): move it onto the hull"));
}

std::vector<Eigen::Vector2d> HullSection::submergedOutline(const Eigen::Vector2d& p_WB, double theta, double level,
                                                         int circle_vertices) const {
  BodyState b;
  b.p_WB = p_WB;
  b.theta = theta;
  std::vector<Eigen::Vector2d> poly;
  if (shape == Shape::Circle) {
    for (int i = 0; i < circle_vertices; ++i) {
      const double a = 2.0 * M_PI * i / circle_vertices;
      poly.push_back(b.toWorld(center_B + radius * Eigen::Vector2d(std::cos(a), std::sin(a))));
    }
  } else {
    for (const auto& v : vertices_B) poly.push_back(b.toWorld(v));
  }
  // Clip the polygon to y <= level (Sutherland-Hodgman against one half-plane).
  std::vector<Eigen::Vector2d> clip;
  const int n = static_cast<int>(poly.size());
  for (int i = 0; i < n; ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % n];
    const bool pin = p.y() <= level, qin = q.y() <= level;
    if (pin) clip.push_back(p);
    if (pin != qin) clip.push_back(p + (q - p) * ((level - p.y()) / (q.y() - p.y())));
  }
  return clip;
}

void HullSection::calcSubmerged(const Eigen::Vector2d& p_WB, double theta, double level, double& area,
                                Eigen::Vector2d& centroid_W) const {
  const std::vector<Eigen::Vector2d> clip = submergedOutline(p_WB, theta, level);
  area = 0.0;
  centroid_W.setZero();
  const int m = static_cast<int>(clip.size());
  for (int i = 0; i < m; ++i) {
    const auto& p = clip[i];
    const auto& q = clip[(i + 1) % m];
    const double c = p.x() * q.y() - q.x() * p.y();
    area += 0.5 * c;
    centroid_W += (p + q) * c / 6.0;
  }
  if (area > 0.0) centroid_W /= area;
}

}  // namespace nwt::bem
