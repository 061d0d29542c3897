// Scenarios arm_motion{1,2}_{cvode,rk4} (report 6.1): the arm's two open-loop torque
// motions with CVODE BDF (relative tolerance 1e-8, the reference) and with classical RK4
// (0.05 ms steps), both at 1 ms communication steps, with the benchmark's viscous joint
// friction (1 N.m.s/rad) and joint-limit walls (1e4 N.m/rad, 10 N.m.s/rad).
//
// Until a joint first reaches a limit the motion is smooth and the two must give the same
// trajectory: the bound 1e-3 rad/s is the error of CVODE itself at its default tolerance 1e-6
// over that interval (1.1e-4 and 1.3e-3 rad/s against 1e-8 in motions 1 and 2, measured);
// RK4 agrees with the reference to 1.6e-5 and 8.3e-5. A wall contact switches its damper on
// and off within milliseconds, where a fixed-step method is only first-order accurate, and
// later differences grow from there. Over the whole 5 s the test bounds |q_RK4 - q_CVODE| by
// the measured worst case with a factor of two: 0.15 rad in motion 1 (0.066 measured; its
// link 7, 4e-4 kg.m2 under 50 N.m, hits its walls at up to 50 rad/s; CVODE at 1e-6 is 0.025
// off), 3e-3 rad in motion 2 (1.5e-3; CVODE at 1e-6: 2.7e-3). RK4 at the report's 1 ms step
// is 9.6e-3 rad off in motion 2 and is stopped by the arm FMU's step check in motion 1. Both
// runs must reach 5 s with finite values: the default steps are stable.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_run.hpp"

namespace lwr::scenarios {
namespace {

void compare_solvers(const std::string& motion, double whole_run_bound) {
  const Result cvode = run_scenario(motion + "_cvode");
  const Result rk4 = run_scenario(motion + "_rk4");
  ASSERT_EQ(cvode.rows(), 5001u);
  ASSERT_EQ(rk4.rows(), 5001u);
  EXPECT_DOUBLE_EQ(cvode["time"].back(), 5.0);
  for (const Result* r : {&cvode, &rk4})
    for (int j = 1; j <= 7; ++j)
      for (double x : (*r)["arm.qd[" + std::to_string(j) + "]"]) ASSERT_TRUE(std::isfinite(x));

  const auto first_wall = [](const Result& r) {
    const auto& wall = r["arm.wall_energy"];
    for (std::size_t i = 0; i < r.rows(); ++i)
      if (wall[i] > 0.0) return i;
    return r.rows();
  };
  const std::size_t wall = first_wall(cvode);
  ASSERT_LT(wall, cvode.rows()) << "no joint reaches a limit";
  EXPECT_NEAR(static_cast<double>(first_wall(rk4)), static_cast<double>(wall), 1.0);  // the same 1 ms step
  ASSERT_GT(wall, 50u) << "the comparison interval is too short to mean anything";

  double worst_qd = 0.0, worst_q = 0.0;
  for (std::size_t i = 0; i < wall; ++i)
    for (int j = 1; j <= 7; ++j) {
      const std::string q = "arm.q[" + std::to_string(j) + "]", qd = "arm.qd[" + std::to_string(j) + "]";
      worst_qd = std::max(worst_qd, std::abs(cvode[qd][i] - rk4[qd][i]));
      worst_q = std::max(worst_q, std::abs(cvode[q][i] - rk4[q][i]));
    }
  EXPECT_LT(worst_qd, 1e-3) << "up to t = " << cvode["time"][wall];
  EXPECT_LT(worst_q, 1e-4) << "up to t = " << cvode["time"][wall];
  double worst_q_run = 0.0;
  for (std::size_t i = 0; i < cvode.rows(); ++i)
    for (int j = 1; j <= 7; ++j) {
      const std::string q = "arm.q[" + std::to_string(j) + "]";
      worst_q_run = std::max(worst_q_run, std::abs(cvode[q][i] - rk4[q][i]));
    }
  EXPECT_LT(worst_q_run, whole_run_bound);
  // The torques did what they should: motion 1 drives joint 1 on [0, 1) s, motion 2 joint 2.
  const std::string driven = motion == "arm_motion1" ? "arm.qd[1]" : "arm.qd[2]";
  EXPECT_GT(std::abs(cvode[driven][wall - 1]), 1.0);
}

TEST(ArmMotions, Motion1CvodeAndRk4Agree) { compare_solvers("arm_motion1", 0.15); }

TEST(ArmMotions, Motion2CvodeAndRk4Agree) { compare_solvers("arm_motion2", 3e-3); }

}  // namespace
}  // namespace lwr::scenarios
