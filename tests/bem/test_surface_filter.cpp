// The free-surface filter (bem/tank/surface_filter.h): its response by hand, its taper
// at the hulls' contacts, its sum, and a still tank under it.
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/tank/simulation.h"
#include "nwt/bem/tank/surface_filter.h"
#include "nwt/bem/tank/tank.h"
#include "tank_test_util.h"

using namespace nwt::bem;

namespace {
Eigen::VectorXd wave(int n, double theta, double phase = 0.3) {
  Eigen::VectorXd f(n);
  for (int j = 0; j < n; ++j) f(j) = std::cos(theta * j + phase);
  return f;
}
}  // namespace

// A cosine of theta radians a node is an eigenvector of the filter away from the ends:
// F cos(theta j + a) = (1 - sin^{2p}(theta / 2)) cos(theta j + a) (the binomial weights of
// 4^p F sum against (-1)^i to 4^p - 2^{2p} = 0 at theta = pi). So the two-node wave goes
// to 0 and a wave of 20 nodes keeps its amplitude to 1 - sin^{2p}(pi / 20): 5.9e-4 for 5
// points, 3.6e-7 for 9, 1.4e-10 for 13. Tolerance: round-off (1e-13).
TEST(SurfaceFilter, ResponseByHand) {
  const int n = 60;
  for (int points : {5, 7, 9, 11, 13}) {
    const SurfaceFilter filter{points};
    const int p = (points - 1) / 2;
    for (double theta : {M_PI, 2.0 * M_PI / 20.0, 0.7, 2.5}) {
      const Eigen::VectorXd f0 = wave(n, theta);
      Eigen::VectorXd f = f0;
      filter.apply(f, {n});
      const double r = 1.0 - std::pow(std::sin(0.5 * theta), 2 * p);
      EXPECT_NEAR(filter.response(theta), r, 1e-15);
      for (int j = 0; j < n; ++j) {
        const double expected = j < p || j >= n - p ? f0(j) : r * f0(j);  // the ends within p are left
        ASSERT_NEAR(f(j), expected, 1e-13) << points << " points, theta " << theta << ", node " << j;
      }
    }
    EXPECT_NEAR(filter.response(M_PI), 0.0, 1e-15);
    EXPECT_NEAR(1.0 - filter.response(2.0 * M_PI / 20.0), std::pow(std::sin(M_PI / 20.0), 2 * p), 1e-15);
  }
  EXPECT_NEAR(1.0 - SurfaceFilter{9}.response(2.0 * M_PI / 20.0), 3.6e-7, 0.05e-7);
}

// The 5-point filter is Longuet-Higgins & Cokelet's (-1, 4, 10, 4, -1) / 16, and a filter of
// 2p + 1 points keeps a polynomial of degree < 2p in j (delta^{2p} of it is 0): j^3 by the
// 5-point, j^5 by the 9-point (to round-off, 1e-9 of values up to 3e8).
TEST(SurfaceFilter, WeightsAndPolynomials) {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(9);
  f(4) = 16.0;
  SurfaceFilter{5}.apply(f, {9});
  const double expected[] = {0, 0, -1, 4, 10, 4, -1, 0, 0};
  for (int j = 0; j < 9; ++j) EXPECT_DOUBLE_EQ(f(j), expected[j]) << j;
  for (auto [points, degree] : {std::pair{5, 3}, std::pair{9, 5}, std::pair{13, 11}}) {
    Eigen::VectorXd g(50);
    for (int j = 0; j < 50; ++j) g(j) = std::pow(0.1 * j, degree);
    Eigen::VectorXd h = g;
    SurfaceFilter{points}.apply(h, {50});
    EXPECT_LT((h - g).cwiseAbs().maxCoeff(), 1e-9 * g.cwiseAbs().maxCoeff()) << points;
  }
}

// The taper at a hull's contact: with taper T the change of a node d nodes from a
// segment end at a hull is d / T of the full one (d < T), at the paddle's and the far
// wall's ends none is tapered. Three segments (two hulls between them), the two-node wave
// (full change: to 0), T = 6, 7 points: node d of the middle segment keeps (1 - d / 6)
// of its value, d = 3, 4, 5; the first segment's start and the last one's end are not tapered.
TEST(SurfaceFilter, TaperAtTheHulls) {
  const int n = 30;
  Eigen::VectorXd f(3 * n);
  for (int j = 0; j < 3 * n; ++j) f(j) = (j % 2 == 0 ? 1.0 : -1.0);
  const Eigen::VectorXd f0 = f;
  SurfaceFilter{7, 6}.apply(f, {n, n, n});
  for (int g = 0; g < 3; ++g)
    for (int j = 3; j < n - 3; ++j) {
      int d = n;
      if (g > 0) d = std::min(d, j);
      if (g < 2) d = std::min(d, n - 1 - j);
      const double keep = d >= 6 ? 0.0 : 1.0 - d / 6.0;
      EXPECT_NEAR(f(g * n + j), keep * f0(g * n + j), 1e-14) << "segment " << g << " node " << j;
    }
  // The ends at the paddle and the far wall: full strength from node p = 3 on.
  EXPECT_NEAR(f(3), 0.0, 1e-14);
  EXPECT_NEAR(f(3 * n - 4), 0.0, 1e-14);
}

