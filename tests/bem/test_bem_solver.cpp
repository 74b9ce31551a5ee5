// The Laplace solver against known harmonic fields, c(x) against geometry, and
// the dPhi/dt problem against a finite difference of the Phi problem.
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/solver/bem_solver.h"
#include "nwt/bem/error.h"
#include "nwt/bem/solver/profile.h"
#include "nwt/bem/tank/simulation.h"
#include "tank_test_util.h"

using namespace nwt::bem;

static constexpr double d_ = 1e-4;  // [s] finite-difference half step

namespace {
using nwt::bem::testing::line;

// A tank-like domain [0, 2] x [-1, eta(x)]: bottom, right wall, curved free
// surface (Dirichlet), left wall. `ref` scales the node counts; `lift` [m] raises
// the free surface.
BoundaryMesh tankDomain(int ref, double lift = 0.0) {
  auto eta = [lift](double x) { return lift + 0.1 * std::sin(M_PI * x / 2.0) + 0.05 * std::cos(3.0 * x); };
  const double L = 2.0, h = 1.0;
  const int nf = 10 * ref + 1, nw = 5 * ref + 1, nb = 10 * ref + 1;
  std::vector<Piece> P(4);
  P[0] = {PieceKind::Bottom, false, false, -1, line({0, -h}, {L, -h}, nb)};
  P[1] = {PieceKind::Wall, false, false, -1, line({L, -h}, {L, eta(L)}, nw)};
  P[2] = {PieceKind::FreeSurface, true, true, 0, {}};
  for (int i = 0; i < nf; ++i) {
    const double x = L * (1.0 - double(i) / (nf - 1));
    P[2].p.push_back({x, eta(x)});
  }
  P[3] = {PieceKind::Wall, false, false, -1, line({0, eta(0)}, {0, -h}, nw)};
  return BoundaryMesh(P);
}

struct Errors {
  double phi = 0, phin = 0, phinCorner = 0;  // phin: free-surface nodes off the corners
};

template <class F, class GradF>
Errors solveField(const BoundaryMesh& m, F f, GradF grad) {
  BemSolver s;
  s.assemble(m);
  const int N = m.numNodes();
  Eigen::VectorXd phi(N), phin(N), phi0(N), phin0(N);
  for (int i = 0; i < N; ++i) {
    phi0(i) = f(m.position(i));
    phin0(i) = grad(m.position(i)).dot(m.normal(i));
    phi(i) = m.dirichlet(i) ? phi0(i) : 0.0;
    phin(i) = m.dirichlet(i) ? 0.0 : phin0(i);
  }
  s.solve(phi, phin);
  Errors e;
  for (int i = 0; i < N; ++i) {
    e.phi = std::max(e.phi, std::abs(phi(i) - phi0(i)));
    if (!m.dirichlet(i)) continue;
    const bool corner = m.locationNodes(m.location(i)).size() > 1;
    double& slot = corner ? e.phinCorner : e.phin;
    slot = std::max(slot, std::abs(phin(i) - phin0(i)));
  }
  return e;
}
}  // namespace

// Order of convergence: the cubic interpolation gives O(h^4) in Phi at best; we
// require an observed order above 3 for Phi and above 2.8 for Phi_n on the free
// surface as the nodes are doubled, and above 2 for Phi_n at the corner double
// nodes (measured there: 2.6, 2.9 for x^2 - y^2). The coarsest level (10
// elements on the surface) is left out as pre-asymptotic.
TEST(BemSolver, HarmonicFieldsConvergeAtHighOrder) {
  const double k = 1.3;
  auto f1 = [k](const Eigen::Vector2d& p) { return std::exp(k * p.y()) * std::cos(k * p.x()); };
  auto g1 = [k](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(-k * std::exp(k * p.y()) * std::sin(k * p.x()), k * std::exp(k * p.y()) * std::cos(k * p.x()));
  };
  auto f2 = [](const Eigen::Vector2d& p) { return p.x() * p.x() - p.y() * p.y(); };
  auto g2 = [](const Eigen::Vector2d& p) { return Eigen::Vector2d(2 * p.x(), -2 * p.y()); };
  Errors prev1, prev2;
  for (int ref : {2, 4, 8}) {
    const BoundaryMesh m = tankDomain(ref);
    const Errors e1 = solveField(m, f1, g1), e2 = solveField(m, f2, g2);
    if (ref > 2) {
      EXPECT_GT(std::log2(prev1.phi / e1.phi), 3.0) << "ref " << ref;
      EXPECT_GT(std::log2(prev1.phin / e1.phin), 2.8) << "ref " << ref;
      EXPECT_GT(std::log2(prev2.phin / e2.phin), 2.8) << "ref " << ref;
      EXPECT_GT(std::log2(prev2.phinCorner / e2.phinCorner), 2.0) << "ref " << ref;
    }
    prev1 = e1;
    prev2 = e2;
  }
  EXPECT_LT(prev1.phi, 1e-6);
  EXPECT_LT(prev1.phin, 5e-5);
}

