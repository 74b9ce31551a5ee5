// The generating-absorbing zone (wave_absorber.h): its damping profile and its target
// wave by hand (one regular component: linear theory), the delayed ramp, and the bad
// inputs with their keys.
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/error.h"
#include "nwt/bem/waves/wave_absorber.h"
#include "nwt/bem/waves/wavemaker.h"

namespace nb = nwt::bem;

namespace {

nb::TankOptions regular() {
  nb::TankOptions o;
  o.tank.length = 10.0;
  o.tank.depth = 1.0;
  o.wavemaker.frequency = 1.0;
  o.wavemaker.amplitude = 0.01;
  o.wavemaker.ramp = 0.0;
  o.absorber.start = 1.0;
  o.absorber.length = 2.0;
  o.absorber.strength = 1.0;
  o.absorber.on = 0.0;
  return o;
}

// nu = strength omega sin^2(pi (x - x_a) / L) S(t f): 2 pi at the middle once on,
// pi a quarter in, half of it at t = 0.5 s (S(1/2) = 1/2), 0 outside.
TEST(WaveAbsorber, DampingProfileByHand) {
  const nb::TankOptions o = regular();
  const nb::Wavemaker wm(o.wavemaker, 1.0, o.fluid.gravity);
  const nb::WaveAbsorber z(o, wm);
  ASSERT_TRUE(z.enabled());
  EXPECT_NEAR(z.damping(2.0, 5.0), 2 * M_PI, 1e-12);
  EXPECT_NEAR(z.damping(1.5, 5.0), M_PI, 1e-12);
  EXPECT_NEAR(z.damping(2.0, 0.5), M_PI, 1e-12);
  EXPECT_EQ(z.damping(0.5, 5.0), 0.0);
  EXPECT_EQ(z.damping(3.5, 5.0), 0.0);
  EXPECT_EQ(z.damping(2.0, -1.0), 0.0);
}

// eta_I = a cos(k x - omega t), Phi_I = (g a / omega) cosh(k (y + h)) / cosh(k h) sin(k x - omega t),
// a = A H/S (the flap's Biesel transfer function), here with no ramp.
TEST(WaveAbsorber, TargetIsTheLinearWaveOfThePaddle) {
  const nb::TankOptions o = regular();
  const nb::Wavemaker wm(o.wavemaker, 1.0, o.fluid.gravity);
  const nb::WaveAbsorber z(o, wm);
  const double w = 2 * M_PI, g = o.fluid.gravity, k = nb::analytic::waveNumber(w, 1.0, g);
  const double a = 0.01 * nb::analytic::bieselFlap(k, 1.0, 0.0);
  for (double y : {0.0, -0.5, 0.02}) {
    double eta, phi;
    z.target(1.7, y, 3.3, eta, phi);
    const double th = k * 1.7 - w * 3.3;
    EXPECT_NEAR(eta, a * std::cos(th), 1e-15);
    EXPECT_NEAR(phi, g * a / w * std::cosh(k * (y + 1.0)) / std::cosh(k) * std::sin(th), 1e-14) << "y = " << y;
  }
}

// With a ramp T_r, the component at x starts at t = x / cg: nothing before, all after T_r more.
TEST(WaveAbsorber, TargetRampTravelsAtTheGroupSpeed) {
  nb::TankOptions o = regular();
  o.wavemaker.ramp = 2.0;
  const nb::Wavemaker wm(o.wavemaker, 1.0, o.fluid.gravity);
  const nb::WaveAbsorber z(o, wm);
  const double cg = nb::analytic::groupSpeed(2 * M_PI, 1.0, o.fluid.gravity), x = 2.0;
  double eta, phi;
  z.target(x, 0.0, 0.99 * x / cg, eta, phi);
  EXPECT_EQ(eta, 0.0);
  EXPECT_EQ(phi, 0.0);
  // The default switch-on time: after the ramp and the front's crossing of the zone.
  o.absorber.on = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NEAR(nb::WaveAbsorber(o, wm).onTime(), 2.0 + 3.0 / cg, 1e-12);
}

TEST(WaveAbsorber, BadInputNamesTheKey) {
  auto key = [](nb::TankOptions o) {
    try {
      const nb::Wavemaker wm(o.wavemaker, o.tank.depth, o.fluid.gravity);
      nb::WaveAbsorber z(o, wm);
    } catch (const nwt::InputError& e) {
      return e.key();
    }
    return std::string("none");
  };
  nb::TankOptions o = regular();
  EXPECT_EQ(key(o), "none");
  o.absorber.start = 0.0;
  EXPECT_EQ(key(o), "absorber.start");
  o = regular();
  o.beach = {true, 7.5, 1.0, 0.0};  // the beach starts at 2.5 m, inside the zone
  EXPECT_EQ(key(o), "absorber.start");
  o = regular();
  o.absorber.strength = 0.0;
  EXPECT_EQ(key(o), "absorber.strength");
  o = regular();
  o.absorber.length = -1.0;
  EXPECT_EQ(key(o), "absorber.length");
  o = regular();
  o.wavemaker.type = nb::WavemakerType::None;
  EXPECT_EQ(key(o), "absorber.length");
  o = regular();
  o.absorber.length = 0.0;  // off: nothing is checked
  o.absorber.start = -5.0;
  EXPECT_EQ(key(o), "none");
}

}  // namespace
