// HydroForce with a synthetic HydroModel (no BEM): exact added mass, Z states,
// prescribed motion, rejected cases, calcForce calls per step.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "nwt/bem/error.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/coupling/coupled_simulation.h"
#include "nwt/coupling/hydro_force.h"

namespace {

using nwt::coupling::HydroForce;
using nwt::coupling::HydroModel;
using SimTK::MobilizedBody;
using SimTK::SpatialVec;
using SimTK::State;
using SimTK::Vec2;
using SimTK::Vec3;

/// z = [z0, z1] with z0' = z1, z1' = -z0 (z0 = cos t); loads F0 = F0c - K (p - p0), Ma constant.
class SyntheticModel : public HydroModel {
 public:
  explicit SyntheticModel(int nb)
      : nb_(nb), F0c(Eigen::VectorXd::Zero(3 * nb)), K(Eigen::VectorXd::Zero(3 * nb)),
        p0(Eigen::VectorXd::Zero(3 * nb)), Ma(Eigen::MatrixXd::Zero(3 * nb, 3 * nb)) {}
  int getNumBodies() const override { return nb_; }
  int getFluidStateSize() const override { return 2; }
  Eigen::VectorXd getInitialFluidState() const override { return Eigen::Vector2d(1.0, 0.0); }
  void evaluate(double, const Eigen::VectorXd& z, const std::vector<nwt::bem::BodyState>& b, Eigen::VectorXd& zdot,
                nwt::bem::BodyLoads& loads) override {
    zdot = Eigen::Vector2d(z[1], -z[0]);
    loads.F0 = F0c;
    for (int k = 0; k < nb_; ++k) {
      const Eigen::Vector3d p(b[k].p_WB.x(), b[k].p_WB.y(), b[k].theta);
      loads.F0.segment<3>(3 * k) -= K.segment<3>(3 * k).cwiseProduct(p - p0.segment<3>(3 * k));
    }
    loads.Ma = Ma;
  }
  void setAccelerations(const Eigen::VectorXd& a) override { last_a = a; }

  int nb_;
  Eigen::VectorXd F0c, K, p0;
  Eigen::MatrixXd Ma;
  Eigen::VectorXd last_a;
};

/// A random symmetric positive-definite n x n matrix with coupling everywhere.
Eigen::MatrixXd spd(int n, double scale, unsigned seed) {
  std::srand(seed);
  const Eigen::MatrixXd R = Eigen::MatrixXd::Random(n, n);
  return scale * (R * R.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n));
}

/// [ax, ay, alpha] of each body origin, from Simbody's own accelerations.
Eigen::VectorXd bodyAccelerations(const State& s, const std::vector<MobilizedBody>& bodies) {
  Eigen::VectorXd a(3 * bodies.size());
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const SpatialVec& A = bodies[k].getBodyAcceleration(s);
    a.segment<3>(3 * k) << A[1][0], A[1][1], A[0][2];
  }
  return a;
}

/// Residual of M udot + f_inertial - f_other - J^T (F0 - Ma a) with Simbody's udot and a,
/// where f_other is computed with the hydro force disabled (independent of HydroForce).
Eigen::VectorXd eomResidual(const SimTK::MultibodySystem& system, const HydroForce& hf, const State& s,
                            const std::vector<MobilizedBody>& bodies, const SyntheticModel& model) {
  const SimTK::SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
  State s2 = s;
  hf.getForce().disable(s2);
  system.realize(s2, SimTK::Stage::Dynamics);
  SimTK::Vector fm = system.getMobilityForces(s2, SimTK::Stage::Dynamics);
  SimTK::Vector_<SpatialVec> fb = system.getRigidBodyForces(s2, SimTK::Stage::Dynamics);
  const Eigen::VectorXd a = bodyAccelerations(s, bodies);
  const nwt::bem::BodyLoads& L = hf.getLoads(s);
  EXPECT_NEAR((L.Ma - model.Ma).norm(), 0.0, 0.0);
  const Eigen::VectorXd F = L.F0 - L.Ma * a;
  for (std::size_t k = 0; k < bodies.size(); ++k)
    fb[bodies[k].getMobilizedBodyIndex()] += SpatialVec(Vec3(0, 0, F[3 * k + 2]), Vec3(F[3 * k], F[3 * k + 1], 0));
  SimTK::Vector r;
  matter.calcResidualForceIgnoringConstraints(s, fm, fb, s.getUDot(), r);
  Eigen::VectorXd out(r.size());
  for (int i = 0; i < r.size(); ++i) out[i] = r[i];
  return out;
}

