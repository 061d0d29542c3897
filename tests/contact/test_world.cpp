#include <gtest/gtest.h>

#include <array>
#include <random>

#include "lwr/contact/world.hpp"
#include "lwr/physics/chain.hpp"
#include "lwr/physics/robot_description.hpp"
#include "shape_samples.hpp"

namespace lwr::contact {
namespace {

const std::string kScenes = std::string(LWR_RESOURCES_DIR) + "/scenes";

ContactLaw linear_law() {
  ContactLaw law;
  law.stiffness = 1e5;
  law.exponent = 1.0;
  law.damping = 0.0;
  law.friction_coefficient = 0.5;
  law.friction_velocity = 0.01;
  return law;
}

BodyMotion resting_at(const Vec3& p, const Mat3& R = Mat3::Identity()) {
  BodyMotion m;
  m.X_WC = Pose{R, p};
  return m;
}

World world_of(const std::string& xml, int slots = 3) { return World(parse_scene(xml, "test.xml", kScenes, slots)); }

TEST(World, SphereOnTheFloorIsPushedUpAtItsCoM) {
  World w = world_of(R"(<scene><body index="2" name="ball"><sphere radius="0.1"/></body>
                         <obstacle name="floor"><plane/></obstacle></scene>)");
  std::vector<BodyMotion> m(3);
  m[0].X_WC.p = Vec3(std::nan(""), 0, 0);  // empty slots are not read
  m[1] = resting_at(Vec3(0.5, 0.5, 0.098), physics::rotation_about(Vec3::UnitX(), M_PI / 2));
  w.evaluate(m, linear_law());
  const BodyContacts& ball = w.bodies()[1];
  EXPECT_EQ(ball.contacts, 1);
  EXPECT_NEAR(ball.max_depth, 0.002, 1e-15);
  EXPECT_NEAR(ball.normal_force, 200.0, 1e-9);
  // World +z is -y of the ball's CoM frame, rotated by +90 degrees about x.
  EXPECT_NEAR((ball.W_C.force - Vec3(0, 200, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(ball.W_C.moment.norm(), 0.0, 1e-9);  // the force passes through the centre
  EXPECT_EQ(w.bodies()[0].contacts, 0);
  EXPECT_NEAR(w.elastic_energy(), 0.5 * 1e5 * 0.002 * 0.002, 1e-12);
  EXPECT_EQ(w.contacts().size(), 1u);
}

TEST(World, OffCentreShapesGiveAMomentAboutTheCoM) {
  // A body whose sphere sits 0.3 m along x of its CoM frame: the floor's push makes a moment.
  World w = world_of(R"(<scene><body index="1" name="arm"><sphere radius="0.1" xyz="0.3 0 0"/></body>
                         <obstacle name="floor"><plane/></obstacle></scene>)", 1);
  std::vector<BodyMotion> m{resting_at(Vec3(0, 0, 0.099))};
  w.evaluate(m, linear_law());
  const physics::Wrench& W = w.bodies()[0].W_C;
  EXPECT_NEAR(W.force.z(), 100.0, 1e-9);
  // r x F with r = (0.3, 0, -0.1 - depth/2) and F = (0, 0, 100): moment -30 about y.
  EXPECT_NEAR(W.moment.y(), -30.0, 1e-9);
  EXPECT_NEAR(W.moment.x(), 0.0, 1e-9);
}

TEST(World, FrictionAndDampingUseTheVelocityOfTheContactPoint) {
  World w = world_of(R"(<scene><body index="1" name="ball"><sphere radius="0.1"/></body>
                         <obstacle name="floor"><plane/></obstacle></scene>)", 1);
  ContactLaw law = linear_law();
  law.damping = 2.0;
  // Rolling without slipping: v = (1, 0, 0), w = (0, 10, 0) with r = 0.1: the contact point
  // is at rest, so no friction; sinking at 0.1 m/s adds the damping.
  std::vector<BodyMotion> m{resting_at(Vec3(0, 0, 0.098))};
  m[0].v_C = Vec3(1, 0, -0.1);
  m[0].w_C = Vec3(0, 1 / (0.1 - 0.001), 0);  // the contact point is midway in the overlap
  w.evaluate(m, law);
  EXPECT_NEAR(w.bodies()[0].W_C.force.x(), 0.0, 1e-9);
  EXPECT_NEAR(w.bodies()[0].normal_force, 200.0 * (1 + 2.0 * 0.1), 1e-9);
  // Sliding without rolling: friction at the limit, backwards.
  m[0].w_C = Vec3::Zero();
  m[0].v_C = Vec3(1, 0, 0);
  w.evaluate(m, law);
  EXPECT_NEAR(w.bodies()[0].W_C.force.x(), -0.5 * 200.0, 1e-6);
  EXPECT_GT(w.dissipated_power(), 0.0);
}

TEST(World, BodiesPushEachOtherEquallyAndOppositely) {
  World w = world_of(R"(<scene><body index="1" name="a"><box size="0.2 0.1 0.3" xyz="0.05 0 0"/></body>
                         <body index="3" name="b"><capsule radius="0.05" length="0.3"/></body></scene>)");
  std::mt19937 rng(7);
  int touching = 0;
  for (int i = 0; i < 200; ++i) {
    std::vector<BodyMotion> m(3);
    m[0] = resting_at(Vec3::Zero());
    m[0].X_WC = testing::random_pose(rng, 0.05);
    m[2].X_WC = testing::random_pose(rng, 0.15);
    m[0].v_C = Vec3(0.1, 0, 0);
    m[2].w_C = Vec3(0, 0, 1);
    w.evaluate(m, linear_law());
    if (w.contacts().empty()) continue;
    ++touching;
    const auto& a = w.bodies()[0];
    const auto& b = w.bodies()[2];
    // In the world: forces cancel, and so do the moments about the world origin.
    const Vec3 F_a = m[0].X_WC.R * a.W_C.force, F_b = m[2].X_WC.R * b.W_C.force;
    EXPECT_NEAR((F_a + F_b).norm(), 0.0, 1e-9 * (1 + F_a.norm()));
    const Vec3 M_a = m[0].X_WC.R * a.W_C.moment + m[0].X_WC.p.cross(F_a);
    const Vec3 M_b = m[2].X_WC.R * b.W_C.moment + m[2].X_WC.p.cross(F_b);
    EXPECT_NEAR((M_a + M_b).norm(), 0.0, 1e-9 * (1 + F_a.norm()));
    EXPECT_EQ(a.contacts, b.contacts);
  }
  EXPECT_GT(touching, 20);
}

TEST(World, IgnoredPairsNeverTouch) {
  const std::string shapes = R"(<body index="1" name="a"><sphere radius="0.1"/></body>
                                <body index="2" name="b"><sphere radius="0.1"/></body>
                                <obstacle name="floor"><plane/></obstacle>)";
  World touching = world_of("<scene>" + shapes + "</scene>");
  World ignoring = world_of("<scene>" + shapes + R"(<ignore first="a" second="b"/><ignore first="floor" second="b"/></scene>)");
  std::vector<BodyMotion> m{resting_at(Vec3(0, 0, 0.09)), resting_at(Vec3(0.15, 0, 0.09)), BodyMotion{}};
  touching.evaluate(m, linear_law());
  ignoring.evaluate(m, linear_law());
  EXPECT_EQ(touching.bodies()[1].contacts, 2);  // the floor and body a
  EXPECT_EQ(ignoring.bodies()[1].contacts, 0);
  EXPECT_EQ(ignoring.bodies()[0].contacts, 1);  // the floor only
  EXPECT_EQ(touching.pair_count(), 3u);
  EXPECT_EQ(ignoring.pair_count(), 1u);
}

TEST(World, EnergyBalanceAlongAMotion) {
  // A box tumbling into the floor: the power the contacts take from the body equals the rate
  // of the elastic energy plus the dissipation (central differences along the motion).
  World w = world_of(R"(<scene><body index="1" name="box"><box size="0.2 0.3 0.1"/></body>
                         <obstacle name="floor"><plane/></obstacle></scene>)", 1);
  ContactLaw law = linear_law();
  law.exponent = 1.5;
  law.stiffness = 1e7;
  law.damping = 0.5;
  BodyMotion m0 = resting_at(Vec3(0, 0, 0.06), physics::rotation_about(Vec3(1, 1, 0).normalized(), 0.2));
  m0.v_C = Vec3(0.2, -0.1, -0.3);
  m0.w_C = Vec3(0.5, 1.0, -0.4);
  const auto moved = [&](double t) {
    BodyMotion m = m0;
    m.X_WC.p += t * (m0.X_WC.R * m0.v_C);
    m.X_WC.R = m0.X_WC.R * Eigen::AngleAxisd(t * m0.w_C.norm(), m0.w_C.normalized()).toRotationMatrix();
    return m;
  };
  const double dt = 1e-6;
  std::vector<BodyMotion> m{moved(0)};
  w.evaluate(m, law);
  ASSERT_GT(w.contacts().size(), 0u);
  const physics::Wrench W = w.bodies()[0].W_C;
  const double power_to_body = W.force.dot(m0.v_C) + W.moment.dot(m0.w_C);
  const double dissipated = w.dissipated_power();
  m = {moved(dt)};
  w.evaluate(m, law);
  const double e_plus = w.elastic_energy();
  m = {moved(-dt)};
  w.evaluate(m, law);
  const double e_minus = w.elastic_energy();
  EXPECT_NEAR(-power_to_body, (e_plus - e_minus) / (2 * dt) + dissipated, 1e-5 * std::abs(power_to_body));
}

// The arm scene at rest poses (upright, and bent at a few joints): no two links may touch,
// so the scene's ignore list is complete (links 5 and 7 overlap at every pose) and a falling
// arm starts free. The CoM poses are chained by hand from the URDF joints, not by SerialChain.
TEST(World, TheArmSceneHasNoSelfContactAtRestPoses) {
  const std::string urdf_path = std::string(LWR_RESOURCES_DIR) + "/kuka_lwr4plus.urdf";
  const physics::RobotDescription urdf = physics::read_urdf(urdf_path);
  const physics::SerialChain chain = physics::SerialChain::from_description(urdf);
  World w(read_scene(kScenes + "/lwr_table.xml", 7));
  const std::vector<std::array<double, 7>> poses = {
      {0, 0, 0, 0, 0, 0, 0}, {0, -0.3, 0, 0, 0, 0, 0}, {1, -1, 0.5, 1.5, 0, 1.9, 0}, {0, 0.5, 0, -1.5, 0, -1.9, 0}};
  for (const auto& q : poses) {
    std::vector<BodyMotion> m(7);
    Pose X_W_link = Pose::Identity();
    int k = 0;
    for (const auto& joint : urdf.joints) {
      X_W_link = X_W_link * joint.origin;
      if (joint.type == physics::JointDescription::Type::Fixed) continue;
      X_W_link.R = X_W_link.R * physics::rotation_about(joint.axis, q[k]);
      m[k].X_WC = X_W_link * chain.links[k].X_body_link.inverse() * chain.links[k].X_body_com;
      ++k;
    }
    w.evaluate(m, linear_law());
    int self = 0;
    for (const ContactRecord& c : w.contacts()) self += c.body_a != 0;
    EXPECT_EQ(self, 0) << "q2 = " << q[1] << ", q4 = " << q[3];
  }
}

TEST(World, RefusesAWrongNumberOfMotions) {
  World w = world_of(R"(<scene><body index="1" name="a"><sphere radius="0.1"/></body></scene>)");
  EXPECT_THROW(w.evaluate(std::vector<BodyMotion>(2), linear_law()), std::invalid_argument);
}

}  // namespace
}  // namespace lwr::contact