// The sum: the filter changes sum_j f_j only by terms at the segment's ends, so a packet
// that vanishes there keeps its sum (its volume on a uniform grid) to round-off, whatever
// the width and the taper; the packet's two-node part is removed meanwhile.
TEST(SurfaceFilter, PacketKeepsItsSum) {
  const int n = 160;  // two segments of 80, the packet in the first (centre node 40)
  Eigen::VectorXd f(n);
  for (int j = 0; j < n; ++j) {
    const double s = (j - 40.0) / 6.0;
    f(j) = std::exp(-s * s) * (1.0 + 0.3 * (j % 2 == 0 ? 1.0 : -1.0));
  }
  for (int points : {5, 9, 13})
    for (int taper : {0, 8}) {
      Eigen::VectorXd g = f;
      SurfaceFilter{points, taper}.apply(g, {n / 2, n / 2});
      EXPECT_NEAR(g.sum(), f.sum(), 1e-12 * f.sum()) << points << " points, taper " << taper;
      double sawtooth = 0.0;  // the two-node content near the packet's peak
      for (int j = 30; j < 50; ++j) sawtooth += (j % 2 == 0 ? 1.0 : -1.0) * g(j);
      EXPECT_LT(std::abs(sawtooth), 0.05) << points;  // 20 nodes x 0.3 x ~0.5 = 3 before
    }
}

// A still tank stays still under the filter every step: a box held at rest at the
// waterline, the 9-point filter blended to the 5-point one over 6 nodes from its contacts
// and tapered over 3 (every path of SurfaceFilter::apply), ABM4 with its history carried
// through the filter: the surface and potential stay at 0 to 1e-12 over 60 steps.
TEST(SurfaceFilter, StillTankStaysStill) {
  TankOptions o = nwt::bem::testing::stillTankOptions(3.0, 1.0, 0.1);
  o.mesh.body_spacing = 0.04;
  o.mesh.smoothing_every = 1;
  o.mesh.smoothing_points = 9;
  o.mesh.smoothing_contact_nodes = 6;
  o.mesh.smoothing_taper = 3;
  o.time.integrator = Integrator::ABM4;
  const Tank tank(o, {nwt::bem::testing::boxHull()});
  TankSimulation sim(tank, nwt::bem::testing::heldAt(1.5));
  for (int i = 0; i < 60; ++i) sim.step();
  const FreeSurfaceState s = sim.getSurface();
  EXPECT_LT(s.y.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT(s.phi.cwiseAbs().maxCoeff(), 1e-12);
}

// The blend to the 5-point filter at a hull's contact (contact_nodes N): on a cosine of
// theta radians a node both filters are multiplications, so node d from the contact gets
// (w R_9 + (1 - w) R_5) cos, w = d / N, and R_5 alone within p = 4 nodes (d = 2, 3); beyond
// N the 9-point alone; at the paddle's end the nodes within p are left. 9 points, N = 8,
// two segments of 40 (one hull between), theta = 1.2. Tolerance: round-off.
TEST(SurfaceFilter, BlendToFivePointsAtTheContact) {
  const int n = 40;
  const double theta = 1.2;
  Eigen::VectorXd f0(2 * n);
  for (int g = 0; g < 2; ++g) f0.segment(g * n, n) = wave(n, theta);
  Eigen::VectorXd f = f0;
  const SurfaceFilter filter{9, 0, 8};
  filter.apply(f, {n, n});
  const double r5 = SurfaceFilter{5}.response(theta), r9 = SurfaceFilter{9}.response(theta);
  for (int g = 0; g < 2; ++g)
    for (int j = 0; j < n; ++j) {
      const int d = g == 0 ? n - 1 - j : j;  // to the hull (segment 0 ends there, 1 starts there)
      const int wall = g == 0 ? j : n - 1 - j;  // to the paddle or the far wall
      double r;
      if (d < 2 || (wall < 4 && d >= 8)) r = 1.0;  // left
      else if (d < 4) r = r5;
      else if (d < 8) r = d / 8.0 * r9 + (1.0 - d / 8.0) * r5;
      else r = r9;
      EXPECT_NEAR(f(g * n + j), r * f0(g * n + j), 1e-14) << "segment " << g << " node " << j;
    }
}