// (a) One body, diagonal Ma at its centre of mass: a = f / (m + ma), exact.
TEST(HydroForce, DiagonalAddedMassEqualsHeavierBody) {
  const double m = 237.3, I = 20.0, g = 9.81;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, g);
  MobilizedBody body = nwt::bodies::addFreeHull(matter, m, I, Vec2(0, 0), Vec2(1.0, 0.2), 0.1);
  SyntheticModel model(1);
  model.F0c << 30.0, 2500.0, -4.0;
  model.Ma.diagonal() << 120.0, 310.0, 7.5;
  HydroForce hf(system, model, {body});
  State s = system.realizeTopology();
  body.setOneU(s, 0, 0.7);  // omega: no effect on the COM's acceleration
  body.setOneU(s, 1, -0.3);
  system.realize(s, SimTK::Stage::Acceleration);
  const Eigen::VectorXd a = bodyAccelerations(s, {body});
  EXPECT_NEAR(a[0], 30.0 / (m + 120.0), 1e-10);
  EXPECT_NEAR(a[1], (2500.0 - m * g) / (m + 310.0), 1e-10);
  EXPECT_NEAR(a[2], -4.0 / (I + 7.5), 1e-10);
  EXPECT_NEAR((hf.getAccelerations(s) - a).norm(), 0.0, 1e-12);
  EXPECT_NEAR((model.last_a - a).norm(), 0.0, 1e-12);
  EXPECT_NEAR(hf.getAppliedLoads(s)[0], 30.0 - 120.0 * a[0], 1e-9);
  EXPECT_NEAR(hf.getBodyStates(s)[0].theta, 0.1, 1e-15);
  EXPECT_NEAR(hf.getBodyStates(s)[0].omega, 0.7, 1e-15);
  EXPECT_NEAR(hf.getBodyStates(s)[0].p_WB.x(), 1.0, 1e-15);
}

// Ma = 0: exactly F0 is applied.
TEST(HydroForce, ZeroAddedMassAppliesF0) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, 9.81);
  MobilizedBody body = nwt::bodies::addFreeHull(matter, 10.0, 2.0, Vec2(0.1, -0.05), Vec2(0, 0));
  SyntheticModel model(1);
  model.F0c << 1.0, 50.0, 0.3;
  HydroForce hf(system, model, {body});
  State s = system.realizeTopology();
  body.setOneU(s, 0, 1.3);
  system.realize(s, SimTK::Stage::Acceleration);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(hf.getAppliedLoads(s)[i], model.F0c[i]);
  EXPECT_NEAR((hf.getAccelerations(s) - bodyAccelerations(s, {body})).norm(), 0.0, 1e-12);
}

// Only welded bodies (bodies.N.motion: fixed, alone): the system has no mobility at
// all. The loads are still evaluated, a = 0 exactly and F0 - Ma a = F0 is reported;
// the fluid's Z states are stepped (z0 = cos t), plain and with structure sub-steps.
// (Before issue 31 Simbody threw "getElt(i): expected 0 <= i < 0" in the residual.)
TEST(HydroForce, OnlyWeldedBodiesAreEvaluatedAndStepped) {
  for (const int substeps : {1, 3}) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, 9.81);
    MobilizedBody a = nwt::bodies::addFixedHull(matter, 50.0, 3.0, Vec2(0, -0.05), Vec2(1.0, 0.0), 0.0);
    MobilizedBody b = nwt::bodies::addFixedHull(matter, 20.0, 1.0, Vec2(0, 0), Vec2(3.0, -0.1), 0.2);
    SyntheticModel model(2);
    model.F0c << 3.0, 400.0, -0.5, -1.0, 150.0, 0.25;
    model.Ma = spd(6, 40.0, 5);
    HydroForce hf(system, model, {a, b});
    const State s0 = system.realizeTopology();
    ASSERT_EQ(matter.getNumMobilities(), 0);
    nwt::coupling::CoupledSimulation sim(system, s0, 0.01, nwt::bem::Integrator::ABM4, hf, substeps);
    sim.runTo(0.5);
    const State& s = sim.getState();
    ASSERT_NEAR(s.getTime(), 0.5, 1e-12);
    EXPECT_EQ(hf.getAccelerations(s).norm(), 0.0);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(hf.getAppliedLoads(s)[i], model.F0c[i]) << i;
    EXPECT_NEAR(hf.getBodyStates(s)[1].theta, 0.2, 1e-15);
    EXPECT_NEAR(hf.getBodyStates(s)[1].p_WB.x(), 3.0, 1e-15);
    EXPECT_NEAR(hf.getFluidState(s)[0], std::cos(0.5), 1e-8) << substeps;
    EXPECT_EQ(model.last_a.norm(), 0.0);
  }
}

