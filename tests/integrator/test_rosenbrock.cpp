// The Rosenbrock-W method (ros34pw2): its order is 3 whatever matrix W stands in for the
// Jacobian (the exact one, a wrong one, none at all), which is what lets a system hand over
// only the stiff part it knows; the system's own solves and the dense fallback give the same
// steps; and with the stiff part in W, a stiff problem takes steps set by accuracy alone.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>

#include "lwr/integrator/integrator.h"
#include "test_helpers.h"
#include "test_systems.h"

namespace lwr::integrator {
namespace {

using testing::PendulumChain;
using testing::settings_for;

/// The pendulum chain with its own linear solves, W = scale * (df/dx by central differences):
/// scale 1 is (nearly) the exact Jacobian, 0.5 a wrong one, 0 none (an explicit method).
class PendulumsWithSolves : public PendulumChain {
 public:
  explicit PendulumsWithSolves(double scale, double wall_stiffness = 0.0, double wall_damping = 0.0)
      : PendulumChain(wall_stiffness, wall_damping),
        scale_(scale),
        wall_stiffness_(wall_stiffness),
        wall_damping_(wall_damping),
        J_(size(), size()),
        lu_(size()) {}
  /// The walls' rate where a pendulum is in one (their damping fades in over 1 mrad).
  double stiff_rate(double, const Eigen::Ref<const Eigen::VectorXd>& x) override {
    double rate = 0.0;
    for (int i = 0; i < kPendulums; ++i) {
      const double penetration = std::max(0.0, std::abs(x[i]) - 0.5);
      if (penetration > 0.0)
        rate = std::max({rate, std::sqrt(wall_stiffness_), std::min(1.0, penetration / 1e-3) * wall_damping_});
    }
    return rate;
  }
  bool provides_linear_solve() const override { return true; }
  int set_jacobian_point(double t, const Eigen::Ref<const Eigen::VectorXd>& x) override {
    ++jacobian_points;
    const int n = size();
    Eigen::VectorXd xp = x, fp(n), fm(n);
    for (int j = 0; j < n; ++j) {
      const double delta = 1e-6 * std::max(1.0, std::abs(x[j]));
      xp[j] = x[j] + delta;
      derivatives(t, xp, fp);
      xp[j] = x[j] - delta;
      derivatives(t, xp, fm);
      xp[j] = x[j];
      J_.col(j) = scale_ * (fp - fm) / (2.0 * delta);
    }
    return 0;
  }
  int factor(double gamma_h) override {
    lu_.compute(Eigen::MatrixXd::Identity(size(), size()) - gamma_h * J_);
    return 0;
  }
  int solve(Eigen::Ref<Eigen::VectorXd> b) override {
    b = lu_.solve(Eigen::VectorXd(b));
    return 0;
  }
  long jacobian_points = 0;

