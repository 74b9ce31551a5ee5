// The air gap between the free surface and a wet deck (bem/air_gap.h): hand-computable
// cases (a level deck over still water, a cosine crest under a level deck), the search
// against brute force on the same splines, the velocities against the analytic rates.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "nwt/bem/air_gap.h"
#include "nwt/bem/error.h"
#include "nwt/bem/spline.h"

using nwt::bem::AirGap;
using nwt::bem::calcAirGap;
using nwt::bem::calcUnderside;
using nwt::bem::FreeSurfaceState;
using nwt::bem::RigidPiece;

namespace {

// Three segments (wall to body 0, body 0 to body 1, body 1 to the wall) of n nodes each
// on [0, 1], [x0, x1], [2, 3]; the middle one from eta(x), its nodes moving at
// (U, eta_t + U eta_x) so that the surface's rate at fixed x is eta_t.
template <class Eta, class EtaX, class EtaT>
FreeSurfaceState threeSegments(int n, double x0, double x1, Eta eta, EtaX etaX, EtaT etaT, double U,
                               Eigen::VectorXd& dstate, bool graded = true) {
  FreeSurfaceState s;
  s.segments = {n, n, n};
  const int N = 3 * n;
  s.x.resize(N), s.y.resize(N), s.phi = Eigen::VectorXd::Zero(N);
  dstate = Eigen::VectorXd::Zero(3 * N);
  const double a[3] = {0.0, x0, 2.0}, b[3] = {1.0, x1, 3.0};
  for (int g = 0; g < 3; ++g)
    for (int j = 0; j < n; ++j) {
      double u = double(j) / (n - 1);
      if (graded) u = u * u * (3.0 - 2.0 * u);  // nodes crowded at both ends, as at the hulls
      const int i = g * n + j;
      s.x(i) = a[g] + (b[g] - a[g]) * u;
      s.y(i) = g == 1 ? eta(s.x(i)) : 0.0;
      if (g == 1) {
        dstate(i) = U;
        dstate(N + i) = etaT(s.x(i)) + U * etaX(s.x(i));
      }
    }
  return s;
}

// A level deck of `links` pieces from xa to xb at height h, at rest.
std::vector<RigidPiece> levelDeck(double xa, double xb, double h, int links) {
  std::vector<RigidPiece> d;
  for (int l = 0; l < links; ++l) {
    RigidPiece p;
    p.p0 = {xa + (xb - xa) * l / links, h};
    p.p1 = {xa + (xb - xa) * (l + 1) / links, h};
    d.push_back(p);
  }
  return d;
}

}  // namespace

// Over still water a level deck's clearance is its height, bit for bit, with no velocity.
TEST(AirGap, StillWaterUnderALevelDeckGivesItsHeight) {
  Eigen::VectorXd ds;
  auto zero = [](double) { return 0.0; };
  const FreeSurfaceState s = threeSegments(21, 1.2, 1.8, zero, zero, zero, 0.0, ds);
  const AirGap g = calcAirGap(s, ds, 1, 1, levelDeck(1.2, 1.8, 0.2, 7));
  EXPECT_EQ(g.clearance, 0.2);
  EXPECT_EQ(g.velocity, 0.0);
  EXPECT_EQ(g.wetted, 0.0);
  EXPECT_GE(g.x, 1.2);
  EXPECT_LE(g.x, 1.8);
  // 0.05 m below the links' axes.
  EXPECT_EQ(calcAirGap(s, ds, 1, 1, calcUnderside(levelDeck(1.2, 1.8, 0.2, 7), 0.05)).clearance, 0.2 - 0.05);
  // Segment 0 (wall to body 0) lies under no part of this deck.
  EXPECT_TRUE(std::isnan(calcAirGap(s, ds, 0, 0, levelDeck(1.2, 1.8, 0.2, 7)).clearance));
}

