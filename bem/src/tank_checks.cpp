// Tank: the option checks (the constructor) and the bottom profile's corners.
#include "nwt/bem/tank.h"

#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bem/detail/str.h"

namespace nwt::bem {

namespace {

void requirePositive(double v, const char* key, const char* unit) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError(key, detail::cat(key, " = ", v, " ", unit, ": must be > 0"));
}

/// A spacing [m] must give at most MeshOptions::kMaxNodesPerLine nodes along `length` [m]
/// (else the node count overflows an int and the matrix any memory).
void requireNodeCount(double spacing, const char* key, double length, const char* of) {
  if (!(length / spacing <= MeshOptions::kMaxNodesPerLine))
    throw InputError(key, detail::cat(key, " = ", spacing, " m: gives ", length / spacing, " nodes along ", of, " = ",
                                      length, " m, at most ", MeshOptions::kMaxNodesPerLine, " allowed"));
}

std::string pointText(const BottomPoint& b) { return detail::cat("[", b.x, ", ", b.depth, "] m"); }

/// The bottom rules that involve the wavemaker and the initial surface (see
/// TankGeometryOptions::bottom); `c` = bottomCorners(o.tank).
void checkBottomUse(const TankOptions& o, const std::vector<Eigen::Vector2d>& c) {
  const auto& B = o.tank.bottom;
  const double h = o.tank.depth;
  const auto& w = o.wavemaker;
  if (w.type == WavemakerType::Piston && o.tank.bottom.size() > 0) {
    if (c[1].y() != c[0].y())
      throw InputError("tank.bottom.1", detail::cat("tank.bottom.1 = ", pointText(B[1]),
                                                    ": with a piston the first piece must be level (depth = tank.depth = ",
                                                    h, " m): the piston's foot slides along it"));
    if (!(c[1].x() > w.amplitude + o.mesh.bottom_spacing))
      throw InputError("tank.bottom", detail::cat("tank.bottom: the first kink (x = ", c[1].x(),
                                                  " m) must lie beyond the piston's reach, wavemaker.amplitude + "
                                                  "mesh.bottom_spacing = ", w.amplitude + o.mesh.bottom_spacing, " m"));
  }
  if (o.initial.type != InitialSurface::Still && c.size() > 2)
    throw InputError("tank.bottom", "tank.bottom: initial.type standing_wave and solitary_wave assume a flat bottom; "
                                    "give a flat profile (all depths equal) or initial.type: still");
}

}  // namespace

std::vector<Eigen::Vector2d> bottomCorners(const TankGeometryOptions& tank) {
  const double L = tank.length, h = tank.depth;
  const auto& B = tank.bottom;
  if (B.empty()) return {{0.0, -h}, {L, -h}};
  if (B.size() < 2)
    throw InputError("tank.bottom", detail::cat("tank.bottom has ", B.size(),
                                                " point: it needs at least 2, [[0, d0], ..., [tank.length, dn]] in m"));
  for (size_t i = 0; i < B.size(); ++i) {
    const std::string key = detail::cat("tank.bottom.", i);
    const std::string is = detail::cat(key, " = ", pointText(B[i]), ": ");
    if (!(B[i].depth > 0.0) || !std::isfinite(B[i].depth))
      throw InputError(key, is + "the depth must be > 0 and finite (the bottom lies below the still water, y = 0)");
    if (!std::isfinite(B[i].x)) throw InputError(key, is + "x must be finite");
    if (i == 0 && B[i].x != 0.0) throw InputError(key, is + "the first point must be at x = 0 m (the wavemaker)");
    if (i > 0 && !(B[i].x > B[i - 1].x))
      throw InputError(key, is + detail::cat("x must be > the previous point's x = ", B[i - 1].x, " m (increasing)"));
  }
  if (std::abs(B.back().x - L) > 1e-9 * L)
    throw InputError(detail::cat("tank.bottom.", B.size() - 1),
                     detail::cat("tank.bottom.", B.size() - 1, " = ", pointText(B.back()),
                                 ": the last point must be at x = tank.length = ", L, " m"));
  if (B.front().depth != h)
    throw InputError("tank.depth", detail::cat("tank.depth = ", h, " m: must equal the depth of tank.bottom.0 = ",
                                               B.front().depth, " m (the depth at the wavemaker)"));
  std::vector<Eigen::Vector2d> c{{0.0, -B.front().depth}};
  for (size_t i = 1; i < B.size(); ++i) {
    const Eigen::Vector2d p(i + 1 == B.size() ? L : B[i].x, -B[i].depth);
    if (c.size() >= 2) {  // drop the previous corner when it is no kink
      const Eigen::Vector2d a = c[c.size() - 2], m = c.back();
      const Eigen::Vector2d u = m - a, v = p - m;
      if (std::abs(u.x() * v.y() - u.y() * v.x()) <= 1e-12 * u.norm() * v.norm()) c.pop_back();
    }
    c.push_back(p);
  }
  return c;
}

