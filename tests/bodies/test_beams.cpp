// Link-chain beams (beam_builder.h) and dry modes (dry_modes.h): natural frequencies of
// link chains against docs/structure.md and the Euler-Bernoulli beam (beam_theory.h),
// the Eq. 16 joint moment against Simbody's mobility forces and reactions, Newton-Euler
// on the reactions, the rigid switch, and the seed catamaran's dry modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "nwt/bem/error.h"
#include "nwt/bodies/beam_builder.h"
#include "nwt/bodies/beam_theory.h"
#include "nwt/bodies/dry_modes.h"
#include "nwt/bodies/hull_builder.h"
#include "simbody_model.h"

namespace nb = nwt::bodies;
using SimTK::Vec2;
using SimTK::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;

using nwt_test::Model;

/// The elastic frequencies: the values after the `zeros` leading rigid modes, which must be 0.
std::vector<double> elastic(const std::vector<double>& f, int zeros) {
  EXPECT_GE(static_cast<int>(f.size()), zeros);
  for (int k = 0; k < zeros && k < static_cast<int>(f.size()); ++k) EXPECT_EQ(f[k], 0.0) << "mode " << k;
  if (static_cast<int>(f.size()) > zeros) EXPECT_GT(f[zeros], 0.0);
  return std::vector<double>(f.begin() + std::min<int>(zeros, f.size()), f.end());
}

void expectRel(double got, double want, double rel, const std::string& what) {
  EXPECT_NEAR(got, want, rel * std::abs(want)) << what << ": " << got << " vs " << want;
}

// 7 links, 0.9 kg, 0.2 m, 67.71 N m/rad (the defaults), link 1 at the origin along x.
nb::Beam freeFreeChain(Model& m, const nb::BeamOptions& base = {}) {
  nb::BeamOptions o = base;
  o.root = nb::BeamRoot::Free;
  return nb::addBeam(m.matter, m.forces, m.matter.updGround(), Vec2(0, 0), 0.0, o);
}

}  // namespace

// (a) docs/structure.md / simbody-facts table.
TEST(BeamModes, FreeFreeChainMatchesTable) {
  Model m;
  nb::Beam beam = freeFreeChain(m);
  const SimTK::State& s = m.system.realizeTopology();
  EXPECT_EQ(s.getNQ(), 9);
  const auto f = elastic(nb::calcDryModes(m.system, s), 3);
  ASSERT_EQ(f.size(), 6u);
  expectRel(f[0], 3.151, 1e-3, "f1");
  expectRel(f[1], 8.670, 1e-3, "f2");
  expectRel(f[2], 16.853, 1e-3, "f3");
}

TEST(BeamModes, PinnedPinnedChainMatchesTable) {
  Model m;
  nb::BeamOptions o;
  o.root = nb::BeamRoot::Pin;
  nb::Beam beam = nb::addBeam(m.matter, m.forces, m.matter.updGround(), Vec2(0, 0), 0.0, o);
  // Far end pinned to Ground: the end of link 7 held at (1.4, 0) (z row redundant).
  SimTK::Constraint::Ball(m.matter.updGround(), Vec3(1.4, 0, 0), beam.links.back(), Vec3(0.2, 0, 0));
  const SimTK::State& s = m.system.realizeTopology();
  const auto f = elastic(nb::calcDryModes(m.system, s), 0);
  // 7 pins - 1: for the straight chain only the y row of the constraint is first order (the
  // axial row of G vanishes, inextensible links), as in linear beam theory.
  ASSERT_EQ(f.size(), 6u);
  for (double v : f) std::printf(" %.4f", v);
  std::printf(" Hz pinned-pinned\n");
  expectRel(f[0], 1.390, 1e-3, "f1");
  expectRel(f[1], 5.558, 1e-3, "f2");
  expectRel(f[2], 12.470, 1e-3, "f3");
  // Continuous pinned-pinned beam: beta_n L = n pi.
  for (int n = 1; n <= 3; ++n) {
    const double fc = nb::beam_theory::frequency(nb::beam_theory::pinnedPinnedRoot(n), 1.4, 67.71 * 0.2, 4.5);
    expectRel(f[n - 1], fc, 0.025, "pinned-pinned vs Euler-Bernoulli n=" + std::to_string(n));
  }
}