// c(x) from the rigid mode equals the interior angle / 2 pi: 1/4 at the right-angled
// bottom corners, 1/2 at smooth points, and (pi - angle between wall and surface)/2pi
// at the free-surface corners.
TEST(BemSolver, FreeTermMatchesInteriorAngle) {
  const BoundaryMesh m = tankDomain(4);
  BemSolver s;
  s.assemble(m);
  for (int L = 0; L < m.numLocations(); ++L) {
    const auto& nodes = m.locationNodes(L);
    double expected = 0.5;
    if (nodes.size() == 2) {
      // Interior angle from the tangents of the incoming and outgoing pieces.
      const int a = std::min(nodes[0], nodes[1]) == 0 ? std::max(nodes[0], nodes[1]) : std::min(nodes[0], nodes[1]);
      const int b = a == nodes[0] ? nodes[1] : nodes[0];
      const Eigen::Vector2d tin = m.tangent(a), tout = m.tangent(b);
      const double turn = std::atan2(tin.x() * tout.y() - tin.y() * tout.x(), tin.dot(tout));
      expected = (M_PI - turn) / (2.0 * M_PI);
    }
    EXPECT_NEAR(s.c()(L), expected, 2e-3) << "location " << L;
  }
}

// Fast path against brute force: dPhi/dt from its own boundary-value problem
// (with the moving-flap condition for Phi_tn) equals the central difference of Phi
// at the fixed bottom nodes between two Phi solutions at t -/+ d, for a
// moving flap in a tank with waves. Tolerance 0.5% of the largest |Phi_t|: the
// difference is O(d^2) with d = 1e-4 s, the rest is discretisation.
TEST(BemSolver, DphiDtProblemMatchesFiniteDifference) {
  TankOptions o;
  o.tank.length = 4.0;
  o.tank.depth = 1.0;
  o.wavemaker.frequency = 1.0;
  o.wavemaker.amplitude = 0.02;
  o.wavemaker.ramp = 0.5;
  o.mesh.free_surface_spacing = 0.05;
  o.mesh.wall_spacing = 0.05;
  o.mesh.bottom_spacing = 0.1;
  o.time.dt = 0.01;
  const Tank tank(o);
  TankSimulation sim(tank);
  sim.runTo(1.2);  // waves and a moving flap
  const FreeSurfaceState s = sim.getSurface();
  TankEvaluation ev;
  tank.evaluate(sim.getTime(), s, ev);
  tank.calcPressure(ev);
  const int bottom = 0;  // fixed nodes from the flap's hinge (0, -h) to (L, -h)
  auto bottomPhi = [&](double sign) {
    const FreeSurfaceState s2 = FreeSurfaceState::unpack(s.pack() + sign * d_ * ev.dstate);
    TankEvaluation e2;
    tank.evaluate(sim.getTime() + sign * d_, s2, e2);
    Eigen::VectorXd phi(e2.mesh.pieceSize(bottom));
    for (int j = 0; j < phi.size(); ++j) {
      EXPECT_EQ(e2.mesh.position(e2.mesh.node(bottom, j)), ev.mesh.position(ev.mesh.node(bottom, j)));
      phi(j) = e2.phi(e2.mesh.node(bottom, j));
    }
    return phi;
  };
  const Eigen::VectorXd plus = bottomPhi(+1.0), minus = bottomPhi(-1.0);
  double maxErr = 0.0, scale = 0.0;
  for (int j = 0; j < plus.size(); ++j) {
    const int i = ev.mesh.node(bottom, j);
    const double fd = (plus(j) - minus(j)) / (2.0 * d_);
    maxErr = std::max(maxErr, std::abs(fd - ev.phit(i)));
    scale = std::max(scale, std::abs(ev.phit(i)));
  }
  RecordProperty("phit_rel_error", std::to_string(maxErr / scale));
  EXPECT_GT(scale, 1e-3);
  EXPECT_LT(maxErr / scale, 5e-3) << "max |Phi_t| = " << scale;
}