// The results belong to the State (a lazy cache entry): two States realised one
// after the other keep their own loads; a changed State has none until realised.
// Frozen loads are a discrete variable: they act only in the State that holds them.
TEST(HydroForce, ResultsAndFrozenLoadsArePerState) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  MobilizedBody body = nwt::bodies::addFreeHull(matter, 10.0, 2.0, Vec2(0, 0), Vec2(0, 0));
  SyntheticModel model(1);
  model.F0c << 1.0, 50.0, 0.3;
  model.K << 0.0, 100.0, 0.0;  // F0_y = 50 - 100 y
  HydroForce hf(system, model, {body});
  State s1 = system.realizeTopology();
  State s2 = s1;
  body.setOneQ(s2, 2, 0.1);  // y = 0.1 m
  system.realize(s1, SimTK::Stage::Acceleration);
  system.realize(s2, SimTK::Stage::Acceleration);
  EXPECT_EQ(hf.getLoads(s1).F0[1], 50.0);
  EXPECT_EQ(hf.getLoads(s2).F0[1], 50.0 - 100.0 * 0.1);
  EXPECT_EQ(hf.getBodyStates(s2)[0].p_WB.y(), 0.1);
  EXPECT_EQ(hf.getBodyStates(s1)[0].p_WB.y(), 0.0);
  EXPECT_EQ(hf.getAppliedLoads(s1)[1], 50.0);  // Ma = 0: F0 itself
  body.setOneQ(s1, 2, 0.2);  // s1 changed: its results are out of date
  EXPECT_THROW(hf.getLoads(s1), SimTK::Exception::Base);

  nwt::bem::BodyLoads frozen;
  frozen.F0 = Eigen::Vector3d(0.0, 7.0, 0.0);
  frozen.Ma = Eigen::Matrix3d::Identity();
  EXPECT_FALSE(hf.isFrozen(s1));
  hf.setFrozenLoads(s1, frozen);
  EXPECT_TRUE(hf.isFrozen(s1));
  EXPECT_FALSE(hf.isFrozen(s2));
  const long before = hf.getNumEvaluations();
  system.realize(s1, SimTK::Stage::Acceleration);
  EXPECT_EQ(hf.getNumEvaluations(), before);  // the model was not called
  EXPECT_EQ(hf.getLoads(s1).F0[1], 7.0);
  EXPECT_NEAR(hf.getAccelerations(s1)[1], 7.0 / (10.0 + 1.0), 1e-12);  // (m + Ma) a = F0
  EXPECT_EQ(hf.getLoads(s2).F0[1], 50.0 - 100.0 * 0.1);  // s2 untouched
  hf.clearFrozenLoads(s1);
  system.realize(s1, SimTK::Stage::Acceleration);
  EXPECT_EQ(hf.getNumEvaluations(), before + 1);
  EXPECT_EQ(hf.getLoads(s1).F0[1], 50.0 - 100.0 * 0.2);
  frozen.Ma = Eigen::Matrix2d::Identity();
  EXPECT_THROW(hf.setFrozenLoads(s1, frozen), nwt::InputError);
}

/// Two hulls with offset centres of mass, joined by a Pin at a deck point with a
/// MobilityLinearSpring and Damper, gravity, fully coupled Ma; returns the bodies.
std::vector<MobilizedBody> buildPair(SimTK::MultibodySystem& system, SimTK::SimbodyMatterSubsystem& matter,
                                     SimTK::GeneralForceSubsystem& forces) {
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, 9.81);
  MobilizedBody h1 = nwt::bodies::addFreeHull(matter, 237.3, 20.0, Vec2(0.006, -0.1), Vec2(-0.5, 0.0), 0.02);
  const SimTK::Body::Rigid b2(nwt::bodies::planarMassProperties(150.0, 12.0, Vec2(0.3, -0.08)));
  MobilizedBody::Pin h2(h1, SimTK::Transform(Vec3(0.4, 0.1, 0)), b2, SimTK::Transform(Vec3(-0.2, 0.1, 0)));
  SimTK::Force::MobilityLinearSpring(forces, h2, 0, 67.71, 0.0);
  SimTK::Force::MobilityLinearDamper(forces, h2, 0, 0.1);
  (void)system;
  return {h1, h2};
}

