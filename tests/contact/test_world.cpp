#include <gtest/gtest.h>

#include <array>
#include <cstring>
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

/// The arm's link CoM poses at joint angles q, chained by hand from the URDF joints, not by
/// SerialChain.
std::vector<BodyMotion> arm_at(const std::array<double, 7>& q) {
  static const physics::RobotDescription urdf = physics::read_urdf(std::string(LWR_RESOURCES_DIR) + "/kuka_lwr4plus.urdf");
  static const physics::SerialChain chain = physics::SerialChain::from_description(urdf);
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
  return m;
}

// The arm scene at rest poses (upright, and bent at a few joints): no two links may touch,
// so the scene's ignore list is complete (links 5 and 7 overlap at every pose) and a falling
// arm starts free.
TEST(World, TheArmSceneHasNoSelfContactAtRestPoses) {
  World w(read_scene(kScenes + "/lwr_table.xml", 7));
  const std::vector<std::array<double, 7>> poses = {
      {0, 0, 0, 0, 0, 0, 0}, {0, -0.3, 0, 0, 0, 0, 0}, {1, -1, 0.5, 1.5, 0, 1.9, 0}, {0, 0.5, 0, -1.5, 0, -1.9, 0}};
  for (const auto& q : poses) {
    const std::vector<BodyMotion> m = arm_at(q);
    w.evaluate(m, linear_law());
    int self = 0;
    for (const ContactRecord& c : w.contacts()) self += c.body_a != 0;
    EXPECT_EQ(self, 0) << "q2 = " << q[1] << ", q4 = " << q[3];
  }
}

/// What World::evaluate computed before it had a broad phase beyond bounding spheres: every
/// pair's narrow phase (an obstacle's box face as a plane where box_face_contacts applies), in the World's order (obstacles against bodies, then bodies against
/// bodies of higher index), the forces summed in that order. The oracle of the tests below.
struct EveryPair {
  std::vector<BodyContacts> bodies;
  std::vector<ContactRecord> contacts;
};
EveryPair every_pair(const Scene& scene, const std::vector<BodyMotion>& motions, const ContactLaw& law) {
  EveryPair r;
  r.bodies.assign(scene.body_slots, BodyContacts{});
  const auto X_WS = [&](int body, std::size_t s) { return motions[body - 1].X_WC * scene.body(body)->shapes[s].X_FS; };
  const auto point_velocity = [&](int body, const Vec3& p_W) -> Vec3 {
    if (body == 0) return Vec3::Zero();
    const BodyMotion& m = motions[body - 1];
    return m.X_WC.R * m.v_C + (m.X_WC.R * m.w_C).cross(p_W - m.X_WC.p);
  };
  const auto apply = [&](int body, const Vec3& p_W, const Vec3& f_W, const ContactPoint& c, double f_n) {
    BodyContacts& b = r.bodies[body - 1];
    b.W_C.force += f_W;
    b.W_C.moment += (p_W - motions[body - 1].X_WC.p).cross(f_W);
    b.contacts += 1;
    b.max_depth = std::max(b.max_depth, c.depth);
    b.normal_force += f_n;
  };
  const auto pair = [&](int body_a, int obstacle_a, const Shape& a, const Pose& X_WA, int body_b, std::size_t sb) {
    std::vector<ContactPoint> points;
    const Shape& b = scene.body(body_b)->shapes[sb].shape;
    // The World's narrow phase: an obstacle's box face as a plane where it applies.
    const bool face = body_a == 0 && a.type == Shape::Type::box && b.type != Shape::Type::sphere &&
                      box_face_contacts(a, X_WA, b, X_WS(body_b, sb), points);
    if (!face) collide(a, X_WA, b, X_WS(body_b, sb), points);
    for (const ContactPoint& c : points) {
      const ContactForce f = contact_force(law, c.depth, c.normal_W, point_velocity(body_b, c.point_W) - point_velocity(body_a, c.point_W));
      apply(body_b, c.point_W, f.force_on_B, c, f.normal_force);
      if (body_a != 0) apply(body_a, c.point_W, -f.force_on_B, c, f.normal_force);
      r.contacts.push_back({body_a, obstacle_a, body_b, c, f});
    }
  };
  for (const SceneBody& b : scene.bodies)
    for (std::size_t o = 0; o < scene.obstacles.size(); ++o) {
      if (scene.ignored_obstacle_pairs.count({b.index, o})) continue;
      for (const PlacedShape& a : scene.obstacles[o].shapes)
        for (std::size_t sb = 0; sb < b.shapes.size(); ++sb) pair(0, static_cast<int>(o), a.shape, a.X_FS, b.index, sb);
    }
  for (const SceneBody& a : scene.bodies)
    for (const SceneBody& b : scene.bodies) {
      if (b.index <= a.index || scene.ignored_body_pairs.count({a.index, b.index})) continue;
      for (std::size_t sa = 0; sa < a.shapes.size(); ++sa)
        for (std::size_t sb = 0; sb < b.shapes.size(); ++sb) pair(a.index, -1, a.shapes[sa].shape, X_WS(a.index, sa), b.index, sb);
    }
  for (int k = 0; k < scene.body_slots; ++k) {
    if (!scene.body(k + 1)) continue;
    const Mat3& R = motions[k].X_WC.R;
    r.bodies[k].W_C.force = R.transpose() * r.bodies[k].W_C.force;
    r.bodies[k].W_C.moment = R.transpose() * r.bodies[k].W_C.moment;
  }
  return r;
}

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

