// Structure sub-stepping (multirate ABM4, coupled_simulation.h) on the seed's
// elastic catamaran structure (dry modes up to 40 Hz) with a synthetic linear fluid
// model: hydrostatic springs, a 1 Hz wave load on hull 1, constant added mass and a
// two-state "fluid" z that the ABM4 part integrates. No BEM: these runs take
// milliseconds, so the reference can be RK4 at a step 20 times smaller.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "nwt/bem/error.h"
#include "nwt/bodies/beam_builder.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/coupling/coupled_simulation.h"
#include "nwt/coupling/hydro_force.h"

namespace {

using nwt::coupling::CoupledSimulation;
using nwt::coupling::HydroForce;
using nwt::coupling::HydroModel;

constexpr double kMass = 237.3, kInertia = 20.0, kG = 9.81;  // [kg/m], [kg m^2/m], [m/s^2]

/// Per hull: F0 = W - K (p - p_0) + wave(t) [hull 1 only] - C v (radiation-like
/// damping, velocity dependent as the BEM's F0 is), Ma constant and diagonal;
/// z = [cos t, -sin t] integrated by the fluid part of the scheme.
class LinearFluid : public HydroModel {
 public:
  LinearFluid(Eigen::Vector3d p1, Eigen::Vector3d p2) : p0_{p1, p2} {}
  int getNumBodies() const override { return 2; }
  int getFluidStateSize() const override { return 2; }
  Eigen::VectorXd getInitialFluidState() const override { return Eigen::Vector2d(1.0, 0.0); }
  void evaluate(double t, const Eigen::VectorXd& z, const std::vector<nwt::bem::BodyState>& b, Eigen::VectorXd& zdot,
                nwt::bem::BodyLoads& loads) override {
    if (reuse_) ++(t == lastT_ ? reusedAtSameTime : reusedElsewhere);
    reuse_ = false;
    lastT_ = t;
    zdot = Eigen::Vector2d(z[1], -z[0]);
    loads.F0.resize(6);
    loads.Ma = Eigen::MatrixXd::Zero(6, 6);
    const Eigen::Vector3d K(500.0, 4414.0, 300.0), C(20.0, 400.0, 30.0), Ma(150.0, 350.0, 8.0);
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector3d p(b[k].p_WB.x(), b[k].p_WB.y(), b[k].theta), v(b[k].v_WB.x(), b[k].v_WB.y(), b[k].omega);
      Eigen::Vector3d F = -K.cwiseProduct(p - p0_[k]) - C.cwiseProduct(v);
      F.y() += weight_[k];
      if (k == 0) F += std::sin(2.0 * M_PI * t) * Eigen::Vector3d(30.0, 80.0, 12.0);
      loads.F0.segment<3>(3 * k) = F;
      loads.Ma.diagonal().segment<3>(3 * k) = Ma;
    }
  }
  void offerBoundaryReuse() override {
    reuse_ = true;
    ++flags;
  }
  Eigen::Vector3d p0_[2];
  double weight_[2] = {0, 0};
  int flags = 0, reusedAtSameTime = 0, reusedElsewhere = 0;  // offerBoundaryReuse's protocol

 private:
  bool reuse_ = false;
  double lastT_ = NAN;
};

/// The seed's twin hull (docs/catamaran.md): hull 1 Planar, a 7-link beam, hull 2
/// welded to link 7; c = 67.71 N m/rad, d = damping [N m s].
struct Catamaran {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::unique_ptr<LinearFluid> fluid;
  std::unique_ptr<HydroForce> hydro;
  SimTK::MobilizedBody hull1, hull2;
  nwt::bodies::Beam beam;
  SimTK::State s0;

