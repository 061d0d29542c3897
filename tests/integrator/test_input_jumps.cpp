// Inputs that jump at every communication point, as an FMU's do: the result must match the
// exact piecewise solution, which it would not if a method carried the derivative of the old
// inputs across the jump (FSAL's last stage, CVODE's history): the last tests show that.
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

/// The input over communication step k: jumps of up to 80 at every step.
double jumping_input(long k) { return 40.0 * std::sin(1.7 * static_cast<double>(k)); }

struct JumpRun {
  bool ok = true;
  double max_error = 0.0;  // over all communication points
  long steps = 0;          // internal steps
};

/// The oscillator (omega = 2 pi) and the decay (lambda = 3) driven by jumping_input over
/// `count` communication steps of `dt` [s], against their exact piecewise solutions. With
/// `notify`, the integrator is told of every jump (for Restart::on_input_change).
JumpRun run_oscillator(const Settings& settings, double dt, long count, bool notify) {
  HarmonicOscillator oscillator(2.0 * M_PI);
  Eigen::Vector2d exact(1.0, 0.0);
  Integrator integrator(oscillator, settings, 0.0, exact);
  JumpRun run;
  for (long k = 0; k < count; ++k) {
    oscillator.u = jumping_input(k);
    if (notify) integrator.notify_input_change();
    const double t_out = static_cast<double>(k + 1) * dt;
    exact = oscillator.exact(exact, t_out - integrator.time());
    if (!integrator.advance(t_out).ok()) {
      run.ok = false;
      break;
    }
    run.max_error = std::max(run.max_error, (integrator.state() - exact).cwiseAbs().maxCoeff());
  }
  run.steps = integrator.statistics().steps;
  return run;
}

JumpRun run_decay(const Settings& settings, double dt, long count, bool notify) {
  ExponentialDecay decay(3.0);
  double exact = 1.0;
  Integrator integrator(decay, settings, 0.0, Eigen::VectorXd::Ones(1));
  JumpRun run;
  for (long k = 0; k < count; ++k) {
    decay.u = jumping_input(k);
    if (notify) integrator.notify_input_change();
    const double t_out = static_cast<double>(k + 1) * dt;
    exact = decay.exact(exact, t_out - integrator.time());
    if (!integrator.advance(t_out).ok()) {
      run.ok = false;
      break;
    }
    run.max_error = std::max(run.max_error, std::abs(integrator.state()(0) - exact));
  }
  run.steps = integrator.statistics().steps;
  return run;
}

// The budget of a local-error control: each accepted step may add about one tolerance (in
// the solver's weighted norm, so a few tolerances in the max norm: the states reach ~6), and
// over one second nothing amplifies past errors much. Measured: at most 1.6 x tol x steps
// (CVODE BDF, the method with the most steps); the bound is 10.
constexpr double kTolerance = 1e-8;
double error_budget(const JumpRun& run) { return 10.0 * kTolerance * static_cast<double>(run.steps); }

class AdaptiveInputJumps : public ::testing::TestWithParam<Method> {};

TEST_P(AdaptiveInputJumps, MatchTheExactPiecewiseSolution) {
  const Settings settings = settings_for(GetParam(), kTolerance);
  const JumpRun oscillator = run_oscillator(settings, 1e-3, 1000, false);
  const JumpRun decay = run_decay(settings, 1e-3, 1000, false);
  ASSERT_TRUE(oscillator.ok);
  ASSERT_TRUE(decay.ok);
  EXPECT_LE(oscillator.max_error, error_budget(oscillator)) << oscillator.steps << " steps";
  EXPECT_LE(decay.max_error, error_budget(decay)) << decay.steps << " steps";
}

INSTANTIATE_TEST_SUITE_P(Methods, AdaptiveInputJumps,
                         ::testing::Values(Method::cvode_bdf, Method::cvode_adams,
                                           Method::arkode_erk, Method::arkode_dirk),
                         testing::method_test_name);

// Jumps every 10 ms, and steps that divide it: the fixed-step methods keep their order
// through the jumps (a stale stage would make RK4 first order).
TEST(FixedStepInputJumps, KeepTheirOrder) {
  for (auto [method, order] : {std::pair{Method::rk4, 4.0}, std::pair{Method::euler, 1.0}}) {
    const double h = method == Method::rk4 ? 2.5e-3 : 2.5e-4;  // whole numbers per 10 ms
    const JumpRun coarse = run_oscillator(settings_for(method, 1e-8, h), 0.01, 100, false);
    const JumpRun fine = run_oscillator(settings_for(method, 1e-8, h / 2.0), 0.01, 100, false);
    ASSERT_TRUE(coarse.ok && fine.ok);
    EXPECT_NEAR(std::log2(coarse.max_error / fine.max_error), order, 0.15)
        << method_name(method) << ": errors " << coarse.max_error << ", " << fine.max_error;
  }
}

