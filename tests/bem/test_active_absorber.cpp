// The paddle's active absorber (active_absorber.h): its design (the ideal gain at the
// design frequency), its time-domain filter against its transfer function (brute force),
// the target's elevation at the paddle, a still tank that stays still, and the bad inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "nwt/bem/active_absorber.h"
#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/error.h"
#include "nwt/bem/simulation.h"
#include "nwt/bem/tank.h"
#include "nwt/bem/wavemaker.h"

namespace nb = nwt::bem;
using cd = std::complex<double>;

namespace {
nb::TankOptions flapTank() {
  nb::TankOptions o;
  o.tank.length = 6.0;
  o.tank.depth = 1.0;
  o.wavemaker.frequency = 1.0;
  o.wavemaker.amplitude = 0.01;
  o.wavemaker.ramp = 2.0;
  o.wavemaker.absorption = nb::Absorption::Active;
  o.mesh.free_surface_spacing = 0.1;
  o.mesh.wall_spacing = 0.1;
  o.mesh.bottom_spacing = 0.3;
  o.time.dt = 0.02;
  return o;
}
}  // namespace

// At the design frequency the filter's gain is the ideal -1 / (G - E), and the paddle
// reflects nothing (linear theory); away from it some: between 0 and 1.
TEST(ActiveAbsorber, DesignFrequencyGainIsTheIdealOne) {
  for (double hinge : {0.0, 0.4}) {
    nb::TankOptions o = flapTank();
    o.wavemaker.hinge_height = hinge;
    const nb::Wavemaker wm(o.wavemaker, 1.0, o.fluid.gravity);
    const nb::ActiveAbsorber a(o, wm);
    ASSERT_TRUE(a.enabled());
    const double w0 = 2 * M_PI;
    const cd K = nb::analytic::idealAbsorptionGain(nb::analytic::paddleElevationTransfer(w0, 1.0, 9.81, 1.0 - hinge, 128));
    EXPECT_NEAR(std::abs(a.gain(w0) - K), 0.0, 1e-12 * std::abs(K));
    EXPECT_LT(a.reflection(w0), 1e-12);
    for (double f : {0.5, 0.8, 1.2, 2.0}) {
      EXPECT_GT(a.reflection(2 * M_PI * f), 1e-3) << f;
      EXPECT_LT(a.reflection(2 * M_PI * f), 1.0) << f;
    }
    EXPECT_DOUBLE_EQ(a.getTau(), 5.0);
  }
}

// Passive at every frequency: R <= 1 from 0.001 to 20 times the design frequency, up to
// kh = 100 (Re K_f <= 0, active_absorber.h), for a flap hinged at the bottom and 0.4 m up and
// a piston, designed in deep (kh = 4), intermediate (1.6) and shallow water (0.3).
TEST(ActiveAbsorber, PassiveAtEveryFrequency) {
  for (double f0 : {1.0, 0.6, 0.17}) {
    for (int kind = 0; kind < 3; ++kind) {
      nb::TankOptions o = flapTank();
      o.wavemaker.frequency = f0;
      if (kind == 1) o.wavemaker.hinge_height = 0.4;
      if (kind == 2) o.wavemaker.type = nb::WavemakerType::Piston;
      const nb::ActiveAbsorber a(o, nb::Wavemaker(o.wavemaker, 1.0, o.fluid.gravity));
      for (double r = 0.001; r < 20.0; r *= 1.1) {
        const double w = 2 * M_PI * f0 * r;
        if (nb::analytic::waveNumber(w, 1.0, 9.81) > 100.0) break;
        EXPECT_LE(a.gain(w).real(), 1e-12) << f0 << " " << kind << " " << r;
        EXPECT_LE(a.reflection(w), 1.0 + 1e-12) << f0 << " " << kind << " " << r;
      }
    }
  }
}