// (b) Simbody's udot satisfies the equations of motion with the load F0 - Ma a.
TEST(HydroForce, CoupledAddedMassIsConsistent) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const std::vector<MobilizedBody> bodies = buildPair(system, matter, forces);
  SyntheticModel model(2);
  model.F0c << 20.0, 3000.0, -15.0, -8.0, 1700.0, 4.0;
  model.Ma = spd(6, 80.0, 7);
  ASSERT_GT(std::abs(model.Ma(0, 2)), 1.0);  // x-theta and body-body coupling present
  ASSERT_GT(std::abs(model.Ma(1, 4)), 1.0);
  HydroForce hf(system, model, bodies);
  State s = system.realizeTopology();
  bodies[0].setOneQ(s, 0, 0.05);
  bodies[1].setOneQ(s, 0, -0.3);  // spring stretched
  bodies[0].setOneU(s, 0, 0.8);   // angular velocities: Coriolis bias terms
  bodies[0].setOneU(s, 1, 0.2);
  bodies[1].setOneU(s, 0, -1.5);
  system.realize(s, SimTK::Stage::Acceleration);
  const Eigen::VectorXd r = eomResidual(system, hf, s, bodies, model);
  EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-9) << r.transpose();
  EXPECT_LT((hf.getAccelerations(s) - bodyAccelerations(s, bodies)).cwiseAbs().maxCoeff(), 1e-10);
  // The solve is not trivial: without Ma the accelerations differ.
  EXPECT_GT((hf.getAppliedLoads(s) - model.F0c).norm(), 1.0);
}

// (c) A body five times lighter than its added mass, stiffness from F0: stable and
// exact (x'' = -k x / (m + ma)) for 10 s with fixed-step RK Merson (4th order).
TEST(HydroForce, LightBodyIsStable) {
  const double ma = 500.0, m = ma / 5, I = 0.5, k = 2000.0;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  MobilizedBody body = nwt::bodies::addFreeHull(matter, m, I, Vec2(0, 0), Vec2(0, 0.05));
  SyntheticModel model(1);
  model.Ma.diagonal() << ma, ma, 5 * I;
  model.Ma(0, 2) = model.Ma(2, 0) = 0.0;
  model.K << 0.0, k, 0.0;
  HydroForce hf(system, model, {body});
  State s = system.realizeTopology();
  SimTK::RungeKuttaMersonIntegrator integ(system);
  integ.setFixedStepSize(0.01);
  SimTK::TimeStepper ts(system, integ);
  ts.initialize(s);
  ts.stepTo(10.0);
  const double w = std::sqrt(k / (m + ma));
  const State& e = integ.getState();
  EXPECT_NEAR(e.getTime(), 10.0, 1e-12);
  EXPECT_NEAR(body.getOneQ(e, 2), 0.05 * std::cos(w * 10.0), 1e-7);
  EXPECT_NEAR(body.getOneU(e, 2), -0.05 * w * std::sin(w * 10.0), 1e-6);
}

