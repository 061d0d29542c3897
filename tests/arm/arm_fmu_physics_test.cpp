// The arm's physics through the FMI interface: energy conservation, solver agreement on the
// report's motions, coming to rest against gravity, and the report's two motions with the true
// inertias at 1 ms communication steps.
#include <gtest/gtest.h>

#include <cmath>

#include "arm_runner.hpp"

namespace lwr::arm::testing {
namespace {

bool finite(const Trajectory& r) {
  for (const auto& q : r.q)
    for (double v : q)
      if (!std::isfinite(v)) return false;
  for (const auto& qd : r.qd)
    for (double v : qd)
      if (!std::isfinite(v)) return false;
  return true;
}

TEST(ArmPhysics, EnergyIsConservedWithoutFrictionAndLimits) {
  // Free swing under gravity from a bent, moving start: nothing adds or removes energy, so
  // kinetic + potential stays at its start value to the integration tolerance.
  FmuInstance arm(arm_binary(), arm_description().guid, arm_resource_uri());
  RunSettings s;
  s.limits = false;
  s.relative_tolerance = 1e-8;
  s.q0 = {0.3, 1.2, -0.4, -0.9, 0.5, 1.0, 0.2};
  s.qd0 = {0.5, -0.3, 0.8, 0.2, -1.0, 0.6, 2.0};
  configure(arm, s);
  const auto& md = arm_description();
  for (int j = 1; j <= 7; ++j) ASSERT_EQ(arm.set_real(md.vr("damping[" + std::to_string(j) + "]"), 0.0), fmi2OK);
  const double e0 = arm.real(md.vr("total_energy"));
  double worst = 0.0, ke_max = 0.0;
  for (int n = 0; n < 10000; ++n) {
    ASSERT_EQ(arm.do_step(n * 1e-3, 1e-3), fmi2OK) << arm.log_text();
    worst = std::max(worst, std::abs(arm.real(md.vr("total_energy")) - e0));
    ke_max = std::max(ke_max, arm.real(md.vr("kinetic_energy")));
    EXPECT_EQ(arm.real(md.vr("power_friction")), 0.0);
  }
  std::cout << "energy: start " << e0 << " J, largest kinetic " << ke_max << " J, largest drift " << worst << " J\n";
  EXPECT_GT(ke_max, 10.0);  // the arm really swings
  // 1e-8 relative per step on states of O(1) over 1e4 steps: a drift below 1e-5 of the
  // energy that sloshes between kinetic and potential.
  EXPECT_LT(worst, 1e-5 * ke_max);
}

TEST(ArmPhysics, CvodeAndSmallStepRk4AgreeOnMotion2) {
  // Horizon 0.45 s: up to the first wall contact (joint 2 reaches its limit at about 0.5 s).
  // There the damper of the wall switches on and the right-hand side has a kink, across which
  // a fixed-step method is only first-order accurate: RK4 at 10 us and at 5 us then differ by
  // 3e-5 rad after 1 s, so no fixed step resolves the contact to 1e-6. Before it, RK4 at 10 us
  // and ERK at rtol 1e-12 agree to 1e-9 rad. CVODE needs its absolute tolerance tightened with
  // the relative one: with atol 1e-8 it ends 2e-6 rad away even at rtol 1e-10.
  RunSettings cvode;
  cvode.solver = Solver::cvode_bdf;
  cvode.relative_tolerance = 1e-10;
  cvode.absolute_tolerance = 1e-12;
  cvode.stop = 0.45;
  RunSettings rk4 = cvode;
  rk4.solver = Solver::rk4;
  rk4.fixed_step = 1e-5;
  const Trajectory a = run(motion2(), cvode, 1000);
  const Trajectory b = run(motion2(), rk4, 1000);
  ASSERT_EQ(a.status, fmi2OK) << a.log;
  ASSERT_EQ(b.status, fmi2OK) << b.log;
  const double diff = max_abs_difference(a.final_q(), b.final_q());
  std::cout << "CVODE vs RK4 after 0.45 s of motion 2: " << diff << " rad\n";
  EXPECT_LT(diff, 1e-6);
}

TEST(ArmPhysics, ReleasedHorizontalTheArmComesToRestWithinItsLimits) {
  RunSettings s;
  s.q0[1] = M_PI / 2;  // joint 2 at 90 deg: the arm sticks out horizontally
  s.stop = 20.0;
  s.benchmark_friction = false;  // the FMU's default friction (with a Stribeck peak) ...
  s.robot_description = "";      // ... and its default description, the identified one
  const Trajectory r = run([](double) { return JointVector{}; }, s, 100);
  ASSERT_EQ(r.status, fmi2OK) << r.log;
  const double limit = 2.0943951023931953;  // joint 2: +-120 deg
  double worst_overshoot = 0.0;
  for (const auto& q : r.q) worst_overshoot = std::max(worst_overshoot, std::abs(q[1]) - limit);
  std::cout << "released: largest joint-2 overshoot " << worst_overshoot << " rad, final q2 " << r.final_q()[1]
            << ", final qd";
  for (double v : r.qd.back()) std::cout << " " << v;
  std::cout << "\n";
  EXPECT_LT(worst_overshoot, 0.005);  // a few milliradians into the 1e4 N.m/rad wall
  // At rest: joint 2 on its wall; the others hold still but for the creep that regularised
  // Coulomb friction allows under a load below its level (rate = load / (coulomb / scale)).
  EXPECT_LT(std::abs(r.qd.back()[1]), 1e-6);
  for (double v : r.qd.back()) EXPECT_LT(std::abs(v), 1e-2);
  EXPECT_GT(r.final_q()[1], 1.5);  // it fell forward, onto its wall
}

struct MotionCase {
  const char* name;
  TorqueProfile torque;
};

class ReportMotions : public ::testing::TestWithParam<int> {};

const MotionCase& motion_case(int i) {
  static const MotionCase cases[] = {{"motion1", motion1}, {"motion2", motion2()}};
  return cases[i];
}

TEST_P(ReportMotions, DefaultSolverAndCvodeBdfRunWithoutDiscard) {
  const MotionCase& m = motion_case(GetParam());
  RunSettings defaults;
  defaults.benchmark_friction = false;
  defaults.robot_description = "";
  RunSettings bdf = defaults;
  bdf.solver = Solver::cvode_bdf;
  for (const RunSettings& s : {defaults, bdf}) {
    const Trajectory r = run(m.torque, s, 100);
    EXPECT_EQ(r.status, fmi2OK) << m.name << "\n" << r.log;
    EXPECT_DOUBLE_EQ(r.t_end, 5.0) << m.name;
    EXPECT_TRUE(finite(r)) << m.name;
  }
}

TEST_P(ReportMotions, Rk4AtOneMillisecondAgreesOrDiscardsCleanly) {
  const MotionCase& m = motion_case(GetParam());
  RunSettings rk4;
  rk4.solver = Solver::rk4;
  rk4.fixed_step = 1e-3;
  const Trajectory r = run(m.torque, rk4, 100);
  EXPECT_TRUE(finite(r)) << m.name;
  if (r.status == fmi2OK) {
    RunSettings reference;
    reference.solver = Solver::arkode_erk;
    reference.relative_tolerance = 1e-8;
    const Trajectory ref = run(m.torque, reference, 100);
    ASSERT_EQ(ref.status, fmi2OK);
    const double diff = max_abs_difference(r.final_q(), ref.final_q());
    std::cout << m.name << ": RK4 at 1 ms ends " << diff << " rad from the adaptive reference\n";
    // "Agree" to a degree (the scale on which the report compared its figures): RK4 at 1 ms is
    // only first-order accurate across each wall contact, where the damper switches on.
    EXPECT_LT(diff, M_PI / 180) << m.name;
  } else {
    EXPECT_EQ(r.status, fmi2Discard) << m.name << "\n" << r.log;
    EXPECT_NE(r.log.find("too long for joint"), std::string::npos) << r.log;
    std::cout << m.name << ": RK4 at 1 ms discards at t = " << r.t_end << " s\n";
  }
}

INSTANTIATE_TEST_SUITE_P(Motions, ReportMotions, ::testing::Values(0, 1),
                         [](const auto& info) { return std::string(motion_case(info.param).name); });

}  // namespace
}  // namespace lwr::arm::testing