  explicit Catamaran(double damping) {
    hull1 = nwt::bodies::addFreeHull(matter, kMass, kInertia, {-0.006, -0.304}, {3.575, 0.0});
    nwt::bodies::BeamOptions bo;
    bo.damping = damping;
    const SimTK::MassProperties m2 = nwt::bodies::planarMassProperties(kMass, kInertia, {0.006, -0.304});
    const SimTK::Transform X_EB(SimTK::Vec3(0.225, -0.2, 0.0));
    beam = nwt::bodies::addBeam(matter, forces, hull1, {0.225, 0.2}, 0.0, bo, &m2, &X_EB);
    hull2 = beam.endBody;
    SimTK::Force::Gravity(forces, matter, -SimTK::YAxis, kG);
    fluid = std::make_unique<LinearFluid>(Eigen::Vector3d(3.575, 0, 0), Eigen::Vector3d(5.425, 0, 0));
    // Each hull carries its own weight and half of the beam's.
    const double beamWeight = 7 * bo.link_mass * kG;
    fluid->weight_[0] = fluid->weight_[1] = kMass * kG + 0.5 * beamWeight;
    hydro = std::make_unique<HydroForce>(system, *fluid, std::vector<SimTK::MobilizedBody>{hull1, hull2});
    s0 = system.realizeTopology();
    // Kick the beam so that its high modes are excited from the start.
    beam.links[3].setOneU(s0, 0, 0.5);
  }
  double roll(const SimTK::State& s, const SimTK::MobilizedBody& b) const {
    const SimTK::Mat33 R = b.getBodyRotation(s);
    return std::atan2(R(1, 0), R(0, 0));
  }
};

struct Record {
  std::vector<double> roll1, roll2, j3;
  bool finite = true;
};

Record run(double damping, double dt, nwt::bem::Integrator method, int substeps, double tEnd, int every) {
  Catamaran c(damping);
  CoupledSimulation sim(c.system, c.s0, dt, method, *c.hydro, substeps);
  Record r;
  try {
    sim.runTo(tEnd, [&](const SimTK::State& s) {
      if (sim.getNumSteps() % every != 0) return;
      r.roll1.push_back(c.roll(s, c.hull1));
      r.roll2.push_back(c.roll(s, c.hull2));
      r.j3.push_back(nwt::bodies::calcJointAngle(s, c.beam, 3));
      if (!std::isfinite(r.roll1.back()) || std::abs(r.roll1.back()) > 10.0) throw nwt::RunError(s.getTime(), "blew up");
    });
  } catch (const nwt::RunError&) {
    r.finite = false;
  }
  return r;
}

double maxDiff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}
double maxAbs(const std::vector<double>& a) {
  double d = 0;
  for (double x : a) d = std::max(d, std::abs(x));
  return d;
}

// Plain ABM4 at the seed's dt = 0.01 s is unstable for the 40 Hz mode (omega dt = 2.5);
// with 4 structure sub-steps it is stable and agrees with RK4 at dt = 0.0005 s (the
// reference) to 1e-4 of the roll amplitude over 4 s, with the seed's damping d = 0.1 N m s
// and with a tenth of it.
TEST(StructureSubsteps, StableAndAccurateAtTheSeedStep) {
  for (double d : {0.1, 0.01}) {
    SCOPED_TRACE("damping " + std::to_string(d));
    const Record plain = run(d, 0.01, nwt::bem::Integrator::ABM4, 1, 4.0, 1);
    EXPECT_FALSE(plain.finite && maxAbs(plain.j3) < 1.0) << "plain ABM4 should blow up here";
    const Record sub = run(d, 0.01, nwt::bem::Integrator::ABM4, 4, 4.0, 1);
    const Record ref = run(d, 0.0005, nwt::bem::Integrator::RK4, 1, 4.0, 20);
    ASSERT_TRUE(sub.finite);
    ASSERT_EQ(sub.roll1.size(), ref.roll1.size());
    const double amp = maxAbs(ref.roll1);
    EXPECT_GT(amp, 1e-3);
    std::printf("d = %.2f N m s: plain ABM4 %s; 4 sub-steps: roll1 error %.2e of %.2e rad, roll2 %.2e, j3 %.2e of "
                "%.2e rad\n", d, plain.finite ? "bounded" : "blew up", maxDiff(sub.roll1, ref.roll1), amp,
                maxDiff(sub.roll2, ref.roll2), maxDiff(sub.j3, ref.j3), maxAbs(ref.j3));
    EXPECT_LT(maxDiff(sub.roll1, ref.roll1), 1e-4 * amp);
    EXPECT_LT(maxDiff(sub.roll2, ref.roll2), 1e-4 * maxAbs(ref.roll2));
    EXPECT_LT(maxDiff(sub.j3, ref.j3), 2e-3 * maxAbs(ref.j3));
  }
}