// Brute force: the states driven by eta_p = eta_0p + cos(w t), stepped by RK4 (dt = T/400)
// for 30 times the filter's slowest time (tau = 5 s), give V_c = Re(gain(w) e^{-i w t})
// to 1e-6 (the leftover transient e^{-t/tau} of 150 s and the step's error), at w0 and 1.6 w0;
// X_c is the integral of V_c: its rate is V_c.
TEST(ActiveAbsorber, FilterFollowsItsTransferFunction) {
  const nb::TankOptions o = flapTank();
  const nb::Wavemaker wm(o.wavemaker, 1.0, o.fluid.gravity);
  const nb::ActiveAbsorber a(o, wm);
  for (double w : {2 * M_PI, 1.6 * 2 * M_PI}) {
    auto etaP = [&](double t, double& rate) {
      double target_rate;
      const double e = a.targetElevation(t, &target_rate) + std::cos(w * t);
      rate = target_rate - w * std::sin(w * t);
      return e;
    };
    auto f = [&](double t, const Eigen::Vector3d& z) {
      double rate;
      const double e = etaP(t, rate);
      Eigen::VectorXd dz(3);
      a.rates(t, e, rate, z, dz);
      return Eigen::Vector3d(dz);
    };
    Eigen::Vector3d z = Eigen::Vector3d::Zero();
    const double dt = 2 * M_PI / w / 400;
    double t = 0;
    for (int i = 0; i < std::lround(150.0 / dt); ++i, t += dt) {
      const Eigen::Vector3d k1 = f(t, z), k2 = f(t + dt / 2, z + dt / 2 * k1), k3 = f(t + dt / 2, z + dt / 2 * k2),
                            k4 = f(t + dt, z + dt * k3);
      z += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    double rate, X, V;
    a.correction(t, etaP(t, rate), z, X, V);
    EXPECT_NEAR(V, std::real(a.gain(w) * std::exp(cd(0, -w * t))), 1e-6 * std::abs(a.gain(w))) << w;
    EXPECT_DOUBLE_EQ(X, z(2));
    EXPECT_NEAR(f(t, z)(2), V, 1e-15);
  }
}

// The target's elevation at the paddle after the ramp: the progressive wave A H/S and the
// evanescent modes, |(G + E) omega A| in amplitude, Re((G + E)(-i w)(i A) e^{-i w t}).
TEST(ActiveAbsorber, TargetElevationAtThePaddle) {
  const nb::TankOptions o = flapTank();
  const nb::Wavemaker wm(o.wavemaker, 1.0, o.fluid.gravity);
  const nb::ActiveAbsorber a(o, wm);
  const double w = 2 * M_PI;
  const auto p = nb::analytic::paddleElevationTransfer(w, 1.0, 9.81, 1.0, 128);
  for (double t : {3.0, 3.3, 7.1}) {
    const double expect = std::real((p.G + p.E) * cd(0, -w) * cd(0, 0.01) * std::exp(cd(0, -w * t)));
    EXPECT_NEAR(a.targetElevation(t), expect, 1e-15) << t;
  }
  EXPECT_EQ(a.targetElevation(0.0), 0.0);  // before the ramp
}

// A still tank with the absorber stays still (no wave, no correction), and its state has the
// three absorber states after the surface; the bad inputs name wavemaker.absorption.
TEST(ActiveAbsorber, StillTankStaysStillAndBadInputs) {
  nb::TankOptions o = flapTank();
  o.wavemaker.amplitude = 0.0;
  const nb::Tank tank(o);
  nb::TankSimulation sim(tank, tank.initialState());
  for (int i = 0; i < 5; ++i) sim.step();
  const nb::FreeSurfaceState s = sim.getSurface();
  ASSERT_EQ(s.paddle.size(), 3);
  EXPECT_EQ(s.paddle.norm(), 0.0);
  EXPECT_EQ(s.y.norm(), 0.0);
  auto bad = [](nb::TankOptions b) {
    try {
      nb::Tank t(b);
    } catch (const nwt::InputError& e) {
      return std::string(e.key());
    }
    return std::string("no error");
  };
  nb::TankOptions none = flapTank();
  none.wavemaker.type = nb::WavemakerType::None;
  EXPECT_EQ(bad(none), "wavemaker.absorption");
  nb::TankOptions zone = flapTank();
  zone.absorber.start = 1.0;
  zone.absorber.length = 2.0;
  EXPECT_EQ(bad(zone), "wavemaker.absorption");
  nb::TankOptions both = flapTank();
  both.wavemaker.absorption = nb::Absorption::Both;
  EXPECT_EQ(bad(both), "wavemaker.absorption");
  zone.wavemaker.absorption = nb::Absorption::Both;
  EXPECT_EQ(bad(zone), "no error");
}

// The table of docs/waves.md ("Its reflection coefficient against frequency"): R(f / f0)
// of ActiveAbsorber::reflection for the four paddles, to the table's 3 decimals (the docs
// follow the code: a change to the filter must change both). Printed with -V.
TEST(ActiveAbsorber, ReflectionTableOfTheDocs) {
  struct Row {
    nb::WavemakerType type;
    double depth, hinge, f0;
    std::vector<double> R;
  };
  const std::vector<double> ratios = {0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.5, 2.0};
  const std::vector<Row> rows = {
      {nb::WavemakerType::Flap, 1.0, 0.0, 1.0, {0.137, 0.131, 0.111, 0.079, 0.040, 0, 0.040, 0.079, 0.116, 0.186, 0.331}},
      {nb::WavemakerType::Flap, 1.0, 0.4, 1.0, {0.221, 0.182, 0.136, 0.087, 0.041, 0, 0.037, 0.070, 0.101, 0.156, 0.267}},
      {nb::WavemakerType::Flap, 1.0, 0.0, 0.6, {0.142, 0.117, 0.091, 0.062, 0.032, 0, 0.032, 0.062, 0.091, 0.140, 0.225}},
      {nb::WavemakerType::Piston, 0.8, 0.0, 0.35, {0.016, 0.011, 0.008, 0.006, 0.003, 0, 0.005, 0.010, 0.017, 0.035, 0.097}}};
  for (const Row& row : rows) {
    nb::TankOptions o = flapTank();
    o.tank.depth = row.depth;
    o.wavemaker.type = row.type;
    o.wavemaker.hinge_height = row.hinge;
    o.wavemaker.frequency = row.f0;
    const nb::ActiveAbsorber a(o, nb::Wavemaker(o.wavemaker, row.depth, o.fluid.gravity));
    std::printf("f0 = %.2f Hz, h = %.1f m, hinge %.1f m:", row.f0, row.depth, row.hinge);
    for (size_t i = 0; i < ratios.size(); ++i) {
      const double R = a.reflection(2 * M_PI * row.f0 * ratios[i]);
      std::printf(" %.3f", R);
      EXPECT_NEAR(R, row.R[i], 5e-4 + 1e-12) << row.f0 << " " << row.hinge << " " << ratios[i];
    }
    std::printf("\n");
  }
}

// Regrids (ABM4, its history carried to the new nodes, RegridMap) leave the absorber's
// states alone: they are not per node. A wave from a flap of 1 cm stroke amplitude, regridded every
// 10 steps, against the same run without regrids, over 2.5 s (the ramp's 2 s and after):
// the stroke's correction X_c and the filter's states agree to 1 % of their size (the
// regrid's interpolation of the surface, O(h^4), moves eta_p by a little).
TEST(ActiveAbsorber, RegridsCarryTheStates) {
  auto run = [](int every) {
    nb::TankOptions o = flapTank();
    o.time.integrator = nb::Integrator::ABM4;
    o.mesh.regrid_every = every;
    const nb::Tank tank(o);
    nb::TankSimulation sim(tank, tank.initialState());
    for (int i = 0; i < 125; ++i) sim.step();
    EXPECT_EQ(sim.getNumRegrids() > 0, every > 0);
    return sim.getSurface().paddle;
  };
  const Eigen::VectorXd with = run(10), without = run(0);
  ASSERT_EQ(with.size(), nb::ActiveAbsorber::kStates);
  std::printf("states with regrids %.6g %.6g %.6g, without %.6g %.6g %.6g\n", with(0), with(1), with(2), without(0),
              without(1), without(2));
  EXPECT_GT(without.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT((with - without).cwiseAbs().maxCoeff(), 0.01 * without.cwiseAbs().maxCoeff());
}

// Smoothing (mesh.smoothing_every, ABM4's history carried through the filter,
// Tank::smoothPacked) leaves the absorber's states alone: they are not per node. By hand:
// smoothPacked on [x; y; phi; states] changes y and phi as on [x; y; phi] alone and leaves
// x and the states bit for bit. Then a smoothed ABM4 run with active absorption steps
// through its smoothings (before, smoothPacked's size check aborted it) with finite states.
TEST(ActiveAbsorber, SmoothingLeavesTheStates) {
  const std::vector<int> segments{7, 9};
  const int n = 16;
  Eigen::VectorXd v(3 * n + nb::ActiveAbsorber::kStates);
  for (int i = 0; i < v.size(); ++i) v(i) = std::sin(0.7 * i) + 0.01 * i * i;
  Eigen::VectorXd nodes = v.head(3 * n), packed = v;
  nb::Tank::smoothPacked(nodes, segments);
  nb::Tank::smoothPacked(packed, segments);
  EXPECT_EQ(packed.head(3 * n), nodes);
  EXPECT_EQ(packed.tail(nb::ActiveAbsorber::kStates), v.tail(nb::ActiveAbsorber::kStates));
  EXPECT_EQ(packed.head(n), v.head(n));
  EXPECT_NE(packed.segment(n, n), v.segment(n, n));  // the filter did act on y

  nb::TankOptions o = flapTank();
  o.time.integrator = nb::Integrator::ABM4;
  o.mesh.smoothing_every = 10;
  const nb::Tank tank(o);
  nb::TankSimulation sim(tank, tank.initialState());
  for (int i = 0; i < 125; ++i) sim.step();
  const Eigen::VectorXd states = sim.getSurface().paddle;
  ASSERT_EQ(states.size(), nb::ActiveAbsorber::kStates);
  EXPECT_TRUE(states.allFinite());
  EXPECT_GT(states.cwiseAbs().maxCoeff(), 0.0);
}
