// HullSet (hull_set.h): the hulls named once; their poses read from the Simbody model
// (a hull on a beam sits where the beam puts it: by hand), in the order added, and
// the mistakes a user makes rejected with the hull's name.
#include <gtest/gtest.h>

#include "nwt/bem/error.h"
#include "nwt/bodies/beam_builder.h"
#include "nwt/bodies/hull_builder.h"
#include "nwt/coupling/hull_set.h"

namespace nc = nwt::coupling;
namespace nb = nwt::bodies;

namespace {

struct Catamaran {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  nwt::bem::HullSection section = nwt::bem::HullSection::polygon({{-0.2, -0.2}, {0.2, -0.2}, {0.2, 0.1}, {-0.2, 0.1}}, 5);
  SimTK::MobilizedBody::Planar hull1 = nb::addFreeHull(matter, 80.0, 1.0, {0, -0.05}, {2.0, -0.01}, 0.02);
  nb::Beam beam;
  const SimTK::Transform X_EB{SimTK::Vec3(0.2, -0.1, 0)};  // hull 2's frame from the beam's end
  Catamaran() {
    nb::BeamOptions b;  // 7 links of 0.2 m
    const SimTK::MassProperties m2 = nb::planarMassProperties(80.0, 1.0, {0, -0.05});
    beam = nb::addBeam(matter, forces, hull1, {0.2, 0.1}, 0.0, b, &m2, &X_EB);
  }
};

// Hull 2 by hand: B2 = B1 origin + R(0.02) [(0.2, 0.1) + (1.4, 0) + (0.2, -0.1)] = B1 + R(0.02) (1.8, 0).
TEST(HullSet, PosesComeFromTheModel) {
  Catamaran c;
  nc::HullSet hulls;
  hulls.add("hull1", c.hull1, c.section).add("hull2", c.beam.endBody, c.section);
  EXPECT_EQ(hulls.size(), 2);
  EXPECT_EQ(hulls.getNames(), (std::vector<std::string>{"hull1", "hull2"}));
  EXPECT_EQ(hulls.getSections().size(), 2u);
  EXPECT_EQ(hulls.getBodies()[1].getMobilizedBodyIndex(), c.beam.endBody.getMobilizedBodyIndex());
  const SimTK::State s = c.system.realizeTopology();
  const auto p = hulls.calcPoses(s);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0].p_WB.x(), 2.0, 1e-15);
  EXPECT_NEAR(p[0].p_WB.y(), -0.01, 1e-15);
  EXPECT_NEAR(p[0].theta, 0.02, 1e-15);
  EXPECT_NEAR(p[1].p_WB.x(), 2.0 + 1.8 * std::cos(0.02), 1e-14);
  EXPECT_NEAR(p[1].p_WB.y(), -0.01 + 1.8 * std::sin(0.02), 1e-14);
  EXPECT_NEAR(p[1].theta, 0.02, 1e-14);
  const auto st = hulls.calcStaticsHulls(s);
  EXPECT_EQ(st[1].name, "hull2");
  EXPECT_EQ(st[1].given.p_WB, p[1].p_WB);
}

TEST(HullSet, VelocitiesComeFromTheModel) {
  Catamaran c;
  nc::HullSet hulls;
  hulls.add("hull1", c.hull1, c.section);
  SimTK::State s = c.system.realizeTopology();
  s.updU()[0] = 0.5;  // omega [rad/s]
  s.updU()[2] = -0.3;  // vy [m/s]
  const auto p = hulls.calcPoses(s);
  EXPECT_DOUBLE_EQ(p[0].omega, 0.5);
  EXPECT_DOUBLE_EQ(p[0].v_WB.y(), -0.3);
}

TEST(HullSet, MistakesNameTheHull) {
  Catamaran c;
  nc::HullSet hulls;
  hulls.add("hull1", c.hull1, c.section);
  auto message = [&](const std::string& name, const SimTK::MobilizedBody& b) {
    try {
      hulls.add(name, b, c.section);
    } catch (const nwt::InputError& e) {
      EXPECT_EQ(e.key(), "hulls");
      return std::string(e.what());
    }
    return std::string("no InputError");
  };
  EXPECT_NE(message("hull1", c.beam.endBody).find("hull `hull1` is added twice"), std::string::npos);
  EXPECT_NE(message("hull2", c.hull1).find("hull `hull2`: its body already carries hull `hull1`"), std::string::npos);
  EXPECT_NE(message("", c.hull1).find("the name is empty"), std::string::npos);
  EXPECT_NE(message("sea", c.matter.Ground()).find("Ground cannot carry a hull"), std::string::npos);
}

}  // namespace
