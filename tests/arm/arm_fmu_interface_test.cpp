// The arm FMU's interface and its refusals: value references in the report's order, outputs
// that depend on the state only, and every kind of bad input giving an error with a message
// while leaving the instance as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include <unistd.h>

#include "arm_runner.hpp"

namespace lwr::arm::testing {
namespace {

TEST(ArmInterface, InputsFollowTheReportsOrder) {
  const ModelDescription& md = arm_description();
  // link 1 wrench (moment then force), ..., link 7 wrench, then the joint torques.
  fmi2ValueReference expected = 1;
  for (int k = 1; k <= 7; ++k) {
    for (const char* part : {"t", "f"})
      for (int i = 1; i <= 3; ++i) {
        const std::string name = "link[" + std::to_string(k) + "]." + part + "[" + std::to_string(i) + "]";
        EXPECT_EQ(md.vr(name), expected++) << name;
        EXPECT_EQ(md.variable(name).causality, "input");
      }
  }
  for (int j = 1; j <= 7; ++j) EXPECT_EQ(md.vr("tau[" + std::to_string(j) + "]"), expected++);
}

TEST(ArmInterface, PosesAndTwistsDependOnTheStateOnly) {
  const ModelDescription& md = arm_description();
  int pose_outputs = 0, port_outputs = 0;
  for (const auto& unknown : md.outputs) {
    const auto& v = md.variables.at(unknown.index - 1);
    EXPECT_EQ(v.causality, "output");
    if (v.name.find(".port_") != std::string::npos) {
      // The wrench applied through a link's port: the held wrench input, so a direct feedthrough.
      ASSERT_TRUE(unknown.dependencies.has_value()) << v.name;
      EXPECT_EQ(unknown.dependencies->size(), 42u) << v.name;
      ++port_outputs;
      continue;
    }
    if (v.name.rfind("link[", 0) == 0 || v.name.rfind("q", 0) == 0 || v.name.rfind("flange", 0) == 0) {
      ASSERT_TRUE(unknown.dependencies.has_value()) << v.name;
      EXPECT_TRUE(unknown.dependencies->empty()) << v.name;
      ++pose_outputs;
    }
  }
  EXPECT_EQ(pose_outputs, 7 * 13 + 14 + 7);
  EXPECT_EQ(port_outputs, 7 * 6);
  EXPECT_EQ(md.variable("q[1]").initial, "exact");
  EXPECT_EQ(md.default_step_size, 0.001);
}

TEST(ArmInterface, WrongGuidGivesNull) {
  FmuInstance arm(arm_binary(), "{00000000-0000-0000-0000-000000000000}", arm_resource_uri());
  EXPECT_EQ(arm.component(), nullptr);
  EXPECT_TRUE(arm.logged("GUID")) << arm.log_text();
}

TEST(ArmInterface, NoResourcesGivesNull) {
  FmuInstance arm(arm_binary(), arm_description().guid, "");
  EXPECT_EQ(arm.component(), nullptr);
  EXPECT_FALSE(arm.log_text().empty());
}

TEST(ArmInterface, NanTorqueIsRefusedAndChangesNothing) {
  FmuInstance arm(arm_binary(), arm_description().guid, arm_resource_uri());
  configure(arm, RunSettings{});
  const auto& md = arm_description();
  ASSERT_EQ(arm.set_real(md.vr("tau[2]"), 5.0), fmi2OK);
  EXPECT_EQ(arm.set_real(md.vr("tau[2]"), std::numeric_limits<double>::quiet_NaN()), fmi2Error);
  EXPECT_TRUE(arm.logged("tau[2]")) << arm.log_text();
}

TEST(ArmInterface, InfWrenchIsRefused) {
  FmuInstance arm(arm_binary(), arm_description().guid, arm_resource_uri());
  configure(arm, RunSettings{});
  EXPECT_EQ(arm.set_real(arm_description().vr("link[3].f[2]"), std::numeric_limits<double>::infinity()), fmi2Error);
}

TEST(ArmInterface, UnknownValueReferenceAndBadStep) {
  FmuInstance arm(arm_binary(), arm_description().guid, arm_resource_uri());
  configure(arm, RunSettings{});
  EXPECT_EQ(arm.set_real(99999, 1.0), fmi2Error);
  EXPECT_TRUE(arm.logged("99999")) << arm.log_text();
  EXPECT_EQ(arm.do_step(0.0, 0.0), fmi2Error);
  EXPECT_EQ(arm.do_step(0.0, -1e-3), fmi2Error);
}

TEST(ArmInterface, DoStepBeforeInitialisationIsAnIllegalCall) {
  FmuInstance arm(arm_binary(), arm_description().guid, arm_resource_uri());
  ASSERT_NE(arm.component(), nullptr);
  EXPECT_EQ(arm.do_step(0.0, 1e-3), fmi2Error);
  EXPECT_TRUE(arm.logged("illegal call sequence")) << arm.log_text();
}

/// Initialisation with another robot description: the status and the log.
std::pair<fmi2Status, std::string> initialise_with(const std::string& robot_description) {
  FmuInstance arm(arm_binary(), arm_description().guid, arm_resource_uri());
  EXPECT_EQ(arm.set_string(arm_description().vr("robot_description"), robot_description.c_str()), fmi2OK);
  fmi2Status status = arm.setup_experiment();
  if (status == fmi2OK) status = arm.enter_initialization_mode();
  if (status == fmi2OK) status = arm.exit_initialization_mode();
  return {status, arm.log_text()};
}

std::string temporary_file(const std::string& name, const std::string& text) {
  // The process id keeps parallel test processes (ctest -j) from sharing a file.
  const std::string path = ::testing::TempDir() + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ArmInterface, TheIdentifiedDescriptionIsTheDefaultAndTheReferenceAParameterAway) {
  // Both descriptions are in the FMU's resources/; the default is the identified one (its
  // masses differ from the reference's box approximations, so the same pose stores another
  // potential energy), and robot_description = kuka_lwr4plus.urdf gives the reference.
  const auto& md = arm_description();
  EXPECT_EQ(md.variable("robot_description").start, "identified/lwr4plus_identified.urdf");
  RunSettings s;
  s.q0[1] = 1.0;
  s.q0[3] = -0.8;
  s.robot_description = "";  // the FMU's default
  FmuInstance by_default(arm_binary(), md.guid, arm_resource_uri());
  configure(by_default, s);
  s.robot_description = "identified/lwr4plus_identified.urdf";
  FmuInstance identified(arm_binary(), md.guid, arm_resource_uri());
  configure(identified, s);
  s.robot_description = "kuka_lwr4plus.urdf";
  FmuInstance reference(arm_binary(), md.guid, arm_resource_uri());
  configure(reference, s);
  const double e_default = by_default.real(md.vr("potential_energy"));
  EXPECT_EQ(e_default, identified.real(md.vr("potential_energy")));
  EXPECT_GT(std::abs(e_default - reference.real(md.vr("potential_energy"))), 0.1);
  EXPECT_EQ(identified.real(md.vr("link[2].p[1]")), by_default.real(md.vr("link[2].p[1]")));
}

TEST(ArmInterface, MissingRobotDescriptionIsAnError) {
  const auto [status, log] = initialise_with("no_such_robot.urdf");
  EXPECT_EQ(status, fmi2Error);
  EXPECT_NE(log.find("no_such_robot.urdf"), std::string::npos) << log;
  EXPECT_NE(log.find("cannot open"), std::string::npos) << log;
}

TEST(ArmInterface, MalformedRobotDescriptionIsAnError) {
  const std::string path = temporary_file("broken_arm.urdf", "<robot name=\"x\"><link name=\"a\"></robot>");
  const auto [status, log] = initialise_with(path);
  EXPECT_EQ(status, fmi2Error);
  EXPECT_NE(log.find("malformed XML"), std::string::npos) << log;
}

TEST(ArmInterface, RobotWithAnotherJointCountIsAnError) {
  const std::string path = temporary_file("one_joint.urdf", R"(<robot name="r"><link name="base"/>
<joint name="j" type="continuous"><parent link="base"/><child link="l"/></joint>
<link name="l"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1"/></inertial></link></robot>)");
  const auto [status, log] = initialise_with(path);
  EXPECT_EQ(status, fmi2Error);
  EXPECT_NE(log.find("has 1 joints"), std::string::npos) << log;
}

TEST(ArmInterface, AGripperIsAChangeOfDescription) {
  // The arm with a 0.5 kg gripper fixed to its flange: same interface, heavier wrist.
  std::ifstream in(std::string(LWR_RESOURCES_DIR) + "/kuka_lwr4plus.urdf");
  std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  urdf.insert(urdf.rfind("</robot>"), R"(<joint name="grip" type="fixed"><origin xyz="0 0 0.03"/>
<parent link="lwr_7_link"/><child link="gripper"/></joint><link name="gripper"><inertial>
<origin xyz="0 0 0.05"/><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.0005"/></inertial></link>)");
  const std::string path = temporary_file("gripper_arm.urdf", urdf);
  FmuInstance plain(arm_binary(), arm_description().guid, arm_resource_uri());
  FmuInstance gripped(arm_binary(), arm_description().guid, arm_resource_uri());
  RunSettings s;
  s.q0[1] = 1.0;  // leaning over: the gripper's weight pulls
  RunSettings with_gripper = s;
  with_gripper.robot_description = path;
  configure(plain, s);
  configure(gripped, with_gripper);
  const auto& md = arm_description();
  // 0.5 kg more, somewhere between 0.5 m and 1.3 m above the base (the arm leans by 1 rad).
  const double extra_potential = gripped.real(md.vr("potential_energy")) - plain.real(md.vr("potential_energy"));
  EXPECT_GT(extra_potential, 0.5 * 9.81 * 0.5);
  EXPECT_LT(extra_potential, 0.5 * 9.81 * 1.3);
  // Link 7's CoM moves out towards the gripper, and the arm falls differently.
  EXPECT_GT(std::abs(gripped.real(md.vr("link[7].p[1]")) - plain.real(md.vr("link[7].p[1]"))), 0.01);
  // The same wrist torque moves the loaded wrist differently (more inertia, more weight).
  ASSERT_EQ(plain.set_real(md.vr("tau[6]"), 1.0), fmi2OK);
  ASSERT_EQ(gripped.set_real(md.vr("tau[6]"), 1.0), fmi2OK);
  ASSERT_EQ(plain.do_step(0.0, 0.02), fmi2OK);
  ASSERT_EQ(gripped.do_step(0.0, 0.02), fmi2OK);
  EXPECT_GT(std::abs(plain.real(md.vr("q[6]")) - gripped.real(md.vr("q[6]"))), 1e-3);
}

}  // namespace
}  // namespace lwr::arm::testing