// A crest eta = a cos(k (x - xc)) under a level deck at h: least clearance h - a at xc;
// a deck below the crest (h < a) is wetted over 2 acos(h / a) / k. The spline of 41
// graded nodes represents the cosine to about 1e-7 m.
TEST(AirGap, ACrestUnderALevelDeck) {
  const double a = 0.05, k = 5.0, xc = 1.47, U = 0.2, w = 2.0;
  auto eta = [&](double x) { return a * std::cos(k * (x - xc)); };
  auto etaX = [&](double x) { return -a * k * std::sin(k * (x - xc)); };
  auto etaT = [&](double x) { return a * w * std::cos(k * (x - xc)); };  // the crest rising
  Eigen::VectorXd ds;
  const FreeSurfaceState s = threeSegments(41, 1.2, 1.8, eta, etaX, etaT, U, ds);
  const AirGap dry = calcAirGap(s, ds, 1, 1, levelDeck(1.2, 1.8, 0.08, 7));
  EXPECT_NEAR(dry.clearance, 0.08 - a, 1e-7);
  EXPECT_NEAR(dry.x, xc, 1e-4);
  EXPECT_NEAR(dry.velocity, a * w, 1e-5);
  EXPECT_EQ(dry.wetted, 0.0);
  const double h = 0.03;
  const AirGap wet = calcAirGap(s, ds, 1, 1, levelDeck(1.2, 1.8, h, 7));
  EXPECT_NEAR(wet.clearance, h - a, 1e-7);
  EXPECT_NEAR(wet.wetted, 2.0 * std::acos(h / a) / k, 1e-6);
}

// The search against brute force: a surface of two crests and a sagging, tilted deck of
// 7 links with kinks, moving; the least clearance over 2e5 points of the same splines,
// and 2e5 more about the least of them.
TEST(AirGap, AgreesWithBruteForceOnTheSameSplines) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U01(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const double a1 = 0.03 + 0.03 * U01(rng), a2 = 0.02 * U01(rng), k1 = 3.0 + 6.0 * U01(rng), k2 = 11.0;
    const double ph = 6.28 * U01(rng);
    auto eta = [&](double x) { return a1 * std::cos(k1 * x + ph) + a2 * std::sin(k2 * x); };
    auto etaX = [&](double x) { return -a1 * k1 * std::sin(k1 * x + ph) + a2 * k2 * std::cos(k2 * x); };
    auto etaT = [&](double x) { return 0.1 * std::sin(3.0 * x); };
    Eigen::VectorXd ds;
    const FreeSurfaceState s = threeSegments(31, 1.2, 1.8, eta, etaX, etaT, 0.1, ds);
    // The deck: a sagging chain from (1.15, 0.1) to (1.85, 0.08) (reaching past the segment).
    std::vector<RigidPiece> deck;
    const int links = 7;
    auto P = [&](int l) {
      const double u = double(l) / links;
      return Eigen::Vector2d(1.15 + 0.7 * u, 0.1 - 0.02 * u - 0.03 * std::sin(M_PI * u));
    };
    for (int l = 0; l < links; ++l) {
      RigidPiece p;
      p.p0 = P(l), p.p1 = P(l + 1);
      p.v0 = {0.05, -0.1}, p.v1 = {0.05, -0.1 + 0.02 * l};
      deck.push_back(p);
    }
    const AirGap g = calcAirGap(s, ds, 1, 1, deck);
    // Brute force on the same splines (chord-length parameter, as Tank::calcElevation).
    std::vector<double> c(31, 0.0), xs(31), ys(31);
    for (int j = 0; j < 31; ++j) {
      xs[j] = s.x(31 + j), ys[j] = s.y(31 + j);
      if (j) c[j] = c[j - 1] + std::hypot(xs[j] - xs[j - 1], ys[j] - ys[j - 1]);
    }
    const nwt::bem::CubicSpline X(c, xs), Y(c, ys);
    auto clearance = [&](double cc) {
      const double x = X.value(cc);
      double yd = INFINITY;
      for (int l = 0; l < links; ++l)
        if (x >= P(l).x() && x <= P(l + 1).x())
          yd = std::min(yd, P(l).y() + (x - P(l).x()) / (P(l + 1).x() - P(l).x()) * (P(l + 1).y() - P(l).y()));
      return yd - Y.value(cc);
    };
    // 2e5 points over the segment, then 2e5 over the two intervals beside the least.
    double best = INFINITY, cbest = 0.0, lo = 0.0, hi = c.back();
    for (int pass = 0; pass < 2; ++pass) {
      const double a = lo, b = hi;
      for (int i = 0; i <= 200000; ++i) {
        const double cc = a + (b - a) * i / 200000.0;
        if (const double f = clearance(cc); f < best) best = f, cbest = cc;
      }
      lo = std::max(0.0, cbest - (b - a) / 100000.0), hi = std::min(c.back(), cbest + (b - a) / 100000.0);
    }
    const double xbest = X.value(cbest);
    EXPECT_LE(g.clearance, best + 1e-14) << trial;  // never above the brute force's least sample
    EXPECT_NEAR(g.clearance, best, 1e-11) << trial;  // measured: at most 5.8e-13
    EXPECT_NEAR(g.x, xbest, 1e-4) << trial;
  }
}

