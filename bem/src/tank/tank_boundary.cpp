// Tank: the boundary at one time (bottom, walls, wavemaker, free-surface segments
// and the wetted hulls) and the bottom profile's depth.
#include "nwt/bem/tank/tank.h"

#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bem/detail/str.h"
#include "nwt/bem/tank/waterline.h"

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

}  // namespace

double Tank::calcDepth(double x) const {
  size_t i = 1;
  while (i + 1 < bed_.size() && bed_[i].x() < x) ++i;
  const Eigen::Vector2d &a = bed_[i - 1], &b = bed_[i];
  return -(a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x()));
}

Eigen::Vector2d Tank::projectOnHull(int k, const BodyState& b, const Eigen::Vector2d& r) const {
  const HullSection& H = hulls_[k];
  if (H.shape == HullSection::Shape::Circle) {
    const Eigen::Vector2d c = b.toWorld(H.center_B);
    return c + H.radius * (r - c).normalized();
  }
  const int n = static_cast<int>(H.vertices_B.size());
  Eigen::Vector2d best = r, p0 = r, q0 = r;
  double bestD = INFINITY;
  int i0 = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d p = b.toWorld(H.vertices_B[i]), q = b.toWorld(H.vertices_B[(i + 1) % n]);
    const double tq = std::clamp((r - p).dot(q - p) / (q - p).squaredNorm(), 0.0, 1.0);
    const Eigen::Vector2d c = p + tq * (q - p);
    if ((c - r).norm() < bestD) bestD = (c - r).norm(), best = c, p0 = p, q0 = q, i0 = i;
  }
  // A waterline point within kVertexSnap h of a corner is the corner (waterline.h): the
  // hull piece between them would be too short for its nodes. A vertex on a straight
  // side is no corner: the point stays where the state has it.
  const double snap = kVertexSnap * o_.mesh.waterlineSpacing();
  if ((best - p0).norm() < snap && isPolygonCorner(H.vertices_B, i0)) return p0;
  if ((best - q0).norm() < snap && isPolygonCorner(H.vertices_B, (i0 + 1) % n)) return q0;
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
  std::vector<Eigen::Vector2d> corners{right};
  // Both waterline points on one edge: the wetted part is the piece between them when
  // the left one comes after the right one clockwise (towards v[e]: a hull nearly out of
  // the water), else the whole outline but the dry piece between them (nearly submerged).
  const Eigen::Vector2d e = v[(eR + 1) % n] - v[eR];
  const bool onePiece = eR == eL && (left - v[eR]).dot(e) < (right - v[eR]).dot(e);
  for (int i = eR; !onePiece; i = (i - 1 + n) % n) {
    corners.push_back(v[i]);
    if (i == (eL + 1) % n) break;
  }
  corners.push_back(left);
  // Drop corners that coincide with a waterline point.
  std::vector<Eigen::Vector2d> c2;
  for (const auto& c : corners)
    if (c2.empty() || (c - c2.back()).norm() > 1e-9) c2.push_back(c);
  // Water run over a deck edge: the piece of deck between the contact and the deck edge,
  // while shorter than a quarter of the waterline spacing, is one straight element. Its nn
  // nodes crowded next to the corner's singular flow gave the contact a Phi_s, and a
  // velocity, of several m/s (docs/validation.md, "Known fault (fixed)").
  const double hw = o_.mesh.waterlineSpacing();
  const HullOutline O(H);
  const Eigen::Vector2d deckR = b.toWorld(O.at(O.deckEdge(+1))), deckL = b.toWorld(O.at(O.deckEdge(-1)));
  auto deckEdge = [&](const Eigen::Vector2d& q) { return (q - deckR).norm() < 1e-9 || (q - deckL).norm() < 1e-9; };
  for (size_t i = 0; i + 1 < c2.size(); ++i) {
    Piece pc{PieceKind::Body, false, false, k, {}};
    // c2[0] and c2.back() are the waterline points, the others hull vertices.
    const bool gradeStart = i > 0, gradeEnd = i + 2 < c2.size();
    const bool onDeck = c2.size() > 2 && ((i == 0 && deckEdge(c2[1])) || (i + 2 == c2.size() && deckEdge(c2[i])));
    const int cnt = onDeck && (c2[i + 1] - c2[i]).norm() < 0.25 * hw ? 2 : nn;
    for (int j = 0; j < cnt; ++j)
      pc.p.push_back(c2[i] + (c2[i + 1] - c2[i]) * H.nodeFraction(j, cnt, gradeStart, gradeEnd));
    pc.p.back() = c2[i + 1];
    P.push_back(std::move(pc));
  }
}

void Tank::paddleStroke(double t, const FreeSurfaceState& s, double& X, double& Xd, double& Xdd) const {
  wm_.displacement(t, X, Xd, Xdd);
  if (!active_.enabled()) return;
  NWT_ASSERT(s.paddle.size() == ActiveAbsorber::kStates, "the active absorber's states");
  double Xc, Vc;
  active_.correction(t, s.y(0), s.paddle, Xc, Vc);
  X += Xc;
  Xd += Vc;
}

void Tank::calcPaddle(double t, const FreeSurfaceState& s, double& X, double& theta) const {
  double Xd, Xdd, thd, thdd;
  paddleStroke(t, s, X, Xd, Xdd);
  theta = 0.0;
  if (o_.wavemaker.type == WavemakerType::Flap) wm_.angleOf(X, Xd, Xdd, theta, thd, thdd);
}

std::vector<Piece> Tank::buildPieces(double t, const FreeSurfaceState& s, TankEvaluation& ev) const {
  const double L = o_.tank.length, h = o_.tank.depth;  // h: the depth at the wavemaker
  const int n = s.size(), ng = s.numSegments();
  NWT_ASSERT(ng == getNumBodies() + 1, "one free-surface segment more than bodies");
  double X, Xd, Xdd;
  paddleStroke(t, s, X, Xd, Xdd);
  ev.wavemaker = wm_.motionOf(X, Xd, Xdd);
  const RigidMotion& wm = ev.wavemaker;
  const auto type = o_.wavemaker.type;
  // Left end of the free surface on the wavemaker, right end on the far wall.
  Eigen::Vector2d left(s.x(0), s.y(0)), bottomLeft(0.0, -h), wmLow(0.0, -h);
  if (type == WavemakerType::Flap) {
    double th, thd, thdd;
    wm_.angleOf(X, Xd, Xdd, th, thd, thdd);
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
    if (!(s.y(j) > -calcDepth(s.x(j))))
      throw RunError(t, s.x(j), detail::cat("free surface reached the bottom at x = ", s.x(j), " m (y = ", s.y(j),
                                            " m, the bottom at ", -calcDepth(s.x(j)), " m)"));
  for (int k = 0; k < getNumBodies(); ++k) {
    const Eigen::Vector2d c = ev.bodies[k].p_WB;
    if (!(c.x() > left.x() && c.x() < L && c.y() > -calcDepth(c.x())))
      throw RunError(t, c.x(), detail::cat(hulls_[k].label(k), " left the tank (origin at x = ", c.x(), " m, y = ", c.y(), " m)"));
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

}  // namespace nwt::bem
