#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cstdio>
#include <cstdlib>

#include <random>

#include "lwr/contact/scene.hpp"
#include "lwr/physics/chain.hpp"
#include "lwr/physics/dynamics.hpp"
#include "lwr/physics/robot_description.hpp"

namespace lwr::contact {
namespace {

const std::string kResources = LWR_RESOURCES_DIR;
const std::string kScenes = kResources + "/scenes";

Scene parse(const std::string& xml, int slots = 7) { return parse_scene(xml, "test.xml", kScenes, slots); }

/// The message of the SceneError that parsing `xml` throws ("" if it does not throw).
std::string error_of(const std::string& xml, int slots = 7) {
  try {
    parse(xml, slots);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(SceneReader, ReadsTheArmOnTheTable) {
  const Scene s = read_scene(kScenes + "/lwr_table.xml", 7);
  EXPECT_EQ(s.name, "lwr_table");
  ASSERT_EQ(s.bodies.size(), 7u);
  for (int k = 1; k <= 7; ++k) {
    EXPECT_EQ(s.bodies[k - 1].index, k);
    EXPECT_EQ(s.bodies[k - 1].name, "lwr_" + std::to_string(k) + "_link");
    EXPECT_FALSE(s.bodies[k - 1].shapes.empty());
  }
  ASSERT_EQ(s.obstacles.size(), 3u);  // the arm's base, the table, the floor
  EXPECT_EQ(s.obstacles[0].name, "kuka_lwr4plus_base");
  EXPECT_EQ(s.obstacles[1].name, "table");
  EXPECT_EQ(s.obstacles[2].shapes[0].shape.type, Shape::Type::plane);
  // Neighbours never touch; the others do.
  for (int k = 1; k < 7; ++k) EXPECT_TRUE(s.ignored_body_pairs.count({k, k + 1}));
  EXPECT_FALSE(s.ignored_body_pairs.count({1, 3}));
  EXPECT_TRUE(s.ignored_obstacle_pairs.count({1, 0}));   // the base and link 1
  EXPECT_FALSE(s.ignored_obstacle_pairs.count({2, 0}));
}

// The scene poses the URDF's shapes in each link's CoM frame. Independently of SerialChain,
// chain the URDF joints by hand (origin, then rotation about the axis) to the link frames
// and check that the CoM frame pose from forward kinematics, times the scene's pose of the
// shape, lands each shape where the URDF puts it.
TEST(SceneReader, RobotShapesArePosedInTheLinksCoMFrames) {
  const Scene s = read_scene(kScenes + "/lwr_table.xml", 7);
  const physics::RobotDescription urdf = physics::read_urdf(kResources + "/kuka_lwr4plus.urdf");
  const physics::SerialChain chain = physics::SerialChain::from_description(urdf);
  physics::Workspace ws(chain);
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> angle(-2.0, 2.0);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(7);
    for (int j = 0; j < 7; ++j) q[j] = angle(rng);
    physics::forward_kinematics(chain, ws, q, Eigen::VectorXd::Zero(7));
    Pose X_W_link = Pose::Identity();
    int moving = 0;
    for (const auto& joint : urdf.joints) {
      X_W_link = X_W_link * joint.origin;
      if (joint.type == physics::JointDescription::Type::Fixed) continue;
      X_W_link.R = X_W_link.R * physics::rotation_about(joint.axis, q[moving]);
      const physics::LinkDescription* link = urdf.find_link(joint.child);
      const Pose X_WC = physics::com_pose(chain, ws, moving);
      const SceneBody& body = s.bodies[moving];
      ASSERT_EQ(body.shapes.size(), link->collisions.size());
      for (std::size_t i = 0; i < body.shapes.size(); ++i) {
        const Pose expected = X_W_link * link->collisions[i].origin;
        const Pose actual = X_WC * body.shapes[i].X_FS;
        EXPECT_NEAR((expected.p - actual.p).norm(), 0.0, 1e-12) << body.name << " shape " << i;
        EXPECT_NEAR((expected.R - actual.R).norm(), 0.0, 1e-12) << body.name << " shape " << i;
      }
      ++moving;
    }
    EXPECT_EQ(moving, 7);
  }
}

TEST(SceneReader, ExplicitBodiesObstaclesAndIgnores) {
  const Scene s = parse(R"(<scene name="x">
      <body index="3" name="a"><sphere radius="0.1" xyz="0 0 0.2"/><capsule radius="0.05" length="0.3" rpy="1.5707963267948966 0 0"/></body>
      <body index="1" name="b"><box size="0.1 0.2 0.3"/></body>
      <obstacle name="wall"><plane xyz="1 0 0" normal="-2 0 0"/><cylinder radius="0.2" length="1"/></obstacle>
      <ignore first="a" second="b"/>
      <ignore first="wall" second="a"/>
    </scene>)");
  ASSERT_EQ(s.bodies.size(), 2u);
  EXPECT_EQ(s.bodies[0].name, "b");  // sorted by index
  EXPECT_EQ(s.body(3)->shapes[0].X_FS.p, Vec3(0, 0, 0.2));
  EXPECT_NEAR(s.body(3)->shapes[1].shape.half_length, 0.15, 1e-15);
  EXPECT_TRUE(s.body(3)->shapes[1].X_FS.R.col(2).isApprox(-Vec3::UnitY()));
  EXPECT_EQ(s.body(2), nullptr);
  EXPECT_TRUE(s.obstacles[0].shapes[0].X_FS.R.col(2).isApprox(-Vec3::UnitX()));
  EXPECT_TRUE(s.ignored_body_pairs.count({1, 3}));
  EXPECT_TRUE(s.ignored_obstacle_pairs.count({3, 0}));
}

TEST(SceneReader, SelfCollisionCanBeSwitchedOff) {
  const Scene s = parse(R"(<scene><robot description="../kuka_lwr4plus.urdf" self_collision="false"/></scene>)");
  EXPECT_EQ(s.ignored_body_pairs.size(), 21u);  // all 7 * 6 / 2 pairs
}

TEST(SceneReader, TheRobotCanStartAtAnotherSlot) {
  const Scene s = parse(R"(<scene><body index="1" name="ball"><sphere radius="0.1"/></body>
                           <robot description="../kuka_lwr4plus.urdf" first_body="2"/></scene>)", 8);
  EXPECT_EQ(s.body(2)->name, "lwr_1_link");
  EXPECT_EQ(s.body(8)->name, "lwr_7_link");
  EXPECT_TRUE(s.ignored_body_pairs.count({2, 3}));
  EXPECT_FALSE(s.ignored_body_pairs.count({1, 2}));
}

struct BadScene {
  const char* what;
  std::string xml;
  std::string message;  ///< a fragment the error must contain
};

class SceneErrors : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneErrors, NameTheFileTheLineAndTheProblem) {
  const BadScene& bad = GetParam();
  const std::string message = error_of(bad.xml);
  ASSERT_FALSE(message.empty()) << bad.what << ": no error";
  EXPECT_EQ(message.rfind("test.xml:", 0), 0u) << message;
  EXPECT_NE(message.find(bad.message), std::string::npos) << message;
}

const std::string kBall = R"(<body index="1" name="ball"><sphere radius="0.1"/></body>)";

INSTANTIATE_TEST_SUITE_P(
    SceneReader, SceneErrors,
    ::testing::Values(
        BadScene{"malformed", "<scene>\n<body index=\"1\" name=\"a\">\n</scene>", "test.xml:3: malformed XML"},
        BadScene{"root", "<world/>", "the root element must be <scene>"},
        BadScene{"element", "<scene>\n" + kBall + "\n<bodies/></scene>", "test.xml:3: <bodies>: unknown element"},
        BadScene{"attribute", "<scene>" + kBall + "<obstacle name=\"o\"><sphere radius=\"1\" center=\"0 0 0\"/></obstacle></scene>",
                 "unknown attribute 'center' (allowed: radius, xyz, rpy)"},
        BadScene{"missing radius", "<scene><body index=\"1\" name=\"a\"><sphere/></body></scene>", "missing attribute 'radius'"},
        BadScene{"negative radius", "<scene><body index=\"1\" name=\"a\"><sphere radius=\"-1\"/></body></scene>",
                 "radius must be finite and > 0"},
        BadScene{"not a number", "<scene><body index=\"1\" name=\"a\"><sphere radius=\"0.1m\"/></body></scene>",
                 "unparsable number in '0.1m'"},
        BadScene{"infinite", "<scene><body index=\"1\" name=\"a\"><sphere radius=\"1e999\"/></body></scene>", "non-finite number"},
        BadScene{"box size", "<scene><body index=\"1\" name=\"a\"><box size=\"1 1\"/></body></scene>",
                 "attribute 'size' must be three numbers"},
        BadScene{"flat box", "<scene><body index=\"1\" name=\"a\"><box size=\"1 0 1\"/></body></scene>", "every edge length"},
        BadScene{"plane body", "<scene><body index=\"1\" name=\"a\"><plane/></body></scene>", "a plane is unbounded"},
        BadScene{"zero normal", "<scene>" + kBall + "<obstacle name=\"o\"><plane normal=\"0 0 0\"/></obstacle></scene>",
                 "'normal' must not be zero"},
        BadScene{"unknown shape", "<scene><body index=\"1\" name=\"a\"><cone radius=\"1\"/></body></scene>", "unknown shape"},
        BadScene{"empty body", "<scene><body index=\"1\" name=\"a\"/></scene>", "<body name=\"a\">: has no shapes"},
        BadScene{"index 0", "<scene><body index=\"0\" name=\"a\"><sphere radius=\"1\"/></body></scene>", "outside 1..7"},
        BadScene{"index 8", "<scene><body index=\"8\" name=\"a\"><sphere radius=\"1\"/></body></scene>",
                 "this contact world has 7 body slots"},
        BadScene{"fractional index", "<scene><body index=\"1.5\" name=\"a\"><sphere radius=\"1\"/></body></scene>",
                 "'index' must be an integer"},
        BadScene{"index twice", "<scene>" + kBall + "<body index=\"1\" name=\"b\"><sphere radius=\"1\"/></body></scene>",
                 "body 1 is already 'ball'"},
        BadScene{"name twice", "<scene>" + kBall + "<obstacle name=\"ball\"><sphere radius=\"1\"/></obstacle></scene>",
                 "the name 'ball' is used twice"},
        BadScene{"no name", "<scene><body index=\"1\"><sphere radius=\"1\"/></body></scene>", "missing attribute 'name'"},
        BadScene{"no bodies", "<scene><obstacle name=\"o\"><plane/></obstacle></scene>", "no bodies"},
        BadScene{"robot file", "<scene><robot description=\"nowhere.urdf\"/></scene>", "robot description: "},
        BadScene{"robot too long", "<scene><robot description=\"../kuka_lwr4plus.urdf\" first_body=\"2\"/></scene>",
                 "would be bodies 2..8, outside 1..7"},
        BadScene{"robot overlaps", "<scene>" + kBall + "<robot description=\"../kuka_lwr4plus.urdf\"/></scene>",
                 "body 1 is already 'ball'"},
        BadScene{"self_collision", "<scene><robot description=\"../kuka_lwr4plus.urdf\" self_collision=\"no\"/></scene>",
                 "must be true or false"},
        BadScene{"ignore unknown", "<scene>" + kBall + "<ignore first=\"ball\" second=\"wall\"/></scene>",
                 "no body or obstacle is called 'wall'"},
        BadScene{"ignore itself", "<scene>" + kBall + "<ignore first=\"ball\" second=\"ball\"/></scene>",
                 "a body does not touch itself"},
        BadScene{"ignore obstacles", "<scene>" + kBall + "<obstacle name=\"o\"><plane/></obstacle><obstacle name=\"p\"><plane/></obstacle>"
                 "<ignore first=\"o\" second=\"p\"/></scene>", "two obstacles never touch"}));

TEST(SceneReader, MissingFileIsNamed) {
  try {
    read_scene("/nonexistent/scene.xml", 7);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/scene.xml: cannot open the scene file"), std::string::npos) << e.what();
  }
}

// The scene is a parameter anyone can set; a FIFO or a device named there was read forever.
// Without a writer, opening the FIFO would block: the child gives up after 10 s.
TEST(SceneReader, SpecialFilesAreRefusedUnread) {
  const std::string fifo = "/tmp/lwr-scene-fifo-" + std::to_string(::getpid());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EXIT(
      {
        ::alarm(10);
        try {
          read_scene(fifo, 7);
        } catch (const SceneError& e) {
          std::_Exit(std::string(e.what()) == fifo + ": not a regular file" ? 0 : 1);
        }
        std::_Exit(2);
      },
      ::testing::ExitedWithCode(0), "");
  std::remove(fifo.c_str());
  try {
    read_scene("/dev/null", 7);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/null: not a regular file");
  }
}

TEST(SceneReader, RobotDescriptionErrorsNameTheUrdf) {
  const std::string message = error_of("<scene><robot description=\"nowhere.urdf\"/></scene>");
  EXPECT_NE(message.find(kScenes + "/nowhere.urdf"), std::string::npos) << message;
}

}  // namespace
}  // namespace lwr::contact