// The underside of a link turning at w about a point: offset d along the upward normal's
// opposite, its ends moving as points of the same rigid body.
TEST(AirGap, UndersideMovesWithItsLink) {
  const double th = 0.3, w = 1.7, d = 0.05, L = 0.2;
  const Eigen::Vector2d o(4.0, 0.2), vo(0.1, -0.3), t(std::cos(th), std::sin(th)), n(-std::sin(th), std::cos(th));
  auto vel = [&](const Eigen::Vector2d& p) { return Eigen::Vector2d(vo.x() - w * (p - o).y(), vo.y() + w * (p - o).x()); };
  RigidPiece a;
  a.p0 = o, a.p1 = o + L * t, a.v0 = vel(a.p0), a.v1 = vel(a.p1);
  for (const RigidPiece& link : {a, RigidPiece{a.p1, a.p0, a.v1, a.v0}}) {  // either direction: below is below
    const RigidPiece u = calcUnderside({link}, d).at(0);
    EXPECT_NEAR((u.p0 - (link.p0 - d * n)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((u.p1 - (link.p1 - d * n)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((u.v0 - vel(u.p0)).norm(), 0.0, 1e-14);
    EXPECT_NEAR((u.v1 - vel(u.p1)).norm(), 0.0, 1e-14);
  }
  EXPECT_THROW(calcUnderside({a}, NAN), nwt::InputError);
}

// The deck's rate at fixed x: a level deck sinking at 0.3 m/s over still water closes the
// gap at 0.3 m/s; a tilted deck sliding along x at 0.5 m/s with slope 0.1 lowers at fixed
// x by 0.05 m/s.
TEST(AirGap, DeckRateAtFixedX) {
  Eigen::VectorXd ds;
  auto zero = [](double) { return 0.0; };
  const FreeSurfaceState s = threeSegments(21, 1.2, 1.8, zero, zero, zero, 0.0, ds);
  std::vector<RigidPiece> sinking = levelDeck(1.2, 1.8, 0.2, 3);
  for (auto& p : sinking) p.v0 = p.v1 = {0.0, -0.3};
  EXPECT_NEAR(calcAirGap(s, ds, 1, 1, sinking).velocity, 0.3, 1e-15);
  RigidPiece tilted;
  tilted.p0 = {1.1, 0.2}, tilted.p1 = {1.9, 0.28}, tilted.v0 = tilted.v1 = {0.5, 0.0};
  const AirGap g = calcAirGap(s, ds, 1, 1, {tilted});
  EXPECT_NEAR(g.x, 1.2, 1e-12);            // the lowest point of the deck over the water
  EXPECT_NEAR(g.clearance, 0.21, 1e-12);
  EXPECT_NEAR(g.velocity, 0.05, 1e-12);    // -(v_y - v_x slope) = 0.5 * 0.1
}