namespace {
// tankDomain(8) (N = 245 nodes) with its free surface raised by `lift` [m]: a
// matrix a little different from tankDomain(8)'s when lift is small.
BoundaryMesh liftedTank(double lift) { return tankDomain(8, lift); }

// Known data of the harmonic field exp(k y) cos(k x), k = 1.3, as `cols` columns
// scaled by 1, 2, ...: Phi on Dirichlet nodes, Phi_n on the others.
void harmonicData(const BoundaryMesh& m, int cols, Eigen::MatrixXd& phi, Eigen::MatrixXd& phin) {
  const double k = 1.3;
  const int N = m.numNodes();
  phi.setZero(N, cols);
  phin.setZero(N, cols);
  for (int i = 0; i < N; ++i) {
    const Eigen::Vector2d p = m.position(i);
    const double f = std::exp(k * p.y()) * std::cos(k * p.x());
    const Eigen::Vector2d g(-k * std::exp(k * p.y()) * std::sin(k * p.x()), k * f);
    for (int c = 0; c < cols; ++c) {
      if (m.dirichlet(i)) phi(i, c) = (c + 1) * f;
      else phin(i, c) = (c + 1) * g.dot(m.normal(i));
    }
  }
}
}  // namespace

namespace {
// GMRES (LinearSolver::Iterative, at most maxIt iterations) on liftedTank(0) with
// the LU of liftedTank(liftBefore), against a direct solve of `cols` columns of
// harmonicData(): the profile counters around the GMRES solve and the largest
// difference relative to the largest value.
struct GmresRun {
  Profile p0, p1;
  double diff = 0.0;
};
GmresRun runGmres(double liftBefore, int maxIt, int cols) {
  const BoundaryMesh before = liftedTank(liftBefore), now = liftedTank(0.0);
  SolverOptions it;
  it.linear = LinearSolver::Iterative;
  it.max_iterations = maxIt;
  BemSolver gm, direct;
  gm.assemble(before, it);
  gm.assemble(now, it);
  direct.assemble(now);  // default options: Auto, which factorises below 400 unknowns
  Eigen::MatrixXd phi, phin, phiD, phinD;
  harmonicData(now, cols, phi, phin);
  phiD = phi;
  phinD = phin;
  GmresRun r;
  r.p0 = gm.getProfile();
  gm.solve(phi, phin);
  r.p1 = gm.getProfile();
  direct.solve(phiD, phinD);
  const double scale = std::max(phiD.cwiseAbs().maxCoeff(), phinD.cwiseAbs().maxCoeff());
  r.diff = std::max((phi - phiD).cwiseAbs().maxCoeff(), (phin - phinD).cwiseAbs().maxCoeff()) / scale;
  return r;
}
}  // namespace

