// Tank: the measurements of an evaluation (volume, energy, wavemaker and hull loads)
// and the surface elevation at a gauge.
#include "nwt/bem/tank/tank.h"

#include <cmath>

#include "nwt/bem/geometry/quadrature.h"
#include "nwt/bem/geometry/spline.h"

namespace nwt::bem {

TankMeasurements Tank::calcMeasurements(const TankEvaluation& ev) const {
  const BoundaryMesh& m = ev.mesh;
  const double rho = o_.fluid.density, g = o_.fluid.gravity;
  TankMeasurements out;
  out.volume = m.area();
  out.kinetic = 0.5 * rho * m.integrateProduct(ev.phi, &ev.phin);
  out.potential = rho * g * m.firstMomentY() - stillPotential_;
  if (ev.hasPressure && m.piece(ev.wmPiece).kind == PieceKind::Wavemaker) {
    const QuadratureRule& q = gaussLegendre(BoundaryMesh::kRuleOrder);
    const Eigen::Vector2d ref = m.position(m.node(ev.wmPiece, m.pieceSize(ev.wmPiece) - 1));
    for (int e = 0; e < m.numElements(); ++e) {
      const auto& E = m.element(e);
      if (E.piece != ev.wmPiece) continue;
      const double h = E.s1 - E.s0;
      const BoundaryMesh::Point* pts = m.rulePoints(e);
      for (int gq = 0; gq < BoundaryMesh::kRuleOrder; ++gq) {
        const auto& P = pts[gq];
        double p = 0.0;
        for (int a = 0; a < E.np; ++a) p += P.N[a] * ev.pressure(E.first + a);
        const Eigen::Vector2d nJ(P.dp.y(), -P.dp.x());  // n |dp/ds|
        const Eigen::Vector2d dF = q.w[gq] * h * p * nJ;
        out.wavemakerForce += dF;
        const Eigen::Vector2d r = P.p - ref;
        out.wavemakerMoment += r.x() * dF.y() - r.y() * dF.x();
        out.wavemakerPower -= dF.dot(ev.wavemaker.velocity(P.p));
      }
    }
  }
  if (ev.hasPressure && getNumBodies() > 0 && ev.hasBodyLoads &&
      o_.solver.body_loads == BodyLoadsMethod::GreenIdentity) {
    out.bodyLoads.assign(getNumBodies(), Eigen::Vector3d::Zero());
    Eigen::VectorXd F = ev.loads.F0;
    if (ev.bodyAccel.size() == F.size()) F -= ev.loads.Ma * ev.bodyAccel;
    for (int k = 0; k < getNumBodies(); ++k) out.bodyLoads[k] = F.segment<3>(3 * k);
  } else if (ev.hasPressure && getNumBodies() > 0) {
    out.bodyLoads.assign(getNumBodies(), Eigen::Vector3d::Zero());
    const QuadratureRule& q = gaussLegendre(BoundaryMesh::kRuleOrder);
    for (int e = 0; e < m.numElements(); ++e) {
      const auto& E = m.element(e);
      const Piece& P = m.piece(E.piece);
      if (P.kind != PieceKind::Body) continue;
      const double h = E.s1 - E.s0;
      const BoundaryMesh::Point* pts = m.rulePoints(e);
      for (int gq = 0; gq < BoundaryMesh::kRuleOrder; ++gq) {
        const auto& Pt = pts[gq];
        double p = 0.0;
        for (int a = 0; a < E.np; ++a) p += Pt.N[a] * ev.pressure(E.first + a);
        const Eigen::Vector2d dF = q.w[gq] * h * p * Eigen::Vector2d(Pt.dp.y(), -Pt.dp.x());
        const Eigen::Vector2d d = Pt.p - ev.bodies[P.tag].p_WB;
        out.bodyLoads[P.tag] += Eigen::Vector3d(dF.x(), dF.y(), d.x() * dF.y() - d.y() * dF.x());
      }
    }
  }
  return out;
}

double Tank::calcGauge(const FreeSurfaceState& s, int g, double t) const {
  const GaugeOptions& gauge = o_.gauges.at(g);
  return gauge.incident ? incident_.calcElevation(gauge.x, t) : calcElevation(s, gauge.x);
}

double Tank::calcElevation(const FreeSurfaceState& s, double x) const {
  for (int g = 0, o = 0; g < s.numSegments(); o += s.segments[g++]) {
    const int n = s.segments[g];
    if (x < s.x(o) || x > s.x(o + n - 1)) continue;
    std::vector<double> c(n, 0.0), xs(n), ys(n);
    for (int j = 0; j < n; ++j) {
      xs[j] = s.x(o + j);
      ys[j] = s.y(o + j);
      if (j > 0) c[j] = c[j - 1] + std::hypot(xs[j] - xs[j - 1], ys[j] - ys[j - 1]);
    }
    const CubicSpline sx(c, xs), sy(c, ys);
    int k = 0;
    while (k < n - 2 && xs[k + 1] < x) ++k;
    double lo = c[k], hi = c[k + 1], sm = 0.5 * (lo + hi);
    for (int it = 0; it < 60; ++it) {  // bisection on the monotone x(s) of this interval
      sm = 0.5 * (lo + hi);
      if (sx.eval(k, sm, 0) < x) lo = sm;
      else hi = sm;
    }
    return sy.eval(k, sm, 0);
  }
  return NAN;  // under a body, or outside the surface
}

}  // namespace nwt::bem