// Told of every jump, the on_input_change policy restarts as often as every_advance does, so
// the two give the same bits.
TEST(InputJumps, NotifyingEveryJumpIsTheDefaultRestart) {
  for (Method method : kAllMethods) {
    Settings every = settings_for(method, 1e-6);
    Settings notified = every;
    notified.restart = Restart::on_input_change;
    HarmonicOscillator a(2.0 * M_PI), b(2.0 * M_PI);
    Integrator by_default(a, every, 0.0, Eigen::Vector2d(1, 0));
    Integrator by_notification(b, notified, 0.0, Eigen::Vector2d(1, 0));
    for (long k = 0; k < 200; ++k) {
      a.u = b.u = jumping_input(k);
      by_notification.notify_input_change();
      ASSERT_TRUE(by_default.advance(static_cast<double>(k + 1) * 1e-3).ok());
      ASSERT_TRUE(by_notification.advance(static_cast<double>(k + 1) * 1e-3).ok());
      ASSERT_EQ(by_default.state(), by_notification.state()) << method_name(method) << " step " << k;
    }
  }
}

// Why the restart: continued across the jumps without it, ERKStep reuses the last stage of
// the old inputs and CVODE Adams its history; both end far (20x and more) from where they end
// with the restart, or fail outright. CVODE BDF and ARKStep's DIRK happen to cope here, which
// is no reason to rely on it.
TEST(InputJumps, WithoutRestartsExplicitRungeKuttaAndAdamsGoWrong) {
  for (Method method : {Method::arkode_erk, Method::cvode_adams}) {
    const Settings restarted = settings_for(method, kTolerance);
    Settings continued = restarted;
    continued.restart = Restart::on_input_change;
    const JumpRun good_oscillator = run_oscillator(restarted, 1e-3, 1000, false);
    const JumpRun good_decay = run_decay(restarted, 1e-3, 1000, false);
    const JumpRun oscillator = run_oscillator(continued, 1e-3, 1000, false);
    const JumpRun decay = run_decay(continued, 1e-3, 1000, false);
    ASSERT_TRUE(good_oscillator.ok && good_decay.ok);
    EXPECT_TRUE(!oscillator.ok || oscillator.max_error > 20.0 * good_oscillator.max_error)
        << method_name(method) << ": " << oscillator.max_error << " against "
        << good_oscillator.max_error;
    EXPECT_TRUE(!decay.ok || decay.max_error > 20.0 * good_decay.max_error)
        << method_name(method) << ": " << decay.max_error << " against " << good_decay.max_error;
  }
}

// With inputs that stay constant, continuing is legitimate and far cheaper for CVODE, which
// otherwise restarts at order 1 every step: the point of Restart::on_input_change.
TEST(InputJumps, ContinuingThroughConstantInputsIsCheaperForCvode) {
  for (Method method : {Method::cvode_bdf, Method::cvode_adams}) {
    Settings every = settings_for(method, 1e-8);
    Settings continued = every;
    continued.restart = Restart::on_input_change;
    HarmonicOscillator a(2.0 * M_PI), b(2.0 * M_PI);
    a.u = b.u = 20.0;
    Integrator restarting(a, every, 0.0, Eigen::Vector2d(1, 0));
    Integrator continuing(b, continued, 0.0, Eigen::Vector2d(1, 0));
    for (long k = 1; k <= 1000; ++k) {
      ASSERT_TRUE(restarting.advance(static_cast<double>(k) * 1e-3).ok());
      ASSERT_TRUE(continuing.advance(static_cast<double>(k) * 1e-3).ok());
    }
    const Eigen::Vector2d exact = a.exact(Eigen::Vector2d(1, 0), 1.0);
    EXPECT_EQ(continuing.statistics().restarts, 1);
    EXPECT_LT(continuing.statistics().rhs_evaluations, restarting.statistics().rhs_evaluations / 2)
        << method_name(method);
    EXPECT_LT((continuing.state() - exact).cwiseAbs().maxCoeff(),
              (restarting.state() - exact).cwiseAbs().maxCoeff())
        << method_name(method);
  }
}

}  // namespace
}  // namespace lwr::integrator
