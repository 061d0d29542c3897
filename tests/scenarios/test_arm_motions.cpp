// Scenarios arm_motion{1,2}_{cvode,rk4} (report 6.1): the arm's two open-loop torque
// motions with CVODE BDF (relative tolerance 1e-8) and with classical RK4 (0.1 ms steps).
//
// What can be compared: the unactuated joints of the arm make it a chaotic multiple pendulum
// once it hits a joint-limit wall (a 1e4 N.m/rad spring that throws the links back within
// milliseconds). Until then the motion is smooth and both solvers must give the same
// trajectory; after it, CVODE at 1e-6 and at 1e-8 drift apart as fast as CVODE and RK4 do,
// so differences there are sensitivity, not solver error. So the test compares the runs up to
// the first wall contact, with a bound of 1e-3 rad/s: CVODE's own error at its default
// tolerance 1e-6 over that interval (2e-3 and 9e-4 rad/s against 1e-8, measured), while RK4
// and CVODE at 1e-8 agree to 2e-4 and 8e-5. It also checks that both runs stay finite to the
// end (the default steps are stable), and that they see the first wall contact at the same time.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_run.hpp"

namespace lwr::scenarios {
namespace {

void compare_solvers(const std::string& motion) {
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
  // The torques did what they should: motion 1 drives joint 1 on [0, 1) s, motion 2 joint 2.
  const std::string driven = motion == "arm_motion1" ? "arm.qd[1]" : "arm.qd[2]";
  EXPECT_GT(std::abs(cvode[driven][wall - 1]), 1.0);
}

TEST(ArmMotions, Motion1CvodeAndRk4AgreeUntilTheFirstWall) { compare_solvers("arm_motion1"); }

TEST(ArmMotions, Motion2CvodeAndRk4AgreeUntilTheFirstWall) { compare_solvers("arm_motion2"); }

}  // namespace
}  // namespace lwr::scenarios
