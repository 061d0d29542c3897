// A stiff linear system (eigenvalues -1 and -1e6 /s, like a joint-limit wall on a light link):
// the implicit methods solve it in few steps; the explicit ones solve it with many steps or
// fail cleanly, with a reason, a finite state and the time they reached.
#include <gtest/gtest.h>

#include <cmath>

#include "lwr/integrator/integrator.h"
#include "test_helpers.h"
#include "test_systems.h"

namespace lwr::integrator {
namespace {

using testing::settings_for;
using testing::StiffLinear;

constexpr double kDt = 0.01;     // communication step [s]
constexpr long kAdvances = 50;   // to 0.5 s
constexpr double kTolerance = 1e-6;

struct StiffRun {
  AdvanceResult last;
  Eigen::Vector2d state;
  double error = 0.0;  // max |x - exact| at the end (or where it failed)
  Statistics statistics;
};

StiffRun run_stiff(const Settings& settings, bool with_jacobian) {
  StiffLinear system(1.0, 1e6, with_jacobian);
  const Eigen::Vector2d x0(1.0, 0.5);
  Integrator integrator(system, settings, 0.0, x0);
  StiffRun run;
  for (long k = 1; k <= kAdvances; ++k) {
    run.last = integrator.advance(static_cast<double>(k) * kDt);
    if (!run.last.ok()) break;
  }
  run.state = integrator.state();
  run.error = (run.state - system.exact(x0, integrator.time())).cwiseAbs().maxCoeff();
  run.statistics = integrator.statistics();
  return run;
}

TEST(StiffProblem, ImplicitMethodsSolveItInFewSteps) {
  for (Method method : {Method::cvode_bdf, Method::arkode_dirk, Method::ros34pw2, Method::ck45_ros34pw2}) {
    const StiffRun run = run_stiff(settings_for(method, kTolerance), false);
    ASSERT_TRUE(run.last.ok()) << run.last.message;
    // The fast mode is gone after microseconds; what is left is smooth.
    EXPECT_LE(run.error, 100.0 * kTolerance) << method_name(method);
    EXPECT_LE(run.statistics.steps, 40 * kAdvances) << method_name(method);
  }
}

TEST(StiffProblem, AnAnalyticJacobianSavesTheFiniteDifferences) {
  for (Method method : {Method::cvode_bdf, Method::arkode_dirk, Method::ros34pw2}) {
    const StiffRun by_differences = run_stiff(settings_for(method, kTolerance), false);
    const StiffRun analytic = run_stiff(settings_for(method, kTolerance), true);
    ASSERT_TRUE(analytic.last.ok()) << analytic.last.message;
    EXPECT_LE(analytic.error, 100.0 * kTolerance) << method_name(method);
    EXPECT_GT(analytic.statistics.jacobian_evaluations, 0) << method_name(method);
    // Each finite-difference Jacobian costs n = 2 evaluations.
    EXPECT_LT(analytic.statistics.rhs_evaluations, by_differences.statistics.rhs_evaluations)
        << method_name(method);
  }
}

TEST(StiffProblem, ExplicitMethodsSolveItSlowlyOrFailCleanly) {
  const StiffRun implicit = run_stiff(settings_for(Method::cvode_bdf, kTolerance), false);
  for (Method method : {Method::cvode_adams, Method::arkode_erk, Method::rk4, Method::euler}) {
    ::testing::internal::CaptureStderr();
    const StiffRun run = run_stiff(settings_for(method, kTolerance, 1e-4), false);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << method_name(method);
    EXPECT_TRUE(run.state.allFinite()) << method_name(method);
    if (run.last.ok()) {
      EXPECT_LE(run.error, 100.0 * kTolerance) << method_name(method);
      // Stability, not accuracy, bounds the explicit step near 2/1e6 s.
      EXPECT_GT(run.statistics.steps, 20 * implicit.statistics.steps) << method_name(method);
    } else {
      EXPECT_FALSE(run.last.message.empty()) << method_name(method);
      EXPECT_LT(run.last.time_reached, kDt * kAdvances) << method_name(method);
    }
  }
  // With steps of 1e-4 s, 100 times the stability limit, the fixed-step methods must fail.
  EXPECT_FALSE(run_stiff(settings_for(Method::rk4, kTolerance, 1e-4), false).last.ok());
  EXPECT_FALSE(run_stiff(settings_for(Method::euler, kTolerance, 1e-4), false).last.ok());
}

}  // namespace
}  // namespace lwr::integrator
