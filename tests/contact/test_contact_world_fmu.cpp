// The ContactWorld FMU through its binary, as an importer uses it: outputs that follow the
// inputs with no step in between, the contact law against its formula, the default scene with
// the arm's links, refusals of bad scenes, inputs and parameters, the FMU state, and
// independent instances in parallel threads.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include <unistd.h>

#include "fmu_test_support.hpp"

namespace {

using lwr::fmu::testing::FmuBinary;
using lwr::fmu::testing::FmuInstance;
using lwr::fmu::testing::ModelDescription;
using lwr::fmu::testing::read_model_description;

const std::string kDir = LWR_FMU_DIR_ContactWorld;

class ContactWorldFmu : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fmu_ = std::make_unique<FmuBinary>(LWR_FMU_BINARY_ContactWorld);
    md_ = std::make_unique<ModelDescription>(read_model_description(LWR_FMU_MODEL_DESCRIPTION_ContactWorld));
    ball_scene_ = scene_file("ball.xml", R"(<scene><body index="2" name="ball"><sphere radius="0.1"/></body>
        <obstacle name="floor"><plane/></obstacle></scene>)");
  }
  static void TearDownTestSuite() {
    md_.reset();
    fmu_.reset();
  }
  static std::unique_ptr<FmuInstance> instantiate(const std::string& name = "contact") {
    return std::make_unique<FmuInstance>(*fmu_, md_->guid, lwr::fmu::testing::file_uri(kDir + "/resources"), false, name);
  }
  static fmi2ValueReference vr(const std::string& name) { return md_->vr(name); }

  /// A scene file in the test's temporary folder, returned as an absolute path.
  static std::string scene_file(const std::string& name, const std::string& xml) {
    // One folder per process: ctest runs the tests of this file in parallel processes, and a
    // file that another process is rewriting reads as empty.
    const auto dir = std::filesystem::temp_directory_path() /
                     ("lwr_contact_world_fmu_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::ofstream(path) << xml;
    return path.string();
  }

  /// A ball of radius 0.1 m as body 2 above the floor z = 0, linear contact 1e5 N/m.
  static std::unique_ptr<FmuInstance> ball_on_floor() {
    auto i = instantiate();
    EXPECT_EQ(i->set_string(vr("scene"), ball_scene_.c_str()), fmi2OK);
    EXPECT_EQ(i->set_real(vr("contact_stiffness"), 1e5), fmi2OK);
    EXPECT_EQ(i->set_real(vr("contact_exponent"), 1.0), fmi2OK);
    EXPECT_EQ(i->set_real(vr("contact_damping"), 0.5), fmi2OK);
    EXPECT_EQ(i->initialize(), fmi2OK) << i->log_text();
    return i;
  }

  static std::unique_ptr<FmuBinary> fmu_;
  static std::unique_ptr<ModelDescription> md_;
  static std::string ball_scene_;  ///< written once: the threads of a test read it together
};

std::unique_ptr<FmuBinary> ContactWorldFmu::fmu_;
std::unique_ptr<ModelDescription> ContactWorldFmu::md_;
std::string ContactWorldFmu::ball_scene_;

TEST_F(ContactWorldFmu, OutputsFollowTheInputsWithoutAStep) {
  auto i = ball_on_floor();
  // At the start values the ball's centre is on the floor, 0.1 m deep: 1e5 N/m * 0.1 m.
  EXPECT_NEAR(i->real(vr("body[2].f[3]")), 1e4, 1e-9);
  // Lifted to 0.098 m: 2 mm deep.
  ASSERT_EQ(i->set_real(vr("body[2].p[3]"), 0.098), fmi2OK);
  EXPECT_NEAR(i->real(vr("body[2].f[3]")), 200.0, 1e-9);
  EXPECT_NEAR(i->real(vr("body[2].penetration")), 0.002, 1e-15);
  EXPECT_EQ(i->integer(vr("body[2].contacts")), 1);
  EXPECT_EQ(i->integer(vr("contacts")), 1);
  EXPECT_NEAR(i->real(vr("total_normal_force")), 200.0, 1e-9);
  EXPECT_NEAR(i->real(vr("elastic_energy")), 0.5 * 1e5 * 0.002 * 0.002, 1e-12);
  // Sinking at 1 m/s adds the Hunt-Crossley damping: 200 (1 + 0.5 * 1).
  ASSERT_EQ(i->set_real(vr("body[2].v[3]"), -1.0), fmi2OK);
  EXPECT_NEAR(i->real(vr("body[2].f[3]")), 300.0, 1e-9);
  EXPECT_NEAR(i->real(vr("dissipated_power")), 100.0, 1e-9);
  // A step changes nothing: the contact world has no state.
  ASSERT_EQ(i->do_step(0.0, 0.01), fmi2OK);
  EXPECT_NEAR(i->real(vr("body[2].f[3]")), 300.0, 1e-9);
  // Empty slots give nothing and are not even read (a zero quaternion there is no error).
  ASSERT_EQ(i->set_real(vr("body[1].quat[1]"), 0.0), fmi2OK);
  EXPECT_EQ(i->real(vr("body[1].f[3]")), 0.0) << i->log_text();
}

