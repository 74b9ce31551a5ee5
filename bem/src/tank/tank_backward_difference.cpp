// Tank: the seed's explicit schemes, kept for comparison: dPhi/dt on the wavemaker
// and on the hulls from a backward difference in time.
#include "nwt/bem/tank/tank.h"

#include <algorithm>
#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bem/geometry/spline.h"

namespace nwt::bem {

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
  r.s_phi.resize(getNumBodies());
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
  ev.hasBodyLoads = false;  // ev.pressure is this pressure now: calcMeasurements() integrates it
  const TankMeasurements meas = calcMeasurements(ev);
  BodyLoads L;
  L.F0.setZero(3 * getNumBodies());
  L.Ma.setZero(3 * getNumBodies(), 3 * getNumBodies());
  for (int k = 0; k < getNumBodies(); ++k) L.F0.segment<3>(3 * k) = meas.bodyLoads[k];
  return L;
}

}  // namespace nwt::bem
