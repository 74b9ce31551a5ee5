// The viscous damping force element (viscous_damping.h): its force and couple by hand, the
// free decays of a body with linear or quadratic damping only against their closed forms, the
// station's role, and the bad inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "nwt/bem/error.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/bodies/viscous_damping.h"
#include "simbody_model.h"

namespace nb = nwt::bodies;
using SimTK::Vec2;
using SimTK::Vec3;

namespace {

using nwt_test::Model;

// By hand: station P = (0.1, -0.2) m in B at theta = 0, u = [omega, vx, vy] = [0.3, 0.5, -0.4]
// (of B's origin, the centre of mass at the origin). P's velocity = v + omega e_z x r =
// (0.5 + 0.3 * 0.2, -0.4 + 0.3 * 0.1) = (0.56, -0.37) m/s.
//   F_x = -2 * 0.56 - 5 * 0.56^2       = -2.688 N/m
//   F_y = -3 * (-0.37) + 7 * 0.37^2    =  2.0683 N/m
//   M   = -0.5 * 0.3 - 11 * 0.3^2      = -1.14 N m/m
// The body force at B's origin: F and the couple plus r x F = r_x F_y - r_y F_x
// = 0.1 * 2.0683 + 0.2 * (-2.688) = -0.33077 N m/m.
TEST(ViscousDamping, ForceAndCoupleByHand) {
  Model m;
  auto hull = nb::addFreeHull(m.matter, 10.0, 1.0, Vec2(0, 0), Vec2(2.3, 0.0));
  nb::ViscousDampingOptions o;
  o.linear = Vec3(2.0, 3.0, 0.5);
  o.quadratic = Vec3(5.0, 7.0, 11.0);
  o.point_B = Vec2(0.1, -0.2);
  nb::addViscousDamping(m.forces, hull, o);
  SimTK::State s = m.system.realizeTopology();
  s.updU()[0] = 0.3;
  s.updU()[1] = 0.5;
  s.updU()[2] = -0.4;
  m.system.realize(s, SimTK::Stage::Dynamics);
  const Vec3 f = nb::calcViscousDampingLoad(s, hull, o);
  EXPECT_NEAR(f[0], -2.688, 1e-12);
  EXPECT_NEAR(f[1], 2.0683, 1e-12);
  EXPECT_NEAR(f[2], -1.14, 1e-12);
  const SimTK::SpatialVec F = m.system.getRigidBodyForces(s, SimTK::Stage::Dynamics)[hull.getMobilizedBodyIndex()];
  EXPECT_NEAR(F[1][0], -2.688, 1e-12);
  EXPECT_NEAR(F[1][1], 2.0683, 1e-12);
  EXPECT_NEAR(F[0][2], -1.14 - 0.33077, 1e-12);
  EXPECT_EQ(m.system.calcPotentialEnergy(s), 0.0);
}

// A free body (no gravity), the station at its centre of mass, released with a sway, heave and
// roll rate: the three decouple. Linear damping alone: v(t) = v0 exp(-b t / m); quadratic alone:
// v(t) = v0 / (1 + q v0 t / m). RK-Merson at 1e-10 keeps them to 1e-7 of v0.
TEST(ViscousDamping, FreeDecaysMatchClosedForms) {
  const double mass = 12.0, inertia = 3.0;
  for (bool quadratic : {false, true}) {
    Model m;
    auto hull = nb::addFreeHull(m.matter, mass, inertia, Vec2(0.05, -0.1), Vec2(1.0, 0.0));
    nb::ViscousDampingOptions o;
    (quadratic ? o.quadratic : o.linear) = Vec3(4.0, 6.0, 1.5);
    o.point_B = Vec2(0.05, -0.1);
    nb::addViscousDamping(m.forces, hull, o);
    SimTK::State s = m.system.realizeTopology();
    // u of the Planar = [omega, v of B's origin]; the centre of mass moves at v + omega x r.
    const double w0 = 0.8, vx0 = 0.6, vy0 = -0.3;
    s.updU()[0] = w0;
    s.updU()[1] = vx0 + w0 * (-0.1);
    s.updU()[2] = vy0 - w0 * 0.05;
    SimTK::RungeKuttaMersonIntegrator integ(m.system);
    integ.setAccuracy(1e-10);
    SimTK::TimeStepper ts(m.system, integ);
    ts.initialize(s);
    auto closed = [&](double v0, double c, double M, double t) {
      return quadratic ? v0 / (1.0 + c * std::abs(v0) * t / M) : v0 * std::exp(-c * t / M);
    };
    for (double t : {0.5, 2.0, 5.0}) {
      ts.stepTo(t);
      const SimTK::State& st = integ.getState();
      m.system.realize(st, SimTK::Stage::Velocity);
      const Vec3 v = hull.findStationVelocityInGround(st, Vec3(0.05, -0.1, 0));
      const double w = hull.getBodyAngularVelocity(st)[2];
      EXPECT_NEAR(v[0], closed(vx0, 4.0, mass, t), 1e-7 * vx0) << "quadratic " << quadratic << " t " << t;
      EXPECT_NEAR(v[1], closed(vy0, 6.0, mass, t), 1e-7 * std::abs(vy0)) << "quadratic " << quadratic << " t " << t;
      EXPECT_NEAR(w, closed(w0, 1.5, inertia, t), 1e-7 * w0) << "quadratic " << quadratic << " t " << t;
    }
  }
}

TEST(ViscousDamping, BadInputNamesTheComponentValueAndUnit) {
  Model m;
  auto hull = nb::addFreeHull(m.matter, 1.0, 1.0, Vec2(0, 0), Vec2(0, 0));
  nb::ViscousDampingOptions o;
  o.quadratic = Vec3(0, 0, -2);
  try {
    nb::addViscousDamping(m.forces, hull, o, "bodies.0.damping");
    FAIL() << "negative damping accepted";
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), "bodies.0.damping.quadratic");
    EXPECT_NE(std::string(e.what()).find("bodies.0.damping.quadratic.2 (roll) = -2 N m s^2/rad^2"), std::string::npos)
        << e.what();
  }
  o.quadratic = Vec3(0, 0, 0);
  o.linear = Vec3(NAN, 0, 0);
  EXPECT_THROW(nb::addViscousDamping(m.forces, hull, o, "bodies.0.damping"), nwt::InputError);
}

}  // namespace
