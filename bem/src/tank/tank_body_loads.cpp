// Tank: the hull loads by the added-mass modes, with the corner modes
// (CornerSingularities) and Green's identity for the phit0 moments.
#include "nwt/bem/tank/tank.h"

#include <vector>

#include "nwt/bem/geometry/corner_singularity.h"
#include "nwt/bem/error.h"

namespace nwt::bem {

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
  const int N = m.numNodes(), nm = 3 * getNumBodies();
  const Eigen::VectorXd &phis = ev.phis, &phiss = ev.phiss;
  Eigen::VectorXd qreg = phitn.col(0);  // Neumann data; on straight hull pieces without V_n Phi_ss
  Eigen::VectorXd Vn = Eigen::VectorXd::Zero(N);
  // psi_i,s per node (rows: modes) on the straight hull pieces without a convex corner.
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
  // The integrands are (scalar at a Gauss point) x (psi_i, psi_i,s or dpsi_i/dn
  // interpolated there). Each scalar times the basis is gathered onto the nodes
  // (cPsi, cPsis, cPsin), and the nodal psi's are applied once at the end: the same
  // sums as point by point, without an nm-vector per point. The corner elements'
  // psi_s, from `cs` at the point, are added there.
  Eigen::VectorXd I = Eigen::VectorXd::Zero(nm), ds(1 + nm);
  Eigen::VectorXd cPsi = Eigen::VectorXd::Zero(N), cPsis = Eigen::VectorXd::Zero(N), cPsin = Eigen::VectorXd::Zero(N);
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
      if (P.dirichlet) {  // - int phit0 dpsi_i/dn ds
        double fv = 0.0;
        for (int a = 0; a < E.np; ++a) fv += Pt.N[a] * phit(E.first + a, 0);
        for (int a = 0; a < E.np; ++a) cPsin(E.first + a) -= (w * fv) * Pt.N[a];
        continue;
      }
      double qv = 0.0, ps = 0.0;
      for (int a = 0; a < E.np; ++a) {
        qv += Pt.N[a] * qreg(E.first + a);
        if (byParts) ps += Pt.N[a] * phis(E.first + a);
      }
      if (corner) {
        cs.derivative(e, Pt, ds.data());
        ps = ds(0);
      }
      double kPsi = w * qv, kPsis = 0.0;  // the factors of psi_i and psi_i,s
      if (byParts) {
        const BodyState& b = ev.bodies[P.tag];
        const Eigen::Vector2d t = Pt.dp / J, n(t.y(), -t.x());
        const double vn = b.velocityAt(Pt.p).dot(n);
        const double dvn = b.omega * Eigen::Vector2d(-t.y(), t.x()).dot(n);  // d(V.n)/ds = w (e_z x t).n
        kPsi -= w * b.omega * ps + w * ps * dvn;  // the -omega Phi_s term of q0; by parts
        kPsis = -w * ps * vn;
      }
      for (int a = 0; a < E.np; ++a) cPsi(E.first + a) += kPsi * Pt.N[a];
      if (corner) I += kPsis * ds.tail(nm);
      else if (byParts)
        for (int a = 0; a < E.np; ++a) cPsis(E.first + a) += kPsis * Pt.N[a];
    }
  }
  I.noalias() += ev.psi.transpose() * cPsi;
  I.noalias() += psisT * cPsis;
  I.noalias() += phitn.rightCols(nm).transpose() * cPsin;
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
      I += ((end == 0 ? -1.0 : 1.0) * Vn(i) * phisEnd) * ev.psi.row(i).transpose();
    }
  }
  return I;
}

const BodyLoads& Tank::calcBodyLoads(TankEvaluation& ev) const {
  const BoundaryMesh& m = ev.mesh;
  const int N = m.numNodes(), nb = getNumBodies(), nm = 3 * nb;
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

}  // namespace nwt::bem
