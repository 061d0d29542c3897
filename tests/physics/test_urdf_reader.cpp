// The URDF reader: the arm's file reads as the README describes it, and every kind of bad
// description fails with a message that names the file, the element and the problem.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cstdio>
#include <cstdlib>

#include <fstream>

#include "chain_factory.hpp"
#include "lwr/physics/description_file.hpp"

namespace lwr::physics::testing {
namespace {

TEST(UrdfReader, ReadsTheArm) {
  const RobotDescription d = read_urdf(arm_urdf_path());
  EXPECT_EQ(d.name, "kuka_lwr4plus");
  EXPECT_EQ(d.links.size(), 9u);   // world, base, 7 links
  EXPECT_EQ(d.joints.size(), 8u);  // world-base fixed, 7 revolute
  const auto& a2 = d.joints[2];
  EXPECT_EQ(a2.name, "lwr_a2_joint");
  EXPECT_EQ(a2.type, JointDescription::Type::Revolute);
  EXPECT_EQ(a2.axis, Vec3(0, -1, 0));
  EXPECT_DOUBLE_EQ(a2.origin.p.z(), 0.2005);
  EXPECT_DOUBLE_EQ(a2.upper, 2.0943951023931953);
  EXPECT_DOUBLE_EQ(a2.damping, 0.0);     // identified (resources/identified/)
  EXPECT_DOUBLE_EQ(a2.friction, 0.58);
  const auto* l1 = d.find_link("lwr_1_link");
  ASSERT_TRUE(l1 && l1->inertial);
  EXPECT_DOUBLE_EQ(l1->inertial->mass, 2.35);
  EXPECT_DOUBLE_EQ(l1->inertial->origin.p.y(), -0.06);
  EXPECT_EQ(l1->collisions.size(), 3u);
  EXPECT_EQ(l1->collisions[2].type, CollisionShape::Type::Cylinder);
  EXPECT_DOUBLE_EQ(l1->collisions[2].length, 0.208);
  double total = 0.0;
  for (const auto& l : d.links)
    if (l.inertial) total += l.inertial->mass;
  EXPECT_NEAR(total, 15.1, 1e-12);
}

TEST(UrdfReader, MatchesTheSharedReferenceCopyButForTheIdentifiedFriction) {
  const std::string shared = std::string(LWR_SHARED_DIR) + "/robot/kuka_lwr4plus.urdf";
  if (!std::ifstream(shared)) GTEST_SKIP() << "no shared reference URDF at " << shared;
  const RobotDescription ref = read_urdf(shared);
  const RobotDescription ours = read_urdf(arm_urdf_path());
  ASSERT_EQ(ours.links.size(), ref.links.size());
  ASSERT_EQ(ours.joints.size(), ref.joints.size());
  for (size_t i = 0; i < ref.links.size(); ++i) {
    const auto& a = ours.links[i];
    const auto& b = ref.links[i];
    EXPECT_EQ(a.name, b.name);
    ASSERT_EQ(a.inertial.has_value(), b.inertial.has_value());
    if (a.inertial) {
      EXPECT_EQ(a.inertial->mass, b.inertial->mass) << a.name;
      EXPECT_EQ(a.inertial->inertia, b.inertial->inertia) << a.name;
      EXPECT_EQ(a.inertial->origin.p, b.inertial->origin.p) << a.name;
    }
    ASSERT_EQ(a.collisions.size(), b.collisions.size()) << a.name;
    for (size_t k = 0; k < a.collisions.size(); ++k) EXPECT_EQ(a.collisions[k].radius, b.collisions[k].radius);
  }
  const double identified_coulomb[] = {0.439, 0.580, 0.631, 0.257, 0.854, 0.115, 0.033};
  for (size_t i = 0; i < ref.joints.size(); ++i) {
    const auto& a = ours.joints[i];
    const auto& b = ref.joints[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.origin.p, b.origin.p) << a.name;
    EXPECT_EQ(a.axis, b.axis) << a.name;
    EXPECT_EQ(a.lower, b.lower) << a.name;
    EXPECT_EQ(a.upper, b.upper) << a.name;
    if (i > 0) {
      EXPECT_EQ(b.friction, 10.0);  // the source's value, not link-side friction
      EXPECT_EQ(a.friction, identified_coulomb[i - 1]) << a.name;
    }
  }
}

TEST(UrdfReader, RpyFollowsTheUrdfConvention) {
  // URDF: R = Rz(yaw) Ry(pitch) Rx(roll), fixed axes.
  const Mat3 R = rotation_from_rpy(Vec3(0.3, -0.2, 1.1));
  const Mat3 expected = (Eigen::AngleAxisd(1.1, Vec3::UnitZ()) * Eigen::AngleAxisd(-0.2, Vec3::UnitY()) *
                         Eigen::AngleAxisd(0.3, Vec3::UnitX()))
                            .toRotationMatrix();
  EXPECT_LT((R - expected).norm(), 1e-15);
  // A pure roll of 90 deg takes y to z.
  EXPECT_LT((rotation_from_rpy(Vec3(M_PI / 2, 0, 0)) * Vec3::UnitY() - Vec3::UnitZ()).norm(), 1e-15);
}

/// A one-joint robot with the given pieces swapped in.
std::string robot(const std::string& joint_type = "revolute", const std::string& axis = "0 0 1",
                  const std::string& mass = "1.0", const std::string& inertia = R"(ixx="0.1" iyy="0.1" izz="0.1")",
                  const std::string& origin = "0 0 0.1") {
  return R"(<robot name="r"><link name="base"/>
<joint name="j1" type=")" + joint_type + R"("><parent link="base"/><child link="l1"/>
<origin xyz=")" + origin + R"("/><axis xyz=")" + axis + R"("/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
<link name="l1"><inertial><mass value=")" + mass + R"("/><inertia )" + inertia + R"(/></inertial></link></robot>)";
}

void expect_error(const std::string& xml, const std::vector<std::string>& fragments) {
  try {
    SerialChain::from_description(parse_urdf(xml, "bad.urdf"));
    ADD_FAILURE() << "no error for:\n" << xml;
  } catch (const DescriptionError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad.urdf"), std::string::npos) << msg;
    for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
  }
}

TEST(UrdfReader, AcceptsTheTemplateRobot) { EXPECT_EQ(SerialChain::from_description(parse_urdf(robot(), "ok")).dof(), 1); }

TEST(UrdfReader, MissingFile) {
  try {
    read_urdf("/nonexistent/robot.urdf");
    FAIL();
  } catch (const DescriptionError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf: cannot open"), std::string::npos) << e.what();
  }
}

// The robot description is a parameter anyone can set; a FIFO or a device named there was
// read forever (found by tests/fuzz: robot_description = /dev/zero ran the arm FMU out of
// memory). Without a writer, opening the FIFO would block: the child gives up after 10 s.
TEST(UrdfReader, SpecialFilesAreRefusedUnread) {
  const std::string fifo = "/tmp/lwr-urdf-fifo-" + std::to_string(::getpid());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EXIT(
      {
        ::alarm(10);
        try {
          read_urdf(fifo);
        } catch (const DescriptionError& e) {
          std::_Exit(std::string(e.what()) == fifo + ": not a regular file" ? 0 : 1);
        }
        std::_Exit(2);
      },
      ::testing::ExitedWithCode(0), "");
  std::remove(fifo.c_str());
  try {
    read_urdf("/dev/null");
    FAIL();
  } catch (const DescriptionError& e) {
    EXPECT_EQ(std::string(e.what()), "/dev/null: not a regular file");
  }
}

// A regular file beyond the limit is refused before it is read (a sparse file: no disk used).
TEST(UrdfReader, FilesBeyondTheSizeLimitAreRefusedUnread) {
  const std::string path = "/tmp/lwr-urdf-huge-" + std::to_string(::getpid()) + ".urdf";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(::ftruncate(::fileno(f), static_cast<off_t>(kMaxDescriptionBytes + 1)), 0);
  std::fclose(f);
  try {
    read_urdf(path);
    ADD_FAILURE() << "no error";
  } catch (const DescriptionError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": larger than 64 MiB, not the robot description file");
  }
  std::remove(path.c_str());
}

