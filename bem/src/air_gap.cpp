// The air gap between the free surface and a wet deck's underside (air_gap.h).
#include "nwt/bem/air_gap.h"

#include <algorithm>
#include <limits>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/spline.h"

namespace nwt::bem {
namespace {

constexpr int kSamples = 8;  // clearance samples per spline interval
constexpr double kInf = std::numeric_limits<double>::infinity();

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The deck as one polyline (the pieces' ends in order, joined), with the velocities.
struct Deck {
  std::vector<Eigen::Vector2d> p, v;
  double xmin = kInf, xmax = -kInf;

  explicit Deck(const std::vector<RigidPiece>& pieces) {
    for (const RigidPiece& q : pieces) {
      for (const auto& [pt, vel] : {std::pair{q.p0, q.v0}, std::pair{q.p1, q.v1}}) {
        if (!p.empty() && pt == p.back()) continue;
        p.push_back(pt);
        v.push_back(vel);
        xmin = std::min(xmin, pt.x());
        xmax = std::max(xmax, pt.x());
      }
    }
  }

  /// The lowest height y_d(X) of the polyline above X [m] (+inf where none is) and the
  /// edge that gives it (-1 when none).
  double height(double X, int* edge = nullptr) const {
    double y = kInf;
    int best = -1;
    for (size_t e = 0; e + 1 < p.size(); ++e) {
      const double x0 = p[e].x(), x1 = p[e + 1].x();
      if (x0 == x1 || X < std::min(x0, x1) || X > std::max(x0, x1)) continue;
      const double s = (X - x0) / (x1 - x0);
      const double ye = p[e].y() + s * (p[e + 1].y() - p[e].y());  // exact on a level edge
      if (ye < y) y = ye, best = static_cast<int>(e);
    }
    if (edge) *edge = best;
    return y;
  }

  /// d y_d / dt at fixed X on edge e [m/s]: v_y - v_x (dy/dx) of the moving edge.
  double rate(double X, int e) const {
    const Eigen::Vector2d d = p[e + 1] - p[e];
    const double s = (X - p[e].x()) / d.x();
    const Eigen::Vector2d vel = v[e] + s * (v[e + 1] - v[e]);
    return vel.y() - vel.x() * d.y() / d.x();
  }
};

/// One free-surface segment as splines over its chord length c: X, Y and the nodes'
/// velocities U = dX/dt, V = dY/dt.
struct SurfaceSegment {
  std::vector<double> c;
  CubicSpline X, Y, U, V;

  SurfaceSegment(const FreeSurfaceState& s, const Eigen::VectorXd& dstate, int g) {
    const int o = s.segmentStart(g), n = s.segments[g], N = s.size();
    std::vector<double> xs(n), ys(n), us(n), vs(n);
    c.assign(n, 0.0);
    for (int j = 0; j < n; ++j) {
      xs[j] = s.x(o + j), ys[j] = s.y(o + j);
      us[j] = dstate(o + j), vs[j] = dstate(N + o + j);
      if (j > 0) c[j] = c[j - 1] + std::hypot(xs[j] - xs[j - 1], ys[j] - ys[j - 1]);
    }
    X.fit(c, xs), Y.fit(c, ys), U.fit(c, us), V.fit(c, vs);
  }
  int intervalOf(double cc) const { return X.interval(cc); }
  /// y_d(X(c)) - Y(c) [m], +inf where the deck is not above the surface point.
  double clearance(const Deck& deck, double cc) const {
    const int k = intervalOf(cc);
    const double y = deck.height(X.eval(k, cc, 0));
    return std::isinf(y) ? kInf : y - Y.eval(k, cc, 0);
  }
};

/// The least of f on [a, b] by golden-section search, to a bracket of `tol`; f unimodal there.
template <class F>
double goldenMin(F f, double a, double b, double tol) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - r * (b - a), x2 = a + r * (b - a), f1 = f(x1), f2 = f(x2);
  while (b - a > tol) {
    if (f1 <= f2) b = x2, x2 = x1, f2 = f1, x1 = b - r * (b - a), f1 = f(x1);
    else a = x1, x1 = x2, f1 = f2, x2 = a + r * (b - a), f2 = f(x2);
  }
  return f1 <= f2 ? x1 : x2;
}

/// The c in [a, b] where f changes sign (f(a) > 0 >= f(b), or the reverse), by bisection to `tol`.
template <class F>
double signChange(F f, double a, double b, double tol) {
  const bool aDry = f(a) > 0.0;
  while (std::abs(b - a) > tol) {
    const double m = 0.5 * (a + b);
    ((f(m) > 0.0) == aDry ? a : b) = m;
  }
  return 0.5 * (a + b);
}

/// The segment's least clearance (fills gap when it is below gap.clearance) and its wetted length.
void scanSegment(const SurfaceSegment& seg, const Deck& deck, AirGap& gap) {
  const int n = static_cast<int>(seg.c.size());
  const double tol = 1e-12 * std::max(seg.c.back(), 1e-300);
  auto f = [&](double cc) { return seg.clearance(deck, cc); };
  std::vector<double> cs, fs;
  for (int k = 0; k + 1 < n; ++k)
    for (int j = (k == 0 ? 0 : 1); j <= kSamples; ++j) {
      const double cc = j == kSamples ? seg.c[k + 1] : seg.c[k] + (seg.c[k + 1] - seg.c[k]) * j / kSamples;
      cs.push_back(cc);
      fs.push_back(f(cc));
    }
  const auto it = std::min_element(fs.begin(), fs.end());
  if (it == fs.end() || std::isinf(*it)) return;  // no point of this segment under the deck
  const size_t i = static_cast<size_t>(it - fs.begin());
  const double a = cs[i > 0 ? i - 1 : 0], b = cs[std::min(i + 1, cs.size() - 1)];
  double cmin = b > a ? goldenMin(f, a, b, tol) : cs[i];
  if (f(cmin) > fs[i]) cmin = cs[i];  // a sample at an end of the deck's reach
  const double fmin = f(cmin);
  // The wetted length: the runs of f <= 0 among the samples and the refined minimum.
  const auto at = std::upper_bound(cs.begin(), cs.end(), cmin) - cs.begin();
  cs.insert(cs.begin() + at, cmin);
  fs.insert(fs.begin() + at, fmin);
  for (size_t j = 0; j < cs.size(); ++j) {
    if (!(fs[j] <= 0.0)) continue;
    size_t e = j;
    while (e + 1 < cs.size() && fs[e + 1] <= 0.0) ++e;
    // Each end between a dry sample (or one beyond the deck's reach, +inf) and a wet one.
    const double c0 = j > 0 ? signChange(f, cs[j - 1], cs[j], tol) : cs[j];
    const double c1 = e + 1 < cs.size() ? signChange(f, cs[e], cs[e + 1], tol) : cs[e];
    gap.wetted += std::abs(seg.X.value(c1) - seg.X.value(c0));
    j = e;
  }
  if (!(fmin < gap.clearance) && !std::isnan(gap.clearance)) return;
  const int k = seg.intervalOf(cmin);
  const double X = seg.X.eval(k, cmin, 0), Xc = seg.X.eval(k, cmin, 1), Yc = seg.Y.eval(k, cmin, 1);
  int edge = -1;
  deck.height(X, &edge);  // the X that clearance() used: an edge holds it
  const double etaT = seg.V.eval(k, cmin, 0) - seg.U.eval(k, cmin, 0) * Yc / Xc;
  gap.clearance = fmin;
  gap.x = X;
  gap.velocity = std::abs(Xc) > 1e-9 * std::abs(Yc) && edge >= 0 ? etaT - deck.rate(X, edge) : NAN;
}

}  // namespace

std::vector<RigidPiece> calcUnderside(const std::vector<RigidPiece>& axes, double offset) {
  if (!std::isfinite(offset))
    throw InputError("wet_deck.offset", detail::cat("wet_deck.offset = ", offset, " m: must be finite"));
  if (offset == 0.0) return axes;
  std::vector<RigidPiece> out;
  for (const RigidPiece& a : axes) {
    const Eigen::Vector2d d = a.p1 - a.p0;
    const double L2 = d.squaredNorm();
    NWT_ASSERT(L2 > 0.0, "calcUnderside: a piece of zero length");
    Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()) / std::sqrt(L2);
    if (n.y() < 0.0) n = -n;
    const double w = cross(d, a.v1 - a.v0) / L2;  // the body's angular velocity [rad/s]
    const Eigen::Vector2d r = -offset * n;        // q - p
    const Eigen::Vector2d dv = w * Eigen::Vector2d(-r.y(), r.x());
    out.push_back({a.p0 + r, a.p1 + r, a.v0 + dv, a.v1 + dv});
  }
  return out;
}

AirGap calcAirGap(const FreeSurfaceState& s, const Eigen::VectorXd& dstate, int first, int last,
                  const std::vector<RigidPiece>& deck) {
  NWT_ASSERT(dstate.size() == 3 * s.size() + s.paddle.size(), "calcAirGap: dstate does not fit the surface state");
  NWT_ASSERT(first >= 0 && first <= last && last < s.numSegments(), "calcAirGap: free-surface segment out of range");
  AirGap gap;
  const Deck d(deck);
  if (d.p.size() < 2) return gap;
  for (int g = first; g <= last; ++g) {
    if (s.segments[g] < 2) continue;
    scanSegment(SurfaceSegment(s, dstate, g), d, gap);
  }
  return gap;
}

}  // namespace nwt::bem
