// save()/restore(): the continuation after a restore is bit-identical to the original's, for
// every method and both restart policies; and integrators in parallel threads give the bits
// of one alone (no shared state).
#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "lwr/integrator/integrator.h"
#include "test_helpers.h"
#include "test_systems.h"

namespace lwr::integrator {
namespace {

using testing::PendulumChain;
using testing::settings_for;

constexpr double kDt = 1e-3;  // [s]

/// Inputs of communication step k. With `hold` > 1 they stay constant over `hold` steps (the
/// case where Restart::on_input_change continues the method's history).
void set_inputs(PendulumChain& chain, long k, long hold) {
  const double phase = static_cast<double>(k / hold);
  for (int i = 0; i < PendulumChain::kPendulums; ++i)
    chain.u[i] = 60.0 * std::sin(0.37 * phase + 0.9 * i);
}

Eigen::VectorXd initial_state() {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(2 * PendulumChain::kPendulums);
  for (int i = 0; i < PendulumChain::kPendulums; ++i) x(i) = 0.3 * std::cos(1.3 * i);
  return x;
}

/// Advances steps [first, last) and returns the state after each one.
std::vector<Eigen::VectorXd> advance_steps(Integrator& integrator, PendulumChain& chain, long first,
                                           long last, long hold) {
  std::vector<Eigen::VectorXd> states;
  for (long k = first; k < last; ++k) {
    const double before = chain.u[0];
    set_inputs(chain, k, hold);
    if (chain.u[0] != before) integrator.notify_input_change();
    const AdvanceResult result = integrator.advance(static_cast<double>(k + 1) * kDt);
    EXPECT_TRUE(result.ok()) << result.message;
    states.push_back(integrator.state());
  }
  return states;
}

/// Bit equality, element by element (== on doubles, so a NaN would fail too).
void expect_identical(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].size(), b[k].size());
    for (Eigen::Index i = 0; i < a[k].size(); ++i)
      ASSERT_EQ(a[k](i), b[k](i)) << "step " << k << ", state " << i;
  }
}

struct SnapshotCase {
  Method method;
  Restart restart;
  long hold;  // input hold, in communication steps
};

class SnapshotReplay : public ::testing::TestWithParam<SnapshotCase> {};

// The pendulum chain with joint-limit walls, so that the saved point falls in stiff phases for
// some pendulums and smooth ones for others; the restore goes into a fresh integrator that
// started elsewhere, and again into the original after it ran on (a rollback).
TEST_P(SnapshotReplay, ContinuationAfterRestoreIsBitIdentical) {
  const SnapshotCase& c = GetParam();
  Settings settings = settings_for(c.method, 1e-7);
  settings.restart = c.restart;

  PendulumChain chain(1e6, 1e4);
  Integrator original(chain, settings, 0.0, initial_state());
  advance_steps(original, chain, 0, 105, c.hold);
  const Snapshot snapshot = original.save();
  const std::vector<Eigen::VectorXd> continued = advance_steps(original, chain, 105, 160, c.hold);

  PendulumChain other_chain(1e6, 1e4);
  Integrator fresh(other_chain, settings, 3.0, Eigen::VectorXd::Zero(14));
  ASSERT_EQ(fresh.restore(snapshot), "");
  set_inputs(other_chain, 104, c.hold);  // the inputs the original had when it saved
  expect_identical(advance_steps(fresh, other_chain, 105, 160, c.hold), continued);

  ASSERT_EQ(original.restore(snapshot), "");
  set_inputs(chain, 104, c.hold);
  expect_identical(advance_steps(original, chain, 105, 160, c.hold), continued);
}

std::vector<SnapshotCase> snapshot_cases() {
  std::vector<SnapshotCase> cases;
  for (Method method : kAllMethods) {
    cases.push_back({method, Restart::every_advance, 1});
    cases.push_back({method, Restart::on_input_change, 10});
  }
  return cases;
}

std::string snapshot_case_name(const ::testing::TestParamInfo<SnapshotCase>& info) {
  return std::string(method_name(info.param.method)) +
         (info.param.restart == Restart::every_advance ? "_every_advance" : "_on_input_change");
}