TEST(BeamModes, EndLinksWeldedToGroundMatchesTable) {
  Model m;
  nb::BeamOptions o;  // root = Weld: link 1 welded to Ground
  nb::Beam beam = nb::addBeam(m.matter, m.forces, m.matter.updGround(), Vec2(0, 0), 0.0, o);
  // Link 7 welded to Ground where it is: its frame at (1.2, 0).
  SimTK::Constraint::Weld(m.matter.updGround(), SimTK::Transform(Vec3(1.2, 0, 0)), beam.links.back(),
                          SimTK::Transform());
  const SimTK::State& s = m.system.realizeTopology();
  const auto f = elastic(nb::calcDryModes(m.system, s), 0);
  for (double v : f) std::printf(" %.4f", v);
  std::printf(" Hz end links welded\n");
  // 6 pins - 2 (the y and rotation rows; the axial row vanishes for the straight chain):
  // links 2..6 move on 6 springs.
  ASSERT_EQ(f.size(), 4u);
  expectRel(f[0], 4.483, 1e-3, "f1");
  expectRel(f[1], 12.727, 1e-3, "f2");
  expectRel(f[2], 25.335, 1e-3, "f3");
}

// (b) Validation: the free-free chain is the lumped free-free Euler-Bernoulli beam with
// EI = c l, mu = m / l (Blevins 1979, Table 8-1; beam_theory.h).
TEST(BeamModes, FreeFreeChainMatchesEulerBernoulli) {
  EXPECT_NEAR(nb::beam_theory::freeFreeRoot(1), 4.730040744862704, 1e-12);
  EXPECT_NEAR(nb::beam_theory::freeFreeRoot(2), 7.853204624095838, 1e-12);
  EXPECT_NEAR(nb::beam_theory::freeFreeRoot(3), 10.99560783800167, 1e-12);
  Model m;
  nb::Beam beam = freeFreeChain(m);
  const auto f = elastic(nb::calcDryModes(m.system, m.system.realizeTopology()), 3);
  const double EI = 67.71 * 0.2, mu = 0.9 / 0.2, L = 1.4;
  for (int n = 1; n <= 3; ++n) {
    const double fc = nb::beam_theory::frequency(nb::beam_theory::freeFreeRoot(n), L, EI, mu);
    std::printf("free-free mode %d: chain %.4f Hz, Euler-Bernoulli %.4f Hz (%+.2f%%)\n", n, f[n - 1], fc,
                100 * (f[n - 1] / fc - 1));
    expectRel(f[n - 1], fc, 0.025, "mode " + std::to_string(n));
  }
}

// (c) Eq. 16 vs the mobility forces that Simbody's spring and damper apply, in motion.
TEST(BeamJoints, Eq16MomentEqualsSimbodyMobilityForces) {
  Model m;
  nb::Beam beam = freeFreeChain(m);
  SimTK::State s = m.system.realizeTopology();
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int k = 0; k < s.getNQ(); ++k) s.updQ()[k] = 0.3 * U(rng);
  for (int k = 0; k < s.getNU(); ++k) s.updU()[k] = 2.0 * U(rng);
  m.system.realize(s, SimTK::Stage::Acceleration);
  const SimTK::Vector& fm = m.system.getMobilityForces(s, SimTK::Stage::Dynamics);
  for (int i = 1; i <= 6; ++i) {
    const auto& pin = beam.joints[i - 1];
    const double q = pin.getOneQ(s, 0), u = pin.getOneU(s, 0);
    EXPECT_NEAR(nb::calcJointAngle(s, beam, i), q, 1e-14);
    const double Mi = nb::calcJointMoment(s, beam, i);
    EXPECT_NEAR(Mi, 67.71 * q + 0.1 * u, 1e-12);
    // The spring and damper apply -M_i to link i+1 (the pin's mobility).
    EXPECT_NEAR(Mi, -fm[pin.getFirstUIndex(s)], 1e-12) << "joint " << i;
    // ... which is inside Simbody's reaction moment on link i+1.
    EXPECT_NEAR(Mi, -nb::calcJointReaction(s, beam, i)[2], 1e-9 * (1 + std::abs(Mi))) << "joint " << i;
  }
}

