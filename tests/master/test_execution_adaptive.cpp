// The adaptive algorithm (execution.hpp) against mock slaves: on the mass-spring oscillator
// (oscillator.hpp), whose exact solution is known, the accepted steps keep the energy residual
// within the tolerance and the result approaches the exact one as the tolerance shrinks, as the
// residual's order says; a rejected step puts back every slave and every value the algorithm
// holds bit for bit, and its shorter retry is the step a run would take directly; rows fall on
// t0 + k T; and the cases the standard allows (no saved state, no variable step, discards) or the
// user asks for (no bonds, an unmeetable tolerance) end or warn as they should.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "master/error.hpp"
#include "master/execution.hpp"
#include "oscillator.hpp"

namespace lwr::master {
namespace {

using testing::MockSlave;
using testing::Oscillator;

constexpr double m = 1.0, k = 100.0;  // omega = 10 rad/s, period 0.63 s

/// Records the row times and, at each, the mass's position.
class Rows : public ExecutionHooks {
 public:
  explicit Rows(Oscillator& o) : o_(o) {}
  void record(double time) override {
    times.push_back(time);
    x.push_back(o_.x());
  }
  std::vector<double> times, x;

 private:
  Oscillator& o_;
};

ExecutionSettings adaptive(double stop, double tolerance) {
  ExecutionSettings s;
  s.adaptive = true;
  s.stop_time = stop;
  s.step_size = 1e-2;  // the first step tried
  s.max_step_size = 0.05;
  s.min_step_size = 1e-8;
  s.energy_tolerance = tolerance;
  return s;
}

TEST(AdaptiveExecution, KeepsEveryStepWithinTheToleranceAndConvergesToTheExactSolution) {
  // The residual of a step is k v^2 h^2 / 2, so at tolerance tol the steps are ~ sqrt(tol) and
  // the error (first order in h over the interval) ~ sqrt(tol): 100 times smaller tolerance, 10
  // times closer and 10 times more steps (measured: 9.8 and 10.0 closer, 8.6 and 9.9 times the
  // steps). The energy gained is the sum of the residuals, each within tol.
  const double stop = 2.0;
  double previous_error = 0.0;
  std::size_t previous_steps = 0;
  for (const double tolerance : {1e-3, 1e-5, 1e-7}) {
    Oscillator o(m, k, 0.1, 0.0);
    Rows rows(o);
    const ExecutionResult r = execute(o.algorithm(), adaptive(stop, tolerance), rows, &o.bonds());
    ASSERT_EQ(r.status, ExecutionStatus::completed) << r.message;
    ASSERT_EQ(rows.times.back(), stop);
    EXPECT_EQ(rows.times.size(), r.steps + 1) << "without an output interval, a row per step";
    EXPECT_EQ(r.tolerance_not_met, 0u);
    EXPECT_LE(r.largest_residual, tolerance) << "an accepted step above the tolerance";
    const double gained = o.energy() - o.initial_energy();
    EXPECT_LE(std::abs(gained), 1.05 * static_cast<double>(r.steps) * tolerance) << "tolerance " << tolerance;
    EXPECT_NEAR(gained / r.total_residual, 1.0, 0.05) << "tolerance " << tolerance;
    // The error against the exact solution, the largest over the rows.
    double error = 0.0;
    for (std::size_t i = 0; i < rows.times.size(); ++i)
      error = std::max(error, std::abs(rows.x[i] - o.exact_x(rows.times[i])));
    // The tolerance's consequence: the energy may have grown by steps x tolerance at most, and
    // the amplitude, sqrt(2 E / k), with it; the error of the phase is of higher order.
    const double amplitude = 0.1;
    EXPECT_LE(error, amplitude * (std::sqrt(1.0 + static_cast<double>(r.steps) * tolerance / o.initial_energy()) - 1.0))
        << "tolerance " << tolerance;
    if (previous_error > 0.0) {
      EXPECT_GT(previous_error / error, 6.0) << "tolerance " << tolerance << ": error " << error;
      EXPECT_LT(previous_error / error, 16.0) << "tolerance " << tolerance << ": error " << error;
      EXPECT_GT(static_cast<double>(r.steps) / static_cast<double>(previous_steps), 6.0);
    }
    previous_error = error;
    previous_steps = r.steps;
  }
  EXPECT_LT(previous_error, 1e-3) << "at 1e-7 J the oscillation of 0.1 m is met to 1 %";
}

TEST(AdaptiveExecution, ARejectedStepPutsEverythingBackAndItsRetryIsTheStepTakenDirectly) {
  // The first step tried (0.05 s) is far above 1e-6 J: it is rejected, shortened until it fits.
  Oscillator o(m, k, 0.1, 1.0);
  Rows rows(o);
  ExecutionSettings s = adaptive(0.02, 1e-6);
  s.step_size = 0.05;
  const ExecutionResult r = execute(o.algorithm(), s, rows, &o.bonds());
  ASSERT_EQ(r.status, ExecutionStatus::completed) << r.message;
  ASSERT_GE(r.rejected_for_residual, 1u);
  // The attempts at t = 0: the rejected ones and the accepted one, each from the same state.
  const auto& times = o.mass.step_times;
  const std::size_t at_start = static_cast<std::size_t>(std::count(times.begin(), times.end(), 0.0));
  ASSERT_EQ(at_start, 1 + r.rejected_for_residual) << "every rejection here is at t = 0";
  for (std::size_t i = 1; i < at_start; ++i) {
    // Bit for bit: the mass's state and the force it was given (which comes from the values
    // the algorithm holds, restored with the slaves), and the spring's.
    EXPECT_EQ(o.attempts[i].mass, o.attempts[0].mass) << "attempt " << i;
    EXPECT_EQ(o.attempts[i].spring, o.attempts[0].spring) << "attempt " << i;
    EXPECT_LT(o.mass.step_sizes[i], o.mass.step_sizes[i - 1]);
  }
  const double accepted = o.mass.step_sizes[at_start - 1];
  EXPECT_EQ(o.spring.step_sizes[at_start - 1], accepted) << "the spring stepped with the mass";

  // A run that takes the accepted step directly ends in the same state, bit for bit.
  Oscillator direct(m, k, 0.1, 1.0);
  Rows direct_rows(direct);
  ExecutionSettings fixed;
  fixed.stop_time = accepted;
  fixed.step_size = accepted;
  const ExecutionResult d = execute(direct.algorithm(), fixed, direct_rows, &direct.bonds());
  ASSERT_EQ(d.status, ExecutionStatus::completed) << d.message;
  ASSERT_EQ(rows.times.size(), r.steps + 1);
  EXPECT_EQ(rows.times[1], accepted);
  EXPECT_EQ(rows.x[1], direct_rows.x[1]);
  // The state at the start of the second step is the direct run's end state.
  ASSERT_GT(o.attempts.size(), at_start);
  direct.mass.reals[Oscillator::mass_F] = direct.spring.reals[Oscillator::spring_F];  // what the next step is given
  EXPECT_EQ(o.attempts[at_start].mass, direct.mass.reals);
  EXPECT_EQ(o.attempts[at_start].spring, direct.spring.reals);
  // Only the accepted step counts, with its own residual.
  EXPECT_LE(r.smallest_step, accepted);
  EXPECT_GE(r.largest_residual, d.largest_residual);
}

TEST(AdaptiveExecution, RecordsAtTheOutputTimesAndStepsToEachOfThem) {
  Oscillator o(m, k, 0.1, 0.0);
  Rows rows(o);
  ExecutionSettings s = adaptive(1.25, 1e-5);
  s.start_time = 0.25;
  s.output_interval = 0.1;
  s.max_step_size.reset();  // the output interval
  const ExecutionResult r = execute(o.algorithm(), s, rows, &o.bonds());
  ASSERT_EQ(r.status, ExecutionStatus::completed) << r.message;
  ASSERT_EQ(rows.times.size(), 11u);
  for (std::size_t j = 0; j < rows.times.size(); ++j) EXPECT_EQ(rows.times[j], 0.25 + static_cast<double>(j) * 0.1) << j;
  EXPECT_EQ(rows.times.back(), 1.25);
  EXPECT_GT(r.steps, 10 * rows.times.size()) << "the steps are the tolerance's, not the output's";
  EXPECT_LE(r.largest_step, 0.1);
  const auto& t = o.mass.step_times;
  const auto& h = o.mass.step_sizes;
  EXPECT_EQ(t.front(), 0.25);
  for (std::size_t j = 1; j + 1 < rows.times.size(); ++j) {
    // A step starts at each output time, and the one before it ends there.
    const auto at = std::find(t.begin(), t.end(), rows.times[j]);
    ASSERT_NE(at, t.end()) << "no step starts at " << rows.times[j];
    const std::size_t i = static_cast<std::size_t>(at - t.begin());
    EXPECT_NEAR(t[i - 1] + h[i - 1], rows.times[j], 4e-16) << j;
  }
  EXPECT_NEAR(t.back() + h.back(), 1.25, 4e-16);
  // Each row holds the slaves' state at its time: close to the exact solution there.
  for (std::size_t j = 0; j < rows.times.size(); ++j)
    EXPECT_NEAR(rows.x[j], o.exact_x(rows.times[j] - 0.25), 2e-3) << rows.times[j];
}

TEST(AdaptiveExecution, EndsOnTheStopTimeWhenTheLastOutputTimeRoundsBelowIt) {
  // 3 x 0.3 is 0.8999999999999999: that row is the stop time's, not one more row 1e-16 s
  // before it, after which the slaves would be asked for a step of 1e-16 s.
  Oscillator o(m, k, 0.1, 0.0);
  Rows rows(o);
  ExecutionSettings s = adaptive(0.9, 1e-3);
  s.output_interval = 0.3;
  s.max_step_size.reset();
  const ExecutionResult r = execute(o.algorithm(), s, rows, &o.bonds());
  ASSERT_EQ(r.status, ExecutionStatus::completed) << r.message;
  EXPECT_EQ(rows.times, (std::vector<double>{0.0, 0.3, 0.6, 0.9}));
  EXPECT_GT(r.smallest_step, 1e-6);
  for (const double h : o.mass.step_sizes) EXPECT_GT(h, 1e-6);
}

TEST(AdaptiveExecution, AnUnmeetableToleranceIsAcceptedAtTheMinimumStepWithOneWarning) {
  Oscillator o(m, k, 0.1, 1.0);
  Rows rows(o);
  ExecutionSettings s = adaptive(0.1, 1e-20);
  s.min_step_size = 1e-3;
  ::testing::internal::CaptureStderr();
  const ExecutionResult r = execute(o.algorithm(), s, rows, &o.bonds());
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(r.status, ExecutionStatus::completed) << r.message;
  EXPECT_EQ(rows.times.back(), 0.1);
  EXPECT_EQ(r.steps, 100u);
  EXPECT_EQ(r.tolerance_not_met, r.steps);
  EXPECT_NEAR(r.smallest_step, 1e-3, 1e-15);
  EXPECT_NEAR(r.largest_step, 1e-3, 1e-15);
  const std::string warning = "above the tolerance at the minimum step 0.001 s; accepted";
  ASSERT_NE(err.find(warning), std::string::npos) << err;
  EXPECT_EQ(err.find(warning), err.rfind(warning)) << "warned more than once:\n" << err;
  EXPECT_NE(step_summary(r).find("; 100 steps above the tolerance at the minimum step"), std::string::npos)
      << step_summary(r);
}

TEST(AdaptiveExecution, StepsWithoutRejectionWhenASlaveCannotSaveItsState) {
  // Non-iterative, as ECCO: the residual only sets the next step. The first step (0.05 s) is far
  // above the tolerance and stays; the next ones are shorter.
  Oscillator o(m, k, 0.1, 1.0);
  o.spring.can_save = false;
  Rows rows(o);
  ExecutionSettings s = adaptive(0.3, 1e-5);
  s.step_size = 0.05;
  ::testing::internal::CaptureStderr();
  const ExecutionResult r = execute(o.algorithm(), s, rows, &o.bonds());
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(r.status, ExecutionStatus::completed) << r.message;
  EXPECT_NE(err.find("warning: instance \"spring\" cannot get and set its state: steps are not rejected"),
            std::string::npos)
      << err;
  EXPECT_EQ(r.rejected_for_residual, 0u);
  EXPECT_EQ(std::count(o.journal.begin(), o.journal.end(), "mass save_state"), 0);
  EXPECT_EQ(std::count(o.journal.begin(), o.journal.end(), "mass restore_state"), 0);
  ASSERT_GE(o.mass.step_sizes.size(), 3u);
  EXPECT_EQ(o.mass.step_sizes[0], 0.05);
  EXPECT_LT(o.mass.step_sizes[1], 0.05 / 2);
  EXPECT_EQ(o.mass.step_sizes.size(), r.steps) << "every step taken was kept";
  EXPECT_GT(r.largest_residual, s.energy_tolerance);
  EXPECT_GE(r.kept_above_tolerance, 1u);
  EXPECT_EQ(r.tolerance_not_met, 0u) << "no step was at the minimum";
  const std::string summary = step_summary(r);
  EXPECT_NE(summary.find("; " + std::to_string(r.kept_above_tolerance) +
                         " steps above the tolerance kept (a slave cannot save its state)"),
            std::string::npos)
      << summary;
  EXPECT_EQ(summary.find("minimum step"), std::string::npos) << summary;
  EXPECT_EQ(rows.times.back(), 0.3);
}

TEST(AdaptiveExecution, RefusesASlaveThatCannotVaryItsStep) {
  Oscillator o(m, k, 0.1, 0.0);
  o.spring.can_vary = false;
  Rows rows(o);
  try {
    execute(o.algorithm(), adaptive(1.0, 1e-5), rows, &o.bonds());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("instance \"spring\" cannot vary its step size"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(o.mass.step_times.empty());
  EXPECT_TRUE(rows.times.empty());
}

TEST(AdaptiveExecution, RefusesASystemWithoutBonds) {
  Oscillator o(m, k, 0.1, 0.0);
  Algorithm& algorithm = o.algorithm();
  Rows rows(o);
  try {
    execute(algorithm, adaptive(1.0, 1e-5), rows, nullptr);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the system declares none"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("use gauss-seidel or jacobi"), std::string::npos) << e.what();
  }
  PowerBonds none(algorithm, {});
  EXPECT_THROW(execute(algorithm, adaptive(1.0, 1e-5), rows, &none), Error);
  EXPECT_TRUE(o.mass.step_times.empty());
}

TEST(AdaptiveExecution, HalvesADiscardedStepAndGivesUpAtTheMinimumStepKeepingTheRows) {
  // The spring discards any step longer than 4 ms; from t = 0.1 s, every step.
  Oscillator o(m, k, 0.1, 0.0);
  o.spring.step = [](MockSlave&, double t, double h) {
    return (h > 4e-3 || t >= 0.1) ? StepResult::discarded : StepResult::accepted;
  };
  Rows rows(o);
  ExecutionSettings s = adaptive(1.0, 1e-3);
  s.min_step_size = 1e-4;
  s.output_interval = 0.05;
  const ExecutionResult r = execute(o.algorithm(), s, rows, &o.bonds());
  EXPECT_EQ(r.status, ExecutionStatus::failed);
  EXPECT_NE(r.message.find("\"spring\" discarded the step from t=0.10000000000000001 s"), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("at the minimum step; giving up"), std::string::npos) << r.message;
  EXPECT_GE(r.rejected_steps, 1u);
  EXPECT_LE(r.largest_step, 4e-3);
  EXPECT_EQ(rows.times, (std::vector<double>{0.0, 0.05, 0.1}));
  ASSERT_TRUE(r.last_recorded_time);
  EXPECT_EQ(*r.last_recorded_time, 0.1);
  EXPECT_NE(std::find(o.journal.begin(), o.journal.end(), "mass restore_state"), o.journal.end());
}

TEST(AdaptiveExecution, SummarisesTheStepsAndTheResidual) {
  ExecutionResult r;
  r.steps = 8123;
  r.rejected_steps = 2;
  r.rejected_for_residual = 10;
  r.smallest_step = 1.2e-5;
  r.largest_step = 1e-3;
  r.residual_measured = true;
  r.largest_residual = 3.1e-4;
  r.total_residual = -2e-3;
  EXPECT_EQ(step_summary(r),
            "8123 steps (12 rejected), smallest 1.2e-05 s, largest 0.001 s, largest energy residual 3.10e-04 J "
            "(-2.00e-03 J in all)");
}

}  // namespace
}  // namespace lwr::master