TEST_F(ContactWorldFmu, WrenchIsInTheBodysCoMFrame) {
  auto i = ball_on_floor();
  // The ball turned by 90 degrees about x: world +z is +y in its CoM frame.
  const double s = std::sqrt(0.5);
  ASSERT_EQ(i->set_real(vr("body[2].quat[1]"), s), fmi2OK);
  ASSERT_EQ(i->set_real(vr("body[2].quat[2]"), s), fmi2OK);
  ASSERT_EQ(i->set_real(vr("body[2].p[3]"), 0.099), fmi2OK);
  EXPECT_NEAR(i->real(vr("body[2].f[2]")), 100.0, 1e-9);
  EXPECT_NEAR(i->real(vr("body[2].f[3]")), 0.0, 1e-9);
}

TEST_F(ContactWorldFmu, DefaultSceneHoldsTheArmAndTheTable) {
  auto i = instantiate();
  ASSERT_EQ(i->initialize(), fmi2OK) << i->log_text();
  // Every link's CoM 0.5 m under the floor: every link's shapes are pushed up.
  for (int k = 1; k <= 7; ++k) ASSERT_EQ(i->set_real(vr("body[" + std::to_string(k) + "].p[3]"), -0.5), fmi2OK);
  for (int k = 1; k <= 7; ++k) {
    EXPECT_GT(i->integer(vr("body[" + std::to_string(k) + "].contacts")), 0) << k;
    EXPECT_GT(i->real(vr("body[" + std::to_string(k) + "].f[3]")), 0.0) << k;
  }
  // Link 7's CoM lifted 0.5 m above the table top (and the others far away): nothing touches it.
  for (int k = 1; k <= 7; ++k) ASSERT_EQ(i->set_real(vr("body[" + std::to_string(k) + "].p[1]"), 5.0 * k), fmi2OK);
  ASSERT_EQ(i->set_real(vr("body[7].p[1]"), 0.6), fmi2OK);
  ASSERT_EQ(i->set_real(vr("body[7].p[3]"), 0.8), fmi2OK);
  EXPECT_EQ(i->integer(vr("body[7].contacts")), 0);
  // Lowered until its cylinder (radius 0.04 m, axis vertical, length 0.05 m) sits 1 mm into
  // the table top at z = 0.30 m: over the middle of the top face it stands on the face as on a
  // plane, on the three rim points of its cap (box_face_contacts), all 1 mm deep.
  ASSERT_EQ(i->set_real(vr("body[7].p[3]"), 0.30 + 0.025 - 0.001), fmi2OK);
  EXPECT_EQ(i->integer(vr("body[7].contacts")), 3);
  EXPECT_NEAR(i->real(vr("body[7].penetration")), 0.001, 1e-9);
  EXPECT_GT(i->real(vr("body[7].f[3]")), 0.0);
}

TEST_F(ContactWorldFmu, ABadSceneIsAnErrorNamingTheFileAndLine) {
  auto i = instantiate();
  const std::string scene = scene_file("bad.xml", "<scene>\n<body index=\"1\" name=\"a\">\n<sphere radius=\"-1\"/></body></scene>");
  ASSERT_EQ(i->set_string(vr("scene"), scene.c_str()), fmi2OK);
  ASSERT_EQ(i->setup_experiment(), fmi2OK);
  ASSERT_EQ(i->enter_initialization_mode(), fmi2OK);
  EXPECT_EQ(i->exit_initialization_mode(), fmi2Error);
  EXPECT_TRUE(i->logged(scene + ":3: <sphere>: radius must be finite and > 0")) << i->log_text();
}

TEST_F(ContactWorldFmu, AMissingSceneIsAnError) {
  auto i = instantiate();
  ASSERT_EQ(i->set_string(vr("scene"), "scenes/nowhere.xml"), fmi2OK);
  ASSERT_EQ(i->setup_experiment(), fmi2OK);
  ASSERT_EQ(i->enter_initialization_mode(), fmi2OK);
  EXPECT_TRUE(std::isnan(i->real(vr("contacts")))) ;  // a Real read of an Integer is refused anyway
  EXPECT_EQ(i->exit_initialization_mode(), fmi2Error);
  EXPECT_TRUE(i->logged("scenes/nowhere.xml: cannot open the scene file")) << i->log_text();
}