 private:
  double scale_, wall_stiffness_, wall_damping_;
  Eigen::MatrixXd J_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

/// Torques that make the motion non-trivial, held per 0.1 s advance.
void set_torques(PendulumChain& system, long advance) {
  for (int i = 0; i < PendulumChain::kPendulums; ++i) system.u[i] = 3.0 * std::sin(0.7 * advance + i);
}

Eigen::VectorXd start() {
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(2 * PendulumChain::kPendulums);
  for (int i = 0; i < PendulumChain::kPendulums; ++i) x0[i] = 0.3 * std::cos(i);
  return x0;
}

/// The state after 1 s in advances of 0.1 s.
Eigen::VectorXd run(PendulumChain& system, const Settings& settings) {
  Integrator integrator(system, settings, 0.0, start());
  for (long k = 1; k <= 10; ++k) {
    set_torques(system, k);
    const AdvanceResult result = integrator.advance(0.1 * static_cast<double>(k));
    if (!result.ok()) {
      ADD_FAILURE() << result.message;
      break;
    }
  }
  return integrator.state();
}

/// Steps of at most h that are never rejected: a tolerance no step can miss.
Settings steps_of(double h) {
  Settings settings = settings_for(Method::ros34pw2);
  settings.relative_tolerance = 0.5;
  settings.absolute_tolerance = 1e6;
  settings.max_step = h;
  return settings;
}

/// The same with the switching method.
Settings switching_steps_of(double h) {
  Settings settings = steps_of(h);
  settings.method = Method::ck45_ros34pw2;
  return settings;
}

Eigen::VectorXd reference() {
  PendulumChain system;
  return run(system, settings_for(Method::rk4, 1e-8, 1e-5));
}

class WMethodOrder : public ::testing::TestWithParam<double> {};

// Halving the step divides the error by 8 with any W: the order conditions of a W-method hold
// for every matrix in place of the Jacobian.
TEST_P(WMethodOrder, IsThreeForAnyApproximateJacobian) {
  const Eigen::VectorXd exact = reference();
  double errors[2];
  int i = 0;
  for (double h : {0.01, 0.005}) {
    PendulumsWithSolves system(GetParam());
    errors[i++] = (run(system, steps_of(h)) - exact).cwiseAbs().maxCoeff();
    EXPECT_GT(system.jacobian_points, 0);
  }
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 3.0, 0.25) << errors[0] << " " << errors[1];
}

INSTANTIATE_TEST_SUITE_P(Scales, WMethodOrder, ::testing::Values(1.0, 0.5, 0.0),
                         [](const ::testing::TestParamInfo<double>& info) {
                           return info.param == 1.0 ? std::string("exact") : info.param == 0.0 ? std::string("none")
                                                                                               : std::string("half");
                         });

// Without the system's solves the stepper builds W by finite differences and factors it
// densely: the same method, so the same solution to within the differences' roundoff.
TEST(Rosenbrock, DenseFallbackAgreesWithTheSystemsOwnSolves) {
  PendulumChain plain;
  PendulumsWithSolves with_solves(1.0);
  const Settings settings = settings_for(Method::ros34pw2, 1e-8);
  const Eigen::VectorXd a = run(plain, settings);
  const Eigen::VectorXd b = run(with_solves, settings);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((a - reference()).cwiseAbs().maxCoeff(), 1e-6);
}

// Stiff walls (1e8 /s^2; at rest 2e-6 rad deep, where their damping has faded in to 2e3 /s:
// modes near -1e3 +- 1e4 i /s) that the chain is pushed into and held in. Resting there, with
// the walls in W the steps are as long as the 1 ms advances; with W = 0 the method is explicit
// and its stability limit (about 2.5e-4 s) sets the steps, for the same answer.
TEST(Rosenbrock, StiffnessInWLetsTheStepsGrow) {
  auto pushed = [](double scale, long& resting_steps) {
    PendulumsWithSolves system(scale, 1e8, 1e6);
    Integrator integrator(system, settings_for(Method::ros34pw2, 1e-6), 0.0, start());
    system.u.fill(200.0);  // into the walls at +0.5 rad within 0.05 s, held there
    resting_steps = 0;
    for (long k = 1; k <= 300; ++k) {
      const AdvanceResult result = integrator.advance(1e-3 * static_cast<double>(k));
      if (!result.ok()) {
        ADD_FAILURE() << result.message;
        break;
      }
      if (k > 150) resting_steps += result.steps;
    }
    return Eigen::VectorXd(integrator.state());
  };
  long with_walls = 0, without = 0;
  const Eigen::VectorXd a = pushed(1.0, with_walls);
  const Eigen::VectorXd b = pushed(0.0, without);
  // The same answer to the accuracy asked (global errors of a few tens of tolerances, built up
  // over the ~2000 steps through the impacts).
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 5e-5);
  EXPECT_GT(a[0], 0.5);  // in the wall
  EXPECT_EQ(with_walls, 150);
  EXPECT_GT(without, 4 * with_walls);
}

// The controller's proposal is carried from one advance to the next: in smooth motion an
// advance of 1 ms takes one step once the step has grown, whatever the inputs do.
TEST(Rosenbrock, CarriesTheStepAcrossCommunicationPoints) {
  PendulumsWithSolves system(1.0);
  Integrator integrator(system, settings_for(Method::ros34pw2, 1e-6), 0.0, start());
  for (long k = 1; k <= 20; ++k) ASSERT_TRUE(integrator.advance(1e-3 * static_cast<double>(k)).ok());
  const long steps_before = integrator.statistics().steps;
  for (long k = 21; k <= 120; ++k) {
    set_torques(system, k);
    ASSERT_TRUE(integrator.advance(1e-3 * static_cast<double>(k)).ok());
  }
  EXPECT_EQ(integrator.statistics().steps - steps_before, 100);
  EXPECT_GE(integrator.step_hint(), 1e-3);
}

}  // namespace
}  // namespace lwr::integrator