TEST(UrdfReader, MalformedXml) { expect_error("<robot name=\"r\"><link name=\"a\"></robot>", {"malformed XML"}); }
TEST(UrdfReader, NoRobotElement) { expect_error("<robo/>", {"no <robot>"}); }
TEST(UrdfReader, UnknownJointType) { expect_error(robot("floating"), {"<joint name=\"j1\">", "unknown joint type 'floating'"}); }
TEST(UrdfReader, ZeroAxis) { expect_error(robot("revolute", "0 0 0"), {"<axis", "axis is zero"}); }
TEST(UrdfReader, UnparsableNumber) { expect_error(robot("revolute", "0 0 one"), {"<axis", "unparsable number"}); }
TEST(UrdfReader, NonFiniteNumber) { expect_error(robot("revolute", "0 0 1", "nan"), {"<mass", "non-finite"}); }
TEST(UrdfReader, InfiniteNumber) { expect_error(robot("revolute", "0 0 1", "1", "ixx=\"inf\" iyy=\"1\" izz=\"1\""), {"<inertia", "non-finite"}); }
TEST(UrdfReader, OverflowingNumber) { expect_error(robot("revolute", "0 0 1", "1e999"), {"<mass", "non-finite"}); }
TEST(UrdfReader, WrongCount) { expect_error(robot("revolute", "0 0 1", "1", R"(ixx="0.1" iyy="0.1" izz="0.1")", "0 0"), {"<origin", "three numbers"}); }
TEST(UrdfReader, NonPositiveMass) { expect_error(robot("revolute", "0 0 1", "0"), {"<mass", "mass must be positive"}); }
TEST(UrdfReader, NegativeMass) { expect_error(robot("revolute", "0 0 1", "-2"), {"<mass", "mass must be positive"}); }
TEST(UrdfReader, InertiaNotPositiveDefinite) {
  expect_error(robot("revolute", "0 0 1", "1", R"(ixx="0.1" iyy="-0.1" izz="0.1")"), {"<inertia", "not positive definite"});
}
TEST(UrdfReader, InertiaBreaksTriangleInequality) {
  expect_error(robot("revolute", "0 0 1", "1", R"(ixx="0.1" iyy="0.1" izz="0.5")"), {"<inertia", "triangle inequality"});
}
TEST(UrdfReader, MissingInertiaAttribute) {
  expect_error(robot("revolute", "0 0 1", "1", R"(ixx="0.1" iyy="0.1")"), {"<inertia", "missing attribute 'izz'"});
}
TEST(UrdfReader, MissingMassOfAMovingLink) {
  expect_error(R"(<robot name="r"><link name="base"/><joint name="j1" type="continuous"><parent link="base"/>
<child link="l1"/></joint><link name="l1"/></robot>)",
               {"<link name=\"l1\">", "missing or non-positive mass"});
}
TEST(UrdfReader, UnknownLink) {
  expect_error(R"(<robot name="r"><link name="base"/><joint name="j1" type="fixed"><parent link="base"/>
<child link="ghost"/></joint></robot>)",
               {"<joint name=\"j1\">", "child link 'ghost' is not defined"});
}
TEST(UrdfReader, RevoluteWithoutLimits) {
  expect_error(R"(<robot name="r"><link name="base"/><joint name="j1" type="revolute"><parent link="base"/>
<child link="l1"/></joint><link name="l1"/></robot>)",
               {"<joint name=\"j1\">", "needs <limit"});
}

