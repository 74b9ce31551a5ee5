#include "nwt/bem/tank.h"

#include <cmath>

#include "nwt/bem/analytic/solitary_wave.h"
#include "nwt/bem/analytic/standing_wave.h"
#include "nwt/bem/corner_singularity.h"
#include "nwt/bem/error.h"
#include "nwt/bem/quadrature.h"
#include "nwt/bem/regrid.h"
#include "nwt/bem/spline.h"
#include "nwt/bem/detail/str.h"

namespace nwt::bem {
namespace {

std::vector<Eigen::Vector2d> lineNodes(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                       double spacing) {
  const double len = (b - a).norm();
  const int n = std::max(4, static_cast<int>(std::ceil(len / spacing - 1e-9)) + 1);
  std::vector<Eigen::Vector2d> p(n);
  for (int i = 0; i < n; ++i) p[i] = a + (b - a) * (static_cast<double>(i) / (n - 1));
  p.back() = b;
  return p;
}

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

int FreeSurfaceState::segmentStart(int g) const {
  int o = 0;
  for (int k = 0; k < g; ++k) o += segments[k];
  return o;
}

Eigen::VectorXd FreeSurfaceState::pack() const {
  Eigen::VectorXd v(3 * size());
  v << x, y, phi;
  return v;
}

FreeSurfaceState FreeSurfaceState::unpack(const Eigen::VectorXd& v, const std::vector<int>& segments) {
  NWT_ASSERT(v.size() % 3 == 0, "free-surface state size");
  const int n = static_cast<int>(v.size() / 3);
  FreeSurfaceState s;
  s.x = v.segment(0, n);
  s.y = v.segment(n, n);
  s.phi = v.segment(2 * n, n);
  s.segments = segments.empty() ? std::vector<int>{n} : segments;
  return s;
}

Tank::Tank(const TankOptions& o, std::vector<HullSection> hulls)
    : o_(o), hulls_(std::move(hulls)), wm_(o.wavemaker, o.tank.depth, o.fluid.gravity) {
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

double Tank::depthAt(double x) const {
  size_t i = 1;
  while (i + 1 < bed_.size() && bed_[i].x() < x) ++i;
  const Eigen::Vector2d &a = bed_[i - 1], &b = bed_[i];
  return -(a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x()));
}

void Tank::checkClearsBottom(int k, const BodyState& b) const {
  const HullSection& H = hulls_[k];
  auto fail = [&](const Eigen::Vector2d& at) {
    throw InputError(detail::cat("bodies.", k), detail::cat(H.label(k), " reaches the bottom (near x = ", at.x(),
                                                            " m, where the bottom is at y = ", -depthAt(at.x()), " m)"));
  };
  // distance from c to the segment [p, q] and its closest point
  auto closest = [](const Eigen::Vector2d& c, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    const double t = std::clamp((c - p).dot(q - p) / (q - p).squaredNorm(), 0.0, 1.0);
    return Eigen::Vector2d(p + t * (q - p));
  };
  if (H.shape == HullSection::Shape::Circle) {
    const Eigen::Vector2d c = b.toWorld(H.center_B);
    if (c.y() <= -depthAt(c.x())) fail(c);
    for (size_t i = 0; i + 1 < bed_.size(); ++i) {
      const Eigen::Vector2d q = closest(c, bed_[i], bed_[i + 1]);
      if ((q - c).norm() <= H.radius) fail(q);
    }
    return;
  }
  const int n = static_cast<int>(H.vertices_B.size());
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector2d p = b.toWorld(H.vertices_B[j]), q = b.toWorld(H.vertices_B[(j + 1) % n]);
    if (p.y() <= -depthAt(p.x())) fail(p);
    for (size_t i = 0; i + 1 < bed_.size(); ++i) {  // the edge [p, q] against the bed piece [a, c]
      const Eigen::Vector2d &a = bed_[i], &c = bed_[i + 1];
      const double s1 = cross(c - a, p - a), s2 = cross(c - a, q - a), s3 = cross(q - p, a - p), s4 = cross(q - p, c - p);
      if (s1 * s2 <= 0.0 && s3 * s4 <= 0.0) fail(closest(p, a, c));
    }
  }
}

double Tank::beachDamping(double x) const {
  if (!o_.beach.enabled) return 0.0;
  const double x0 = o_.tank.length - o_.beach.length, x1 = o_.beach.left_length;
  double q = 0.0;
  if (x > x0) q = (x - x0) / o_.beach.length;
  else if (x1 > 0.0 && x < x1) q = (x1 - x) / x1;
  return o_.beach.strength * 2.0 * M_PI * o_.wavemaker.frequency * q * q;
}

std::vector<double> Tank::surfaceNodes(double a, double b, bool bodyAtA, bool bodyAtB) const {
  return gradedNodes(a, b, bodyAtA, bodyAtB, o_.mesh, numBodies() > 0 ? 5 : 8);
}

FreeSurfaceState Tank::initialState(const std::vector<BodyState>& bodies) const {
  const double L = o_.tank.length, h = o_.tank.depth, g = o_.fluid.gravity;
  NWT_ASSERT(static_cast<int>(bodies.size()) == numBodies(), "one BodyState per hull");
  const auto& ini = o_.initial;
  if (numBodies() > 0 && ini.type != InitialSurface::Still)
    throw InputError("initial.type", "initial.type: floating bodies need a still initial surface");
  // Waterline points of every body on y = 0, left to right.
  std::vector<double> cuts{0.0};
  for (int k = 0; k < numBodies(); ++k) {
    std::vector<double> xs;
    const HullSection& H = hulls_[k];
    if (H.shape == HullSection::Shape::Circle) {
      const Eigen::Vector2d c = bodies[k].toWorld(H.center_B);
      if (std::abs(c.y()) < H.radius) {
        const double dx = std::sqrt(H.radius * H.radius - c.y() * c.y());
        xs = {c.x() - dx, c.x() + dx};
      }
    } else {
      const int n = static_cast<int>(H.vertices_B.size());
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d p = bodies[k].toWorld(H.vertices_B[i]), q = bodies[k].toWorld(H.vertices_B[(i + 1) % n]);
        if ((p.y() < 0.0) != (q.y() < 0.0)) xs.push_back(p.x() + (q.x() - p.x()) * (-p.y()) / (q.y() - p.y()));
      }
      std::sort(xs.begin(), xs.end());
    }
    if (xs.size() != 2)
      throw InputError(detail::cat("bodies.", k),
                       detail::cat(H.label(k), " must pierce the still water surface exactly twice (found ", xs.size(),
                                   " crossings of y = 0): lower it, or check its vertices"));
    if (!(xs[0] > cuts.back() + 1e-9))
      throw InputError(detail::cat("bodies.", k),
                       k == 0 ? detail::cat(H.label(0), " (waterline x = ", xs[0], " m) reaches the wavemaker (x = 0 m)")
                              : detail::cat(H.label(k), " (waterline x = ", xs[0], " m) overlaps ", hulls_[k - 1].label(k - 1),
                                            " (x = ", cuts.back(), " m); bodies must be listed left to right"));
    cuts.push_back(xs[0]);
    cuts.push_back(xs[1]);
    checkClearsBottom(k, bodies[k]);  // a body must also clear the bottom
  }
  if (!(cuts.back() < L - 1e-9))
    throw InputError(detail::cat("bodies.", numBodies() - 1),
                     detail::cat("the last body reaches the far wall (x = ", cuts.back(), " m >= ", L, " m)"));
  cuts.push_back(L);
  FreeSurfaceState s;
  std::vector<double> xs;
  for (size_t g2 = 0; g2 + 1 < cuts.size(); g2 += 2) {
    // segment from cuts[g2] to cuts[g2 + 1]; its ends at bodies are the inner cuts
    const std::vector<double> seg = surfaceNodes(cuts[g2], cuts[g2 + 1], g2 > 0, g2 + 2 < cuts.size());
    xs.insert(xs.end(), seg.begin(), seg.end());
    s.segments.push_back(static_cast<int>(seg.size()));
  }
  const int n = static_cast<int>(xs.size());
  s.x = Eigen::Map<Eigen::VectorXd>(xs.data(), n);
  s.y.setZero(n);
  s.phi.setZero(n);
  if (ini.type == InitialSurface::StandingWave) {
    const double k = ini.mode * M_PI / L;
    const auto sw = analytic::tadjbakhshKeller(ini.amplitude, k, h, g);
    for (int j = 0; j < n; ++j) s.y(j) = sw.eta0(s.x(j));
  } else if (ini.type == InitialSurface::SolitaryWave) {
    const analytic::SolitaryWave sw(ini.amplitude, h, g);
    for (int j = 0; j < n; ++j) {
      const double X = s.x(j) - ini.x0;
      s.y(j) = sw.eta(X);
      s.phi(j) = sw.potential(X, s.y(j));
    }
  }
  return s;
}