INSTANTIATE_TEST_SUITE_P(Methods, SnapshotReplay, ::testing::ValuesIn(snapshot_cases()),
                         snapshot_case_name);

class SnapshotOfEveryMethod : public ::testing::TestWithParam<Method> {};

// With the default policy a save changes nothing: the trajectory of an integrator saved at
// every step is that of one never saved.
TEST_P(SnapshotOfEveryMethod, SavingDoesNotPerturbTheDefaultPolicy) {
  const Settings settings = settings_for(GetParam(), 1e-7);
  PendulumChain a(1e6, 1e4), b(1e6, 1e4);
  Integrator saved(a, settings, 0.0, initial_state());
  Integrator unsaved(b, settings, 0.0, initial_state());
  Snapshot snapshot;
  for (long k = 0; k < 100; ++k) {
    set_inputs(a, k, 1);
    set_inputs(b, k, 1);
    saved.save(snapshot);
    ASSERT_TRUE(saved.advance(static_cast<double>(k + 1) * kDt).ok());
    ASSERT_TRUE(unsaved.advance(static_cast<double>(k + 1) * kDt).ok());
    ASSERT_EQ(saved.state(), unsaved.state()) << "step " << k;
  }
}

TEST_P(SnapshotOfEveryMethod, SnapshotHoldsTimeStateHintAndStatistics) {
  PendulumChain chain;
  Integrator integrator(chain, settings_for(GetParam(), 1e-6), 0.0, initial_state());
  for (long k = 0; k < 20; ++k) ASSERT_TRUE(integrator.advance(static_cast<double>(k + 1) * kDt).ok());
  const Snapshot snapshot = integrator.save();
  EXPECT_EQ(snapshot.t, integrator.time());
  EXPECT_EQ(snapshot.step_hint, integrator.step_hint());
  EXPECT_EQ(Eigen::Map<const Eigen::VectorXd>(snapshot.x.data(), 14), integrator.state());
  EXPECT_EQ(snapshot.statistics.advances, 20);
  if (is_adaptive(GetParam())) {
    EXPECT_GT(snapshot.step_hint, 0.0);
  }
}

TEST_P(SnapshotOfEveryMethod, BadSnapshotsAreRefusedAndChangeNothing) {
  PendulumChain chain;
  Integrator integrator(chain, settings_for(GetParam()), 0.5, initial_state());
  Snapshot wrong_size = integrator.save();
  wrong_size.x.pop_back();
  Snapshot not_finite = integrator.save();
  not_finite.x[3] = std::nan("");
  Snapshot negative_hint = integrator.save();
  negative_hint.step_hint = -1e-3;
  for (const Snapshot* bad : {&wrong_size, &not_finite, &negative_hint}) {
    Snapshot modified = *bad;
    modified.t = 7.0;
    EXPECT_NE(integrator.restore(modified), "");
    EXPECT_EQ(integrator.time(), 0.5);
    EXPECT_EQ(integrator.state(), initial_state());
  }
}

// Each thread owns its integrator and its system; every SUNDIALS object lives in the
// integrator's own SUNContext. Four threads on two cores, so that they interleave.
TEST_P(SnapshotOfEveryMethod, ParallelThreadsAreBitIdenticalToOneAlone) {
  const Settings settings = settings_for(GetParam(), 1e-7);
  auto run = [&settings]() {
    PendulumChain chain(1e6, 1e4);
    Integrator integrator(chain, settings, 0.0, initial_state());
    return advance_steps(integrator, chain, 0, 300, 1);
  };
  const std::vector<Eigen::VectorXd> alone = run();
  std::vector<std::vector<Eigen::VectorXd>> results(4);
  std::vector<std::thread> threads;
  for (auto& result : results) threads.emplace_back([&result, &run] { result = run(); });
  for (std::thread& thread : threads) thread.join();
  for (const auto& result : results) expect_identical(result, alone);
}

INSTANTIATE_TEST_SUITE_P(Methods, SnapshotOfEveryMethod, ::testing::ValuesIn(kAllMethods),
                         testing::method_test_name);

}  // namespace
}  // namespace lwr::integrator