// (d) Newton-Euler on each link of a swinging 2-link chain (pinned root, gravity, spring,
// damper) with Simbody's joint reactions.
TEST(BeamJoints, ReactionsBalanceNewtonEuler) {
  Model m;
  SimTK::Force::Gravity(m.forces, m.matter, -SimTK::YAxis, 9.81);
  nb::BeamOptions o;
  o.links = 2;
  o.root = nb::BeamRoot::Pin;
  o.damping = 0.5;
  nb::Beam beam = nb::addBeam(m.matter, m.forces, m.matter.updGround(), Vec2(0.1, 0.2), -kPi / 3, o);
  SimTK::State s = m.system.realizeTopology();
  beam.links[0].setOneQ(s, 0, 0.4);
  beam.links[1].setOneQ(s, 0, -0.7);
  beam.links[0].setOneU(s, 0, 1.3);
  beam.links[1].setOneU(s, 0, -2.1);
  m.system.realize(s, SimTK::Stage::Acceleration);

  const std::vector<Vec3> R = nb::calcBeamReactions(s, beam);  // [0]: ground -> link 1, [1]: joint 1
  ASSERT_EQ(R.size(), 2u);
  const Vec3 R1 = nb::calcJointReaction(s, beam, 1);
  EXPECT_NEAR((R1 - R[1]).norm(), 0.0, 1e-14);
  const double mass = 0.9, l = 0.2, Izz = mass * l * l / 12, g = 9.81;
  const Vec3 com(l / 2, 0, 0);
  auto cross = [](const Vec3& r, const Vec3& F) { return r[0] * F[1] - r[1] * F[0]; };
  // Loads on link k: +R[k-1] at its origin, -R[k] at its end (joint k, link k+1's origin).
  for (int k = 0; k < 2; ++k) {
    const auto& b = beam.links[k];
    const Vec3 aG = b.findStationAccelerationInGround(s, com), pG = b.findStationLocationInGround(s, com);
    const Vec3 pIn = b.getBodyOriginLocation(s);
    Vec3 F(R[k][0], R[k][1] - mass * g, 0);
    double Mz = R[k][2] + cross(pIn - pG, Vec3(R[k][0], R[k][1], 0));
    if (k + 1 < 2) {
      const Vec3 pOut = beam.links[k + 1].getBodyOriginLocation(s);
      F -= Vec3(R[k + 1][0], R[k + 1][1], 0);
      Mz += -R[k + 1][2] - cross(pOut - pG, Vec3(R[k + 1][0], R[k + 1][1], 0));
    }
    EXPECT_NEAR(mass * aG[0], F[0], 1e-9) << "link " << k + 1;
    EXPECT_NEAR(mass * aG[1], F[1], 1e-9) << "link " << k + 1;
    EXPECT_NEAR(Izz * b.getBodyAngularAcceleration(s)[2], Mz, 1e-9) << "link " << k + 1;
  }
  // The root pin carries no moment; joint 1 carries Eq. 16.
  EXPECT_NEAR(R[0][2], 0.0, 1e-9);
  EXPECT_NEAR(-R[1][2], nb::calcJointMoment(s, beam, 1), 1e-9);
}