/// The world's results are bit for bit the oracle's.
void expect_every_pair_result(const World& w, const EveryPair& expected) {
  ASSERT_EQ(w.contacts().size(), expected.contacts.size());
  for (std::size_t i = 0; i < expected.contacts.size(); ++i) {
    const ContactRecord& c = w.contacts()[i];
    const ContactRecord& e = expected.contacts[i];
    SCOPED_TRACE("contact " + std::to_string(i));
    EXPECT_EQ(c.body_a, e.body_a);
    EXPECT_EQ(c.obstacle_a, e.obstacle_a);
    EXPECT_EQ(c.body_b, e.body_b);
    EXPECT_TRUE(same_bits(c.point.point_W, e.point.point_W));
    EXPECT_TRUE(same_bits(c.point.normal_W, e.point.normal_W));
    EXPECT_TRUE(same_bits(c.point.depth, e.point.depth));
    EXPECT_TRUE(same_bits(c.force.force_on_B, e.force.force_on_B));
  }
  for (std::size_t k = 0; k < expected.bodies.size(); ++k) {
    SCOPED_TRACE("body slot " + std::to_string(k + 1));
    EXPECT_TRUE(same_bits(w.bodies()[k].W_C.force, expected.bodies[k].W_C.force));
    EXPECT_TRUE(same_bits(w.bodies()[k].W_C.moment, expected.bodies[k].W_C.moment));
    EXPECT_EQ(w.bodies()[k].contacts, expected.bodies[k].contacts);
    EXPECT_TRUE(same_bits(w.bodies()[k].max_depth, expected.bodies[k].max_depth));
  }
}

/// Random arm configurations in the table scene, many of them with links in the table, on the
/// floor or in each other, with random twists.
std::vector<BodyMotion> random_arm(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-2.5, 2.5), rate(-3.0, 3.0);
  std::array<double, 7> q;
  for (double& x : q) x = angle(rng);
  std::vector<BodyMotion> m = arm_at(q);
  for (BodyMotion& b : m) {
    b.w_C = Vec3(rate(rng), rate(rng), rate(rng));
    b.v_C = Vec3(rate(rng), rate(rng), rate(rng));
  }
  return m;
}

ContactLaw hertz_law() {
  ContactLaw law;
  law.stiffness = 1e8;
  law.exponent = 1.5;
  law.damping = 2.0;
  law.friction_coefficient = 0.5;
  law.friction_velocity = 0.01;
  return law;
}

// The bounds skip only pairs that cannot touch: on the arm scene in random configurations the
// world gives bit for bit what every pair's narrow phase gives, while running it on far fewer
// pairs.
TEST(World, TheBoundsChangeNoResult) {
  const Scene scene = read_scene(kScenes + "/lwr_table.xml", 7);
  World w(scene);
  std::mt19937 rng(21);
  int with_table = 0, with_floor = 0, self = 0;
  std::size_t narrow = 0, touching = 0;
  for (int i = 0; i < 300; ++i) {
    const std::vector<BodyMotion> m = random_arm(rng);
    w.evaluate(m, hertz_law());
    SCOPED_TRACE("configuration " + std::to_string(i));
    expect_every_pair_result(w, every_pair(scene, m, hertz_law()));
    for (const ContactRecord& c : w.contacts()) {
      with_table += c.body_a == 0 && scene.obstacles[c.obstacle_a].name == "table";
      with_floor += c.body_a == 0 && scene.obstacles[c.obstacle_a].name == "floor";
      self += c.body_a != 0;
    }
    narrow += w.narrow_phase_count();
    touching += w.contacts().size();
    EXPECT_EQ(w.unchanged_pair_count(), 0u);  // every body moved
  }
  EXPECT_GT(with_table, 100);
  EXPECT_GT(with_floor, 50);
  EXPECT_GT(self, 20);
  // Of the 126 pairs, the narrow phase ran on about as many as touch (plane contacts count
  // several points per pair, near misses a pair without a point).
  EXPECT_LT(narrow, 2 * touching);
  EXPECT_LT(narrow, 300u * w.pair_count() / 10);
}

