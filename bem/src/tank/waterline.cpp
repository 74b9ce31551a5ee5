// The contact velocity of a free-surface end node and a hull's exact outline
// (waterline.h).
#include "nwt/bem/tank/waterline.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bem/geometry/spline.h"
#include "nwt/bem/tank/tank.h"
#include "../waves/smoothstep.h"

namespace nwt::bem {

Eigen::Vector2d calcContactVelocity(const Eigen::Vector2d& n_w, const Eigen::Vector2d& t_w, double phin_w,
                                    double phis_w, const Eigen::Vector2d& n_fs, double phin_fs) {
  const double sinA = contactSine(n_w, n_fs);
  Eigen::Vector2d u2{0, 0};
  if (sinA > 0.0) {
    Eigen::Matrix2d A;
    A.row(0) = n_w.transpose();
    A.row(1) = n_fs.transpose();
    u2 = A.partialPivLu().solve(Eigen::Vector2d(phin_w, phin_fs));
  }
  if (sinA >= kContactBlendHigh) return u2;
  const double w = detail::smoothstep((sinA - kContactBlendLow) / (kContactBlendHigh - kContactBlendLow));
  const Eigen::Vector2d uw = phis_w * t_w + phin_w * n_w;
  return w * u2 + (1.0 - w) * uw;
}

namespace {
/// int x dy [m^2] along the free-surface piece's spline through `p` (calcSplineMoments).
double splineArea(const std::vector<Eigen::Vector2d>& p) {
  double a, m;
  calcSplineMoments(p, a, m);
  return a;
}
}  // namespace

void compensateContactSweep(const FreeSurfaceState& s, TankEvaluation& ev, int seg, int j, const Eigen::Vector2d& du) {
  const BoundaryMesh& m = ev.mesh;
  const int n = s.size(), piece = ev.fsPieces[seg], cnt = s.segments[seg], o = s.segmentStart(seg);
  const int out = (j == 0) ? 1 : -1;  // along the piece, away from the contact
  std::vector<Eigen::Vector2d> p(cnt);
  for (int k = 0; k < cnt; ++k) p[k] = m.position(m.node(piece, k));
  // dA/dp of the enclosed area by central differences on the piece's spline, at the contact
  // along du (with the hull piece's int x dy, which ends (j = 0) or starts there: x du_y per
  // unit length along the hull) and at node 1 along its normal.
  const double L = (p[j + out] - p[j]).norm(), eps = 1e-6 * L;
  auto dArea = [&](int k, const Eigen::Vector2d& d) {
    std::vector<Eigen::Vector2d> a = p, b = p;
    a[k] += eps * d, b[k] -= eps * d;
    return (splineArea(a) - splineArea(b)) / (2.0 * eps);
  };
  const double un = du.norm();
  if (!(un > 0.0)) return;
  const Eigen::Vector2d e = du / un;
  const double g0 = dArea(j, e) + out * p[j].x() * e.y();
  const int K = std::min(cnt - 2, kContactFoldPairs);
  double gs = 0.0;
  for (int k = 1; k <= K; ++k) gs += dArea(j + k * out, m.normal(m.node(piece, j + k * out)));
  if (!(gs > 0.0)) return;
  const double vn = -un * g0 / gs;  // the normal velocity added to nodes 1..K [m/s]
  for (int k = 1; k <= K; ++k) {
    const int ik = m.node(piece, j + k * out), jsk = o + cnt - 1 - (j + k * out);
    const Eigen::Vector2d uk = ev.u_fs.row(jsk).transpose(), V = vn * m.normal(ik);
    ev.dstate(jsk) += V.x();
    ev.dstate(n + jsk) += V.y();
    ev.dstate(2 * n + jsk) += V.dot(uk);  // DPhi/Dt = -g y - |u|^2/2 + (u + V) . u
  }
}

void blendContactVelocities(const FreeSurfaceState& s, TankEvaluation& ev) {
  const BoundaryMesh& m = ev.mesh;
  const int n = s.size();
  for (int seg = 0; seg < s.numSegments(); ++seg) {
    const int piece = ev.fsPieces[seg], cnt = s.segments[seg], o = s.segmentStart(seg);
    for (int j : {0, cnt - 1}) {
      // Hull contacts only: the piece runs right to left, so its node 0 is the segment's
      // right end (a hull's left face unless it is the last segment, at the far wall) and
      // its last node the left end (a hull's right face unless segment 0, at the
      // wavemaker). The walls' and the wavemaker's contacts keep the 2x2 system.
      const bool onHull = (j == 0) ? seg + 1 < s.numSegments() : seg > 0;
      if (!onHull) continue;
      const int i = m.node(piece, j);
      const int w = (j == 0) ? m.node(piece - 1, m.pieceSize(piece - 1) - 1) : m.node(piece + 1, 0);
      if (!(contactSine(m.normal(w), m.normal(i)) < kContactBlendHigh)) continue;
      const int js = o + cnt - 1 - j;  // state index
      const Eigen::Vector2d u0 = ev.u_fs.row(js).transpose();
      const Eigen::Vector2d u =
          calcContactVelocity(m.normal(w), m.tangent(w), ev.phin(w), ev.phis(w), m.normal(i), ev.phin(i));
      ev.u_fs.row(js) = u.transpose();
      ev.dstate(js) += u.x() - u0.x();
      ev.dstate(n + js) += u.y() - u0.y();
      ev.dstate(2 * n + js) += 0.5 * (u.squaredNorm() - u0.squaredNorm());
    }
  }
}

void pinContactsAtDeckEdges(const std::vector<HullSection>& hulls, double h, const FreeSurfaceState& s,
                            TankEvaluation& ev) {
  const BoundaryMesh& m = ev.mesh;
  const int n = s.size();
  for (int seg = 0; seg < s.numSegments(); ++seg) {
    const int piece = ev.fsPieces[seg], cnt = s.segments[seg], o = s.segmentStart(seg);
    for (int j : {0, cnt - 1}) {
      // As in blendContactVelocities: piece node 0 is hull seg's left contact, the last node
      // hull seg - 1's right contact.
      const int k = (j == 0) ? seg : seg - 1, side = (j == 0) ? -1 : +1;
      if (k < 0 || k >= static_cast<int>(hulls.size()) || hulls[k].shape != HullSection::Shape::Polygon) continue;
      const HullOutline O(hulls[k]);
      if (!(O.deckSpan() > 0.0)) continue;
      const BodyState& b = ev.bodies[k];
      const int i = m.node(piece, j);
      const Eigen::Vector2d edge = O.at(O.deckEdge(side));
      const int js = o + cnt - 1 - j;
      // Held only when the contact itself (the state) is at the edge, as the after-step
      // treatment leaves it (jet_cut.h), not one the boundary merely puts there within the
      // step in which it arrives: the change of the right-hand side then falls on a step's
      // end, where the integrator restarts (Gear & Osterby 1984).
      if (!isAtDeckEdge(O, b.toBody({s.x(js), s.y(js)}), side, h)) continue;
      // The face's direction down from the edge, in W.
      const double eps = 1e-3 * O.length();
      const Eigen::Vector2d down = (b.toWorld(O.at(O.deckEdge(side) - side * eps)) - b.toWorld(edge)).normalized();
      const Eigen::Vector2d u = ev.u_fs.row(js).transpose(), v = b.velocityAt(m.position(i));
      if ((u - v).dot(down) > 0.0) continue;  // the water falls from the edge: the contact slides down the face
      ev.dstate(js) += v.x() - u.x();
      ev.dstate(n + js) += v.y() - u.y();
      ev.dstate(2 * n + js) += v.dot(u) - u.squaredNorm();  // -g y - |u|^2 / 2 + v . u
    }
  }
}

bool isAtDeckEdge(const HullOutline& O, const Eigen::Vector2d& p_B, int side, double h) {
  return O.deckSpan() > 0.0 && (p_B - O.at(O.deckEdge(side))).norm() <= kHeldAtEdge * h;
}

HullOutline::HullOutline(const HullSection& h) {
  if (h.shape == HullSection::Shape::Circle) {
    circle_ = true;
    c_ = h.center_B;
    r_ = h.radius;
    length_ = 2.0 * M_PI * r_;
    top_ = c_.y() + r_;
    deckRight_ = deckLeft_ = 0.5 * M_PI * r_;  // the top point, at angle pi/2
    return;
  }
  v_ = h.vertices_B;
  const int n = static_cast<int>(v_.size());
  NWT_ASSERT(n >= 3, "a hull polygon of >= 3 vertices");
  s_.assign(n, 0.0);
  Eigen::Vector2d lo = v_[0], hi = v_[0];
  for (int i = 0; i < n; ++i) {
    lo = lo.cwiseMin(v_[i]), hi = hi.cwiseMax(v_[i]);
    if (i > 0) s_[i] = s_[i - 1] + (v_[i] - v_[i - 1]).norm();
  }
  length_ = s_[n - 1] + (v_[0] - v_[n - 1]).norm();
  top_ = hi.y();
  const double tol = 1e-9 * (hi - lo).maxCoeff();
  int right = -1, left = -1;
  for (int i = 0; i < n; ++i) {
    if (v_[i].y() < top_ - tol) continue;
    if (right < 0 || v_[i].x() > v_[right].x()) right = i;
    if (left < 0 || v_[i].x() < v_[left].x()) left = i;
  }
  deckRight_ = s_[right];
  deckLeft_ = s_[left];
}

HullOutline::Foot HullOutline::closest(const Eigen::Vector2d& q) const {
  Foot f;
  if (circle_) {
    const Eigen::Vector2d d = q - c_;
    const double nd = d.norm();
    const Eigen::Vector2d e = nd > 0.0 ? Eigen::Vector2d(d / nd) : Eigen::Vector2d(1.0, 0.0);
    f.p = c_ + r_ * e;
    double a = std::atan2(e.y(), e.x());
    if (a < 0.0) a += 2.0 * M_PI;
    f.s = a * r_;
    f.dist = std::abs(nd - r_);
    return f;
  }
  const int n = static_cast<int>(v_.size());
  f.dist = INFINITY;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d &a = v_[i], &b = v_[(i + 1) % n];
    const double len2 = (b - a).squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((q - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d p = a + u * (b - a);
    const double d = (p - q).norm();
    if (d < f.dist) f.dist = d, f.p = p, f.s = s_[i] + u * std::sqrt(len2);
  }
  if (f.s >= length_) f.s -= length_;
  return f;
}

bool isKink(const Eigen::Vector2d& in, const Eigen::Vector2d& out) {
  return std::abs(in.x() * out.y() - in.y() * out.x()) > 1e-12 * in.norm() * out.norm();
}

bool isPolygonCorner(const std::vector<Eigen::Vector2d>& v, int i) {
  const int n = static_cast<int>(v.size());
  return isKink(v[i] - v[(i - 1 + n) % n], v[(i + 1) % n] - v[i]);
}

HullOutline::Foot HullOutline::snapped(const Eigen::Vector2d& q, double tol) const {
  Foot f = closest(q);
  for (size_t i = 0; i < v_.size(); ++i)
    if ((f.p - v_[i]).norm() < tol && isPolygonCorner(v_, static_cast<int>(i))) {
      f.p = v_[i];
      f.s = s_[i];
      f.dist = (q - v_[i]).norm();
      break;
    }
  return f;
}

bool HullOutline::inside(const Eigen::Vector2d& q) const {
  if (circle_) return (q - c_).norm() < r_;
  const int n = static_cast<int>(v_.size());
  bool in = false;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d &a = v_[i], &b = v_[(i + 1) % n];
    if ((a.y() > q.y()) != (b.y() > q.y()) && q.x() < a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
      in = !in;
  }
  return in;
}

bool HullOutline::firstCrossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double& u, double& s) const {
  const Eigen::Vector2d d = b - a;
  u = INFINITY;
  if (circle_) {  // |a + u d - c|^2 = r^2
    const Eigen::Vector2d f = a - c_;
    const double A = d.squaredNorm(), B = 2.0 * f.dot(d), C = f.squaredNorm() - r_ * r_;
    const double disc = B * B - 4.0 * A * C;
    if (!(A > 0.0) || disc < 0.0) return false;
    const double sq = std::sqrt(disc);
    for (double root : {(-B - sq) / (2.0 * A), (-B + sq) / (2.0 * A)})
      if (root >= 0.0 && root <= 1.0) {
        u = root;
        break;
      }
    if (!std::isfinite(u)) return false;
    s = closest(a + u * d).s;
    return true;
  }
  const int n = static_cast<int>(v_.size());
  auto cross = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q) { return p.x() * q.y() - p.y() * q.x(); };
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d &p = v_[i], e = v_[(i + 1) % n] - v_[i];
    const double den = cross(d, e);
    if (den == 0.0) continue;  // parallel
    const double uu = cross(p - a, e) / den, w = cross(p - a, d) / den;
    if (uu >= 0.0 && uu <= 1.0 && w >= 0.0 && w <= 1.0 && uu < u) {
      u = uu;
      s = s_[i] + w * e.norm();
    }
  }
  if (!std::isfinite(u)) return false;
  if (s >= length_) s -= length_;
  return true;
}