// The end weld's reaction is at the joint (link n's end), not at B's origin: on B, the
// weld's force and moment about the joint, with gravity, give B's Newton-Euler equations.
TEST(BeamJoints, EndWeldReactionIsAtTheJoint) {
  Model m;
  SimTK::Force::Gravity(m.forces, m.matter, -SimTK::YAxis, 9.81);
  nb::BeamOptions o;
  o.links = 3;
  o.root = nb::BeamRoot::Pin;
  const double mB = 237.3, IB = 20.0, g = 9.81;
  const Vec3 comB(0.006, -0.304, 0);  // in B
  const SimTK::MassProperties massB = nb::planarMassProperties(mB, IB, Vec2(comB[0], comB[1]));
  const SimTK::Transform X_EB(Vec3(0.225, -0.2, 0));
  nb::Beam beam = nb::addBeam(m.matter, m.forces, m.matter.updGround(), Vec2(0.0, 0.0), 0.0, o, &massB, &X_EB);
  SimTK::State s = m.system.realizeTopology();
  beam.links[0].setOneQ(s, 0, 0.3);
  beam.links[1].setOneQ(s, 0, -0.2);
  beam.links[2].setOneU(s, 0, 0.8);
  m.system.realize(s, SimTK::Stage::Acceleration);
  const std::vector<Vec3> R = nb::calcBeamReactions(s, beam);
  ASSERT_EQ(R.size(), 4u);
  const SimTK::MobilizedBody& B = beam.endBody;
  const Vec3 pJ = beam.links[2].findStationLocationInGround(s, Vec3(o.link_length, 0, 0));
  EXPECT_NEAR((B.findStationLocationInGround(s, Vec3(-0.225, 0.2, 0)) - pJ).norm(), 0.0, 1e-12);
  const Vec3 pG = B.findStationLocationInGround(s, comB), aG = B.findStationAccelerationInGround(s, comB);
  auto cross = [](const Vec3& r, const Vec3& F) { return r[0] * F[1] - r[1] * F[0]; };
  EXPECT_NEAR(mB * aG[0], R[3][0], 1e-8);
  EXPECT_NEAR(mB * aG[1], R[3][1] - mB * g, 1e-8);
  EXPECT_NEAR(IB * B.getBodyAngularAcceleration(s)[2], R[3][2] + cross(pJ - pG, Vec3(R[3][0], R[3][1], 0)), 1e-8);
}

// (e) The rigid switch: no pin mobilities, only rigid modes; weld moments from reactions.
TEST(BeamRigid, NoPinsAndOnlyRigidModes) {
  Model m;
  nb::BeamOptions o;
  o.rigid = true;
  nb::Beam beam = freeFreeChain(m, o);
  const SimTK::State& s = m.system.realizeTopology();
  EXPECT_EQ(s.getNQ(), 3);  // the Planar root only
  EXPECT_TRUE(beam.springs.empty());
  EXPECT_EQ(beam.joints.size(), 6u);
  const auto f = nb::calcDryModes(m.system, s);
  ASSERT_EQ(f.size(), 3u);
  for (double v : f) EXPECT_EQ(v, 0.0);
}

TEST(BeamRigid, WeldMomentIsCantileverBendingMoment) {
  Model m;
  const double g = 9.81, mass = 0.9, l = 0.2;
  SimTK::Force::Gravity(m.forces, m.matter, -SimTK::YAxis, g);
  nb::BeamOptions o;
  o.rigid = true;  // root = Weld to Ground: a horizontal rigid cantilever at rest
  nb::Beam beam = nb::addBeam(m.matter, m.forces, m.matter.updGround(), Vec2(0, 0), 0.0, o);
  SimTK::State s = m.system.realizeTopology();
  m.system.realize(s, SimTK::Stage::Acceleration);
  for (int i = 1; i <= 6; ++i) {
    // Weight of links i+1..7 at (k - i - 1/2) l outboard of joint i, tip down: M_i < 0 as Eq. 16.
    double Mi = 0;
    for (int k = i + 1; k <= 7; ++k) Mi -= mass * g * (k - i - 0.5) * l;
    EXPECT_NEAR(nb::calcJointMoment(s, beam, i), Mi, 1e-9) << "joint " << i;
    EXPECT_NEAR(nb::calcJointAngle(s, beam, i), 0.0, 1e-15);
  }
  EXPECT_THROW(nb::calcJointMoment(s, beam, 0), std::out_of_range);
  EXPECT_THROW(nb::calcJointMoment(s, beam, 7), std::out_of_range);
}