TEST_F(ContactWorldFmu, UnusableInputsAreErrorsNamingTheVariable) {
  {
    // Non-finite values never arrive: the glue refuses them.
    auto i = ball_on_floor();
    EXPECT_EQ(i->set_real(vr("body[2].v[1]"), std::nan("")), fmi2Error);
    EXPECT_TRUE(i->logged("is not finite")) << i->log_text();
  }
  {
    auto i = ball_on_floor();
    ASSERT_EQ(i->set_real(vr("body[2].quat[1]"), 0.5), fmi2OK);
    EXPECT_TRUE(std::isnan(i->real(vr("body[2].f[3]"))));
    EXPECT_TRUE(i->logged("body[2].quat has norm 0.5: not a rotation (ball)")) << i->log_text();
  }
  {
    // A quaternion written with four digits is still accepted (and normalised).
    auto i = ball_on_floor();
    ASSERT_EQ(i->set_real(vr("body[2].quat[1]"), 0.7071), fmi2OK);
    ASSERT_EQ(i->set_real(vr("body[2].quat[4]"), 0.7071), fmi2OK);
    ASSERT_EQ(i->set_real(vr("body[2].p[3]"), 0.099), fmi2OK);
    EXPECT_NEAR(i->real(vr("body[2].f[3]")), 100.0, 1e-9) << i->log_text();
  }
}

TEST_F(ContactWorldFmu, UnusableParametersAreRefused) {
  auto i = ball_on_floor();
  EXPECT_EQ(i->set_real(vr("contact_exponent"), 0.5), fmi2Error);  // below its min attribute
  auto j = instantiate();
  ASSERT_EQ(j->set_real(vr("contact_stiffness"), 0.0), fmi2OK);  // its min, but the law needs > 0
  ASSERT_EQ(j->setup_experiment(), fmi2OK);
  ASSERT_EQ(j->enter_initialization_mode(), fmi2OK);
  EXPECT_EQ(j->exit_initialization_mode(), fmi2Error);
  EXPECT_TRUE(j->logged("contact stiffness must be finite and > 0")) << j->log_text();
  // Tuned during the simulation: refused and not applied.
  auto k = ball_on_floor();
  ASSERT_EQ(k->set_real(vr("body[2].p[3]"), 0.098), fmi2OK);
  EXPECT_EQ(k->set_real(vr("friction_velocity"), 0.0), fmi2Error);
}

TEST_F(ContactWorldFmu, StateRestoresTheInputsAndParameters) {
  auto i = ball_on_floor();
  ASSERT_EQ(i->set_real(vr("body[2].p[3]"), 0.098), fmi2OK);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmu_->fmi2GetFMUstate(i->component(), &state), fmi2OK);
  ASSERT_EQ(i->set_real(vr("body[2].p[3]"), 0.095), fmi2OK);
  ASSERT_EQ(i->set_real(vr("contact_stiffness"), 2e5), fmi2OK);
  EXPECT_NEAR(i->real(vr("body[2].f[3]")), 1000.0, 1e-9);
  ASSERT_EQ(fmu_->fmi2SetFMUstate(i->component(), state), fmi2OK);
  EXPECT_NEAR(i->real(vr("body[2].f[3]")), 200.0, 1e-9);
  ASSERT_EQ(fmu_->fmi2FreeFMUstate(i->component(), &state), fmi2OK);
}

TEST_F(ContactWorldFmu, InstancesInParallelThreadsAreIndependent) {
  // Each thread its own instance and depth; every result must be its own k d.
  std::vector<double> forces(4, 0.0);
  std::vector<std::thread> threads;
  for (int n = 0; n < 4; ++n)
    threads.emplace_back([&, n] {
      auto i = ball_on_floor();
      double f = 0.0;
      for (int rep = 0; rep < 200; ++rep) {
        i->set_real(vr("body[2].p[3]"), 0.1 - 0.001 * (n + 1));
        f = i->real(vr("body[2].f[3]"));
        i->do_step(rep * 0.001, 0.001);
      }
      forces[n] = f;
    });
  for (auto& t : threads) t.join();
  for (int n = 0; n < 4; ++n) EXPECT_NEAR(forces[n], 1e5 * 0.001 * (n + 1), 1e-9) << n;
}

}  // namespace
