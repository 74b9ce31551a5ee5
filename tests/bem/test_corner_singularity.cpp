// CornerSingularities: the r^lambda corner mode of a harmonic function at a convex
// body corner, recovered from nodal values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "nwt/bem/geometry/corner_singularity.h"

using namespace nwt::bem;

namespace {
// The fluid is the square [-1, 1]^2 less the body quadrant [0, 1] x [-1, 0]: a corner
// of fluid angle 3 pi / 2 at the origin between the body faces x = 0 (face a, going
// up) and y = 0 (face b, going right); n points into the body.
std::vector<Piece> lShape(int n) {
  auto line = [n](Eigen::Vector2d a, Eigen::Vector2d b, PieceKind kind) {
    Piece p{kind, false, false, kind == PieceKind::Body ? 0 : -1, {}};
    for (int j = 0; j < n; ++j) p.p.push_back(a + (b - a) * (j / (n - 1.0)));
    return p;
  };
  return {line({0, -1}, {0, 0}, PieceKind::Body), line({0, 0}, {1, 0}, PieceKind::Body),
          line({1, 0}, {1, 1}, PieceKind::Wall),  line({1, 1}, {-1, 1}, PieceKind::Wall),
          line({-1, 1}, {-1, -1}, PieceKind::Wall), line({-1, -1}, {0, -1}, PieceKind::Wall)};
}
constexpr double kLambda = 2.0 / 3.0;
// f = A r^(2/3) cos(2 theta / 3) + 0.3 x - 0.2 y + 0.1 (x^2 - y^2), theta in [0, 3 pi/2]
// from the positive x axis through the fluid.
double theta(const Eigen::Vector2d& p) {
  double t = std::atan2(p.y(), p.x());
  return t < -M_PI / 2 + 1e-12 ? t + 2 * M_PI : t;  // face a (x = 0, y < 0) is 3 pi / 2
}
double f(const Eigen::Vector2d& p, double A) {
  return A * std::pow(p.norm(), kLambda) * std::cos(kLambda * theta(p)) + 0.3 * p.x() - 0.2 * p.y() +
         0.1 * (p.x() * p.x() - p.y() * p.y());
}
Eigen::Vector2d grad(const Eigen::Vector2d& p, double A) {
  const double r = p.norm(), t = theta(p);
  const double fr = A * kLambda * std::pow(r, kLambda - 1) * std::cos(kLambda * t);
  const double ft = -A * kLambda * std::pow(r, kLambda - 1) * std::sin(kLambda * t);  // (1/r) df/dtheta
  const Eigen::Vector2d er(std::cos(t), std::sin(t)), et(-std::sin(t), std::cos(t));
  return fr * er + ft * et + Eigen::Vector2d(0.3 + 0.2 * p.x(), -0.2 - 0.2 * p.y());
}
}  // namespace

// Hand-computable: the corner is found with lambda = 2/3, A is recovered and f_s at
// the Gauss points of the body faces matches the exact derivative, also on the
// elements next to the corner where f_s ~ r^(-1/3). Measured: A within 0.77 % with
// 9 nodes a face (h = 0.125 m; the r^2 term biases the fit) and 0.12 % with 33, f_s
// within 0.74 % / 0.12 % of the largest |f_s| on the elements. Tolerances 1.5 % / 0.3 %.
TEST(CornerSingularities, RecoversTheCornerModeOfAnLShape) {
  const double A = 1.7;
  for (int n : {9, 33}) {
    const BoundaryMesh m(lShape(n));
    Eigen::MatrixXd F(m.numNodes(), 1), Fn(m.numNodes(), 1);
    for (int i = 0; i < m.numNodes(); ++i) {
      F(i, 0) = f(m.position(i), A);
      Fn(i, 0) = m.pieceOf(i) <= 1 && m.position(i).norm() > 0 ? grad(m.position(i), A).dot(m.normal(i)) : 0.0;
    }
    // the Neumann data at the corner double nodes: grad of the regular part . n
    Fn(m.node(0, n - 1), 0) = Eigen::Vector2d(0.3, -0.2).dot(m.normal(m.node(0, n - 1)));
    Fn(m.node(1, 0), 0) = Eigen::Vector2d(0.3, -0.2).dot(m.normal(m.node(1, 0)));
    const CornerSingularities cs(m, F, Fn);
    ASSERT_EQ(cs.numCorners(), 1);
    EXPECT_NEAR(cs.exponent(0), kLambda, 1e-12);
    EXPECT_NEAR(cs.coefficient(0, 0) / A, 1.0, n == 9 ? 0.015 : 0.003) << n << " nodes";
    double err = 0.0, scale = 0.0;
    int singular = 0;
    for (int e = 0; e < m.numElements(); ++e) {
      const auto& E = m.element(e);
      if (E.piece > 1) continue;
      bool atStart = false;
      std::vector<double> x, w;
      if (cs.singularEnd(e, &atStart)) {
        ++singular;
        EXPECT_EQ(atStart, E.piece == 1);
        CornerSingularities::singularRule(atStart, 8, x, w);
      } else {
        x = {0.1, 0.5, 0.9};
      }
      BoundaryMesh::Point pts[BoundaryMesh::kMaxBatch];
      m.evalRule(e, x, pts);
      for (size_t g = 0; g < x.size(); ++g) {
        double fs = 0.0;
        cs.derivative(e, pts[g], &fs);
        const double exact = grad(pts[g].p, A).dot(pts[g].dp.normalized());
        err = std::max(err, std::abs(fs - exact));
        scale = std::max(scale, std::abs(exact));
      }
    }
    EXPECT_EQ(singular, 2);
    EXPECT_LT(err, (n == 9 ? 0.015 : 0.003) * scale) << n << " nodes: err " << err << " scale " << scale;
    RecordProperty("A_ratio_" + std::to_string(n), std::to_string(cs.coefficient(0, 0) / A));
    RecordProperty("fs_err_rel_" + std::to_string(n), std::to_string(err / scale));
  }
}

// The substituted rule x = tau^3 integrates the corner's r^(2 lambda - 2) (the |u|^2
// of the loads) exactly enough: int_0^1 x^(-2/3) dx = 3.
TEST(CornerSingularities, SingularRuleIntegratesTheCornerPower) {
  std::vector<double> x, w;
  CornerSingularities::singularRule(true, 8, x, w);
  double s = 0.0;
  for (size_t g = 0; g < x.size(); ++g) s += w[g] * std::pow(x[g], -2.0 / 3.0);
  EXPECT_NEAR(s, 3.0, 3e-6);
  CornerSingularities::singularRule(false, 8, x, w);
  s = 0.0;
  for (size_t g = 0; g < x.size(); ++g) s += w[g] * std::pow(1.0 - x[g], -2.0 / 3.0);
  EXPECT_NEAR(s, 3.0, 3e-6);
}