// (d) Z states advance with the system; calcForce calls per step.
TEST(HydroForce, FluidStateIsIntegratedAndCallsPerStep) {
  struct Case {
    const char* name;
    SimTK::Integrator* integ;
  };
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, 9.81);
  const std::vector<MobilizedBody> bodies = buildPair(system, matter, forces);
  SyntheticModel model(2);
  model.F0c << 0.0, 3800.0, 0.0, 0.0, 1500.0, 0.0;
  model.Ma = spd(6, 50.0, 3);
  model.K << 0, 9000.0, 300.0, 0, 5000.0, 200.0;
  HydroForce hf(system, model, bodies);
  State s0 = system.realizeTopology();
  EXPECT_EQ(hf.getFluidState(s0), Eigen::Vector2d(1.0, 0.0));

  SimTK::RungeKuttaMersonIntegrator merson(system);
  SimTK::RungeKutta3Integrator rk3(system);
  SimTK::SemiExplicitEuler2Integrator see2(system);
  for (SimTK::Integrator* integ : {static_cast<SimTK::Integrator*>(&merson), static_cast<SimTK::Integrator*>(&rk3),
                                   static_cast<SimTK::Integrator*>(&see2)}) {
    integ->setFixedStepSize(0.01);
    integ->setReturnEveryInternalStep(true);
    SimTK::TimeStepper ts(system, *integ);
    ts.initialize(s0);
    const long c0 = hf.getNumEvaluations();
    const long n0 = integ->getNumStepsTaken();
    while (integ->getTime() < 1.0 - 1e-12) ts.stepTo(1.0);
    const double perStep = double(hf.getNumEvaluations() - c0) / double(integ->getNumStepsTaken() - n0);
    std::printf("[ calls  ] %s: %ld steps, %.2f calcForce calls per step\n", integ->getMethodName(),
                long(integ->getNumStepsTaken() - n0), perStep);
    // The step's end state is not evaluated by the step itself: the next step does it
    // (its first stage). Realizing it for output costs that call once, and the next
    // step then reuses it: still perStep calls per step in all.
    const State& fin = integ->getState();
    const long before = hf.getNumEvaluations();
    system.realize(fin, SimTK::Stage::Acceleration);
    const long forOutput = hf.getNumEvaluations() - before;
    EXPECT_EQ(forOutput, 1) << integ->getMethodName();
    EXPECT_EQ(hf.getBodyStates(fin)[1].p_WB.y(), bodies[1].getBodyOriginLocation(fin)[1]);
    EXPECT_LT((hf.getAccelerations(fin) - bodyAccelerations(fin, bodies)).cwiseAbs().maxCoeff(), 1e-10);
    const Eigen::VectorXd z = hf.getFluidState(fin);
    const double t1 = integ->getTime();
    ts.stepTo(t1 + 0.01);  // one more step
    EXPECT_NEAR(integ->getTime(), t1 + 0.01, 1e-12);
    EXPECT_NEAR(double(hf.getNumEvaluations() - before), std::round(perStep), 1e-12) << integ->getMethodName();
    if (integ == &merson) {
      EXPECT_NEAR(z[0], std::cos(1.0), 1e-6);
      EXPECT_NEAR(z[1], -std::sin(1.0), 1e-6);
      EXPECT_NEAR(perStep, 5.0, 0.011);
      // The accelerations are consistent all along the run.
      State s = integ->getState();
      system.realize(s, SimTK::Stage::Acceleration);  // at t = 1.01
      EXPECT_LT(eomResidual(system, hf, s, bodies, model).cwiseAbs().maxCoeff(), 1e-9);
    } else {
      EXPECT_NEAR(z[0], std::cos(1.0), 3e-3);
    }
  }
}

// A prescribed hull coupled through Ma to a free one: the prescribed u's are known,
// the free rows satisfy the equations of motion, a of the prescribed hull is exact.
TEST(HydroForce, PrescribedAndWeldedBodies) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, 9.81);
  nwt::bodies::PrescribedOscillation osc;
  osc.dof = nwt::bodies::PrescribedOscillation::Dof::Heave;
  osc.amplitude = 0.02;
  osc.frequency = 0.8;
  osc.ramp_time = 2.0;
  MobilizedBody forced = nwt::bodies::addPrescribedHull(matter, 100.0, 5.0, Vec2(0, -0.1), Vec2(-1.0, 0.0), 0.0, osc);
  MobilizedBody free = nwt::bodies::addFreeHull(matter, 237.3, 20.0, Vec2(0.006, -0.1), Vec2(1.0, 0.0));
  MobilizedBody fixed = nwt::bodies::addFixedHull(matter, 50.0, 3.0, Vec2(0, 0), Vec2(3.0, -0.2), 0.1);
  const std::vector<MobilizedBody> bodies{forced, free, fixed};
  SyntheticModel model(3);
  model.F0c << 5.0, 900.0, 1.0, -3.0, 2300.0, 0.5, 0, 0, 0;
  model.Ma = spd(9, 60.0, 11);
  model.K << 0, 0, 0, 0, 9000.0, 400.0, 0, 0, 0;
  model.p0 << 0, 0, 0, 1.0, 0.0, 0.0, 0, 0, 0;
  HydroForce hf(system, model, bodies);
  State s = system.realizeTopology();
  SimTK::RungeKuttaMersonIntegrator integ(system);
  integ.setFixedStepSize(1.0 / 64);
  SimTK::TimeStepper ts(system, integ);
  ts.initialize(s);
  ts.stepTo(1.5);
  State e = integ.getState();
  system.realize(e, SimTK::Stage::Acceleration);
  const double t = e.getTime();
  ASSERT_NEAR(t, 1.5, 1e-12);
  const Vec3 y = osc.eval(t);
  EXPECT_NEAR(forced.getBodyOriginLocation(e)[1], y[0], 1e-12);
  EXPECT_NEAR(forced.getBodyOriginLocation(e)[0], -1.0, 1e-12);
  const Eigen::VectorXd a = hf.getAccelerations(e);
  EXPECT_NEAR(a[1], y[2], 1e-10);
  EXPECT_NEAR(a[0], 0.0, 1e-12);
  EXPECT_NEAR(a.segment<3>(6).norm(), 0.0, 1e-14);  // welded
  EXPECT_LT((a - bodyAccelerations(e, bodies)).cwiseAbs().maxCoeff(), 1e-10);
  const Eigen::VectorXd r = eomResidual(system, hf, e, bodies, model);
  for (SimTK::UIndex u : matter.getFreeUDotIndex(e)) EXPECT_LT(std::abs(r[u]), 1e-9) << "u " << u;
  EXPECT_EQ(matter.getFreeUDotIndex(e).size(), 3u);
  // calcM keeps the prescribed u's (their rows are in M; HydroForce uses M_FF).
  SimTK::Matrix M;
  matter.calcM(e, M);
  for (SimTK::UIndex u : matter.getKnownUDotIndex(e)) EXPECT_GT(M(u, u), 1.0);
}

