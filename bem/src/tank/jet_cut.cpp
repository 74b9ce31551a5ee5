// The after-step treatment of the waterlines (jet_cut.h): contacts re-solved on the
// hulls' outlines, nodes inside a hull dropped, run-up jets cut, water over a deck edge
// spilled, each segment's node count restored.
#include "nwt/bem/tank/jet_cut.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "nwt/bem/detail/str.h"
#include "nwt/bem/error.h"
#include "nwt/bem/geometry/quadrature.h"
#include "nwt/bem/geometry/spline.h"
#include "nwt/bem/tank/tank.h"
#include "nwt/bem/tank/waterline.h"

namespace nwt::bem {
namespace {

using Vec = Eigen::Vector2d;

/// One contact's nodes, from the contact outward, in the body frame B.
struct Side {
  std::vector<Vec> p;
  std::vector<double> phi;
};

/// A change of one contact: the first `drop` nodes replaced by the new contact.
struct Cut {
  ContactChange kind = ContactChange::None;
  int drop = 0;            // leading nodes dropped (P_0 .. P_{drop-1})
  Vec contact{0, 0};       // the new contact (B)
  double phi = 0;          // its Phi
  double span = 0;         // along the surface [m]
};

/// Arc length along the polyline from p[0] to p[j].
double arcTo(const std::vector<Vec>& p, int j) {
  double s = 0.0;
  for (int i = 1; i <= j; ++i) s += (p[i] - p[i - 1]).norm();
  return s;
}

/// The same along a polyline (the hull's straight edges).
void polylineMoments(const std::vector<Vec>& pts, double& a, double& m) {
  a = m = 0.0;
  for (size_t k = 0; k + 1 < pts.size(); ++k) {
    const Vec &p = pts[k], d = pts[k + 1] - pts[k];
    a += (p.x() + 0.5 * d.x()) * d.y();
    m += d.y() * (p.x() * p.y() + 0.5 * (p.x() * d.y() + p.y() * d.x()) + d.x() * d.y() / 3.0);
  }
}

/// A cut at the surface's node J: the nodes before it dropped, the new contact its closest
/// point f of the outline, with J's Phi (the cut runs normal to the outline).
Cut cutAt(ContactChange kind, const Side& sd, int J, const HullOutline::Foot& f) {
  Cut c;
  c.kind = kind;
  c.drop = J;
  c.contact = f.p;
  c.phi = sd.phi[J];
  c.span = arcTo(sd.p, J);
  return c;
}

/// Whether a contact at p (B) reached its deck edge on `side` within the step and is not on it
/// yet: the boundary has it at the edge (its closest point within kVertexSnap h of the edge,
/// Tank::projectOnHull) but it is not at the edge (isAtDeckEdge), so not yet held
/// (pinContactsAtDeckEdges). Put on the edge, it is held from the next step on.
bool reachedDeckEdge(const HullOutline& O, const Vec& p, int side, double h) {
  if (!(O.deckSpan() > 0.0) || isAtDeckEdge(O, p, side, h)) return false;
  const Vec edge = O.at(O.deckEdge(side));
  return (O.snapped(p, kVertexSnap * h).p - edge).norm() <= 1e-12 * O.length();
}

/// Step 1: nodes inside the outline (a repair); else a contact off it: back on it, or,
/// when it climbed past its deck edge (its closest point is the edge and it is above the
/// deck level), onto the deck just inboard of the edge, the old contact kept as the next
/// node (the water goes over the edge: an Overtopping event without volume).
Cut findRepair(const HullOutline& O, const Side& sd, double h, int side) {
  Cut c;
  const int n = static_cast<int>(sd.p.size());
  int J = -1;
  for (int j = 1; j + 1 < n; ++j)
    if (O.inside(sd.p[j])) J = j;
  const HullOutline::Foot f0 = O.closest(sd.p[0]);
  if (J < 0 && O.inside(sd.p[0]) && f0.dist > kContactDrift * h) J = 0;
  if (J >= 0) {
    double u, s;
    if (!O.firstCrossing(sd.p[J + 1], sd.p[J], u, s)) return c;
    (void)s;  // cannot happen: one end in, one out
    c.kind = ContactChange::Repaired;
    c.drop = J + 1;
    c.contact = sd.p[J + 1] + u * (sd.p[J] - sd.p[J + 1]);
    c.phi = sd.phi[J + 1] + u * (sd.phi[J] - sd.phi[J + 1]);
    c.span = arcTo(sd.p, J) + (c.contact - sd.p[J]).norm();
    return c;
  }
  const double sE = O.deckEdge(side);
  // A contact held at the deck edge (waterline.h, pinContactsAtDeckEdges) whose next node is
  // above the deck level: the water goes over the edge, the contact onto the deck h/4 inboard,
  // the old one (at the edge, on the outline) dropped.
  if (O.deckSpan() > 0.0 && n > 1 && std::abs(O.arcBetween(f0.s, sE)) <= kVertexSnap * h &&
      f0.dist <= kContactDrift * h && sd.p[1].y() > O.deckLevel() + kContactDrift * h) {
    c.kind = ContactChange::Overtopping;
    c.drop = 1;
    c.contact = O.at(sE + side * std::min(0.25 * h, 0.25 * O.deckSpan()));
    c.phi = sd.phi[0];
    return c;
  }
  // Within kVertexSnap h of the edge: the boundary has the contact at the edge itself then
  // (Tank::projectOnHull), and a contact that rose along the face's line past it lies on
  // the cone of both edges' normals, its closest point either the edge or the deck next to it.
  const bool pastEdge = f0.dist > kContactDrift * h && std::abs(O.arcBetween(f0.s, sE)) <= kVertexSnap * h &&
                        sd.p[0].y() > O.deckLevel() + kContactDrift * h;
  if (!pastEdge && reachedDeckEdge(O, sd.p[0], side, h)) {
    c.kind = ContactChange::Projected;
    c.drop = 1;
    c.contact = O.at(sE);
    c.phi = sd.phi[0];
    return c;
  }
  if (!(f0.dist > kContactDrift * h)) return c;
  if (pastEdge && O.deckSpan() > 0.0) {
    c.kind = ContactChange::Overtopping;
    c.drop = 0;  // inserted in front of the old contact
    c.contact = O.at(sE + side * std::min(0.25 * h, 0.25 * O.deckSpan()));
    c.phi = sd.phi[0];
    return c;
  }
  c.kind = ContactChange::Projected;
  c.drop = 1;
  c.contact = f0.p;
  c.phi = sd.phi[0];
  return c;
}

/// Step 2, water on the deck that has run more than half the deck's width from its edge:
/// the layer is cut at its first node off the deck (outboard of the edge), back to that
/// node's closest point of the outline.
Cut findDeckLayer(const HullOutline& O, const Side& sd, int side) {
  Cut c;
  const int n = static_cast<int>(sd.p.size());
  const double s0 = O.closest(sd.p[0]).s, sE = O.deckEdge(side);
  if (!O.onDeck(s0) || std::abs(O.arcBetween(sE, s0)) <= 0.5 * O.deckSpan()) return c;
  const double xE = O.at(sE).x();
  int J = 1;
  while (J + 2 < n && side * (sd.p[J].x() - xE) <= 0.0) ++J;
  return cutAt(ContactChange::Overtopping, sd, J, O.closest(sd.p[J]));
}

/// Step 3: a thin run-up film on the face: cut where it is h thick if it is longer than
/// h / sin(jetAngle).
Cut findJet(const HullOutline& O, const Side& sd, double h, double jetAngle, int side) {
  Cut c;
  const int n = static_cast<int>(sd.p.size());
  double dPrev = 0.0;
  for (int j = 1; j + 1 < n; ++j) {
    const HullOutline::Foot f = O.closest(sd.p[j]);
    // The surface's normal out of the fluid: the left-to-right tangent turned by +90 deg.
    const Vec t = double(side) * (sd.p[j + 1] - sd.p[j - 1]);
    const Vec nrm(-t.y(), t.x());
    const bool film = f.dist < h && (f.p - sd.p[j]).dot(nrm) < 0.0;
    if (film) {
      dPrev = f.dist;
      continue;
    }
    if (j < 2) return c;  // no film beyond the contact
    // The length at which the film's thickness reaches h (between nodes j-1 and j).
    const double sPrev = arcTo(sd.p, j - 1), seg = (sd.p[j] - sd.p[j - 1]).norm();
    const double frac = f.dist > dPrev ? std::clamp((h - dPrev) / (f.dist - dPrev), 0.0, 1.0) : 1.0;
    const double L = sPrev + frac * seg;
    if (!(L * std::sin(jetAngle) > h)) return c;
    return cutAt(ContactChange::JetCut, sd, j, f);
  }
  return c;
}

/// A cut of a layer on the deck at node J = c.drop: the new contact on the deck the height
/// of J above the deck level inboard of J's foot (of the deck edge when J lies outboard of
/// it), a cut at 45 deg to the deck in B, not normal to it. A cut normal to the deck left the
/// surface standing vertically over the new contact (its next node straight above it, at
/// J's height: 2.5 cm over hull 1's deck edge in the survival case Hs 0.14 m, Tp 1.4 s at
/// t = 18.71 s), which the next step tipped over the contact ("free-surface nodes
/// crossed"). The new contact's Phi is the layer's, interpolated along the deck between the
/// nodes over it (Phi varies little across a thin layer; J's own Phi, 2-5 cm outboard, set a
/// backflow at the contact that tipped the surface over it, 0.1 s later). No cut (kind
/// None) when the layer is no longer along the deck than J's height: it is not a film there.
Cut obliqueOnDeck(const HullOutline& O, const Side& sd, int side, Cut c) {
  const int J = c.drop;
  const HullOutline::Foot f = O.closest(sd.p[J]);
  const double s0 = O.onDeck(f.s) ? f.s : O.deckEdge(side), height = std::max(0.0, sd.p[J].y() - O.deckLevel());
  const double arc = O.arcBetween(s0, O.closest(sd.p[0]).s);
  if (!(std::abs(arc) > height)) return Cut{};
  const double a = std::copysign(height, arc);  // the new contact, from s0 along the deck
  c.contact = O.at(s0 + a);
  for (int k = 0; k < J; ++k) {
    const double a0 = O.arcBetween(s0, O.closest(sd.p[k]).s), a1 = O.arcBetween(s0, O.closest(sd.p[k + 1]).s);
    if ((a0 - a) * (a1 - a) <= 0.0 && a0 != a1) {
      c.phi = sd.phi[k] + (a - a0) / (a1 - a0) * (sd.phi[k + 1] - sd.phi[k]);
      break;
    }
  }
  return c;
}

/// Drops the first cut.drop nodes and puts the new contact in front.
void applyCut(Side& sd, const Cut& c) {
  sd.p.erase(sd.p.begin(), sd.p.begin() + c.drop);
  sd.phi.erase(sd.phi.begin(), sd.phi.begin() + c.drop);
  sd.p.insert(sd.p.begin(), c.contact);
  sd.phi.insert(sd.phi.begin(), c.phi);
}

/// Restores n nodes. The new contact and the node after it stay (the first element, a cut
/// or the water's way onto the deck, keeps its straight line); the next K + 1 of sd's m
/// nodes, from index 1, K = min(m - 3, max(|d| + 4, 2 |d|)), d = n - m (< 0 after an
/// insertion), become K + d + 1 nodes spread evenly in chord length along the cubic
/// splines x(c), y(c), Phi(c) through them and two more. Returns the number of leading
/// nodes of the result that are new, K + d + 1 (from there on the old nodes, index for
/// index: the tail of sd is the old segment's, shifted by d).
int restoreCount(Side& sd, int n) {
  for (size_t j = 1; j < sd.p.size(); ++j)  // a new contact on a node (a crossing at its end): one point
    if ((sd.p[j] - sd.p[j - 1]).norm() <= 1e-12) {
      sd.p.erase(sd.p.begin() + j);
      sd.phi.erase(sd.phi.begin() + j);
      --j;
    }
  const int m = static_cast<int>(sd.p.size()), d = n - m;
  if (d == 0) return 1;
  const int K = std::min(m - 3, std::max(std::abs(d) + 4, 2 * std::abs(d))), q = std::min(m - 1, K + 3);
  std::vector<double> cc(q, 0.0), xs(q), ys(q), ps(q);
  for (int j = 0; j < q; ++j) {
    if (j > 0) cc[j] = cc[j - 1] + (sd.p[1 + j] - sd.p[j]).norm();
    xs[j] = sd.p[1 + j].x(), ys[j] = sd.p[1 + j].y(), ps[j] = sd.phi[1 + j];
  }
  const CubicSpline sx(cc, xs), sy(cc, ys), sp(cc, ps);
  std::vector<Vec> p{sd.p[0], sd.p[1]};
  std::vector<double> phi{sd.phi[0], sd.phi[1]};
  for (int j = 1; j < K + d; ++j) {
    const double c = cc[K] * j / (K + d);
    p.emplace_back(sx.value(c), sy.value(c));
    phi.push_back(sp.value(c));
  }
  p.insert(p.end(), sd.p.begin() + 1 + K, sd.p.end());
  phi.insert(phi.end(), sd.phi.begin() + 1 + K, sd.phi.end());
  sd.p = std::move(p);
  sd.phi = std::move(phi);
  return K + d + 1;
}

std::string hullName(const HullSection& h, int k) { return h.name.empty() ? detail::cat("body ", k) : h.name; }

/// The change of the fluid's area [m^2] and of its int y dA [m^3] (in W) when the contact
/// side's nodes `old` became `now` (they agree from index `window` on), as the boundary
/// has them: the free-surface piece's splines before and after (each contact at its
/// closest point of the outline, or a vertex within kVertexSnap h: where the boundary puts
/// it; with oldAtFoot the old contact at its closest point: where the flow put it) and the
/// outline between the two contacts, along which the boundary runs from the
/// right contact and to the left one.
void areaChange(const HullOutline& O, const BodyState& b, const Side& old, const Side& now, int window, int side,
                double h, double& dA, double& dM, bool oldAtFoot = false) {
  const int n = static_cast<int>(old.p.size());
  // The contacts where the boundary has them: their closest points, or a vertex within
  // kVertexSnap h (Tank::projectOnHull).
  const HullOutline::Foot fNew = O.snapped(now.p[0], kVertexSnap * h),
                          fOld = oldAtFoot ? O.closest(old.p[0]) : O.snapped(old.p[0], kVertexSnap * h);
  std::vector<Vec> before(n), after(n);  // in the piece's order, right to left
  for (int j = 0; j < n; ++j) {
    const int jj = side > 0 ? n - 1 - j : j;  // the piece's node j is the contact side's jj
    after[j] = b.toWorld(jj == 0 ? fNew.p : jj < window ? now.p[jj] : old.p[jj]);
    before[j] = jj == 0 ? b.toWorld(fOld.p) : b.toWorld(old.p[jj]);
  }
  double a0, m0, a1, m1, ap, mp;
  calcSplineMoments(before, a0, m0);
  calcSplineMoments(after, a1, m1);
  const double sNew = fNew.s, sOld = fOld.s;
  std::vector<Vec> path;
  for (const Vec& q : O.path(sNew, sOld, O.arcBetween(sNew, sOld) >= 0.0 ? 1 : -1)) path.push_back(b.toWorld(q));
  polylineMoments(path, ap, mp);
  dA = a1 - a0 + (side > 0 ? ap : -ap);
  dM = m1 - m0 + (side > 0 ? mp : -mp);
}

/// Steps 1-3 on one contact's nodes `sd` (changed in place): the cuts made, in order.
/// Throws RunError for water over the deck edge of a hull with green_water = Stop.
std::vector<Cut> cutContact(const HullOutline& O, const HullSection& hull, int k, int side, double h, double t,
                            const BodyState& b, Side& sd) {
  std::vector<Cut> cuts;
  Cut c = findRepair(O, sd, h, side);
  if (c.kind == ContactChange::Overtopping && hull.green_water == HullSection::GreenWater::Stop) {
    const Vec at = b.toWorld(sd.p[0]);
    throw RunError(t, at.x(),
                   detail::cat("water over ", hullName(hull, k), "'s deck at t = ", t, " s (its ",
                               side < 0 ? "left" : "right", " face's contact ", at.y(),
                               " m above the still water, past the deck edge; bodies.", k, ".green_water: stop)"));
  }
  if (c.kind != ContactChange::None) cuts.push_back(c), applyCut(sd, c);
  // The surface folded along the face (a node on the contact's side in x of the next one out,
  // in the first kContactFoldPairs pairs, which Tank::isContactFold let through the step): cut
  // at the node beyond the outermost fold, normal to the face.
  int fold = -1;
  for (int m = 0; m < kContactFoldPairs && m + 1 < static_cast<int>(sd.p.size()); ++m)
    if (double(side) * (b.toWorld(sd.p[m]).x() - b.toWorld(sd.p[m + 1]).x()) >= 0.0) fold = m;
  if (fold >= 0) {
    c = cutAt(ContactChange::Repaired, sd, fold + 1, O.closest(sd.p[fold + 1]));
    cuts.push_back(c), applyCut(sd, c);
  }
  const bool onDeck = O.onDeck(O.closest(sd.p[0]).s);
  c = findJet(O, sd, h, hull.jet_angle, side);
  if (c.kind == ContactChange::None) c = findDeckLayer(O, sd, side);
  if (c.kind != ContactChange::None && onDeck) {
    c.kind = ContactChange::Overtopping;  // the water cut lies on the deck
    c = obliqueOnDeck(O, sd, side, c);
  }
  if (c.kind != ContactChange::None) cuts.push_back(c), applyCut(sd, c);
  return cuts;
}

}  // namespace

int treatWaterlines(const Tank& tank, double t, FreeSurfaceState& s, const std::vector<BodyState>& bodies,
                    EventList& events) {
  const MeshOptions& mesh = tank.getOptions().mesh;
  const double h = mesh.waterlineSpacing();
  const double rhoG = tank.getOptions().fluid.density * tank.getOptions().fluid.gravity;
  int changed = 0;
  for (int k = 0; k < tank.getNumBodies(); ++k) {
    const HullSection& hull = tank.getHulls()[k];
    const HullOutline O(hull);
    const BodyState& b = bodies[k];
    for (int side : {-1, +1}) {
      const int g = side < 0 ? k : k + 1, o = s.segmentStart(g), n = s.segments[g];
      if (n < 8) continue;  // too short to treat: left as the step left it
      auto index = [&](int j) { return side > 0 ? o + j : o + n - 1 - j; };  // from the contact outward
      Side sd;
      for (int j = 0; j < n; ++j) {
        if (!std::isfinite(s.x(index(j))) || !std::isfinite(s.y(index(j)))) return changed;  // evaluate() reports it
        sd.p.push_back(b.toBody({s.x(index(j)), s.y(index(j))}));
        sd.phi.push_back(s.phi(index(j)));
      }
      const Side old = sd;
      const double runup = s.y(index(0));  // the contact's height before
      const std::vector<Cut> cuts = cutContact(O, hull, k, side, h, t, b, sd);
      if (cuts.empty() || static_cast<int>(sd.p.size()) < 7) continue;  // nothing, or too little left to spread
      const int window = restoreCount(sd, n);
      NWT_ASSERT(static_cast<int>(sd.p.size()) == n, "a contact's treatment keeps the node count");
      for (int j = 0; j < window; ++j) {
        const Vec w = b.toWorld(sd.p[j]);
        s.x(index(j)) = w.x(), s.y(index(j)) = w.y(), s.phi(index(j)) = sd.phi[j];
      }
      ++changed;
      // One event for the contact: its strongest change (a cut, a repair, the water past
      // the deck edge), with the whole change of the fluid's area.
      const Cut* main = nullptr;
      for (const Cut& cut : cuts)
        if (cut.kind != ContactChange::Projected && (!main || cut.drop > 0)) main = &cut;
      // A contact that arrived within its deck edge's snap zone in this step (on the outline,
      // not yet at the edge: reachedDeckEdge) lay where the flow put it, at its foot, while
      // the boundary had it at the edge (Tank::projectOnHull): the area between the two,
      // which the step's volume took in at the snap, is the treatment's, booked with it
      // (alone a WaterlineRepair when nothing else changed the contact).
      const bool arrived = reachedDeckEdge(O, old.p[0], side, h) && O.closest(old.p[0]).dist <= kContactDrift * h;
      if (!main && !arrived) continue;
      double dA, dM;
      areaChange(O, b, old, sd, window, side, h, dA, dM, arrived);
      Event e;
      e.kind = !main                                     ? EventKind::WaterlineRepair
               : main->kind == ContactChange::JetCut       ? EventKind::JetCut
               : main->kind == ContactChange::Overtopping ? EventKind::Overtopping
                                                          : EventKind::WaterlineRepair;
      e.t = t;
      e.x = b.toWorld(sd.p[0]).x();
      e.body = k;
      e.side = side;
      e.volume = -dA;
      e.energy = -rhoG * dM;
      e.runup = runup;
      e.span = main ? main->span : 0.0;
      events.push_back(e);
    }
  }
  return changed;
}

}  // namespace nwt::bem
