// Every method against analytic solutions: the fixed-step methods show their order, the
// adaptive ones an error that follows the tolerance; and every method ends each advance
// exactly on t_out without evaluating the system beyond it.
#include <gtest/gtest.h>

#include <cmath>

#include "lwr/integrator/integrator.h"
#include "test_helpers.h"
#include "test_systems.h"

namespace lwr::integrator {
namespace {

using testing::ExponentialDecay;
using testing::HarmonicOscillator;
using testing::settings_for;

constexpr double kOmega = 2.0 * M_PI;  // [rad/s]: one period per second

/// Max error of the oscillator started at (1, 0) after `horizon` [s] in advances of `dt`
/// (the rate scaled by 1/omega, so that both components weigh alike).
double oscillator_error(const Settings& settings, double horizon, double dt) {
  HarmonicOscillator oscillator(kOmega);
  const Eigen::Vector2d x0(1.0, 0.0);
  Integrator integrator(oscillator, settings, 0.0, x0);
  const long steps = std::lround(horizon / dt);
  for (long k = 1; k <= steps; ++k) {
    const AdvanceResult result = integrator.advance(static_cast<double>(k) * dt);
    if (!result.ok()) {
      ADD_FAILURE() << result.message;
      return std::nan("");
    }
  }
  const Eigen::Vector2d exact = oscillator.exact(x0, horizon);
  return std::max(std::abs(integrator.state()(0) - exact(0)),
                  std::abs(integrator.state()(1) - exact(1)) / kOmega);
}

/// Error of x' = -3 x from x = 1 after `horizon` [s] in advances of `dt`.
double decay_error(const Settings& settings, double horizon, double dt) {
  ExponentialDecay decay(3.0);
  Integrator integrator(decay, settings, 0.0, Eigen::VectorXd::Ones(1));
  const long steps = std::lround(horizon / dt);
  for (long k = 1; k <= steps; ++k) {
    const AdvanceResult result = integrator.advance(static_cast<double>(k) * dt);
    if (!result.ok()) {
      ADD_FAILURE() << result.message;
      return std::nan("");
    }
  }
  return std::abs(integrator.state()(0) - std::exp(-3.0 * horizon));
}

// Halving the step divides the error by 2^order once the step is in the asymptotic range
// (here h*omega <= 0.06); the observed order must be within 0.1 of the theoretical one.
void expect_order(Method method, double h, double order) {
  const Settings coarse = settings_for(method, 1e-8, h);
  const Settings fine = settings_for(method, 1e-8, h / 2.0);
  const double oscillator_ratio = oscillator_error(coarse, 2.0, 0.1) / oscillator_error(fine, 2.0, 0.1);
  const double decay_ratio = decay_error(coarse, 2.0, 0.1) / decay_error(fine, 2.0, 0.1);
  EXPECT_NEAR(std::log2(oscillator_ratio), order, 0.1) << "error ratio " << oscillator_ratio;
  EXPECT_NEAR(std::log2(decay_ratio), order, 0.1) << "error ratio " << decay_ratio;
}

TEST(FixedStepAccuracy, HalvingTheStepDividesTheRk4ErrorBy16) { expect_order(Method::rk4, 0.01, 4.0); }

TEST(FixedStepAccuracy, HalvingTheStepHalvesTheEulerError) { expect_order(Method::euler, 0.005, 1.0); }

class AdaptiveAccuracy : public ::testing::TestWithParam<Method> {};

// Advances of 0.1 s, so that the error control sets the steps rather than the communication
// points. The error control bounds the local error per step; over the ~10..1000 steps of two
// periods of an undamped oscillator the global error grows to a few tens of tolerances (BDF's
// phase error the most: 40-130 measured), so the bound is 200 tolerances. The decay damps
// past errors, hence 20. And the error must fall with the tolerance: by at least 300 over four
// decades (a local-error control gives tol^(p/(p+1)), >= 10^2.5 for p >= 2).
TEST_P(AdaptiveAccuracy, ErrorFollowsTheTolerance) {
  double oscillator_errors[3];
  int i = 0;
  for (double tolerance : {1e-5, 1e-7, 1e-9}) {
    const Settings settings = settings_for(GetParam(), tolerance);
    const double oscillator = oscillator_error(settings, 2.0, 0.1);
    const double decay = decay_error(settings, 2.0, 0.1);
    EXPECT_LE(oscillator, 200.0 * tolerance) << "tolerance " << tolerance;
    EXPECT_LE(decay, 20.0 * tolerance) << "tolerance " << tolerance;
    oscillator_errors[i++] = oscillator;
  }
  EXPECT_GE(oscillator_errors[0] / oscillator_errors[2], 300.0);
}

INSTANTIATE_TEST_SUITE_P(Methods, AdaptiveAccuracy,
                         ::testing::Values(Method::cvode_bdf, Method::cvode_adams,
                                           Method::arkode_erk, Method::arkode_dirk,
                                           Method::ros34pw2, Method::ck45_ros34pw2),
                         testing::method_test_name);

class EveryMethod : public ::testing::TestWithParam<Method> {};

// The FMU's inputs hold only up to t_out: evaluating the system past it would use them where
// they no longer apply. And the time reached must be t_out itself, not a value rounded near
// it, or the master's and the FMU's clocks drift apart.
TEST_P(EveryMethod, EndsExactlyOnTheCommunicationPointAndNeverEvaluatesBeyondIt) {
  testing::TimeRecorder system;
  // Steps that are not binary fractions, at a time where t_out - t loses digits.
  Integrator integrator(system, settings_for(GetParam(), 1e-6), 1000.0, Eigen::VectorXd::Ones(1));
  for (long k = 1; k <= 300; ++k) {
    const double t_out = 1000.0 + static_cast<double>(k) * 1.1e-3;
    const AdvanceResult result = integrator.advance(t_out);
    ASSERT_TRUE(result.ok()) << result.message;
    EXPECT_EQ(result.time_reached, t_out);
    EXPECT_EQ(integrator.time(), t_out);
    EXPECT_LE(system.latest_time, t_out);
    EXPECT_GT(result.rhs_evaluations, 0);
    EXPECT_GT(result.steps, 0);
  }
  EXPECT_NEAR(integrator.state()(0), std::exp(-300 * 1.1e-3), 1e-4);  // Euler: ~1e-5
}

TEST_P(EveryMethod, AdvancingToTheCurrentTimeDoesNothing) {
  ExponentialDecay decay(3.0);
  Integrator integrator(decay, settings_for(GetParam()), 0.5, Eigen::VectorXd::Ones(1));
  const AdvanceResult result = integrator.advance(0.5);
  EXPECT_TRUE(result.ok());
  EXPECT_EQ(result.rhs_evaluations, 0);
  EXPECT_EQ(integrator.state()(0), 1.0);
  EXPECT_EQ(integrator.statistics().advances, 0);
}

// A master may ask for an interval at the resolution of the time variable (one ulp at
// t = 1000 s is 1.1e-13 s): the methods must take it, and then go on as before.
TEST_P(EveryMethod, TakesIntervalsOfOneUlp) {
  HarmonicOscillator oscillator(kOmega);
  Integrator integrator(oscillator, settings_for(GetParam(), 1e-6), 1000.0, Eigen::Vector2d(1, 0));
  ASSERT_TRUE(integrator.advance(1000.001).ok());
  const double t_out = std::nextafter(1000.001, 2000.0);
  const AdvanceResult tiny = integrator.advance(t_out);
  EXPECT_TRUE(tiny.ok()) << tiny.message;
  EXPECT_EQ(integrator.time(), t_out);
  const AdvanceResult next = integrator.advance(1000.002);
  EXPECT_TRUE(next.ok()) << next.message;
  const Eigen::Vector2d exact = oscillator.exact(Eigen::Vector2d(1, 0), 1000.002 - 1000.0);
  EXPECT_LT((integrator.state() - exact).cwiseAbs().maxCoeff(), 1e-5);
}

TEST_P(EveryMethod, StatisticsAddUpTheAdvances) {
  HarmonicOscillator oscillator(kOmega);
  Integrator integrator(oscillator, settings_for(GetParam(), 1e-6), 0.0, Eigen::Vector2d(1, 0));
  long rhs = 0, steps = 0;
  for (long k = 1; k <= 50; ++k) {
    const AdvanceResult result = integrator.advance(static_cast<double>(k) * 1e-3);
    ASSERT_TRUE(result.ok());
    rhs += result.rhs_evaluations;
    steps += result.steps;
  }
  const Statistics& statistics = integrator.statistics();
  EXPECT_EQ(statistics.advances, 50);
  EXPECT_EQ(statistics.restarts, 50);
  EXPECT_EQ(statistics.failed_advances, 0);
  EXPECT_EQ(statistics.rhs_evaluations, rhs);
  EXPECT_EQ(statistics.steps, steps);
  const std::string line = integrator.statistics_line();
  EXPECT_NE(line.find(std::string(method_name(GetParam()))), std::string::npos) << line;
  EXPECT_NE(line.find("50 advances"), std::string::npos) << line;
  EXPECT_NE(line.find(std::to_string(rhs) + " rhs"), std::string::npos) << line;
}

INSTANTIATE_TEST_SUITE_P(Methods, EveryMethod, ::testing::ValuesIn(kAllMethods),
                         testing::method_test_name);

}  // namespace
}  // namespace lwr::integrator
