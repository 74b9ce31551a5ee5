// Tank: one evaluation (the boundary, the Phi problem, the state derivative with
// the absorbing beach).
#include "nwt/bem/tank/tank.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/waves/breaking.h"
#include "nwt/bem/error.h"
#include "nwt/bem/detail/str.h"
#include "nwt/bem/tank/waterline.h"

namespace nwt::bem {

double Tank::calcBeachDamping(double x) const {
  if (!o_.beach.enabled) return 0.0;
  const double x0 = o_.tank.length - o_.beach.length, x1 = o_.beach.left_length;
  double q = 0.0;
  if (x > x0) q = (x - x0) / o_.beach.length;
  else if (x1 > 0.0 && x < x1) q = (x1 - x) / x1;
  return o_.beach.strength * 2.0 * M_PI * o_.wavemaker.frequency * q * q;
}

void Tank::evaluate(double t, const FreeSurfaceState& s, TankEvaluation& ev) const {
  NWT_ASSERT(getNumBodies() == 0, "a tank with bodies needs their states");
  evaluate(t, s, {}, ev);
}

void Tank::evaluate(double t, const FreeSurfaceState& s, const std::vector<BodyState>& bodies,
                    TankEvaluation& ev) const {
  checkState(t, s, bodies);
  ev.t = t;
  ev.hasPressure = false;
  ev.hasBodyLoads = false;
  ev.bodies = bodies;
  ev.segments = s.segments;
  ev.mesh = BoundaryMesh(buildPieces(t, s, ev));
  ev.solver.assemble(ev.mesh, o_.solver);
  solveOnBoundary(s, bodies, ev);
}

void Tank::checkState(double t, const FreeSurfaceState& s, const std::vector<BodyState>& bodies) const {
  NWT_ASSERT(static_cast<int>(bodies.size()) == getNumBodies(), "one BodyState per hull");
  const int n = s.size();
  // Where segment g lies, for the messages: "between body 0 and body 1".
  auto between = [&](int g) {
    const int ng = s.numSegments();
    return detail::cat("between ", g == 0 ? std::string("the wavemaker") : hulls_[g - 1].label(g - 1), " and ",
                       g + 1 == ng ? std::string("the far wall") : hulls_[g].label(g));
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
      if (!(s.x(j) > s.x(j - 1)) && !isContactFold(s, bodies, g, j))
        throw RunError(t, 0.5 * (s.x(j - 1) + s.x(j)),
                       detail::cat("free-surface nodes ", j - 1, " and ", j, " crossed (x = ", s.x(j - 1), " m, ",
                                   s.x(j), " m, y = ", s.y(j - 1), " m, ", s.y(j), " m) ", between(g),
                                   ": the surface overturned (a breaking wave) or the mesh tangled"));
  for (int k = 0; k < getNumBodies(); ++k)
    if (!bodies[k].p_WB.allFinite() || !std::isfinite(bodies[k].theta) || !bodies[k].v_WB.allFinite() ||
        !std::isfinite(bodies[k].omega))
      throw RunError(t, detail::cat("non-finite state of body ", k));
}

bool Tank::isContactFold(const FreeSurfaceState& s, const std::vector<BodyState>& bodies, int g, int j) const {
  const int o = s.segmentStart(g), cnt = s.segments[g];
  if (cnt < 8) return false;
  int k = -1, outer = -1;  // the hull, and the node of the pair farther from its contact
  if (g > 0 && j - o <= kContactFoldPairs) k = g - 1, outer = j;  // hull g-1's right contact (node o)
  else if (g + 1 < s.numSegments() && o + cnt - 1 - (j - 1) <= kContactFoldPairs) k = g, outer = j - 1;  // hull g's left
  if (k < 0) return false;
  const double h = o_.mesh.waterlineSpacing();
  return HullOutline(hulls_[k]).closest(bodies[k].toBody({s.x(outer), s.y(outer)})).dist < kContactFoldPairs * h;
}

bool Tank::reevaluate(double t, const FreeSurfaceState& s, const std::vector<BodyState>& bodies,
                      TankEvaluation& ev) const {
  NWT_ASSERT(t == ev.t && s.segments == ev.segments && bodies.size() == ev.bodies.size(),
             "reevaluate: not an evaluation at the same time and segmentation");
  checkState(t, s, bodies);
  ev.hasPressure = false;
  ev.hasBodyLoads = false;
  ev.bodies = bodies;  // before buildPieces: the hulls at these poses
  BoundaryMesh fresh(buildPieces(t, s, ev));
  const double tol = o_.time.corrector_reuse;  // 0: assemble every evaluation
  const bool reuse = tol > 0.0 && calcBoundaryChange(ev.mesh, fresh) <= tol;
  ev.mesh = std::move(fresh);  // the solver keeps its pointer: the same object, this boundary
  if (reuse) ev.solver.countReuse();
  else ev.solver.assemble(ev.mesh, o_.solver);
  solveOnBoundary(s, bodies, ev);
  return reuse;
}

double calcBoundaryChange(const BoundaryMesh& a, const BoundaryMesh& b) {
  if (a.numNodes() != b.numNodes() || a.numPieces() != b.numPieces()) return INFINITY;
  for (int k = 0; k < a.numPieces(); ++k)
    if (a.pieceSize(k) != b.pieceSize(k) || a.piece(k).kind != b.piece(k).kind) return INFINITY;
  double worst = 0.0;
  for (int e = 0; e < a.numElements(); ++e) {
    const auto& E = a.element(e);
    const double d = std::max((b.position(E.node0) - a.position(E.node0)).norm(),
                              (b.position(E.node0 + 1) - a.position(E.node0 + 1)).norm());
    worst = std::max(worst, d / E.chord);
  }
  return worst;
}

void Tank::solveOnBoundary(const FreeSurfaceState& s, const std::vector<BodyState>& bodies, TankEvaluation& ev) const {
  const int n = s.size();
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
  calcAbsorberTargets(ev);
  ev.dstate.resize(3 * n + s.paddle.size());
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
      const double nu = calcBeachDamping(p.x());
      ev.dstate(js) = u.x();
      ev.dstate(n + js) = u.y() - nu * p.y();
      ev.dstate(2 * n + js) = -g * p.y() + 0.5 * u.squaredNorm() - nu * s.phi(js);
      if (ev.zoneNu.size() > 0 && ev.zoneNu(i) > 0.0) {  // wave_absorber.h
        ev.dstate(n + js) -= ev.zoneNu(i) * (p.y() - ev.zoneEta(i));
        ev.dstate(2 * n + js) -= ev.zoneNu(i) * (s.phi(js) - ev.zonePhi(i));
      }
    }
  }
  // Where a segment's end meets its wall or hull at a thin (or nearly flat) wedge, the
  // 2x2 system above is singular: the wall side's velocity takes over (waterline.h).
  // The contact velocities of the blend and the pin are not the 2x2 system's, which
  // moves the surface with the flux Phi_n there: the area they sweep apart from it goes to
  // the next nodes (compensateContactSweep).
  const Eigen::VectorXd d0 = ev.dstate;
  blendContactVelocities(s, ev);
  pinContactsAtDeckEdges(hulls_, o_.mesh.waterlineSpacing(), s, ev);
  for (int seg = 0; seg < s.numSegments(); ++seg) {
    const int cnt = s.segments[seg], o = s.segmentStart(seg);
    for (int j : {0, cnt - 1}) {
      const int js = o + cnt - 1 - j;
      const Eigen::Vector2d du(ev.dstate(js) - d0(js), ev.dstate(n + js) - d0(n + js));
      if (((j == 0) ? seg + 1 < s.numSegments() : seg > 0) && du.squaredNorm() > 0.0)
        compensateContactSweep(s, ev, seg, j, du);
    }
  }
  if (!ev.breaking.empty()) addBreakingDamping(s, ev, o_.mesh.free_surface_spacing);  // breaking.h
  else ev.breakingPhit.resize(0);
  if (active_.enabled()) {
    // The absorber's states and the correction's acceleration, from d eta_p / dt of the
    // surface's first node (active_absorber.h): the paddle's motion with its acceleration.
    const double Vdot = active_.rates(ev.t, s.y(0), ev.dstate(n), s.paddle, ev.dstate.tail(ActiveAbsorber::kStates));
    double X, Xd, Xdd;
    paddleStroke(ev.t, s, X, Xd, Xdd);
    ev.wavemaker = wm_.motionOf(X, Xd, Xdd + Vdot);
  }
}

void Tank::calcAbsorberTargets(TankEvaluation& ev) const {
  const BoundaryMesh& m = ev.mesh;
  if (!absorber_.enabled()) {
    ev.zoneNu.resize(0), ev.zoneEta.resize(0), ev.zonePhi.resize(0);
    return;
  }
  const int N = m.numNodes();
  ev.zoneNu.setZero(N), ev.zoneEta.setZero(N), ev.zonePhi.setZero(N);
  std::vector<int> in;
  std::vector<double> x, y;
  for (int piece : ev.fsPieces)
    for (int j = 0; j < m.pieceSize(piece); ++j) {
      const int i = m.node(piece, j);
      const Eigen::Vector2d& p = m.position(i);
      if ((ev.zoneNu(i) = absorber_.damping(p.x(), ev.t)) > 0.0) in.push_back(i), x.push_back(p.x()), y.push_back(p.y());
    }
  std::vector<double> eta(in.size()), phi(in.size());
  absorber_.targets(x.data(), y.data(), static_cast<int>(in.size()), ev.t, eta.data(), phi.data());
  for (size_t k = 0; k < in.size(); ++k) ev.zoneEta(in[k]) = eta[k], ev.zonePhi(in[k]) = phi[k];
}

}  // namespace nwt::bem