// Gravity is left out of the dry modes; with it, a hanging 1-link pendulum has
// f = sqrt(3 g / (2 l)) / (2 pi), which checks the body-force part of K.
TEST(DryModes, GravityExcludedOrPendulum) {
  Model m;
  SimTK::Force::Gravity(m.forces, m.matter, -SimTK::YAxis, 9.81);
  nb::BeamOptions o;
  o.links = 1;
  o.root = nb::BeamRoot::Pin;
  nb::addBeam(m.matter, m.forces, m.matter.updGround(), Vec2(0, 0), -kPi / 2, o);
  const SimTK::State& s = m.system.realizeTopology();
  const auto dry = nb::calcDryModes(m.system, s);
  ASSERT_EQ(dry.size(), 1u);
  EXPECT_EQ(dry[0], 0.0);
  nb::DryModesOptions with;
  with.exclude_gravity = false;
  const auto f = nb::calcDryModes(m.system, s, with);
  ASSERT_EQ(f.size(), 1u);
  expectRel(f[0], std::sqrt(3 * 9.81 / (2 * 0.2)) / (2 * kPi), 1e-7, "pendulum");
}

TEST(BeamBuilder, RejectsBadInput) {
  Model m;
  nb::BeamOptions o;
  o.links = 0;
  EXPECT_THROW(nb::addBeam(m.matter, m.forces, m.matter.updGround(), Vec2(0, 0), 0, o), nwt::InputError);
  o = {};
  o.stiffness = -1;
  EXPECT_THROW(nb::addBeam(m.matter, m.forces, m.matter.updGround(), Vec2(0, 0), 0, o), nwt::InputError);
  o = {};
  o.link_length = 0;
  EXPECT_THROW(nb::addBeam(m.matter, m.forces, m.matter.updGround(), Vec2(0, 0), 0, o), nwt::InputError);
  const SimTK::Transform X;
  EXPECT_THROW(nb::addBeam(m.matter, m.forces, m.matter.updGround(), Vec2(0, 0), 0, {}, nullptr, &X),
               nwt::InputError);
}