Tank::Tank(const TankOptions& o, std::vector<HullSection> hulls)
    : o_(o), hulls_(std::move(hulls)), wm_(o.wavemaker, o.tank.depth, o.fluid.gravity), absorber_(o, wm_), incident_(o, wm_) {
  o_.wavemaker = wm_.options();  // the amplitude derived from wave_height
  for (size_t k = 0; k < hulls_.size(); ++k) {
    if (hulls_[k].nodes_per_segment < 4 || hulls_[k].nodes_per_segment > MeshOptions::kMaxNodesPerLine)
      throw InputError(detail::cat("bodies.", k, ".nodes_per_segment"),
                       detail::cat("bodies.", k, ".nodes_per_segment = ", hulls_[k].nodes_per_segment,
                                   ": must be in [4, ", MeshOptions::kMaxNodesPerLine, "]"));
    const double q = hulls_[k].node_grading;
    if (!(q >= 1.0 && q <= HullSection::kMaxNodeGrading))
      throw InputError(detail::cat("bodies.", k, ".node_grading"),
                       detail::cat("bodies.", k, ".node_grading = ", q, " (dimensionless): must be in [1, ",
                                   HullSection::kMaxNodeGrading, "]"));
    if (hulls_[k].shape == HullSection::Shape::Circle && q != 1.0)
      throw InputError(detail::cat("bodies.", k, ".node_grading"),
                       detail::cat("bodies.", k, ".node_grading = ", q, ": a circle's nodes are uniform (polygons only)"));
  }
  requirePositive(o.tank.length, "tank.length", "m");
  requirePositive(o.tank.depth, "tank.depth", "m");
  requirePositive(o.fluid.density, "fluid.density", "kg/m^3");
  requirePositive(o.fluid.gravity, "fluid.gravity", "m/s^2");
  requirePositive(o.time.dt, "time.dt", "s");
  requirePositive(o.time.end, "time.end", "s");
  requirePositive(o.mesh.free_surface_spacing, "mesh.free_surface_spacing", "m");
  requirePositive(o.mesh.wall_spacing, "mesh.wall_spacing", "m");
  requirePositive(o.mesh.bottom_spacing, "mesh.bottom_spacing", "m");
  requireNodeCount(o.mesh.free_surface_spacing, "mesh.free_surface_spacing", o.tank.length, "tank.length");
  if (o.mesh.body_spacing != 0.0 && !(o.mesh.body_spacing >= o.mesh.free_surface_spacing / 100.0 &&
                                      o.mesh.body_spacing <= o.mesh.free_surface_spacing))
    throw InputError("mesh.body_spacing",
                     detail::cat("mesh.body_spacing = ", o.mesh.body_spacing, " m: must be 0 (off) or in [",
                                 o.mesh.free_surface_spacing / 100.0, ", ", o.mesh.free_surface_spacing,
                                 "] m (mesh.free_surface_spacing / 100 to mesh.free_surface_spacing)"));
  if (!(o.mesh.body_transition > 0.0 && std::isfinite(o.mesh.body_transition)))
    throw InputError("mesh.body_transition",
                     detail::cat("mesh.body_transition = ", o.mesh.body_transition, " m: must be > 0 and finite"));
  bed_ = nwt::bem::bottomCorners(o.tank);
  checkBottomUse(o, bed_);
  requireNodeCount(o.mesh.wall_spacing, "mesh.wall_spacing", std::max(o.tank.depth, -bed_.back().y()),
                   "the far wall's depth");
  if (o.mesh.regrid_every < 0)
    throw InputError("mesh.regrid_every",
                     detail::cat("mesh.regrid_every = ", o.mesh.regrid_every, " steps: must be >= 0 (0 = off)"));
  if (!(o.mesh.regrid_ratio == 0.0 || (o.mesh.regrid_ratio > 1.0 && std::isfinite(o.mesh.regrid_ratio))))
    throw InputError("mesh.regrid_ratio", detail::cat("mesh.regrid_ratio = ", o.mesh.regrid_ratio,
                                                      " (dimensionless): must be 0 (regrid at every check) or > 1"));
  requireNodeCount(o.mesh.bottom_spacing, "mesh.bottom_spacing", o.tank.length, "tank.length");
  // The wavemaker's options were checked by wm_ (Wavemaker's constructor).
  if (o.beach.enabled) {
    if (!(o.beach.length > 0.0 && o.beach.length < o.tank.length))
      throw InputError("beach.length", detail::cat("beach.length = ", o.beach.length, " m: must lie in (0, tank.length = ", o.tank.length, " m)"));
    requirePositive(o.beach.strength, "beach.strength", "(-)");
    if (!(o.beach.left_length >= 0.0 && o.beach.left_length + o.beach.length < o.tank.length))
      throw InputError("beach.left_length", detail::cat("beach.left_length = ", o.beach.left_length,
                                                        " m: the two zones must fit in the tank"));
  }
  // A gauge reads the free-surface spline; where the water is shallower than the
  // elements (the larger of the free-surface and bottom spacing), the free surface
  // and the bottom are closer than one element and the BEM's near-singular
  // integrals between them are not resolved: such a gauge is refused.
  const double minDepth = std::max(o.mesh.free_surface_spacing, o.mesh.bottom_spacing);
  for (size_t i = 0; i < o.gauges.size(); ++i) {
    const double x = o.gauges[i].x;
    if (!(x >= 0.0 && x <= o.tank.length))
      throw InputError(detail::cat("gauges.", i, ".x"),
                       detail::cat("gauges.", i, ".x = ", x, " m: must lie in [0, tank.length = ", o.tank.length, " m]"));
    if (o.gauges[i].incident && incident_.empty())
      throw InputError(detail::cat("gauges.", i, ".incident"),
                       detail::cat("gauges.", i, ".incident = true: an incident gauge records the paddle's linear wave, ",
                                   "and this wavemaker has none (type none, or signal file)"));
    if (!(depthAt(x) >= minDepth))
      throw InputError(detail::cat("gauges.", i, ".x"),
                       detail::cat("gauges.", i, ".x = ", x, " m: the depth there, ", depthAt(x),
                                   " m, is below the mesh's element length max(mesh.free_surface_spacing, "
                                   "mesh.bottom_spacing) = ", minDepth, " m: the mesh cannot resolve it"));
  }
  for (size_t i = 0; i + 1 < bed_.size(); ++i) {
    const double dx = bed_[i + 1].x() - bed_[i].x(), d0 = -bed_[i].y(), d1 = -bed_[i + 1].y();
    stillVolume_ += dx * (d0 + d1) / 2.0;
    stillPotential_ -= o.fluid.density * o.fluid.gravity * dx * (d0 * d0 + d0 * d1 + d1 * d1) / 6.0;
  }
}

}  // namespace nwt::bem