const char* kLink = R"(<inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1"/></inertial>)";

std::string link(const std::string& name) { return "<link name=\"" + name + "\">" + kLink + "</link>"; }
std::string joint(const std::string& name, const std::string& parent, const std::string& child,
                  const std::string& type = "continuous") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/></joint>";
}

TEST(UrdfReader, BranchIsNotAChain) {
  expect_error("<robot name=\"r\"><link name=\"base\"/>" + link("a") + link("b") + link("c") + joint("j1", "base", "a") +
                   joint("j2", "a", "b") + joint("j3", "a", "c") + "</robot>",
               {"chain branches", "'a'"});
}
TEST(UrdfReader, FixedBranchIsFolded) {
  // A fixed side branch (a sensor, a tool frame) is rigidly attached: still a serial chain.
  const auto chain = SerialChain::from_description(
      parse_urdf("<robot name=\"r\"><link name=\"base\"/>" + link("a") + link("b") + link("s") +
                     joint("j1", "base", "a") + joint("j2", "a", "b") + joint("fix", "a", "s", "fixed") + "</robot>",
                 "ok.urdf"));
  EXPECT_EQ(chain.dof(), 2);
  EXPECT_DOUBLE_EQ(chain.links[0].inertia.mass, 2.0);
}
TEST(UrdfReader, CycleIsNotAChain) {
  expect_error("<robot name=\"r\">" + link("a") + link("b") + joint("j1", "a", "b") + joint("j2", "b", "a") + "</robot>",
               {"cycle"});
}
TEST(UrdfReader, TwoParentsIsNotATree) {
  expect_error("<robot name=\"r\"><link name=\"base\"/>" + link("a") + link("b") + joint("j1", "base", "a") +
                   joint("j2", "base", "b") + joint("j3", "a", "b") + "</robot>",
               {"<joint name=\"j3\">", "already has parent joint"});
}
TEST(UrdfReader, SeveralRoots) {
  expect_error("<robot name=\"r\"><link name=\"base\"/><link name=\"other\"/>" + link("a") + joint("j1", "base", "a") +
                   "</robot>",
               {"several root links", "'base'", "'other'"});
}
TEST(UrdfReader, DuplicateLink) {
  expect_error("<robot name=\"r\"><link name=\"base\"/><link name=\"base\"/></robot>", {"duplicate link name"});
}

}  // namespace
}  // namespace lwr::physics::testing

namespace lwr::physics::testing {
namespace {
TEST(UrdfReader, MessagesGiveTheLine) {
  try {
    parse_urdf("<robot name=\"r\">\n<link name=\"base\"/>\n<link name=\"l\"><inertial><mass value=\"-1\"/></inertial></link></robot>",
               "lines.urdf");
    FAIL();
  } catch (const DescriptionError& e) {
    EXPECT_NE(std::string(e.what()).find("lines.urdf:3: <mass"), std::string::npos) << e.what();
  }
  try {
    parse_urdf("<robot name=\"r\">\n\n<link name=\"base\">\n</robot>", "broken.urdf");
    FAIL();
  } catch (const DescriptionError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.urdf:4: malformed XML"), std::string::npos) << e.what();
  }
}
}  // namespace
}  // namespace lwr::physics::testing
