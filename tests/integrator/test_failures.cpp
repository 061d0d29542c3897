// Bad input never crashes and never passes silently: a failing right-hand side, too much work
// and bad arguments give a defined failure with a message and the time reached, the state
// stays finite, and SUNDIALS prints nothing (its messages go into the result).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "lwr/integrator/integrator.h"
#include "test_helpers.h"
#include "test_systems.h"

namespace lwr::integrator {
namespace {

using testing::FailingSystem;
using testing::HarmonicOscillator;
using testing::settings_for;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDt = 1e-3;      // communication step [s]
constexpr double kTFail = 0.01055;  // the right-hand side breaks here [s], inside step 10

/// Captures what is written to the stdout and stderr file descriptors (C's printf included).
class CapturedOutput {
 public:
  CapturedOutput() {
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
  }
  /// Ends the capture; returns both streams' text.
  std::string release() {
    std::string text = ::testing::internal::GetCapturedStdout();
    return text + ::testing::internal::GetCapturedStderr();
  }
};

struct FailureCase {
  Method method;
  FailingSystem::Mode mode;
};

class RhsFailure : public ::testing::TestWithParam<FailureCase> {};

TEST_P(RhsFailure, GivesACleanFailureWithTheTimeReached) {
  const FailureCase& c = GetParam();
  FailingSystem system(c.mode, kTFail);
  const Eigen::Vector2d x0(1.0, -2.0);
  Integrator integrator(system, settings_for(c.method, 1e-6), 0.0, x0);

  CapturedOutput output;
  AdvanceResult result;
  long k = 0;
  for (; k < 20; ++k) {
    result = integrator.advance(static_cast<double>(k + 1) * kDt);
    if (!result.ok()) break;
  }
  EXPECT_EQ(output.release(), "");
  EXPECT_EQ(k, 10) << "failed in the wrong step: " << result.message;
  EXPECT_NE(result.failure, Failure::none);
  EXPECT_NE(result.failure, Failure::bad_argument);
  EXPECT_GE(result.time_reached, 0.010);
  // A successful step evaluates the system at its end (the adaptive methods' last stage), so
  // it ends before kTFail; Euler's last good step evaluated only at its start.
  const double fixed_step = settings_for(c.method).fixed_step;
  EXPECT_LE(result.time_reached, c.method == Method::euler ? kTFail + fixed_step : kTFail);
  EXPECT_EQ(integrator.time(), result.time_reached);
  EXPECT_TRUE(integrator.state().allFinite());
  // The state is the solution at the time reached (the method's accuracy, 1e-6 or Euler's).
  EXPECT_NEAR(integrator.state()(0), std::exp(-result.time_reached), 1e-5);
  EXPECT_NE(result.message.find(std::string(method_name(c.method))), std::string::npos)
      << result.message;
  const char* expected = "";
  switch (c.mode) {
    case FailingSystem::Mode::nan: expected = "xdot[0] = nan"; break;
    case FailingSystem::Mode::recoverable_forever: expected = "(recoverable)"; break;
    case FailingSystem::Mode::unrecoverable: expected = "(unrecoverable)"; break;
    case FailingSystem::Mode::exception: expected = "the model broke"; break;
  }
  EXPECT_NE(result.message.find(expected), std::string::npos) << result.message;
  if (c.mode == FailingSystem::Mode::unrecoverable || c.mode == FailingSystem::Mode::exception) {
    EXPECT_EQ(result.failure, Failure::rhs_failed) << result.message;
  }

  // A second attempt from where it stopped fails the same way, still cleanly.
  CapturedOutput again_output;
  const AdvanceResult again = integrator.advance(0.02);
  EXPECT_EQ(again_output.release(), "");
  EXPECT_FALSE(again.ok());
  EXPECT_FALSE(again.message.empty());
  EXPECT_TRUE(integrator.state().allFinite());
  EXPECT_EQ(integrator.statistics().failed_advances, 2);
}

std::vector<FailureCase> failure_cases() {
  std::vector<FailureCase> cases;
  for (Method method : kAllMethods)
    for (auto mode : {FailingSystem::Mode::nan, FailingSystem::Mode::recoverable_forever,
                      FailingSystem::Mode::unrecoverable, FailingSystem::Mode::exception})
      cases.push_back({method, mode});
  return cases;
}

std::string failure_case_name(const ::testing::TestParamInfo<FailureCase>& info) {
  const char* modes[] = {"nan", "recoverable", "unrecoverable", "exception"};
  return std::string(method_name(info.param.method)) + "_" +
         modes[static_cast<int>(info.param.mode)];
}

INSTANTIATE_TEST_SUITE_P(Methods, RhsFailure, ::testing::ValuesIn(failure_cases()),
                         failure_case_name);

class FailureOfEveryMethod : public ::testing::TestWithParam<Method> {};

// The very first evaluation (at t0, where CVODE and ARKODE start) already fails.
TEST_P(FailureOfEveryMethod, RhsFailingAtTheStartFailsTheFirstAdvance) {
  FailingSystem system(FailingSystem::Mode::nan, 0.0);
  Integrator integrator(system, settings_for(GetParam()), 0.0, Eigen::Vector2d(1.0, 2.0));
  CapturedOutput output;
  const AdvanceResult result = integrator.advance(kDt);
  EXPECT_EQ(output.release(), "");
  EXPECT_FALSE(result.ok());
  EXPECT_EQ(result.time_reached, 0.0);
  EXPECT_EQ(integrator.state(), Eigen::Vector2d(1.0, 2.0));
  EXPECT_NE(result.message.find("xdot[0] = nan"), std::string::npos) << result.message;
}

TEST_P(FailureOfEveryMethod, TooManyStepsIsAFailureWithTheTimeReached) {
  HarmonicOscillator oscillator(2.0 * M_PI);
  Settings settings = settings_for(GetParam(), 1e-10, 1e-4);
  settings.max_steps_per_advance = 5;
  Integrator integrator(oscillator, settings, 0.0, Eigen::Vector2d(1.0, 0.0));
  CapturedOutput output;
  const AdvanceResult result = integrator.advance(1.0);
  EXPECT_EQ(output.release(), "");
  EXPECT_EQ(result.failure, Failure::too_much_work) << result.message;
  EXPECT_LT(result.time_reached, 1.0);
  EXPECT_EQ(integrator.time(), result.time_reached);
  EXPECT_TRUE(integrator.state().allFinite());
  EXPECT_LE(result.steps, 5);
  EXPECT_FALSE(result.message.empty());
  // What was reached is the solution there, and a new attempt goes on from it.
  EXPECT_NEAR(integrator.state()(0), std::cos(2.0 * M_PI * result.time_reached), 1e-6);
  const AdvanceResult next = integrator.advance(1.0);
  if (is_adaptive(GetParam())) {
    EXPECT_EQ(next.failure, Failure::too_much_work) << next.message;
    EXPECT_GT(next.time_reached, result.time_reached);
    EXPECT_EQ(next.steps, 5);
  }
}

TEST_P(FailureOfEveryMethod, BadTargetTimesAreRefusedAndChangeNothing) {
  HarmonicOscillator oscillator(2.0 * M_PI);
  Integrator integrator(oscillator, settings_for(GetParam()), 1.0, Eigen::Vector2d(1.0, 0.0));
  for (double t_out : {0.5, kNaN, kInf, -kInf}) {
    const AdvanceResult result = integrator.advance(t_out);
    EXPECT_EQ(result.failure, Failure::bad_argument) << t_out;
    EXPECT_EQ(result.time_reached, 1.0);
    EXPECT_EQ(result.rhs_evaluations, 0);
    EXPECT_FALSE(result.message.empty());
  }
  EXPECT_EQ(integrator.time(), 1.0);
  EXPECT_EQ(integrator.state(), Eigen::Vector2d(1.0, 0.0));
  EXPECT_EQ(integrator.statistics().advances, 0);
}

INSTANTIATE_TEST_SUITE_P(Methods, FailureOfEveryMethod, ::testing::ValuesIn(kAllMethods),
                         testing::method_test_name);

TEST(Settings, DefaultsAreValid) { EXPECT_EQ(Settings{}.validate(), ""); }

TEST(Settings, BadValuesAreRefusedWithAReason) {
  HarmonicOscillator oscillator(1.0);
  auto refused = [&oscillator](const Settings& settings) {
    EXPECT_NE(settings.validate(), "");
    EXPECT_THROW(Integrator(oscillator, settings, 0.0, Eigen::Vector2d(1, 0)), std::invalid_argument);
  };
  for (double bad : {0.0, -1e-6, 1.0, kNaN}) {
    Settings settings;
    settings.relative_tolerance = bad;
    refused(settings);
  }
  for (double bad : {0.0, -1e-8, kNaN, kInf}) {
    Settings settings;
    settings.absolute_tolerance = bad;
    refused(settings);
  }
  for (double bad : {0.0, -1e-4, kNaN}) {
    Settings settings;
    settings.method = Method::rk4;
    settings.fixed_step = bad;
    refused(settings);
  }
  Settings negative_max_step;
  negative_max_step.max_step = -1.0;
  refused(negative_max_step);
  Settings no_steps;
  no_steps.max_steps_per_advance = 0;
  refused(no_steps);
  Settings unknown_method;
  unknown_method.method = static_cast<Method>(17);
  refused(unknown_method);
  Settings unknown_restart;
  unknown_restart.restart = static_cast<Restart>(5);
  refused(unknown_restart);
}

TEST(Settings, BadInitialStatesAreRefused) {
  HarmonicOscillator oscillator(1.0);
  EXPECT_THROW(Integrator(oscillator, Settings{}, 0.0, Eigen::Vector3d(1, 0, 0)), std::invalid_argument);
  EXPECT_THROW(Integrator(oscillator, Settings{}, 0.0, Eigen::Vector2d(kNaN, 0)), std::invalid_argument);
  EXPECT_THROW(Integrator(oscillator, Settings{}, kNaN, Eigen::Vector2d(1, 0)), std::invalid_argument);
  Integrator integrator(oscillator, Settings{}, 0.0, Eigen::Vector2d(1, 0));
  EXPECT_THROW(integrator.set_state(0.0, Eigen::Vector3d(1, 0, 0)), std::invalid_argument);
  EXPECT_THROW(integrator.set_state(0.0, Eigen::Vector2d(kInf, 0)), std::invalid_argument);
  EXPECT_EQ(integrator.state(), Eigen::Vector2d(1, 0));
}

}  // namespace
}  // namespace lwr::integrator