// A body whose pose is bit for bit the last call's keeps its pairs' points; the forces follow
// the new twists and law; whatever moves is computed afresh. Each result equals a fresh
// world's.
TEST(World, BodiesThatDidNotMoveKeepTheirPoints) {
  const Scene scene = read_scene(kScenes + "/lwr_table.xml", 7);
  World w(scene);
  std::mt19937 rng(22);
  // Pairs involving link 7: its one shape against the obstacles and the links it may touch.
  std::size_t pairs_of_7 = 0;
  for (std::size_t o = 0; o < scene.obstacles.size(); ++o)
    if (!scene.ignored_obstacle_pairs.count({7, o})) pairs_of_7 += scene.obstacles[o].shapes.size();
  for (const SceneBody& b : scene.bodies)
    if (b.index != 7 && !scene.ignored_body_pairs.count({b.index, 7})) pairs_of_7 += b.shapes.size();
  int touching = 0;
  for (int i = 0; i < 100; ++i) {
    std::vector<BodyMotion> m = random_arm(rng);
    w.evaluate(m, hertz_law());
    touching += !w.contacts().empty();
    // The same motions again, then other twists and another law: no narrow phase at all.
    w.evaluate(m, hertz_law());
    EXPECT_EQ(w.unchanged_pair_count(), w.pair_count());
    EXPECT_EQ(w.narrow_phase_count(), 0u);
    expect_every_pair_result(w, every_pair(scene, m, hertz_law()));
    for (BodyMotion& b : m) b.v_C = -b.v_C;
    ContactLaw softer = hertz_law();
    softer.stiffness = 1e6;
    w.evaluate(m, softer);
    EXPECT_EQ(w.unchanged_pair_count(), w.pair_count());
    expect_every_pair_result(w, every_pair(scene, m, softer));
    // Link 7 alone moves (by a rotation about its CoM).
    m[6].X_WC.R = m[6].X_WC.R * physics::rotation_about(Vec3::UnitX(), 0.3);
    w.evaluate(m, hertz_law());
    EXPECT_EQ(w.unchanged_pair_count(), w.pair_count() - pairs_of_7);
    expect_every_pair_result(w, every_pair(scene, m, hertz_law()));
  }
  EXPECT_GT(touching, 30);
}

// A robot link without collision shapes is a body without shapes: it forms no pair, whatever
// comes before or after it (a Scene is plain data, built here by hand).
TEST(World, BodiesWithoutShapesFormNoPairs) {
  Scene scene;
  scene.body_slots = 3;
  scene.bodies.push_back({1, "two_balls", {{Shape::sphere(0.1), Pose::Identity()}, {Shape::sphere(0.1), Pose{Mat3::Identity(), Vec3(0.3, 0, 0)}}}});
  scene.bodies.push_back({2, "bare", {}});
  scene.bodies.push_back({3, "ball", {{Shape::sphere(0.1), Pose::Identity()}}});
  World w(scene);
  EXPECT_EQ(w.pair_count(), 2u);
  std::vector<BodyMotion> m{resting_at(Vec3::Zero()), resting_at(Vec3(5, 5, 5)), resting_at(Vec3(0.45, 0, 0))};
  w.evaluate(m, linear_law());
  ASSERT_EQ(w.contacts().size(), 1u);  // the second ball of body 1 and body 3's
  EXPECT_EQ(w.contacts()[0].body_a, 1);
  EXPECT_EQ(w.contacts()[0].body_b, 3);
  EXPECT_NEAR(w.contacts()[0].point.depth, 0.05, 1e-15);
  EXPECT_EQ(w.bodies()[1].contacts, 0);
}

TEST(World, RefusesAWrongNumberOfMotions) {
  World w = world_of(R"(<scene><body index="1" name="a"><sphere radius="0.1"/></body></scene>)");
  EXPECT_THROW(w.evaluate(std::vector<BodyMotion>(2), linear_law()), std::invalid_argument);
}

}  // namespace
}  // namespace lwr::contact