Eigen::Vector2d Tank::projectOnHull(int k, const BodyState& b, const Eigen::Vector2d& r) const {
  const HullSection& H = hulls_[k];
  if (H.shape == HullSection::Shape::Circle) {
    const Eigen::Vector2d c = b.toWorld(H.center_B);
    return c + H.radius * (r - c).normalized();
  }
  const int n = static_cast<int>(H.vertices_B.size());
  Eigen::Vector2d best = r;
  double bestD = INFINITY;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = b.toWorld(H.vertices_B[i]), q = b.toWorld(H.vertices_B[(i + 1) % n]);
    const double tq = std::clamp((r - p).dot(q - p) / (q - p).squaredNorm(), 0.0, 1.0);
    const Eigen::Vector2d c = p + tq * (q - p);
    if ((c - r).norm() < bestD) bestD = (c - r).norm(), best = c;
  }
  return best;
}

void Tank::appendBodyPieces(int k, const BodyState& b, const Eigen::Vector2d& right, const Eigen::Vector2d& left,
                            std::vector<Piece>& P) const {
  const HullSection& H = hulls_[k];
  const int nn = H.nodes_per_segment;
  if (H.shape == HullSection::Shape::Circle) {
    const Eigen::Vector2d c = b.toWorld(H.center_B);
    const double aR = std::atan2(right.y() - c.y(), right.x() - c.x());
    double aL = std::atan2(left.y() - c.y(), left.x() - c.x());
    while (aL >= aR) aL -= 2.0 * M_PI;  // clockwise from the right waterline point
    Piece pc{PieceKind::Body, false, true, k, {}};
    for (int j = 0; j < nn; ++j) {
      const double a = aR + (aL - aR) * j / (nn - 1.0);
      pc.p.push_back(c + H.radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    pc.p.front() = right;
    pc.p.back() = left;
    P.push_back(std::move(pc));
    return;
  }
  // Polygon: from the right waterline point clockwise (down the vertex list) to the left one.
  const int n = static_cast<int>(H.vertices_B.size());
  std::vector<Eigen::Vector2d> v(n);
  for (int i = 0; i < n; ++i) v[i] = b.toWorld(H.vertices_B[i]);
  auto edgeOf = [&](const Eigen::Vector2d& r) {
    int best = 0;
    double bestD = INFINITY;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d &p = v[i], &q = v[(i + 1) % n];
      const double tq = std::clamp((r - p).dot(q - p) / (q - p).squaredNorm(), 0.0, 1.0);
      const double d = (p + tq * (q - p) - r).norm();
      if (d < bestD - 1e-12) bestD = d, best = i;
    }
    return best;
  };
  const int eR = edgeOf(right), eL = edgeOf(left);
  if (eR == eL)
    throw RunError(NAN, detail::cat("body ", k, ": both waterline points lie on hull edge ", eR,
                                    " (it left the water or sank)"));
  std::vector<Eigen::Vector2d> corners{right};
  for (int i = eR;; i = (i - 1 + n) % n) {
    corners.push_back(v[i]);
    if (i == (eL + 1) % n) break;
  }
  corners.push_back(left);
  // Drop corners that coincide with a waterline point.
  std::vector<Eigen::Vector2d> c2;
  for (const auto& c : corners)
    if (c2.empty() || (c - c2.back()).norm() > 1e-9) c2.push_back(c);
  for (size_t i = 0; i + 1 < c2.size(); ++i) {
    Piece pc{PieceKind::Body, false, false, k, {}};
    // c2[0] and c2.back() are the waterline points, the others hull vertices.
    const bool gradeStart = i > 0, gradeEnd = i + 2 < c2.size();
    for (int j = 0; j < nn; ++j)
      pc.p.push_back(c2[i] + (c2[i + 1] - c2[i]) * H.nodeFraction(j, nn, gradeStart, gradeEnd));
    pc.p.back() = c2[i + 1];
    P.push_back(std::move(pc));
  }
}

std::vector<Piece> Tank::buildPieces(double t, const FreeSurfaceState& s, TankEvaluation& ev) const {
  const double L = o_.tank.length, h = o_.tank.depth;  // h: the depth at the wavemaker
  const int n = s.size(), ng = s.numSegments();
  NWT_ASSERT(ng == numBodies() + 1, "one free-surface segment more than bodies");
  ev.wavemaker = wm_.motion(t);
  const RigidMotion& wm = ev.wavemaker;
  const auto type = o_.wavemaker.type;
  // Left end of the free surface on the wavemaker, right end on the far wall.
  Eigen::Vector2d left(s.x(0), s.y(0)), bottomLeft(0.0, -h), wmLow(0.0, -h);
  if (type == WavemakerType::Flap) {
    double th, thd, thdd;
    wm_.angle(t, th, thd, thdd);
    const Eigen::Vector2d H = wm_.hinge(), d(std::sin(th), std::cos(th));
    left = H + (left - H).dot(d) * d;
    wmLow = H;
  } else if (type == WavemakerType::Piston) {
    left.x() = wm.p_ref.x();
    bottomLeft.x() = wmLow.x() = wm.p_ref.x();
  } else {
    left.x() = 0.0;
  }
  const Eigen::Vector2d right(L, s.y(n - 1));
  if (!(left.y() > wmLow.y() && right.y() > bed_.back().y()))
    throw RunError(t, left.y() > wmLow.y() ? L : left.x(),
                   detail::cat("free surface reached the bottom at a wall (y = ", left.y(), " m, ", right.y(), " m)"));
  for (int j = 0; j < n; ++j)
    if (!(s.y(j) > -depthAt(s.x(j))))
      throw RunError(t, s.x(j), detail::cat("free surface reached the bottom at x = ", s.x(j), " m (y = ", s.y(j),
                                            " m, the bottom at ", -depthAt(s.x(j)), " m)"));
  for (int k = 0; k < numBodies(); ++k) {
    const Eigen::Vector2d c = ev.bodies[k].p_WB;
    if (!(c.x() > left.x() && c.x() < L && c.y() > -depthAt(c.x())))
      throw RunError(t, c.x(), detail::cat("body ", k, " left the tank (origin at x = ", c.x(), " m, y = ", c.y(), " m)"));
  }
  std::vector<Piece> P;
  // The bottom: one straight piece per linear piece of the profile (a double node
  // at every kink); a piston's foot slides along the first (level) piece.
  for (size_t i = 0; i + 1 < bed_.size(); ++i)
    P.push_back({PieceKind::Bottom, false, false, -1,
                 lineNodes(i == 0 ? bottomLeft : bed_[i], bed_[i + 1], o_.mesh.bottom_spacing)});
  P.push_back({PieceKind::Wall, false, false, -1, lineNodes(bed_.back(), right, o_.mesh.wall_spacing)});
  ev.fsPieces.assign(ng, -1);
  for (int g = ng - 1; g >= 0; --g) {
    const int o = s.segmentStart(g), m = s.segments[g];
    Piece fs{PieceKind::FreeSurface, true, true, g, {}};
    fs.p.resize(m);
    for (int j = 0; j < m; ++j) fs.p[j] = {s.x(o + m - 1 - j), s.y(o + m - 1 - j)};
    // ends: on the far wall or a body's hull (right), on a body or the wavemaker (left)
    fs.p.front() = g == ng - 1 ? right : projectOnHull(g, ev.bodies[g], fs.p.front());
    fs.p.back() = g == 0 ? left : projectOnHull(g - 1, ev.bodies[g - 1], fs.p.back());
    ev.fsPieces[g] = static_cast<int>(P.size());
    const Eigen::Vector2d leftEnd = fs.p.back();
    P.push_back(std::move(fs));
    if (g > 0) {
      const int k = g - 1;  // the body between segments g-1 and g
      const int og = s.segmentStart(g - 1) + s.segments[g - 1] - 1;
      const Eigen::Vector2d leftWl = projectOnHull(k, ev.bodies[k], {s.x(og), s.y(og)});
      appendBodyPieces(k, ev.bodies[k], leftEnd, leftWl, P);
    }
  }
  ev.fsPiece = ev.fsPieces[0];
  ev.wmPiece = static_cast<int>(P.size());
  P.push_back({type == WavemakerType::None ? PieceKind::Wall : PieceKind::Wavemaker, false, false, -1,
               lineNodes(left, wmLow, o_.mesh.wall_spacing)});
  if (type == WavemakerType::Flap && o_.wavemaker.hinge_height > 0.0)
    P.push_back({PieceKind::Wall, false, false, -1, lineNodes(wmLow, bottomLeft, o_.mesh.wall_spacing)});
  return P;
}

void Tank::evaluate(double t, const FreeSurfaceState& s, TankEvaluation& ev) const {
  NWT_ASSERT(numBodies() == 0, "a tank with bodies needs their states");
  evaluate(t, s, {}, ev);
}

void Tank::evaluate(double t, const FreeSurfaceState& s, const std::vector<BodyState>& bodies,
                    TankEvaluation& ev) const {
  NWT_ASSERT(static_cast<int>(bodies.size()) == numBodies(), "one BodyState per hull");
  const int n = s.size();
  // Where segment g lies, for the messages: "between body 0 and body 1".
  auto between = [&](int g) {
    const int ng = s.numSegments();
    return detail::cat("between ", g == 0 ? std::string("the wavemaker") : detail::cat("body ", g - 1), " and ",
                       g + 1 == ng ? std::string("the far wall") : detail::cat("body ", g));
  };
  for (int g = 0, o = 0; g < s.numSegments(); o += s.segments[g++])
    for (int j = o; j < o + s.segments[g]; ++j)
      if (!std::isfinite(s.x(j)) || !std::isfinite(s.y(j)) || !std::isfinite(s.phi(j))) {
        // the position: the node's own x, else its nearest finite neighbour's
        double xj = s.x(j);
        for (int d = 1; !std::isfinite(xj) && d < n; ++d)
          xj = j - d >= 0 && std::isfinite(s.x(j - d)) ? s.x(j - d) : (j + d < n ? s.x(j + d) : NAN);
        throw RunError(t, xj, detail::cat("non-finite free-surface node ", j, " (x = ", s.x(j), ", y = ", s.y(j),
                                          ", phi = ", s.phi(j), ") ", between(g)));
      }
  for (int g = 0, o = 0; g < s.numSegments(); o += s.segments[g++])
    for (int j = o + 1; j < o + s.segments[g]; ++j)
      if (!(s.x(j) > s.x(j - 1)))
        throw RunError(t, 0.5 * (s.x(j - 1) + s.x(j)),
                       detail::cat("free-surface nodes ", j - 1, " and ", j, " crossed (x = ", s.x(j - 1), " m, ",
                                   s.x(j), " m, y = ", s.y(j - 1), " m, ", s.y(j), " m) ", between(g),
                                   ": the surface overturned (a breaking wave) or the mesh tangled"));
  for (int k = 0; k < numBodies(); ++k)
    if (!bodies[k].p_WB.allFinite() || !std::isfinite(bodies[k].theta) || !bodies[k].v_WB.allFinite() ||
        !std::isfinite(bodies[k].omega))
      throw RunError(t, detail::cat("non-finite state of body ", k));
  ev.t = t;
  ev.hasPressure = false;
  ev.hasBodyLoads = false;
  ev.bodies = bodies;
  ev.segments = s.segments;
  ev.mesh = BoundaryMesh(buildPieces(t, s, ev));
  ev.solver.assemble(ev.mesh, o_.solver);
  const BoundaryMesh& m = ev.mesh;
  const int N = m.numNodes();
  ev.phi.setZero(N);
  ev.phin.setZero(N);
  for (int g = 0; g < s.numSegments(); ++g) {
    const int o = s.segmentStart(g), cnt = s.segments[g];
    for (int j = 0; j < cnt; ++j) ev.phi(m.node(ev.fsPieces[g], j)) = s.phi(o + cnt - 1 - j);
  }
  for (int k = 0; k < m.numPieces(); ++k) {
    const Piece& P = m.piece(k);
    if (P.kind != PieceKind::Wavemaker && P.kind != PieceKind::Body) continue;
    for (int j = 0; j < m.pieceSize(k); ++j) {
      const int i = m.node(k, j);
      const Eigen::Vector2d V = P.kind == PieceKind::Wavemaker ? ev.wavemaker.velocity(m.position(i))
                                                                : bodies[P.tag].velocityAt(m.position(i));
      ev.phin(i) = V.dot(m.normal(i));
    }
  }
  ev.solver.solve(ev.phi, ev.phin);

  // Phi_s and Phi_ss once per evaluation (the state derivative, the dPhi/dt problem
  // and the pressure all use them).
  m.tangentialDerivatives(ev.phi, &ev.phis, &ev.phiss);
  const Eigen::VectorXd& phis = ev.phis;
  ev.u_fs.resize(n, 2);
  const double g = o_.fluid.gravity;
  ev.dstate.resize(3 * n);
  for (int seg = 0; seg < s.numSegments(); ++seg) {
    const int piece = ev.fsPieces[seg], cnt = s.segments[seg], o = s.segmentStart(seg);
    for (int j = 0; j < cnt; ++j) {
      const int i = m.node(piece, j);
      Eigen::Vector2d u = phis(i) * m.tangent(i) + ev.phin(i) * m.normal(i);
      if (j == 0 || j == cnt - 1) {
        // End node: the normal velocity of the wall or hull it sits on, and Phi_n
        // along the surface normal (the node slides on that boundary).
        const int w = (j == 0) ? m.node(piece - 1, m.pieceSize(piece - 1) - 1) : m.node(piece + 1, 0);
        Eigen::Matrix2d A;
        A.row(0) = m.normal(w).transpose();
        A.row(1) = m.normal(i).transpose();
        u = A.partialPivLu().solve(Eigen::Vector2d(ev.phin(w), ev.phin(i)));
      }
      const int js = o + cnt - 1 - j;  // state index
      ev.u_fs.row(js) = u.transpose();
      const Eigen::Vector2d& p = m.position(i);
      const double nu = beachDamping(p.x());
      ev.dstate(js) = u.x();
      ev.dstate(n + js) = u.y() - nu * p.y();
      ev.dstate(2 * n + js) = -g * p.y() + 0.5 * u.squaredNorm() - nu * s.phi(js);
    }
  }
}

Eigen::VectorXd Tank::calcSurfacePhit(const TankEvaluation& ev, const Eigen::VectorXd& phis) const {
  const BoundaryMesh& m = ev.mesh;
  const double g = o_.fluid.gravity;
  Eigen::VectorXd phit = Eigen::VectorXd::Zero(m.numNodes());
  for (int i = 0; i < m.numNodes(); ++i) {
    if (!m.dirichlet(i)) continue;
    const Eigen::Vector2d& p = m.position(i);
    const Eigen::Vector2d u = phis(i) * m.tangent(i) + ev.phin(i) * m.normal(i);
    phit(i) = -g * p.y() - 0.5 * u.squaredNorm() - beachDamping(p.x()) * ev.phi(i);
  }
  return phit;
}

Eigen::VectorXd Tank::calcKnownPhitn(const TankEvaluation& ev, const Eigen::VectorXd& phis,
                                     const Eigen::VectorXd& phiss) const {
  const BoundaryMesh& m = ev.mesh;
  Eigen::VectorXd phitn = Eigen::VectorXd::Zero(m.numNodes());
  for (int i = 0; i < m.numNodes(); ++i) {
    const Piece& P = m.piece(m.pieceOf(i));
    if (P.kind != PieceKind::Wavemaker && P.kind != PieceKind::Body) continue;
    // d/dt of Phi_n = n.V following the rigid boundary (docs/architecture.md):
    // Phi_tn = n.A + 2 w V_t - w Phi_s + k (V_t^2 - V_t Phi_s - V_n^2) + V_n Phi_ss,
    // with A the boundary point's acceleration; for bodies only its part at zero
    // body acceleration, -w^2 (r - p_WB), is known here.
    const Eigen::Vector2d& p = m.position(i);
    Eigen::Vector2d V, A;
    double w;
    if (P.kind == PieceKind::Wavemaker) {
      V = ev.wavemaker.velocity(p);
      A = ev.wavemaker.acceleration(p);
      w = ev.wavemaker.omega;
    } else {
      const BodyState& b = ev.bodies[P.tag];
      V = b.velocityAt(p);
      A = -b.omega * b.omega * (p - b.p_WB);
      w = b.omega;
    }
    const double Vt = V.dot(m.tangent(i)), Vn = V.dot(m.normal(i)), k = m.curvature(i);
    phitn(i) = A.dot(m.normal(i)) + 2.0 * w * Vt - w * phis(i) + k * (Vt * Vt - Vt * phis(i) - Vn * Vn) +
               Vn * phiss(i);
  }
  return phitn;
}

void Tank::fillPressure(TankEvaluation& ev, const Eigen::VectorXd& phis) const {
  const BoundaryMesh& m = ev.mesh;
  const double g = o_.fluid.gravity, rho = o_.fluid.density;
  ev.pressure.setZero(m.numNodes());
  for (int i = 0; i < m.numNodes(); ++i) {
    if (m.dirichlet(i)) continue;
    const Eigen::Vector2d u = phis(i) * m.tangent(i) + ev.phin(i) * m.normal(i);
    ev.pressure(i) = -rho * (ev.phit(i) + 0.5 * u.squaredNorm() + g * m.position(i).y());
  }
  ev.hasPressure = true;
}

Eigen::VectorXd Tank::calcPhit0Moments(const TankEvaluation& ev, const Eigen::MatrixXd& phit,
                                       const Eigen::MatrixXd& phitn, const CornerSingularities& cs) const {
  // Green's second identity for the harmonic phit0 and psi_i over the fluid
  // boundary (n out of the fluid), with dpsi_i/dn = m_i on its body, 0 on every
  // other Neumann boundary and psi_i = 0 on the free surface:
  //   int_body phit0 m_i ds = int_Neumann psi_i q0 ds - int_free-surface phit0 dpsi_i/dn ds,
  // q0 the known Neumann data of phit0 (calcKnownPhitn). On a straight hull segment
  // q0 holds V_n Phi_ss, which behaves like r^(pi/beta - 2) at a convex corner
  // (beta the fluid angle): not integrable for beta > pi. It is integrated by parts,
  //   int psi V_n Phi_ss ds = [psi V_n Phi_s] - int (psi_s V_n + psi dV_n/ds) Phi_s ds,
  // where psi_s Phi_s ~ r^(2 pi/beta - 2) is integrable, and at a corner the end
  // value of Phi_s is its regular part V(c).t: there grad Phi = V(c), the hull
  // point's velocity, fixed by the two Neumann conditions, and the singular part
  // r^(pi/beta - 1) of the two end terms cancels the corner's own contribution to
  // the identity. At a waterline end psi = 0 (the free surface's value at the
  // double node). The curved pieces (circles) have no corner: q0 as it is. On the
  // faces of a convex corner Phi_s and psi_s come from `cs` (the corner's r^lambda
  // mode; psi_s Phi_s ~ r^(2 lambda - 2) is then integrated by the tau^3 rule).
  const BoundaryMesh& m = ev.mesh;
  const int N = m.numNodes(), nm = 3 * numBodies();
  const Eigen::VectorXd &phis = ev.phis, &phiss = ev.phiss;
  Eigen::VectorXd qreg = phitn.col(0);  // Neumann data; on straight hull pieces without V_n Phi_ss
  Eigen::VectorXd Vn = Eigen::VectorXd::Zero(N);
  // Per node, contiguous: psi_i, dpsi_i/dn (free surface) and psi_i,s (straight hull
  // pieces without a convex corner).
  const Eigen::MatrixXd psiT = ev.psi.transpose(), psinT = phitn.rightCols(nm).transpose();
  Eigen::MatrixXd psisT = Eigen::MatrixXd::Zero(nm, N);
  Eigen::VectorXd f(N), fs(N);
  for (int k = 0; k < m.numPieces(); ++k) {
    const Piece& P = m.piece(k);
    if (P.kind != PieceKind::Body || P.curved) continue;
    for (int j = 0; j < m.pieceSize(k); ++j) {
      const int i = m.node(k, j);
      Vn(i) = ev.bodies[P.tag].velocityAt(m.position(i)).dot(m.normal(i));
      // without V_n Phi_ss (by parts, below) and -omega Phi_s (at the Gauss points)
      qreg(i) += -Vn(i) * phiss(i) + ev.bodies[P.tag].omega * phis(i);
    }
    if (cs.hasCorner(k)) continue;  // psi_s from cs at the Gauss points there
    for (int c = 0; c < nm; ++c) {
      f = ev.psi.col(c);
      m.tangentialDerivatives(k, f, &fs, nullptr);
      for (int j = 0; j < m.pieceSize(k); ++j) psisT(c, m.node(k, j)) = fs(m.node(k, j));
    }
  }
  Eigen::VectorXd I = Eigen::VectorXd::Zero(nm), psiv(nm), psisv(nm), dpsinv(nm), ds(1 + nm);
  std::vector<double> ws;
  for (int e = 0; e < m.numElements(); ++e) {
    const auto& E = m.element(e);
    const Piece& P = m.piece(E.piece);
    // Walls and bottom: q0 = 0 and psi_i's flux is zero.
    if (!P.dirichlet && P.kind != PieceKind::Body && P.kind != PieceKind::Wavemaker) continue;
    const bool byParts = P.kind == PieceKind::Body && !P.curved, corner = byParts && cs.hasCorner(E.piece);
    const double h = E.s1 - E.s0;
    BoundaryMesh::Point pts[BoundaryMesh::kMaxBatch];
    const int ng = cs.elementRule(e, corner, ws, pts);
    for (int gq = 0; gq < ng; ++gq) {
      const auto& Pt = pts[gq];
      const double J = Pt.dp.norm(), w = ws[gq] * h * J;
      if (P.dirichlet) {
        double fv = 0.0;
        dpsinv.setZero();
        for (int a = 0; a < E.np; ++a) {
          fv += Pt.N[a] * phit(E.first + a, 0);
          dpsinv += Pt.N[a] * psinT.col(E.first + a);
        }
        I -= (w * fv) * dpsinv;
        continue;
      }
      double qv = 0.0, ps = 0.0;
      psiv.setZero();
      psisv.setZero();
      for (int a = 0; a < E.np; ++a) {
        const int i = E.first + a;
        qv += Pt.N[a] * qreg(i);
        psiv += Pt.N[a] * psiT.col(i);
        if (byParts) {
          ps += Pt.N[a] * phis(i);
          psisv += Pt.N[a] * psisT.col(i);
        }
      }
      if (corner) {
        cs.derivative(e, Pt, ds.data());
        ps = ds(0);
        psisv = ds.tail(nm);
      }
      I += (w * qv) * psiv;
      if (!byParts) continue;
      const BodyState& b = ev.bodies[P.tag];
      I -= (w * b.omega * ps) * psiv;  // the -omega Phi_s term of q0
      const Eigen::Vector2d t = Pt.dp / J, n(t.y(), -t.x());
      const double vn = b.velocityAt(Pt.p).dot(n);
      const double dvn = b.omega * Eigen::Vector2d(-t.y(), t.x()).dot(n);  // d(V.n)/ds = w (e_z x t).n
      I -= (w * ps) * (vn * psisv + dvn * psiv);
    }
  }
  // End terms [psi V_n Phi_s] of each straight hull piece.
  for (int k = 0; k < m.numPieces(); ++k) {
    const Piece& P = m.piece(k);
    if (P.kind != PieceKind::Body || P.curved) continue;
    for (int end = 0; end < 2; ++end) {
      const int nb = end == 0 ? k - 1 : k + 1;  // the piece across this end
      const bool corner = nb >= 0 && nb < m.numPieces() && m.piece(nb).kind == PieceKind::Body &&
                          m.piece(nb).tag == P.tag;
      const int i = m.node(k, end == 0 ? 0 : m.pieceSize(k) - 1);
      const double Vs = ev.bodies[P.tag].velocityAt(m.position(i)).dot(m.tangent(i));
      const double phisEnd = corner ? Vs : phis(i);
      I += ((end == 0 ? -1.0 : 1.0) * Vn(i) * phisEnd) * psiT.col(i);
    }
  }
  return I;
}

const BodyLoads& Tank::calcBodyLoads(TankEvaluation& ev) const {
  const BoundaryMesh& m = ev.mesh;
  const int N = m.numNodes(), nb = numBodies(), nm = 3 * nb;
  const double g = o_.fluid.gravity, rho = o_.fluid.density;
  NWT_ASSERT(ev.phis.size() == N && ev.phiss.size() == N, "calcBodyLoads before evaluate");
  const Eigen::VectorXd &phis = ev.phis, &phiss = ev.phiss;
  // Column 0: the known problem; column 1 + 3k + c: unit acceleration of mode c of body k.
  Eigen::MatrixXd phit = Eigen::MatrixXd::Zero(N, 1 + nm), phitn = Eigen::MatrixXd::Zero(N, 1 + nm);
  phit.col(0) = calcSurfacePhit(ev, phis);
  phitn.col(0) = calcKnownPhitn(ev, phis, phiss);
  for (int i = 0; i < N; ++i) {
    const Piece& P = m.piece(m.pieceOf(i));
    if (P.kind != PieceKind::Body) continue;
    const Eigen::Vector2d& n = m.normal(i);
    const Eigen::Vector2d d = m.position(i) - ev.bodies[P.tag].p_WB;
    phitn(i, 1 + 3 * P.tag) = n.x();
    phitn(i, 2 + 3 * P.tag) = n.y();
    phitn(i, 3 + 3 * P.tag) = d.x() * n.y() - d.y() * n.x();  // n . (e_z x d)
  }
  ev.solver.solve(phit, phitn);
  ev.phit0 = phit.col(0);
  ev.psi = phit.rightCols(nm);
  const bool green = o_.solver.body_loads == BodyLoadsMethod::GreenIdentity;
  // Loads: F_i = int p m_i ds over each body, m = (n_x, n_y, d x n), with
  // p = -rho (Phi_t + |u|^2/2 + g y) and Phi_t = phit0 + psi a. With the Green
  // identity the phit0 part of F0 is added below (calcPhit0Moments); here p0 then
  // holds only -rho (|u|^2/2 + g y).
  Eigen::VectorXd p0 = Eigen::VectorXd::Zero(N);
  for (int i = 0; i < N; ++i) {
    if (m.dirichlet(i)) continue;
    const Eigen::Vector2d u = phis(i) * m.tangent(i) + ev.phin(i) * m.normal(i);
    p0(i) = -rho * ((green ? 0.0 : ev.phit0(i)) + 0.5 * u.squaredNorm() + g * m.position(i).y());
  }
  BodyLoads& L = ev.loads;
  L.F0.setZero(nm);
  L.Ma.setZero(nm, nm);
  // Phi and psi_i near the convex hull corners: their tangential derivatives with the
  // corner singularity r^(lambda - 1) represented (CornerSingularities); column 0 is Phi.
  Eigen::MatrixXd F(N, 1 + nm), Fn(N, 1 + nm);
  F.col(0) = ev.phi;
  Fn.col(0) = ev.phin;
  F.rightCols(nm) = ev.psi;
  Fn.rightCols(nm) = phitn.rightCols(nm);
  // (pressure: the corners are found, nothing fitted; the nodal pressure is used as it is)
  const CornerSingularities cs = green ? CornerSingularities(m, F, Fn)
                                       : CornerSingularities(m, Eigen::MatrixXd(N, 0), Eigen::MatrixXd(N, 0));
  std::vector<double> ws;
  Eigen::VectorXd psiv(nm), ds(1 + nm);
  for (int e = 0; e < m.numElements(); ++e) {
    const auto& E = m.element(e);
    const Piece& P = m.piece(E.piece);
    if (P.kind != PieceKind::Body) continue;
    const int k = P.tag;
    const double h = E.s1 - E.s0;
    const bool corner = green && cs.hasCorner(E.piece);
    BoundaryMesh::Point pts[BoundaryMesh::kMaxBatch];
    const int ng = cs.elementRule(e, corner, ws, pts);
    for (int gq = 0; gq < ng; ++gq) {
      const auto& Pt = pts[gq];
      const Eigen::Vector2d nJ(Pt.dp.y(), -Pt.dp.x());  // n |dp/ds|
      const Eigen::Vector2d d = Pt.p - ev.bodies[k].p_WB;
      const Eigen::Vector3d mode(nJ.x(), nJ.y(), d.x() * nJ.y() - d.y() * nJ.x());
      double pv = 0.0;
      psiv.setZero(nm);
      for (int a = 0; a < E.np; ++a) psiv += Pt.N[a] * ev.psi.row(E.first + a).transpose();
      if (corner) {
        // -rho (|u|^2/2 + g y) with u from the corner-aware Phi_s (green: no phit0 here)
        double un = 0.0;
        for (int a = 0; a < E.np; ++a) un += Pt.N[a] * ev.phin(E.first + a);
        cs.derivative(e, Pt, ds.data());
        pv = -rho * (0.5 * (ds(0) * ds(0) + un * un) + g * Pt.p.y());
      } else {
        for (int a = 0; a < E.np; ++a) pv += Pt.N[a] * p0(E.first + a);
      }
      const double w = ws[gq] * h;
      L.F0.segment<3>(3 * k) += w * pv * mode;
      // p contains -rho psi a: the load is F0 - Ma a with Ma = rho int psi_j m_i
      L.Ma.middleRows<3>(3 * k) += (w * rho) * mode * psiv.transpose();
    }
  }
  if (green) L.F0 -= rho * calcPhit0Moments(ev, phit, phitn, cs);
  ev.hasBodyLoads = true;
  return L;
}

void Tank::calcPressure(TankEvaluation& ev, const Eigen::VectorXd* bodyAccel) const {
  const BoundaryMesh& m = ev.mesh;
  NWT_ASSERT(ev.phis.size() == m.numNodes() && ev.phiss.size() == m.numNodes(), "calcPressure before evaluate");
  const Eigen::VectorXd &phis = ev.phis, &phiss = ev.phiss;
  if (numBodies() > 0) {
    if (!ev.hasBodyLoads) calcBodyLoads(ev);
    ev.phit = ev.phit0;
    if (bodyAccel) ev.phit += ev.psi * (*bodyAccel);
    if (bodyAccel) ev.bodyAccel = *bodyAccel;
    else ev.bodyAccel.resize(0);
  } else {
    Eigen::VectorXd phit = calcSurfacePhit(ev, phis), phitn = calcKnownPhitn(ev, phis, phiss);
    ev.solver.solve(phit, phitn);
    ev.phit = phit;
  }
  fillPressure(ev, phis);
}

void Tank::calcPressureBackwardDifference(TankEvaluation& ev, const TankEvaluation& prev) const {
  const BoundaryMesh& m = ev.mesh;
  const BoundaryMesh& mp = prev.mesh;
  const double dt = ev.t - prev.t, g = o_.fluid.gravity, rho = o_.fluid.density;
  NWT_ASSERT(dt > 0.0, "backward difference needs an earlier evaluation");
  Eigen::VectorXd phis;
  m.tangentialDerivatives(ev.phi, &phis, nullptr);
  ev.phit.setZero(m.numNodes());
  ev.pressure.setZero(m.numNodes());
  // Material coordinate on the wavemaker: distance from its lower end (hinge or
  // piston foot), which is the same point of the wavemaker at both times.
  auto coords = [](const BoundaryMesh& mm, int piece, const Eigen::Vector2d& low,
                   const Eigen::VectorXd& f, std::vector<double>& xi, std::vector<double>& v) {
    const int n = mm.pieceSize(piece);
    xi.resize(n);
    v.resize(n);
    for (int j = 0; j < n; ++j) {  // nodes run from the top down: reverse to increasing xi
      const int i = mm.node(piece, n - 1 - j);
      xi[j] = (mm.position(i) - low).norm();
      v[j] = f(i);
    }
  };
  const Eigen::Vector2d lowNow = m.position(m.node(ev.wmPiece, m.pieceSize(ev.wmPiece) - 1));
  const Eigen::Vector2d lowPrev = mp.position(mp.node(prev.wmPiece, mp.pieceSize(prev.wmPiece) - 1));
  std::vector<double> xiP, vP, xiN, vN;
  coords(mp, prev.wmPiece, lowPrev, prev.phi, xiP, vP);
  coords(m, ev.wmPiece, lowNow, ev.phi, xiN, vN);
  const CubicSpline before(xiP, vP);
  for (int j = 0; j < m.pieceSize(ev.wmPiece); ++j) {
    const int i = m.node(ev.wmPiece, j);
    const Eigen::Vector2d& p = m.position(i);
    const double xi = (p - lowNow).norm();
    const double DphiDt = (ev.phi(i) - before.value(xi)) / dt;  // following the wavemaker point
    const Eigen::Vector2d u = phis(i) * m.tangent(i) + ev.phin(i) * m.normal(i);
    const Eigen::Vector2d V = ev.wavemaker.velocity(p);
    // seed Eq. 15: p = rho (-g y - |u|^2/2 - DPhi/Dt + V.u)
    ev.pressure(i) = rho * (-g * p.y() - 0.5 * u.squaredNorm() - DphiDt + V.dot(u));
    ev.phit(i) = DphiDt - V.dot(u);
  }
  ev.hasPressure = true;
}

BodySurfacePhi Tank::recordBodyPhi(const TankEvaluation& ev) const {
  const BoundaryMesh& m = ev.mesh;
  BodySurfacePhi r;
  r.t = ev.t;
  r.s_phi.resize(numBodies());
  for (int i = 0; i < m.numNodes(); ++i) {
    const Piece& P = m.piece(m.pieceOf(i));
    if (P.kind != PieceKind::Body) continue;
    const Eigen::Vector2d p_B = ev.bodies[P.tag].toBody(m.position(i));
    r.s_phi[P.tag].push_back({hulls_[P.tag].contourCoordinate(p_B), ev.phi(i)});
  }
  for (auto& v : r.s_phi) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end(), [](auto& a, auto& b) { return b.first - a.first < 1e-12; }), v.end());
  }
  return r;
}