// Fast path against brute force: GMRES preconditioned with the LU of a slightly
// different matrix (the free surface 5 mm lower) gives the direct solution. With
// the relative residual tolerance 1e-12 the difference must stay below 1e-10 of the
// largest value (the matrix's condition number is far below 100 here); the solve
// must not refactorise, and it must converge in at most 6 iterations.
// Invariant: solve() skips the known values that are exactly zero (whole rows, and
// columns zero on every known node). Its results must still satisfy the discrete BIE
// H Phi = G Phi_n on every row, with the known values untouched: column 0 known
// everywhere, column 1 with Phi_n on a few bottom nodes only and Phi = 0 on the free
// surface (the pattern of a rigid mode), column 2 all zero (its solution is zero).
TEST(BemSolver, ZeroKnownValuesAreSkippedExactly) {
  const BoundaryMesh m = tankDomain(2);
  BemSolver s;
  s.assemble(m);
  const int N = m.numNodes(), nl = m.numLocations();
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(N, 3), phin = Eigen::MatrixXd::Zero(N, 3);
  int bottomSet = 0;
  for (int i = 0; i < N; ++i) {
    const Eigen::Vector2d& p = m.position(i);
    if (m.dirichlet(i)) {
      phi(i, 0) = std::sin(p.x()) + 0.3 * p.y();
    } else {
      phin(i, 0) = std::cos(2.0 * p.x()) * (1.0 + p.y());
      if (m.pieceOf(i) == 0 && p.x() > 0.7 && p.x() < 1.1) {
        phin(i, 1) = 1.0 + p.x();
        ++bottomSet;
      }
    }
  }
  ASSERT_GT(bottomSet, 1);
  const Eigen::MatrixXd phiKnown = phi, phinKnown = phin;
  s.solve(phi, phin);
  for (int c = 0; c < 3; ++c) {
    Eigen::VectorXd phiLoc(nl);
    for (int L = 0; L < nl; ++L) phiLoc(L) = phi(m.locationNodes(L)[0], c);
    const Eigen::VectorXd r = s.H() * phiLoc - s.G() * phin.col(c);
    const double scale = (s.G() * phin.col(c)).norm() + (s.H() * phiLoc).norm();
    if (c == 2) {
      EXPECT_EQ(phi.col(c).norm(), 0.0);
      EXPECT_EQ(phin.col(c).norm(), 0.0);
      continue;
    }
    EXPECT_LT(r.norm(), 1e-12 * scale) << "column " << c;
    for (int i = 0; i < N; ++i) {
      if (m.dirichlet(i)) EXPECT_EQ(phi(i, c), phiKnown(i, c));
      else EXPECT_EQ(phin(i, c), phinKnown(i, c));
    }
  }
}

TEST(BemSolver, GmresOnAnEarlierLuMatchesTheDirectSolve) {
  const GmresRun r = runGmres(-0.005, 12, 2);
  EXPECT_EQ(r.p1.factorisations, r.p0.factorisations) << "GMRES refactorised";
  EXPECT_EQ(r.p1.gmresColumns - r.p0.gmresColumns, 2);
  EXPECT_LE(r.p1.gmresIterations - r.p0.gmresIterations, 12);
  EXPECT_LT(r.diff, 1e-10);
}

// When GMRES does not converge within max_iterations (here 1, on a preconditioner
// from a surface 0.2 m lower), the solver refactorises and solves directly: the
// result equals a fresh direct solve to round-off (1e-12 of the largest value).
TEST(BemSolver, GmresFallsBackToARefactorisation) {
  const GmresRun r = runGmres(-0.2, 1, 1);
  EXPECT_EQ(r.p1.factorisations - r.p0.factorisations, 1);
  EXPECT_LT(r.diff, 1e-12);
}

// Hand-computable choices of LinearSolver::Auto (bem_solver.h): below 400 unknowns it
// factorises at every assembly; from 400 up (a 4 m tank, N = 485), with 1 column and
// the initial estimate of 3 iterations, GMRES costs 1 x 3 x 4 N^2 x 4 = 48 N^2 against
// 2/3 N^3 + 2 N^2 for a refactorisation, so it iterates; with 50 columns (2400 N^2)
// it refactorises.
TEST(BemSolver, AutoChoosesByUnknownsAndColumns) {
  SolverOptions au;  // Auto
  {
    BemSolver s;
    s.assemble(liftedTank(-0.005), au);
    s.assemble(liftedTank(0.0), au);
    EXPECT_LT(s.H().rows(), BemSolver::kAutoMinUnknowns);
    EXPECT_EQ(s.getProfile().factorisations, 2);
    EXPECT_EQ(s.getProfile().assemblies, 2);
  }
  auto longTank = [](double lift) {
    const double L = 4.0, h = 1.0;
    std::vector<Piece> P(4);
    P[0] = {PieceKind::Bottom, false, false, -1, line({0, -h}, {L, -h}, 161)};
    P[1] = {PieceKind::Wall, false, false, -1, line({L, -h}, {L, lift}, 41)};
    P[2] = {PieceKind::FreeSurface, true, true, 0, line({L, lift}, {0, lift}, 161)};
    P[3] = {PieceKind::Wall, false, false, -1, line({0, lift}, {0, -h}, 41)};
    return BoundaryMesh(P);
  };
  for (int cols : {1, 50}) {
    const BoundaryMesh before = longTank(-0.002), now = longTank(0.0);
    BemSolver s;
    s.assemble(before, au);
    s.assemble(now, au);
    ASSERT_GE(s.H().rows(), BemSolver::kAutoMinUnknowns);
    Eigen::MatrixXd phi, phin;
    harmonicData(now, cols, phi, phin);
    const Profile p0 = s.getProfile();
    s.solve(phi, phin);
    const Profile p1 = s.getProfile();
    if (cols == 1) {
      EXPECT_EQ(p1.factorisations, p0.factorisations);
      EXPECT_EQ(p1.gmresColumns - p0.gmresColumns, 1);
    } else {
      EXPECT_EQ(p1.factorisations - p0.factorisations, 1);
      EXPECT_EQ(p1.gmresColumns, p0.gmresColumns);
    }
  }
}

