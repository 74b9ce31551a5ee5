// Tank: the free surface: its state (packing), its initial layout and state (with
// the checks of the bodies' initial poses) and its smoothing.
#include "nwt/bem/tank/tank.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/analytic/solitary_wave.h"
#include "nwt/bem/analytic/standing_wave.h"
#include "nwt/bem/error.h"
#include "nwt/bem/geometry/regrid.h"
#include "nwt/bem/detail/str.h"

namespace nwt::bem {

int FreeSurfaceState::segmentStart(int g) const {
  int o = 0;
  for (int k = 0; k < g; ++k) o += segments[k];
  return o;
}

Eigen::VectorXd FreeSurfaceState::pack() const {
  Eigen::VectorXd v(3 * size() + paddle.size());
  if (paddle.size() == 0) v << x, y, phi;
  else v << x, y, phi, paddle;
  return v;
}

FreeSurfaceState FreeSurfaceState::unpack(const Eigen::VectorXd& v, const std::vector<int>& segments) {
  int n = 0;
  for (int c : segments) n += c;
  if (segments.empty()) {
    NWT_ASSERT(v.size() % 3 == 0, "free-surface state size");
    n = static_cast<int>(v.size() / 3);
  }
  NWT_ASSERT(v.size() >= 3 * n, "free-surface state size");
  FreeSurfaceState s;
  s.x = v.segment(0, n);
  s.y = v.segment(n, n);
  s.phi = v.segment(2 * n, n);
  s.paddle = v.tail(v.size() - 3 * n);
  s.segments = segments.empty() ? std::vector<int>{n} : segments;
  return s;
}

void Tank::checkClearsBottom(int k, const BodyState& b) const {
  const HullSection& H = hulls_[k];
  auto fail = [&](const Eigen::Vector2d& at) {
    throw InputError(detail::cat("bodies.", k), detail::cat(H.label(k), " reaches the bottom (near x = ", at.x(),
                                                            " m, where the bottom is at y = ", -calcDepth(at.x()), " m)"));
  };
  // distance from c to the segment [p, q] and its closest point
  auto closest = [](const Eigen::Vector2d& c, const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    const double t = std::clamp((c - p).dot(q - p) / (q - p).squaredNorm(), 0.0, 1.0);
    return Eigen::Vector2d(p + t * (q - p));
  };
  if (H.shape == HullSection::Shape::Circle) {
    const Eigen::Vector2d c = b.toWorld(H.center_B);
    if (c.y() <= -calcDepth(c.x())) fail(c);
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
    if (p.y() <= -calcDepth(p.x())) fail(p);
    for (size_t i = 0; i + 1 < bed_.size(); ++i) {  // the edge [p, q] against the bed piece [a, c]
      const Eigen::Vector2d &a = bed_[i], &c = bed_[i + 1];
      const double s1 = cross(c - a, p - a), s2 = cross(c - a, q - a), s3 = cross(q - p, a - p), s4 = cross(q - p, c - p);
      if (s1 * s2 <= 0.0 && s3 * s4 <= 0.0) fail(closest(p, a, c));
    }
  }
}

std::vector<double> Tank::surfaceNodes(double a, double b, bool bodyAtA, bool bodyAtB) const {
  return gradedNodes(a, b, bodyAtA, bodyAtB, o_.mesh, getNumBodies() > 0 ? 5 : 8);
}

FreeSurfaceState Tank::initialState(const std::vector<BodyState>& bodies) const {
  const double L = o_.tank.length, h = o_.tank.depth, g = o_.fluid.gravity;
  NWT_ASSERT(static_cast<int>(bodies.size()) == getNumBodies(), "one BodyState per hull");
  const auto& ini = o_.initial;
  if (getNumBodies() > 0 && ini.type != InitialSurface::Still)
    throw InputError("initial.type", "initial.type: floating bodies need a still initial surface");
  // Waterline points of every body on y = 0, left to right.
  std::vector<double> cuts{0.0};
  for (int k = 0; k < getNumBodies(); ++k) {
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
    throw InputError(detail::cat("bodies.", getNumBodies() - 1),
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
  s.paddle.setZero(active_.numStates());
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

void Tank::smooth(FreeSurfaceState& s, const SurfaceFilter& filter) {
  filter.apply(s.y, s.segments);
  filter.apply(s.phi, s.segments);
}

void Tank::smoothPacked(Eigen::Ref<Eigen::VectorXd> v, const std::vector<int>& segments, const SurfaceFilter& filter) {
  int n = 0;
  for (int c : segments) n += c;
  NWT_ASSERT(v.size() >= 3 * n, "smoothPacked: a vector of [x; y; phi] of every node (then the paddle's states, left)");
  filter.apply(v.segment(n, n), segments);
  filter.apply(v.segment(2 * n, n), segments);
}

}  // namespace nwt::bem