BodyLoads Tank::calcBodyLoadsBackwardDifference(TankEvaluation& ev, const BodySurfacePhi& prev) const {
  const BoundaryMesh& m = ev.mesh;
  const double dt = ev.t - prev.t, g = o_.fluid.gravity, rho = o_.fluid.density;
  NWT_ASSERT(dt > 0.0, "backward difference needs an earlier time");
  Eigen::VectorXd phis;
  m.tangentialDerivatives(ev.phi, &phis, nullptr);
  ev.pressure.setZero(m.numNodes());
  for (int i = 0; i < m.numNodes(); ++i) {
    const Piece& P = m.piece(m.pieceOf(i));
    if (P.kind != PieceKind::Body) continue;
    const BodyState& b = ev.bodies[P.tag];
    const double sc = hulls_[P.tag].contourCoordinate(b.toBody(m.position(i)));
    // Phi at the same hull point before: linear interpolation in the contour coordinate
    const auto& v = prev.s_phi[P.tag];
    NWT_ASSERT(v.size() >= 2, "backward difference: no earlier hull values");
    auto it = std::lower_bound(v.begin(), v.end(), std::pair<double, double>(sc, -INFINITY));
    if (it == v.begin()) ++it;
    if (it == v.end()) --it;
    const auto& [s1, f1] = *it;
    const auto& [s0, f0] = *(it - 1);
    const double before = f0 + (f1 - f0) * (sc - s0) / (s1 - s0);
    const double DphiDt = (ev.phi(i) - before) / dt;
    const Eigen::Vector2d u = phis(i) * m.tangent(i) + ev.phin(i) * m.normal(i);
    const Eigen::Vector2d V = b.velocityAt(m.position(i));
    ev.pressure(i) = rho * (-g * m.position(i).y() - 0.5 * u.squaredNorm() - DphiDt + V.dot(u));  // Eq. 15
  }
  ev.hasPressure = true;
  ev.hasBodyLoads = false;  // ev.pressure is this pressure now: measure() integrates it
  const TankMeasurements meas = measure(ev);
  BodyLoads L;
  L.F0.setZero(3 * numBodies());
  L.Ma.setZero(3 * numBodies(), 3 * numBodies());
  for (int k = 0; k < numBodies(); ++k) L.F0.segment<3>(3 * k) = meas.bodyLoads[k];
  return L;
}