// Issue 18: a beam's ends must be on its hulls (BeamEnds; the rule at
// bem::HullSection::attachmentTolerance, a quarter of the section's size: 0.173 m for
// the seed's section, 0.692 m tall). Example 3's beam passes; its start 0.4 m above the
// deck, or hull 2 welded 0.5 m beyond the beam's end, throw InputError naming both.
TEST(BeamBuilder, EndsMustBeOnTheirHulls) {
  auto hull = [](const char* name) {
    auto h = nwt::bem::HullSection::polygon(
        {{0.0, -0.492}, {0.3, -0.432}, {0.225, -0.1}, {0.225, 0.2}, {-0.225, 0.2}, {-0.225, -0.1}, {-0.3, -0.432}}, 9);
    h.name = name;
    return h;
  };
  const nwt::bem::HullSection h1 = hull("hull1"), h2 = hull("hull2");
  auto build = [&](const Vec2& p_A, const Vec3& p_EB) {
    Model m;
    auto hull1 = nb::addFreeHull(m.matter, 237.3, 20.0, Vec2(-0.006, -0.304), Vec2(3.575, 0));
    const SimTK::MassProperties mass2 = nb::planarMassProperties(237.3, 20.0, Vec2(0.006, -0.304));
    const SimTK::Transform X_EB(p_EB);
    nb::BeamOptions o;
    o.name = "beam12";
    try {
      nb::addBeam(m.matter, m.forces, hull1, p_A, 0.0, o, &mass2, &X_EB, {&h1, &h2});
    } catch (const nwt::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(build(Vec2(0.225, 0.2), Vec3(0.225, -0.2, 0)), "");  // example 3: deck level, inner sides
  EXPECT_EQ(build(Vec2(0.225, 0.3), Vec3(0.225, -0.3, 0)), "");  // 0.1 m up (data/catamaran_close.yaml)
  const std::string air = build(Vec2(0.225, 0.6), Vec3(0.225, -0.2, 0));
  EXPECT_NE(air.find("beam `beam12`: its start p_A = [0.225, 0.6] m is 0.4 m outside the section of body `hull1`"),
            std::string::npos)
      << air;
  EXPECT_NE(air.find("at most 0.173 m"), std::string::npos) << air;
  const std::string beyond = build(Vec2(0.225, 0.2), Vec3(0.725, -0.2, 0));  // B's frame 0.5 m farther
  EXPECT_NE(beyond.find("beam `beam12`: its end (~X_endB).p() = [-0.725, 0.2] m is 0.5 m outside the section of "
                        "body `hull2`"),
            std::string::npos)
      << beyond;
  // Unnamed sections are "body A" / "body B"; a section for B needs B.
  Model m;
  nwt::bem::HullSection anon = h1;
  anon.name.clear();
  auto hull1 = nb::addFreeHull(m.matter, 237.3, 20.0, Vec2(0, 0), Vec2(3.575, 0));
  try {
    nb::addBeam(m.matter, m.forces, hull1, Vec2(1.0, 0.2), 0.0, {}, nullptr, nullptr, {&anon, nullptr});
    ADD_FAILURE() << "no throw";
  } catch (const nwt::InputError& e) {
    EXPECT_EQ(e.key(), "beam.p_A");
    EXPECT_NE(std::string(e.what()).find("outside the section of body A"), std::string::npos) << e.what();
  }
  EXPECT_THROW(nb::addBeam(m.matter, m.forces, hull1, Vec2(0, 0), 0.0, {}, nullptr, nullptr, {nullptr, &h2}),
               nwt::InputError);
}

// The seed catamaran: hulls 237.3 kg, 20 kg m^2 (per unit width), hull 1 Planar, link 1
// welded at hull 1's COM, hull 2 welded to link 7 with its COM at the beam end; COMs at
// -0.7 and +0.7 m. The seed reports about 4.3 / 11.8 / 23.8 Hz for the first beam modes but
// not its end conditions; those numbers fit a clamped 1.2 m span (docs/structure.md), so
// they are printed and recorded, not tested against: this layout (a 1.4 m chain between
// the COMs, its end links welded to the hulls) is not the seed's unstated one. Checked: 9
// coordinates, 3 rigid planar modes, 6 elastic, and the elastic ones against simple models.
TEST(SeedCatamaran, DryModes) {
  for (bool rigid : {false, true}) {
    Model m;
    SimTK::Force::Gravity(m.forces, m.matter, -SimTK::YAxis, 9.81);  // excluded by calcDryModes
    auto hull1 = nb::addFreeHull(m.matter, 237.3, 20.0, Vec2(0, 0), Vec2(-0.7, 0));
    const SimTK::MassProperties hullMass = nb::planarMassProperties(237.3, 20.0, Vec2(0, 0));
    nb::BeamOptions o;
    o.rigid = rigid;
    nb::Beam beam = nb::addBeam(m.matter, m.forces, hull1, Vec2(0, 0), 0.0, o, &hullMass);
    SimTK::State s = m.system.realizeTopology();
    m.system.realize(s, SimTK::Stage::Position);
    EXPECT_NEAR((beam.endBody.getBodyOriginLocation(s) - Vec3(0.7, 0, 0)).norm(), 0.0, 1e-14);
    EXPECT_EQ(s.getNQ(), rigid ? 3 : 9);
    const auto f = nb::calcDryModes(m.system, s);
    ASSERT_EQ(f.size(), rigid ? 3u : 9u);
    const auto e = elastic(f, 3);
    if (rigid) {
      EXPECT_TRUE(e.empty());
      continue;
    }
    std::printf("seed catamaran dry modes [Hz]:");
    for (double v : f) std::printf(" %.4f", v);
    std::printf("\n");
    for (int k = 0; k < 6; ++k) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.4f", e[k]);
      ::testing::Test::RecordProperty("f" + std::to_string(k + 1) + "_Hz", buf);
    }
    // Two slow hull modes: the hulls (20 kg m^2) roll on the soft beam. The lowest, hulls
    // rolling in opposite senses on the 6 springs in series (c/6, link inertia neglected):
    // f = sqrt(2 (c/6) / I) / (2 pi) = 0.169 Hz.
    expectRel(e[0], std::sqrt(2 * (67.71 / 6) / 20.0) / (2 * kPi), 0.02, "opposite hull roll");
    EXPECT_LT(e[1], 1.0);
    // Then the beam modes with its end links held by the heavy hulls: close to the chain
    // with links 1 and 7 welded to Ground (4.483 / 12.727 / 25.335 Hz, above).
    expectRel(e[2], 4.483, 0.02, "beam mode 1");
    expectRel(e[3], 12.727, 0.02, "beam mode 2");
    expectRel(e[4], 25.335, 0.02, "beam mode 3");
  }
}
