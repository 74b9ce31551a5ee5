// BoundaryMesh: the per-element points of the standard rule against evalRule, and
// the area and first moment of a rectangle by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "nwt/bem/geometry/boundary.h"
#include "nwt/bem/geometry/quadrature.h"
#include "tank_test_util.h"

using namespace nwt::bem;

namespace {
using nwt::bem::testing::line;

// [0, 2] x [-1, eta(x)], the free surface curved (a spline) when `curved`.
BoundaryMesh box(bool curved, double amplitude) {
  auto eta = [amplitude](double x) { return amplitude * std::sin(M_PI * x / 2.0); };
  std::vector<Piece> P(4);
  P[0] = {PieceKind::Bottom, false, false, -1, line({0, -1}, {2, -1}, 9)};
  P[1] = {PieceKind::Wall, false, false, -1, line({2, -1}, {2, eta(2)}, 5)};
  P[2] = {PieceKind::FreeSurface, true, curved, 0, {}};
  for (int i = 0; i < 17; ++i) {
    const double x = 2.0 * (1.0 - i / 16.0);
    P[2].p.push_back({x, eta(x)});
  }
  P[3] = {PieceKind::Wall, false, false, -1, line({0, eta(0)}, {0, -1}, 5)};
  return BoundaryMesh(P);
}
}  // namespace

// Fast path against brute force: the stored points are evalRule's, bit for bit, on
// straight and curved pieces.
TEST(BoundaryMesh, RulePointsAreEvalRuleOfEachElement) {
  const BoundaryMesh m = box(true, 0.1);
  const QuadratureRule& q = gaussLegendre(BoundaryMesh::kRuleOrder);
  BoundaryMesh::Point ref[BoundaryMesh::kMaxBatch];
  for (int e = 0; e < m.numElements(); ++e) {
    m.evalRule(e, q.x, ref);
    const BoundaryMesh::Point* got = m.rulePoints(e);
    for (int g = 0; g < BoundaryMesh::kRuleOrder; ++g) {
      EXPECT_EQ(got[g].p, ref[g].p) << "element " << e << " point " << g;
      EXPECT_EQ(got[g].dp, ref[g].dp) << "element " << e << " point " << g;
      EXPECT_EQ(std::memcmp(got[g].N, ref[g].N, sizeof ref[g].N), 0) << "element " << e << " point " << g;
    }
  }
}

// Hand-computable: a flat 2 m x 1 m box has the area 2 m^2 and int y dA =
// 2 * (0 - 1) / 2 = -1 m^3; int 1 ds is the perimeter, 6 m.
TEST(BoundaryMesh, AreaFirstMomentAndPerimeterOfAFlatBox) {
  const BoundaryMesh m = box(false, 0.0);
  EXPECT_NEAR(m.area(), 2.0, 1e-14);
  EXPECT_NEAR(m.firstMomentY(), -1.0, 1e-14);
  const Eigen::VectorXd one = Eigen::VectorXd::Ones(m.numNodes());
  EXPECT_NEAR(m.integrateProduct(one, nullptr), 6.0, 1e-13);                    // the stored rule
  EXPECT_NEAR(m.integrateProduct(one, &one, 4), 6.0, 1e-13);                     // another rule
  EXPECT_NEAR(m.integrateProduct(one, nullptr, BoundaryMesh::kRuleOrder), m.integrateProduct(one, nullptr, 5), 1e-13);
}