TankMeasurements Tank::measure(const TankEvaluation& ev) const {
  const BoundaryMesh& m = ev.mesh;
  const double rho = o_.fluid.density, g = o_.fluid.gravity;
  TankMeasurements out;
  out.volume = m.area();
  out.kinetic = 0.5 * rho * m.integrateProduct(ev.phi, &ev.phin);
  out.potential = rho * g * m.firstMomentY() - stillPotential_;
  if (ev.hasPressure && m.piece(ev.wmPiece).kind == PieceKind::Wavemaker) {
    const QuadratureRule& q = gaussLegendre(6);
    const Eigen::Vector2d ref = m.position(m.node(ev.wmPiece, m.pieceSize(ev.wmPiece) - 1));
    for (int e = 0; e < m.numElements(); ++e) {
      const auto& E = m.element(e);
      if (E.piece != ev.wmPiece) continue;
      const double h = E.s1 - E.s0;
      BoundaryMesh::Point pts[6];
      m.evalRule(e, q.x, pts);
      for (int gq = 0; gq < 6; ++gq) {
        const auto& P = pts[gq];
        double p = 0.0;
        for (int a = 0; a < E.np; ++a) p += P.N[a] * ev.pressure(E.first + a);
        const Eigen::Vector2d nJ(P.dp.y(), -P.dp.x());  // n |dp/ds|
        const Eigen::Vector2d dF = q.w[gq] * h * p * nJ;
        out.wavemakerForce += dF;
        const Eigen::Vector2d r = P.p - ref;
        out.wavemakerMoment += r.x() * dF.y() - r.y() * dF.x();
        out.wavemakerPower -= dF.dot(ev.wavemaker.velocity(P.p));
      }
    }
  }
  if (ev.hasPressure && numBodies() > 0 && ev.hasBodyLoads &&
      o_.solver.body_loads == BodyLoadsMethod::GreenIdentity) {
    out.bodyLoads.assign(numBodies(), Eigen::Vector3d::Zero());
    Eigen::VectorXd F = ev.loads.F0;
    if (ev.bodyAccel.size() == F.size()) F -= ev.loads.Ma * ev.bodyAccel;
    for (int k = 0; k < numBodies(); ++k) out.bodyLoads[k] = F.segment<3>(3 * k);
  } else if (ev.hasPressure && numBodies() > 0) {
    out.bodyLoads.assign(numBodies(), Eigen::Vector3d::Zero());
    const QuadratureRule& q = gaussLegendre(6);
    for (int e = 0; e < m.numElements(); ++e) {
      const auto& E = m.element(e);
      const Piece& P = m.piece(E.piece);
      if (P.kind != PieceKind::Body) continue;
      const double h = E.s1 - E.s0;
      BoundaryMesh::Point pts[6];
      m.evalRule(e, q.x, pts);
      for (int gq = 0; gq < 6; ++gq) {
        const auto& Pt = pts[gq];
        double p = 0.0;
        for (int a = 0; a < E.np; ++a) p += Pt.N[a] * ev.pressure(E.first + a);
        const Eigen::Vector2d dF = q.w[gq] * h * p * Eigen::Vector2d(Pt.dp.y(), -Pt.dp.x());
        const Eigen::Vector2d d = Pt.p - ev.bodies[P.tag].p_WB;
        out.bodyLoads[P.tag] += Eigen::Vector3d(dF.x(), dF.y(), d.x() * dF.y() - d.y() * dF.x());
      }
    }
  }
  return out;
}

