// The soft horizontal mooring (mooring.h): its force and moment by hand, its energy,
// the free sway period 2 pi sqrt(m / k) of a moored body against the closed form, and
// the bad inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/bodies/mooring.h"
#include "simbody_model.h"

namespace nb = nwt::bodies;
using SimTK::Vec2;
using SimTK::Vec3;

namespace {

using nwt_test::Model;

// By hand: station r = (0.1, -0.2) m in B, body at x = 2.3 m, theta = 0, anchor 2.3 m:
// the station is 0.1 m beyond it. u = [omega, vx, vy] = [0.3, 0.5, 0]: the station's
// x velocity is vx - omega r_y = 0.56 m/s. F_x = -k 0.1 - c 0.56 = -40 * 0.1 - 6 * 0.56
// = -7.36 N/m; the moment about B's origin r x F = -r_y F_x = -0.2 * 7.36 = -1.472 N m/m.
TEST(Mooring, ForceMomentAndEnergyByHand) {
  Model m;
  auto hull = nb::addFreeHull(m.matter, 10.0, 1.0, Vec2(0, 0), Vec2(2.3, 0.0));
  nb::MooringOptions o;
  o.stiffness = 40.0;
  o.damping = 6.0;
  o.point_B = Vec2(0.1, -0.2);
  o.anchor_x = 2.3;
  nb::addMooring(m.forces, hull, o);
  SimTK::State s = m.system.realizeTopology();
  hull.setQToFitTranslation(s, Vec3(2.3, 0, 0));
  s.updU()[0] = 0.3;
  s.updU()[1] = 0.5;
  m.system.realize(s, SimTK::Stage::Dynamics);
  EXPECT_NEAR(nb::calcMooringForce(s, hull, o), -7.36, 1e-12);
  const SimTK::SpatialVec F = m.system.getRigidBodyForces(s, SimTK::Stage::Dynamics)[hull.getMobilizedBodyIndex()];
  EXPECT_NEAR(F[1][0], -7.36, 1e-12);   // force in W
  EXPECT_NEAR(F[1][1], 0.0, 1e-15);     // horizontal line
  EXPECT_NEAR(F[0][2], -1.472, 1e-12);  // moment about B's origin
  EXPECT_NEAR(m.system.calcPotentialEnergy(s), 0.5 * 40.0 * 0.01, 1e-14);
}

// A free body (no gravity) moored at its centre of mass, released 0.05 m from the
// anchor: x(t) = x_A + 0.05 cos(sqrt(k / m) t). Simbody's RK-Merson at 1e-10 must keep
// it to 1e-7 m over two periods (closed form; the integrator's error is far below).
TEST(Mooring, FreeSwayPeriodMatchesClosedForm) {
  Model m;
  const double mass = 12.0, k = 30.0;
  auto hull = nb::addFreeHull(m.matter, mass, 1.0, Vec2(0, 0), Vec2(1.0, 0.0));
  nb::MooringOptions o;
  o.stiffness = k;
  o.anchor_x = 1.0;
  nb::addMooring(m.forces, hull, o);
  SimTK::State s = m.system.realizeTopology();
  s.updQ()[1] = 1.05;
  SimTK::RungeKuttaMersonIntegrator integ(m.system);
  integ.setAccuracy(1e-10);
  SimTK::TimeStepper ts(m.system, integ);
  ts.initialize(s);
  const double w = std::sqrt(k / mass), T = 2 * M_PI / w;
  for (double t : {0.25 * T, 0.5 * T, 1.3 * T, 2.0 * T}) {
    ts.stepTo(t);
    EXPECT_NEAR(integ.getState().getQ()[1], 1.0 + 0.05 * std::cos(w * t), 1e-7) << "t = " << t;
  }
}

TEST(Mooring, BadInputNamesTheKey) {
  Model m;
  auto hull = nb::addFreeHull(m.matter, 1.0, 1.0, Vec2(0, 0), Vec2(0, 0));
  nb::MooringOptions o;
  o.stiffness = -1.0;
  try {
    nb::addMooring(m.forces, hull, o, "bodies.0.mooring");
    FAIL() << "negative stiffness accepted";
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), "bodies.0.mooring.stiffness");
    EXPECT_NE(std::string(e.what()).find("-1 N/m"), std::string::npos) << e.what();
  }
  o.stiffness = 0.0;
  EXPECT_THROW(nb::addMooring(m.forces, hull, o, "bodies.0.mooring"), nwt::InputError);  // does nothing
  o.stiffness = 1.0;
  o.damping = NAN;
  EXPECT_THROW(nb::addMooring(m.forces, hull, o), nwt::InputError);
}

}  // namespace
