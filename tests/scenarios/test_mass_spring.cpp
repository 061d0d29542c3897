// Scenario mass_spring (report 5.1): the mass-spring-damper under a constant 1 N, against the
// analytic solution of x'' + x' + x = 1 from rest.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_run.hpp"

namespace lwr::scenarios {
namespace {

TEST(MassSpring, FollowsTheAnalyticSolution) {
  const Result r = run_scenario("mass_spring");
  const auto& t = r["time"];
  ASSERT_EQ(r.rows(), 10001u);
  EXPECT_DOUBLE_EQ(t.back(), 10.0);
  // I = C = R = 1: damping ratio 1/2, damped frequency w = sqrt(3)/2.
  const double w = std::sqrt(3.0) / 2.0;
  double worst_x = 0.0, worst_v = 0.0;
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const double e = std::exp(-t[i] / 2.0);
    const double x = 1.0 - e * (std::cos(w * t[i]) + std::sin(w * t[i]) / std::sqrt(3.0));
    const double v = e * std::sin(w * t[i]) / w;  // dx/dt
    worst_x = std::max(worst_x, std::abs(r["msd.x"][i] - x));
    worst_v = std::max(worst_v, std::abs(r["msd.v"][i] - v));
  }
  // The bound. The FMU steps exactly for a held force, so the error is rounding
  // (about 1e-14 m); a wrong parameter or an input off by one step would be far above it.
  EXPECT_LT(worst_x, 1e-6);
  EXPECT_LT(worst_v, 1e-6);
  // It settles where the spring holds the force: x = C F = 1 m.
  EXPECT_NEAR(r["msd.x"].back(), 1.0, 0.01);
}

}  // namespace
}  // namespace lwr::scenarios
