// The paddle's linear incident wave (incident_wave.h) by hand: a regular component
// (linear theory), an irregular sea (the sum of its components once every ramp is on),
// empty without components, and the incident gauge of a Tank (calcGauge), with its
// rejection where there is no wave to record.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "nwt/bem/analytic/linear_waves.h"
#include "nwt/bem/error.h"
#include "nwt/bem/incident_wave.h"
#include "nwt/bem/tank.h"
#include "nwt/bem/wavemaker.h"

namespace nb = nwt::bem;

namespace {
nb::TankOptions flapTank() {
  nb::TankOptions o;
  o.tank.length = 10.0;
  o.tank.depth = 1.0;
  o.wavemaker.frequency = 1.0;
  o.wavemaker.amplitude = 0.01;
  o.wavemaker.ramp = 2.0;
  return o;
}
}  // namespace

// Regular: after the ramp has reached x (t > ramp + x / cg), eta_I = a cos(k x - omega t)
// with a = A H/S (the flap's Biesel function); before x / cg, 0. No absorber needed.
TEST(IncidentWave, RegularIsLinearTheory) {
  const nb::TankOptions o = flapTank();
  const nb::Wavemaker wm(o.wavemaker, 1.0, o.fluid.gravity);
  const nb::IncidentWave inc(o, wm);
  ASSERT_FALSE(inc.empty());
  const double w = 2 * M_PI, g = o.fluid.gravity, k = nb::analytic::waveNumber(w, 1.0, g);
  const double cg = nb::analytic::groupSpeed(w, 1.0, g), a = 0.01 * nb::analytic::bieselFlap(k, 1.0, 0.0);
  EXPECT_NEAR(inc.getSlowestGroupSpeed(), cg, 1e-15);
  for (double x : {0.5, 3.0, 7.0}) {
    const double t = 2.0 + x / cg + 1.3;
    EXPECT_NEAR(inc.calcElevation(x, t), a * std::cos(k * x - w * t), 1e-15) << "x = " << x;
    EXPECT_EQ(inc.calcElevation(x, 0.99 * x / cg), 0.0);
  }
}

// Irregular: once every component's ramp has passed x, eta_I is linearElevation of the
// signal's components (wave_spectrum.h), to rounding.
TEST(IncidentWave, IrregularIsTheSumOfItsComponents) {
  nb::TankOptions o = flapTank();
  auto& w = o.wavemaker;
  w.signal = nb::WaveSignal::Irregular;
  w.spectrum.hs = 0.02, w.spectrum.tp = 1.2, w.components = 40, w.seed = 3;
  const nb::Wavemaker wm(w, 1.0, o.fluid.gravity);
  const nb::IncidentWave inc(o, wm);
  const double x = 2.5, t = 2.0 + x / inc.getSlowestGroupSpeed() + 0.1;
  const double ref = nb::linearElevation(wm.components(), x, t);
  EXPECT_NEAR(inc.calcElevation(x, t), ref, 1e-15);
  EXPECT_GT(std::abs(ref), 1e-4);
}

// No wavemaker, or a replayed file: no components, no incident wave; a Tank refuses an
// incident gauge then, naming the key. With a wave, calcGauge records eta_I.
TEST(IncidentWave, TankIncidentGauge) {
  nb::TankOptions o = flapTank();
  o.gauges = {{3.0, false}, {3.0, true}};
  const nb::Tank tank(o);
  const auto s = tank.initialState();
  for (double t : {0.0, 4.5, 9.0})
    EXPECT_EQ(tank.calcGauge(s, 1, t), tank.getIncidentWave().calcElevation(3.0, t));
  EXPECT_EQ(tank.calcGauge(s, 0, 4.5), tank.calcElevation(s, 3.0));
  o.wavemaker.type = nb::WavemakerType::None;
  EXPECT_TRUE(nb::IncidentWave(o, nb::Wavemaker(o.wavemaker, 1.0, o.fluid.gravity)).empty());
  try {
    const nb::Tank bad(o);
    ADD_FAILURE() << "an incident gauge without a wavemaker was accepted";
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), "gauges.1.incident");
  }
}

// The batch (calcMany: lane by lane over the components, libmvec's sin, cos and exp where
// the build has them) against the scalar sums, point by point: a 650-component sea, at
// points in the ramp of some components (t - x / cg below the ramp for the slow ones),
// after every ramp, above and below the still water, and with a stop time (the ramp's
// shortcut off). Brute force: the difference is round-off, at most 1e-13 of the
// components' summed amplitude (eta) and of their summed g a / omega (phi).
TEST(IncidentWave, CalcManyIsCalcPointByPoint) {
  for (double stop : {double(INFINITY), 30.0}) {
    nb::TankOptions o = flapTank();
    auto& w = o.wavemaker;
    w.signal = nb::WaveSignal::Irregular;
    w.spectrum.hs = 0.05, w.spectrum.tp = 1.4, w.components = 650, w.seed = 1, w.stop = stop;
    const nb::Wavemaker wm(w, 1.0, o.fluid.gravity);
    const nb::IncidentWave inc(o, wm);
    double sumA = 0.0, sumP = 0.0;
    for (const auto& c : wm.components()) sumA += std::abs(c.a), sumP += o.fluid.gravity * std::abs(c.a) / c.omega;
    std::vector<double> x, y;
    for (int j = 0; j < 23; ++j) x.push_back(0.3 + 0.41 * j), y.push_back(0.03 * std::sin(1.7 * j));
    for (double t : {1.1, 7.0, 25.0, 31.0, 598.3}) {
      std::vector<double> eta(x.size()), phi(x.size());
      inc.calcMany(x.data(), y.data(), static_cast<int>(x.size()), t, eta.data(), phi.data());
      for (size_t j = 0; j < x.size(); ++j) {
        double e, p;
        inc.calc(x[j], y[j], t, e, p);
        EXPECT_NEAR(eta[j], e, 1e-13 * sumA) << "t = " << t << ", x = " << x[j];
        EXPECT_NEAR(phi[j], p, 1e-13 * sumP) << "t = " << t << ", x = " << x[j];
      }
    }
  }
  // No components: zeros.
  nb::TankOptions o = flapTank();
  o.wavemaker.type = nb::WavemakerType::None;
  const nb::IncidentWave none(o, nb::Wavemaker(o.wavemaker, 1.0, o.fluid.gravity));
  double x = 1.0, y = 0.0, eta = 1.0, phi = 1.0;
  none.calcMany(&x, &y, 1, 2.0, &eta, &phi);
  EXPECT_EQ(eta, 0.0);
  EXPECT_EQ(phi, 0.0);
}
