// Tank: the dPhi/dt problem (its known Dirichlet and Neumann data) and the
// Bernoulli pressure.
#include "nwt/bem/tank.h"

#include "nwt/bem/error.h"

namespace nwt::bem {

Eigen::VectorXd Tank::calcSurfacePhit(const TankEvaluation& ev, const Eigen::VectorXd& phis) const {
  const BoundaryMesh& m = ev.mesh;
  const double g = o_.fluid.gravity;
  Eigen::VectorXd phit = Eigen::VectorXd::Zero(m.numNodes());
  for (int i = 0; i < m.numNodes(); ++i) {
    if (!m.dirichlet(i)) continue;
    const Eigen::Vector2d& p = m.position(i);
    const Eigen::Vector2d u = phis(i) * m.tangent(i) + ev.phin(i) * m.normal(i);
    phit(i) = -g * p.y() - 0.5 * u.squaredNorm() - calcBeachDamping(p.x()) * ev.phi(i);
    if (ev.zoneNu.size() > 0 && ev.zoneNu(i) > 0.0)  // wave_absorber.h, Tank::calcAbsorberTargets
      phit(i) -= ev.zoneNu(i) * (ev.phi(i) - ev.zonePhi(i));
  }
  if (ev.breakingPhit.size() == phit.size()) phit += ev.breakingPhit;  // breaking.h: -2 nu phi_zz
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

void Tank::calcPressure(TankEvaluation& ev, const Eigen::VectorXd* bodyAccel) const {
  const BoundaryMesh& m = ev.mesh;
  NWT_ASSERT(ev.phis.size() == m.numNodes() && ev.phiss.size() == m.numNodes(), "calcPressure before evaluate");
  const Eigen::VectorXd &phis = ev.phis, &phiss = ev.phiss;
  if (getNumBodies() > 0) {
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

}  // namespace nwt::bem