Eigen::Vector2d HullOutline::at(double s) const {
  s = std::fmod(s, length_);
  if (s < 0.0) s += length_;
  if (circle_) return c_ + r_ * Eigen::Vector2d(std::cos(s / r_), std::sin(s / r_));
  const int n = static_cast<int>(v_.size());
  const int i = std::clamp(static_cast<int>(std::upper_bound(s_.begin(), s_.end(), s) - s_.begin()) - 1, 0, n - 1);
  const Eigen::Vector2d &a = v_[i], &b = v_[(i + 1) % n];
  const double len = (b - a).norm();
  return len > 0.0 ? Eigen::Vector2d(a + (b - a) * std::min(1.0, (s - s_[i]) / len)) : a;
}

double HullOutline::arcBetween(double a, double b) const {
  double d = std::fmod(b - a, length_);
  if (d > 0.5 * length_) d -= length_;
  if (d < -0.5 * length_) d += length_;
  return d;
}

std::vector<Eigen::Vector2d> HullOutline::path(double s0, double s1, int dir) const {
  double span = std::fmod(dir * (s1 - s0), length_);  // the arc walked, in [0, length)
  if (span < 0.0) span += length_;
  std::vector<Eigen::Vector2d> p{at(s0)};
  if (circle_) {
    const int m = static_cast<int>(std::ceil(span / (r_ * M_PI / 90.0)));
    for (int j = 1; j < m; ++j) p.push_back(at(s0 + dir * span * j / m));
  } else {
    std::vector<double> inner;  // the vertices strictly between, by their distance from s0 along dir
    for (double sv : s_) {
      double d = std::fmod(dir * (sv - s0), length_);
      if (d < 0.0) d += length_;
      if (d > 0.0 && d < span) inner.push_back(d);
    }
    std::sort(inner.begin(), inner.end());
    for (double d : inner) p.push_back(at(s0 + dir * d));
  }
  p.push_back(at(s1));
  return p;
}

double HullOutline::deckSpan() const {
  double span = std::fmod(deckLeft_ - deckRight_, length_);
  return span < 0.0 ? span + length_ : span;
}

bool HullOutline::onDeck(double s) const {
  double span = std::fmod(deckLeft_ - deckRight_, length_), d = std::fmod(s - deckRight_, length_);
  if (span < 0.0) span += length_;
  if (d < 0.0) d += length_;
  return d > 0.0 && d < span;
}

}  // namespace nwt::bem