namespace lwr::integrator {
namespace {

// Where nothing is stiff the switching method is Cash-Karp's: order 5 (the 5th-order solution
// is propagated), and never an implicit step.
TEST(Switching, IsTheExplicitMethodOfOrderFiveWhereNothingIsStiff) {
  const Eigen::VectorXd exact = reference();
  double errors[2];
  int i = 0;
  for (double h : {0.02, 0.01}) {
    PendulumsWithSolves system(1.0);
    Integrator integrator(system, switching_steps_of(h), 0.0, start());
    for (long k = 1; k <= 10; ++k) {
      set_torques(system, k);
      ASSERT_TRUE(integrator.advance(0.1 * static_cast<double>(k)).ok());
    }
    errors[i++] = (integrator.state() - exact).cwiseAbs().maxCoeff();
    EXPECT_EQ(integrator.statistics().stiff_steps, 0);
    EXPECT_EQ(system.jacobian_points, 0);
  }
  EXPECT_NEAR(std::log2(errors[0] / errors[1]), 5.0, 0.4) << errors[0] << " " << errors[1];
}

struct WallRun {
  Eigen::VectorXd x;
  Statistics statistics;
  long resting_steps = 0;
};

/// The chain pushed into stiff walls (as in StiffnessInWLetsTheStepsGrow) with `system`.
WallRun into_the_walls(PendulumChain& system, Method method) {
  Integrator integrator(system, settings_for(method, 1e-6), 0.0, start());
  system.u.fill(200.0);
  WallRun run;
  for (long k = 1; k <= 300; ++k) {
    const AdvanceResult result = integrator.advance(1e-3 * static_cast<double>(k));
    if (!result.ok()) {
      ADD_FAILURE() << result.message;
      break;
    }
    if (k > 150) run.resting_steps += result.steps;
  }
  run.x = integrator.state();
  run.statistics = integrator.statistics();
  return run;
}

// On the way to the walls the steps are explicit; resting in them, implicit and as long as
// the advances, as the Rosenbrock method alone takes them; the answers agree.
TEST(Switching, GoesImplicitWhereTheStiffPartHoldsTheExplicitStepDown) {
  PendulumsWithSolves a(1.0, 1e8, 1e6), b(1.0, 1e8, 1e6);
  const WallRun switching = into_the_walls(a, Method::ck45_ros34pw2);
  const WallRun rosenbrock = into_the_walls(b, Method::ros34pw2);
  EXPECT_EQ(switching.resting_steps, 150);
  EXPECT_GT(switching.statistics.stiff_steps, 150);
  EXPECT_LT(switching.statistics.stiff_steps, switching.statistics.steps);  // the free part explicit
  EXPECT_LT((switching.x - rosenbrock.x).cwiseAbs().maxCoeff(), 5e-5);
}

// A system that gives no rate: the explicit stages' estimate finds the stiffness, and the
// dense fallback of W solves it.
TEST(Switching, FindsTheStiffnessFromTheStagesWhenTheSystemGivesNoRate) {
  PendulumChain plain(1e8, 1e6);
  PendulumsWithSolves with_rate(1.0, 1e8, 1e6);
  const WallRun estimated = into_the_walls(plain, Method::ck45_ros34pw2);
  const WallRun given = into_the_walls(with_rate, Method::ck45_ros34pw2);
  EXPECT_GT(estimated.statistics.stiff_steps, 100);
  // Resting: at most a few explicit retries every 20 implicit steps.
  EXPECT_LT(estimated.resting_steps, 2 * 150);
  EXPECT_LT((estimated.x - given.x).cwiseAbs().maxCoeff(), 5e-5);
}

// The phase is part of the state: a snapshot taken in the implicit phase continues exactly.
TEST(Switching, ASnapshotInTheImplicitPhaseContinuesBitForBit) {
  PendulumsWithSolves system(1.0, 1e8, 1e6);
  Integrator original(system, settings_for(Method::ck45_ros34pw2, 1e-6), 0.0, start());
  system.u.fill(200.0);
  for (long k = 1; k <= 200; ++k) ASSERT_TRUE(original.advance(1e-3 * static_cast<double>(k)).ok());
  const Snapshot snapshot = original.save();
  ASSERT_EQ(snapshot.phase, 1);
  PendulumsWithSolves copy_system(1.0, 1e8, 1e6);
  copy_system.u.fill(200.0);
  Integrator copy(copy_system, settings_for(Method::ck45_ros34pw2, 1e-6), 0.0, start());
  ASSERT_EQ(copy.restore(snapshot), "");
  for (long k = 201; k <= 260; ++k) {
    ASSERT_TRUE(original.advance(1e-3 * static_cast<double>(k)).ok());
    ASSERT_TRUE(copy.advance(1e-3 * static_cast<double>(k)).ok());
    ASSERT_EQ(original.state(), copy.state()) << k;
  }
  Snapshot wrong = snapshot;
  wrong.phase = 2;
  EXPECT_NE(copy.restore(wrong), "");
}

}  // namespace
}  // namespace lwr::integrator
