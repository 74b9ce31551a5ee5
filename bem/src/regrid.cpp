#include "nwt/bem/regrid.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bem/quadrature.h"
#include "nwt/bem/spline.h"
#include "nwt/bem/tank.h"

namespace nwt::bem {
namespace {

/// The splines of one segment: x(c), y(c) over its chord-length parameter c, the arc
/// length s(c) from the segment's first node, and Phi(s) over the arc length.
struct SegmentCurve {
  std::vector<double> c, S;  // chord parameter and arc length at the knots [m]
  CubicSpline x, y, phi;

  SegmentCurve(const FreeSurfaceState& st, int g, bool withPhi) {
    const int o = st.segmentStart(g), n = st.segments[g];
    std::vector<double> xs(n), ys(n), ps(withPhi ? n : 0);
    c.assign(n, 0.0);
    for (int j = 0; j < n; ++j) {
      xs[j] = st.x(o + j);
      ys[j] = st.y(o + j);
      if (withPhi) ps[j] = st.phi(o + j);
      if (j > 0) c[j] = c[j - 1] + std::hypot(xs[j] - xs[j - 1], ys[j] - ys[j - 1]);
    }
    x.fit(c, xs);
    y.fit(c, ys);
    S.assign(n, 0.0);
    for (int k = 0; k + 1 < n; ++k) S[k + 1] = S[k] + arc(k, c[k + 1]);
    // Phi over the arc length (a smooth parameter of the surface; over the chord length
    // Phi's interpolation error falls only as h^3 on a graded grid, tests/bem/test_regrid.cpp).
    if (withPhi) phi.fit(S, ps);
  }
  /// |dr/dc| on interval k at c [-].
  double speed(int k, double cc) const { return std::hypot(x.eval(k, cc, 1), y.eval(k, cc, 1)); }
  /// Arc length from c_k to cc on interval k [m] (8-point Gauss-Legendre).
  double arc(int k, double cc) const {
    const QuadratureRule& q = gaussLegendre(8);
    const double h = cc - c[k];
    double a = 0.0;
    for (size_t i = 0; i < q.x.size(); ++i) a += q.w[i] * speed(k, c[k] + h * q.x[i]);
    return a * h;
  }
  /// The chord parameter at arc length s [m] (S_0 < s < S_{n-1}).
  double paramAt(double s) const {
    const int k = std::clamp(static_cast<int>(std::upper_bound(S.begin(), S.end(), s) - S.begin()) - 1, 0,
                             static_cast<int>(S.size()) - 2);
    double lo = c[k], hi = c[k + 1];
    double cc = lo + (hi - lo) * (s - S[k]) / (S[k + 1] - S[k]);
    const double tol = 1e-13 * std::max(S.back(), 1e-300);
    for (int it = 0; it < 60; ++it) {
      const double r = S[k] + arc(k, cc) - s;
      if (std::abs(r) <= tol) break;
      if (r > 0) hi = cc;
      else lo = cc;
      double next = cc - r / speed(k, cc);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // bisection when Newton leaves the bracket
      cc = next;
    }
    return cc;
  }
};

}  // namespace

std::vector<double> gradedNodes(double a, double b, bool bodyAtA, bool bodyAtB, const MeshOptions& mesh,
                                int minNodes, int n) {
  NWT_ASSERT(b > a && n >= 0 && n != 1, "gradedNodes: a < b and n = 0 or n >= 2");
  const double d0 = mesh.free_surface_spacing, db = mesh.body_spacing, l = mesh.body_transition;
  std::vector<double> x;
  if (db <= 0.0 || !(bodyAtA || bodyAtB)) {
    if (n == 0) n = std::max(minNodes, static_cast<int>(std::ceil((b - a) / d0 - 1e-9)) + 1);
    for (int j = 0; j < n; ++j) x.push_back(a + (b - a) * j / (n - 1.0));
    return x;
  }
  // Spacing h(x) = db + (d0 - db) min(dist / l, 1), dist to the nearest body end. The
  // nodes sit at equal steps of the node coordinate N(x) = int_a^x dx' / h(x'),
  // tabulated by the midpoint rule on M intervals.
  auto h = [&](double xm) {
    double d = INFINITY;
    if (bodyAtA) d = std::min(d, xm - a);
    if (bodyAtB) d = std::min(d, b - xm);
    return db + (d0 - db) * std::min(d / l, 1.0);
  };
  const int M = 4096;
  const double dx = (b - a) / M;
  std::vector<double> N(M + 1, 0.0);
  for (int i = 0; i < M; ++i) N[i + 1] = N[i] + dx / h(a + (i + 0.5) * dx);
  if (n == 0) n = std::max(minNodes, static_cast<int>(std::ceil(N[M] - 1e-9)) + 1);
  x.push_back(a);
  for (int j = 1, i = 0; j + 1 < n; ++j) {
    const double target = N[M] * j / (n - 1.0);
    while (i + 1 < M && N[i + 1] < target) ++i;
    x.push_back(a + dx * (i + (target - N[i]) / (N[i + 1] - N[i])));
  }
  x.push_back(b);
  return x;
}

std::vector<double> segmentArcLength(const FreeSurfaceState& s, int g) {
  return SegmentCurve(s, g, false).S;
}

double spacingDrift(const FreeSurfaceState& s, int g, const MeshOptions& mesh) {
  const std::vector<double> S = segmentArcLength(s, g);
  const int n = static_cast<int>(S.size());
  const std::vector<double> T = gradedNodes(0.0, S.back(), g > 0, g + 1 < s.numSegments(), mesh, 2, n);
  double drift = 1.0;
  for (int j = 0; j + 1 < n; ++j) {
    const double r = (S[j + 1] - S[j]) / (T[j + 1] - T[j]);
    drift = std::max(drift, std::max(r, 1.0 / r));
  }
  return drift;
}

RegridMap::Segment regridSegment(FreeSurfaceState& s, int g, const MeshOptions& mesh) {
  const SegmentCurve cv(s, g, true);
  const int o = s.segmentStart(g), n = s.segments[g];
  const std::vector<double> T = gradedNodes(0.0, cv.S.back(), g > 0, g + 1 < s.numSegments(), mesh, 2, n);
  RegridMap::Segment map{o, cv.c, cv.c};
  for (int j = 1; j + 1 < n; ++j) {  // the end nodes stay
    const double cc = cv.paramAt(T[j]);
    const int k = cv.x.interval(cc);
    s.x(o + j) = cv.x.eval(k, cc, 0);
    s.y(o + j) = cv.y.eval(k, cc, 0);
    s.phi(o + j) = cv.phi.value(T[j]);
    map.cn[j] = cc;
  }
  return map;
}

void RegridMap::apply(Eigen::Ref<Eigen::VectorXd> v) const {
  if (segments.empty()) return;
  NWT_ASSERT(v.size() >= 3 * size, "RegridMap::apply: a vector of [x; y; phi] of every node (then the paddle's states)");
  std::vector<double> f;
  for (const Segment& sg : segments) {
    const int n = static_cast<int>(sg.c.size());
    for (int part = 0; part < 3; ++part) {
      const int o = part * size + sg.offset;
      f.assign(v.data() + o, v.data() + o + n);
      const CubicSpline sp(sg.c, f);
      for (int j = 1; j + 1 < n; ++j) v(o + j) = sp.value(sg.cn[j]);
    }
  }
}

int regridIfDue(long steps, FreeSurfaceState& s, const MeshOptions& mesh, RegridMap* map) {
  if (map) *map = RegridMap{{}, s.size()};
  const int every = mesh.regrid_every > 0 ? mesh.regrid_every : (mesh.regrid_ratio > 0.0 ? 1 : 0);
  if (every == 0 || steps % every != 0) return 0;
  // A tangled or non-finite surface is left as it is: the next evaluation throws RunError
  // with the place (the splines need strictly increasing chord lengths).
  for (int g = 0, o = 0; g < s.numSegments(); o += s.segments[g++])
    for (int j = o; j < o + s.segments[g]; ++j)
      if (!std::isfinite(s.x(j)) || !std::isfinite(s.y(j)) || !std::isfinite(s.phi(j)) ||
          (j > o && !(s.x(j) > s.x(j - 1))))
        return 0;
  int done = 0;
  for (int g = 0, o = 0; g < s.numSegments(); o += s.segments[g++]) {
    if (mesh.regrid_ratio > 0.0 && !(spacingDrift(s, g, mesh) > mesh.regrid_ratio)) continue;
    const int n = s.segments[g];
    const Eigen::VectorXd x = s.x.segment(o, n), y = s.y.segment(o, n), phi = s.phi.segment(o, n);
    RegridMap::Segment moved = regridSegment(s, g, mesh);
    // A surface that folds steeply (a jet running up a hull) can give the new nodes
    // x out of order: then keep the old ones, so that the next evaluation finds the
    // surface as the step left it (and stops with the place if it is tangled).
    bool ordered = true;
    for (int j = o + 1; j < o + n; ++j) ordered = ordered && s.x(j) > s.x(j - 1) && std::isfinite(s.y(j));
    if (!ordered) {
      s.x.segment(o, n) = x, s.y.segment(o, n) = y, s.phi.segment(o, n) = phi;
      continue;
    }
    if (map) map->segments.push_back(std::move(moved));
    ++done;
  }
  return done;
}

}  // namespace nwt::bem
