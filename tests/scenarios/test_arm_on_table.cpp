// Scenario arm_on_table: the arm falls onto the table and comes to rest on it.
//
// Energy. With no joint torque, the arm's energy (kinetic, gravitational, joint-limit
// springs) plus the contacts' elastic energy can only fall: joint friction, contact damping
// and friction dissipate, nothing supplies power. In the co-simulation one effect can raise
// it: in the step in which a shape first reaches the table it moves in without any contact
// force (the force is the one of the step's start), and the elastic energy k d^(n+1) / (n+1)
// of that unopposed depth d <= v h appears from nothing. The test bounds the rise of the
// energy above its lowest value so far by that amount for the fastest surface point of the
// run (CoM speed plus 0.2 m, the reach of the links' shapes from their CoM, times the angular
// speed). At h = 1e-4 s it is 2.3 mJ against a bound of about 0.1 J; at 5e-4 s it is 3 J.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_run.hpp"

namespace lwr::scenarios {
namespace {

std::string link(int k, const char* part, int i) {
  return "arm.link[" + std::to_string(k) + "]." + part + "[" + std::to_string(i) + "]";
}

TEST(ArmOnTable, FallsOntoTheTableAndComesToRest) {
  const Result r = run_scenario("arm_on_table");
  const auto& t = r["time"];
  ASSERT_DOUBLE_EQ(t.back(), 5.0);
  const double h = t[1] - t[0];

  // It falls freely first: no contact (no self-contact at the start pose either) until the
  // table is reached after about half a second.
  std::size_t first = 0;
  while (first < r.rows() && r["contact.contacts"][first] == 0) ++first;
  ASSERT_LT(first, r.rows()) << "the arm never touches anything";
  EXPECT_GT(t[first], 0.4);
  EXPECT_LT(t[first], 0.6);

  // Penetration: a few millimetres at most (1.6 mm at the impact).
  double deepest = 0.0;
  for (double d : r["contact.max_penetration"]) deepest = std::max(deepest, d);
  EXPECT_LT(deepest, 3e-3);
  EXPECT_GT(deepest, 1e-4);  // and it did hit something

  // Energy never grows (beyond the first-step penetration bound above).
  constexpr double k = 1e8, n = 1.5;  // the contact law of arm_on_table.ssd
  double fastest = 0.0;
  for (std::size_t i = 0; i < r.rows(); ++i)
    for (int l = 1; l <= 7; ++l) {
      double v2 = 0.0, w2 = 0.0;
      for (int a = 1; a <= 3; ++a) {
        v2 += std::pow(r[link(l, "v", a)][i], 2);
        w2 += std::pow(r[link(l, "w", a)][i], 2);
      }
      fastest = std::max(fastest, std::sqrt(v2) + 0.2 * std::sqrt(w2));
    }
  const double bound = k * std::pow(fastest * h, n + 1.0) / (n + 1.0);
  double lowest = INFINITY, rise = 0.0, rise_time = 0.0;
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const double E = r["arm.total_energy"][i] + r["contact.elastic_energy"][i];
    if (E - lowest > rise) {
      rise = E - lowest;
      rise_time = t[i];
    }
    lowest = std::min(lowest, E);
  }
  EXPECT_LT(rise, bound) << "the energy rose by " << rise << " J at t = " << rise_time << " s";
  const double E0 = r["arm.total_energy"][0], E_end = r["arm.total_energy"].back();
  EXPECT_LT(E_end, E0 - 10.0);  // the fall's energy went into friction and damping

  // At rest on the table: no joint moves, the table carries part of the arm's weight.
  const std::size_t half_second = static_cast<std::size_t>(std::lround(0.5 / h));
  for (int j = 1; j <= 7; ++j) {
    const auto& q = r["arm.q[" + std::to_string(j) + "]"];
    EXPECT_LT(std::abs(r["arm.qd[" + std::to_string(j) + "]"].back()), 0.01) << "joint " << j;
    EXPECT_LT(std::abs(q.back() - q[r.rows() - 1 - half_second]), 1e-3) << "joint " << j;
  }
  EXPECT_GT(r["contact.contacts"].back(), 0.0);
  EXPECT_GT(r["contact.total_normal_force"].back(), 50.0);
  // The hand lies on the table top (z = 0.30 m) rather than below it or on the floor.
  EXPECT_GT(r[link(7, "p", 3)].back(), 0.30);
  EXPECT_LT(r[link(7, "p", 3)].back(), 0.45);
}

}  // namespace
}  // namespace lwr::scenarios
