// Scenario arm_on_table: the arm falls onto the table and comes to rest on it.
//
// As shipped it runs adaptive: the master chooses the steps from the energy residual of the
// seven link bonds (at most the 2 ms output interval), and the arm integrates the contact law
// along its steps from the ContactWorld's contact slots. Issue 13's figures are checked here
// against a reference run of the same system at a fixed 1e-5 s step (the Gauss-Seidel
// algorithm, rows at the same 2 ms):
// - the total energy (the arm's plus the contacts' elastic energy) never rises by more than
//   10 mJ above its lowest value so far (with no torque nothing supplies power; the coupling is
//   what could);
// - the deepest penetration is within 10 % of the reference's;
// - the joint angles are within 2e-3 rad of the reference's up to t = 0.6 s (through the first
//   impact) and within 0.01 rad at 5 s (the pose the arm comes to rest in);
// - it takes at most 10,000 steps, as its summary line says (a fixed step that holds the
//   contact force over each step needs 1e-4 s, 50,000 steps).
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "scenario_run.hpp"

namespace lwr::scenarios {
namespace {

std::string link(int k, const char* part, int i) {
  return "arm.link[" + std::to_string(k) + "]." + part + "[" + std::to_string(i) + "]";
}

double largest_rise(const Result& r) {
  double lowest = INFINITY, rise = 0.0;
  for (std::size_t i = 0; i < r.rows(); ++i) {
    const double E = r["arm.total_energy"][i] + r["contact.elastic_energy"][i];
    rise = std::max(rise, E - lowest);
    lowest = std::min(lowest, E);
  }
  return rise;
}

double deepest(const Result& r) {
  double d = 0.0;
  for (double x : r["contact.max_penetration"]) d = std::max(d, x);
  return d;
}

/// Largest joint-angle difference of rows with time <= until.
double joint_difference(const Result& a, const Result& b, double until) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.rows() && i < b.rows() && a["time"][i] <= until + 1e-9; ++i)
    for (int j = 1; j <= 7; ++j) {
      const std::string q = "arm.q[" + std::to_string(j) + "]";
      worst = std::max(worst, std::abs(a[q][i] - b[q][i]));
    }
  return worst;
}

TEST(ArmOnTable, FallsOntoTheTableAndComesToRest) {
  const Result r = run_scenario("arm_on_table");
  const auto& t = r["time"];
  ASSERT_DOUBLE_EQ(t.back(), 5.0);
  ASSERT_NEAR(t[1] - t[0], 2e-3, 1e-15);  // rows at the annotation's output interval

  // It falls freely first: no contact (no self-contact at the start pose either) until the
  // table is reached after about half a second.
  std::size_t first = 0;
  while (first < r.rows() && r["contact.contacts"][first] == 0) ++first;
  ASSERT_LT(first, r.rows()) << "the arm never touches anything";
  EXPECT_GT(t[first], 0.4);
  EXPECT_LT(t[first], 0.6);

  EXPECT_LT(deepest(r), 3e-3);
  EXPECT_GT(deepest(r), 1e-4);  // and it did hit something
  EXPECT_LE(largest_rise(r), 10e-3);
  const double E0 = r["arm.total_energy"][0], E_end = r["arm.total_energy"].back();
  EXPECT_LT(E_end, E0 - 10.0);  // the fall's energy went into friction and damping

  // At rest on the table: no joint moves, the table carries part of the arm's weight.
  const std::size_t half_second = r.row_at(4.5);
  for (int j = 1; j <= 7; ++j) {
    const auto& q = r["arm.q[" + std::to_string(j) + "]"];
    EXPECT_LT(std::abs(r["arm.qd[" + std::to_string(j) + "]"].back()), 0.01) << "joint " << j;
    EXPECT_LT(std::abs(q.back() - q[half_second]), 1e-3) << "joint " << j;
  }
  EXPECT_GT(r["contact.contacts"].back(), 0.0);
  EXPECT_GT(r["contact.total_normal_force"].back(), 50.0);
  // The hand lies on the table top (z = 0.30 m) rather than below it or on the floor.
  EXPECT_GT(r[link(7, "p", 3)].back(), 0.30);
  EXPECT_LT(r[link(7, "p", 3)].back(), 0.45);

  // The steps, from the summary line.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.master_output, m, std::regex(R"(lwr-cosim: (\d+) steps \((\d+) rejected\))")))
      << r.master_output;
  EXPECT_LE(std::stol(m[1]), 10000) << r.master_output;
}

TEST(ArmOnTable, AgreesWithAFixedStepOf10Microseconds) {
  const Result adaptive = run_scenario("arm_on_table", "", "adaptive");
  const Result reference =
      run_scenario("arm_on_table", "--algorithm gauss-seidel --step-size 1e-5 --output-interval 2e-3", "reference");
  ASSERT_EQ(adaptive.rows(), reference.rows());
  EXPECT_LE(largest_rise(reference), 10e-3);
  EXPECT_NEAR(deepest(adaptive), deepest(reference), 0.1 * deepest(reference));
  EXPECT_LT(joint_difference(adaptive, reference, 0.6), 2e-3);
  EXPECT_LT(joint_difference(adaptive, reference, 5.0), 0.01);
  // The angles at rest, the last row, alone.
  double at_rest = 0.0;
  for (int j = 1; j <= 7; ++j) {
    const std::string q = "arm.q[" + std::to_string(j) + "]";
    at_rest = std::max(at_rest, std::abs(adaptive[q].back() - reference[q].back()));
  }
  EXPECT_LT(at_rest, 0.01);
}

}  // namespace
}  // namespace lwr::scenarios