// Fourth order: halving dt (same sub-step length H/m) cuts the error about 16 times
// (accepted: more than 8 times).
TEST(StructureSubsteps, FourthOrder) {
  const Record ref = run(0.1, 0.0005, nwt::bem::Integrator::RK4, 1, 2.0, 40);
  const Record a = run(0.1, 0.02, nwt::bem::Integrator::ABM4, 8, 2.0, 1);
  const Record b = run(0.1, 0.01, nwt::bem::Integrator::ABM4, 4, 2.0, 2);
  ASSERT_TRUE(a.finite && b.finite);
  const double ea = maxDiff(a.roll1, ref.roll1), eb = maxDiff(b.roll1, ref.roll1);
  std::printf("roll1 error dt = 0.02: %.3e, dt = 0.01: %.3e, ratio %.1f\n", ea, eb, ea / eb);
  EXPECT_GT(ea / eb, 8.0) << "errors " << ea << " and " << eb;
}

// A checkpoint (getSteppingState) taken mid-run and restored into a fresh simulation
// continues bit for bit.
TEST(StructureSubsteps, SteppingStateRestartsBitForBit) {
  Catamaran c1(0.1), c2(0.1);
  CoupledSimulation a(c1.system, c1.s0, 0.01, nwt::bem::Integrator::ABM4, *c1.hydro, 4);
  a.runTo(0.5);
  const nwt::bem::SteppingState st = a.getSteppingState();
  EXPECT_EQ(st.history.size(), 4u);
  CoupledSimulation b(c2.system, c2.s0, 0.01, nwt::bem::Integrator::ABM4, *c2.hydro, 4);
  b.setSteppingState(st);
  a.runTo(1.0);
  b.runTo(1.0);
  EXPECT_EQ(a.getNumSteps(), b.getNumSteps());
  EXPECT_EQ(a.getNumEvaluations(), b.getNumEvaluations());
  const SimTK::Vector& ya = a.getState().getY();
  const SimTK::Vector& yb = b.getState().getY();
  for (int i = 0; i < ya.size(); ++i) EXPECT_EQ(ya[i], yb[i]) << "entry " << i;
}

// The corrector's evaluation of every ABM4 step after the RK4 start-up, and only it,
// is offered the previous evaluation's boundary (HydroModel::offerBoundaryReuse), and
// it comes at that evaluation's time: with and without sub-steps.
TEST(StructureSubsteps, CorrectorOffersBoundaryReuse) {
  for (int m : {1, 4}) {  // one step (m = 1) within ABM4's limit for the 40 Hz mode
    const double dt = m == 1 ? 0.002 : 0.01;
    Catamaran c(0.1);
    CoupledSimulation sim(c.system, c.s0, dt, nwt::bem::Integrator::ABM4, *c.hydro, m);
    sim.runTo(20 * dt);
    EXPECT_EQ(sim.getNumSteps(), 20);
    EXPECT_EQ(c.fluid->flags, 20 - 3) << "m = " << m;  // 3 start-up steps
    EXPECT_EQ(c.fluid->reusedAtSameTime, c.fluid->flags);
    EXPECT_EQ(c.fluid->reusedElsewhere, 0);
  }
}

TEST(StructureSubsteps, RejectsBadSettings) {
  Catamaran c(0.1);
  EXPECT_THROW(CoupledSimulation(c.system, c.s0, 0.01, nwt::bem::Integrator::ABM4, *c.hydro, 0), nwt::InputError);
  EXPECT_THROW(CoupledSimulation(c.system, c.s0, 0.01, nwt::bem::Integrator::RK4, *c.hydro, 4), nwt::InputError);
}

}  // namespace