// (e) Constraints are rejected with a clear message (at construction, or at
// realizeTopology when added later); so is a force subsystem after HydroForce's.
TEST(HydroForce, RejectsUnsupportedModels) {
  SyntheticModel model(2);
  {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    MobilizedBody a = nwt::bodies::addFreeHull(matter, 10, 1, Vec2(0, 0), Vec2(0, 0));
    MobilizedBody b = nwt::bodies::addFreeHull(matter, 10, 1, Vec2(0, 0), Vec2(1, 0));
    HydroForce hf(system, model, {a, b});
    SimTK::Constraint::Rod(a, b, 1.0);
    try {
      system.realizeTopology();
      FAIL() << "no throw";
    } catch (const nwt::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("constraints are not supported"), std::string::npos) << e.what();
    }
  }
  {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    MobilizedBody a = nwt::bodies::addFreeHull(matter, 10, 1, Vec2(0, 0), Vec2(0, 0));
    MobilizedBody b = nwt::bodies::addFreeHull(matter, 10, 1, Vec2(0, 0), Vec2(1, 0));
    SimTK::Constraint::Rod(a, b, 1.0);
    EXPECT_THROW(HydroForce(system, model, {a, b}), nwt::InputError);
    EXPECT_THROW(HydroForce(system, model, {a}), nwt::InputError);                    // wrong count
    EXPECT_THROW(HydroForce(system, model, {a, matter.updGround()}), nwt::InputError);  // Ground
  }
  {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    MobilizedBody a = nwt::bodies::addFreeHull(matter, 10, 1, Vec2(0, 0), Vec2(0, 0));
    MobilizedBody b = nwt::bodies::addFreeHull(matter, 10, 1, Vec2(0, 0), Vec2(1, 0));
    EXPECT_THROW(HydroForce(system, model, {a, a}), nwt::InputError);  // twice
    HydroForce hf(system, model, {a, b});
    SimTK::GeneralForceSubsystem late(system);
    EXPECT_THROW(system.realizeTopology(), nwt::InputError);
  }
  EXPECT_THROW(nwt::bodies::planarMassProperties(0.0, 1.0, Vec2(0, 0)), nwt::InputError);
  EXPECT_THROW(nwt::bodies::planarMassProperties(1.0, -1.0, Vec2(0, 0)), nwt::InputError);
}

// The ramped oscillation and its derivatives (finite differences).
TEST(HullBuilder, PrescribedOscillationDerivatives) {
  nwt::bodies::PrescribedOscillation o;
  o.amplitude = 0.1;
  o.frequency = 0.7;
  o.ramp_time = 3.0;
  EXPECT_EQ(o.eval(0.0), Vec3(0, 0, 0));
  const double h = 1e-5;
  for (double t : {0.4, 1.5, 2.9, 3.5, 7.0}) {
    EXPECT_NEAR(o.eval(t)[1], (o.eval(t + h)[0] - o.eval(t - h)[0]) / (2 * h), 1e-8) << t;
    EXPECT_NEAR(o.eval(t)[2], (o.eval(t + h)[1] - o.eval(t - h)[1]) / (2 * h), 1e-7) << t;
  }
  EXPECT_NEAR(o.eval(5.0)[0], 0.1 * std::sin(2 * M_PI * 0.7 * 5.0), 1e-15);
}

}  // namespace
