// A section's geometry for Ikeda's method and its roll damping terms (nwt/bem/roll_damping.h).
#include "nwt/bem/roll_damping.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <vector>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/quadrature.h"

namespace nwt::bem {
namespace {

/// Beam between and mean depth below `level` of the outermost convex vertices of `hull` below
/// the level (a polygon given counter-clockwise: a left turn is convex); {0, 0} without any.
std::pair<double, double> bilgeCorners(const HullSection& hull, double level) {
  const auto& v = hull.vertices_B;
  const int n = static_cast<int>(v.size());
  int left = -1, right = -1;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a = v[i] - v[(i + n - 1) % n], b = v[(i + 1) % n] - v[i];
    if (!(v[i].y() < level) || a.x() * b.y() - a.y() * b.x() <= 0.0) continue;
    if (left < 0 || v[i].x() < v[left].x()) left = i;
    if (right < 0 || v[i].x() > v[right].x()) right = i;
  }
  if (left < 0) return {0.0, 0.0};
  return {v[right].x() - v[left].x(), level - 0.5 * (v[left].y() + v[right].y())};
}

}  // namespace

RollDampingSection calcRollDampingSection(const HullSection& hull, double level, const Eigen::Vector2d& axis_B) {
  RollDampingSection s;
  s.level = level;
  s.OG = level - axis_B.y();
  const std::vector<Eigen::Vector2d> clip = hull.submergedOutline({0, 0}, 0.0, level, 4096);
  double area = 0.0, cy = 0.0, lo = std::numeric_limits<double>::infinity(), xmin = lo, xmax = -lo, ytop = -lo;
  for (const auto& p : clip) {
    lo = std::min(lo, p.y());
    ytop = std::max(ytop, p.y());
  }
  const double tol = 1e-12 * std::max(1.0, std::abs(level));
  const QuadratureRule& g = gaussLegendre(8);
  const int m = static_cast<int>(clip.size());
  for (int i = 0; i < m; ++i) {
    const Eigen::Vector2d& p = clip[i];
    const Eigen::Vector2d& q = clip[(i + 1) % m];
    const double c = p.x() * q.y() - q.x() * p.y();
    area += 0.5 * c;
    cy += (p.y() + q.y()) * c / 6.0;
    const bool pw = std::abs(p.y() - level) <= tol, qw = std::abs(q.y() - level) <= tol;
    if (pw) xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x());
    if (pw && qw) continue;  // the waterline closes the outline: not wetted
    const double len = (q - p).norm();
    s.girth += len;
    for (std::size_t k = 0; k < g.x.size(); ++k) s.mean_radius += g.w[k] * len * (p + g.x[k] * (q - p) - axis_B).norm();
  }
  if (m < 3 || !(area > 0.0) || !(xmax > xmin) || ytop < level - tol)
    throw InputError("damping", detail::cat("the section does not pierce its still waterline y_B = ", level,
                                            " m (upright, at its rest position): no roll damping can be computed"));
  s.area = area;
  s.centroid_y = cy / area;
  s.beam = xmax - xmin;
  s.draft = level - lo;
  s.sigma = area / (s.beam * s.draft);
  s.mean_radius /= s.girth;
  if (hull.shape == HullSection::Shape::Polygon) std::tie(s.corner_beam, s.corner_depth) = bilgeCorners(hull, level);
  return s;
}

IkedaRollDamping calcIkedaRollDamping(const HullSection& hull, double level, const Eigen::Vector2d& axis_B,
                                      const IkedaRollDampingOptions& o) {
  IkedaRollDamping r;
  r.section = calcRollDampingSection(hull, level, axis_B);
  const RollDampingSection& s = r.section;
  auto scoped = [](const InputError& e) { return InputError("damping." + e.key(), e.what()); };
  try {
    const std::optional<double> R =
        o.bilge_radius ? o.bilge_radius
                       : (hull.shape == HullSection::Shape::Circle ? std::optional<double>(hull.radius) : std::nullopt);
    if (R) {
      // A circle's bilge radius is its radius, at most the drafts and half-beams it has.
      const double Rb = o.bilge_radius ? *R : std::min({*R, s.draft, 0.5 * s.beam});
      r.eddy_method = "round_bilge";
      r.round_bilge = analytic::ikedaRoundBilgeEddy(s.beam, s.draft, s.sigma, Rb, s.OG);
      r.C_R = r.round_bilge->C_R;
      r.eddy_B2 = analytic::eddyQuadraticDamping(o.density, s.draft, r.C_R);
    } else {
      if (!(s.corner_depth > 0.0))
        throw InputError("corners", "the polygon has no convex vertex below its waterline (no bilge corner)");
      r.eddy_method = "barge";
      r.C_R = analytic::ikedaBargeEddy(s.corner_beam, s.corner_depth, s.OG);
      r.eddy_B2 = analytic::eddyQuadraticDamping(o.density, s.corner_depth, r.C_R);
    }
    r.friction = analytic::katoFriction(o.density, o.viscosity, s.girth, s.mean_radius, o.frequency, o.amplitude);
  } catch (const InputError& e) {
    throw scoped(e);
  }
  return r;
}

}  // namespace nwt::bem