double Tank::elevation(const FreeSurfaceState& s, double x) const {
  for (int g = 0, o = 0; g < s.numSegments(); o += s.segments[g++]) {
    const int n = s.segments[g];
    if (x < s.x(o) || x > s.x(o + n - 1)) continue;
    std::vector<double> c(n, 0.0), xs(n), ys(n);
    for (int j = 0; j < n; ++j) {
      xs[j] = s.x(o + j);
      ys[j] = s.y(o + j);
      if (j > 0) c[j] = c[j - 1] + std::hypot(xs[j] - xs[j - 1], ys[j] - ys[j - 1]);
    }
    const CubicSpline sx(c, xs), sy(c, ys);
    int k = 0;
    while (k < n - 2 && xs[k + 1] < x) ++k;
    double lo = c[k], hi = c[k + 1], sm = 0.5 * (lo + hi);
    for (int it = 0; it < 60; ++it) {  // bisection on the monotone x(s) of this interval
      sm = 0.5 * (lo + hi);
      if (sx.eval(k, sm, 0) < x) lo = sm;
      else hi = sm;
    }
    return sy.eval(k, sm, 0);
  }
  return NAN;  // under a body, or outside the surface
}

void Tank::smooth(FreeSurfaceState& s) {
  for (int g = 0, o = 0; g < s.numSegments(); o += s.segments[g++]) {
    const int n = s.segments[g];
    if (n < 7) continue;
    auto lhc = [n, o](Eigen::VectorXd& f) {
      const Eigen::VectorXd v = f.segment(o, n);
      for (int j = 2; j < n - 2; ++j)
        f(o + j) = (-v(j - 2) + 4.0 * v(j - 1) + 10.0 * v(j) + 4.0 * v(j + 1) - v(j + 2)) / 16.0;
    };
    lhc(s.y);
    lhc(s.phi);
  }
}

}  // namespace nwt::bem