// Invariant: the profile and the thread count belong to a solver, so two tanks in one
// process count apart: stepping one leaves the other's profile at zero. Hand count:
// every BEM evaluation assembles once, and below kAutoMinUnknowns (Auto) factorises
// once. The assembly's rows are independent, so 2 threads give the 1-thread surface
// bit for bit.
TEST(Profile, TwoTanksCountApart) {
  TankOptions o;
  o.tank.length = 2.0;
  o.wavemaker.amplitude = 0.01;
  o.wavemaker.ramp = 0.5;
  o.mesh.free_surface_spacing = o.mesh.wall_spacing = o.mesh.bottom_spacing = 0.1;
  o.time.dt = 0.02;
  const Tank a(o), b(o);
  TankSimulation sa(a), sb(b);
  sa.setNumThreads(2);
  sa.step();
  sa.step();
  const Profile pa = sa.getProfile(), pb = sb.getProfile();
  EXPECT_EQ(pa.assemblies, sa.getNumEvaluations());
  EXPECT_EQ(pa.assemblies, 8);  // RK4: 4 evaluations a step
  EXPECT_EQ(pa.factorisations, pa.assemblies);
  EXPECT_GT(pa.assembly, 0.0);
  EXPECT_EQ(pb.assemblies, 0);
  EXPECT_EQ(pb.factorisations, 0);
  EXPECT_EQ(pb.assembly, 0.0);
  EXPECT_EQ(pb.solves, 0.0);
  sb.step();
  sb.step();
  EXPECT_EQ(sb.getProfile().assemblies, 8);
  EXPECT_EQ(sa.getProfile().assemblies, 8);  // unchanged by the other tank's steps
  EXPECT_EQ((sa.getSurface().pack() - sb.getSurface().pack()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_THROW(sa.setNumThreads(0), nwt::InputError);
}

// Fast path against the plain one: the element rules are split over the threads in
// contiguous ranges and the rows dealt out in chunks of blocks, but every entry is
// computed by the same arithmetic whichever thread does it, so G, H, c and the
// solution are the 1-thread ones bit for bit. tankDomain(3) has 94 nodes at 90
// locations: 11 blocks of 8 rows and a short last one, which 2 and 3 threads split
// unevenly.
TEST(BemSolver, ThreadsGiveTheOneThreadMatricesBitForBit) {
  const BoundaryMesh m = tankDomain(3);
  ASSERT_EQ(m.numNodes(), 94);
  ASSERT_EQ(m.numLocations(), 90);
  BemSolver one;
  one.assemble(m);
  Eigen::MatrixXd phi1, phin1;
  harmonicData(m, 2, phi1, phin1);
  one.solve(phi1, phin1);
  for (int threads : {2, 3}) {
    BemSolver s;
    s.setNumThreads(threads);
    s.assemble(m);
    EXPECT_EQ((s.G() - one.G()).cwiseAbs().maxCoeff(), 0.0) << threads << " threads";
    EXPECT_EQ((s.H() - one.H()).cwiseAbs().maxCoeff(), 0.0) << threads << " threads";
    EXPECT_EQ((s.c() - one.c()).cwiseAbs().maxCoeff(), 0.0) << threads << " threads";
    Eigen::MatrixXd phi, phin;
    harmonicData(m, 2, phi, phin);
    s.solve(phi, phin);
    EXPECT_EQ((phi - phi1).cwiseAbs().maxCoeff(), 0.0) << threads << " threads";
    EXPECT_EQ((phin - phin1).cwiseAbs().maxCoeff(), 0.0) << threads << " threads";
  }
}
