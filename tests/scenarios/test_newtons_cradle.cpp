// Scenario newtons_cradle (report 5.2.3): two 1 kg blocks, one on an undamped spring, the
// other free, colliding through the ContactWorld's elastic contact.
//
// The exact outcome. The free block arrives at 1 m/s; the first collision stops it and sends
// the spring block off at 1 m/s; half a spring period later the spring block is back, stops,
// and the free block leaves at -1 m/s. The spring does work during the 22 ms contacts, so the
// exact solution of the continuous system (piecewise linear, integrated to a relative 1e-13)
// differs from this ideal exchange, but only by 1e-9 m/s in the free block's final velocity and
// 4e-5 m/s in the spring block's final swing: the ideal exchange is the reference for the 1 % bar.
//
// The held force (newtons_cradle_held.ssd, the plain interface). Each block holds the contact
// world's force over a communication step while both move, the explicit coupling of every
// co-simulation without iteration. For the relative motion during a collision (reduced mass
// 1/2 kg, contact spring k, w = sqrt(2 k / 1 kg)) a step with the force of its start multiplies
// the energy of that motion by 1 + (w h)^2 / 2 (the determinant of the step's matrix), so a
// collision of duration pi / w gains
//   dE = E_rel (exp(pi w h / 2) - 1),   E_rel = (1/2) (1/2 kg) v_rel^2,
// about 1.1 % of the total at k = 1e4 N/m, h = 1e-4 s. The fixed-step test checks the gain
// against this prediction (within 10 %), so both an unexplained loss and an unexplained gain
// fail. The same error, (k v_rel^2 / 2) h^2 per step, is what the contact bond's energy
// residual measures: under the adaptive algorithm the residual's sum is the gain, and it takes
// a tolerance of 2e-7 J per step (2500 steps per collision) to meet the bar of issue 13, at
// most 0.1 % energy gain per collision and final velocities within 1 % of the exchange.
//
// The contact slots (newtons_cradle.ssd, as shipped). Each block integrates the contact law
// along its step, the other block moving on at its velocity of the step's start; the error
// left is that velocity's change within the step. The scenario meets the bar at its output
// interval of 1 ms (0.007 % per collision), in hardly more steps than rows.
//
// Momentum: the contact forces on the two blocks are equal and opposite at every step, so the
// total momentum changes only by the spring's impulse, which the tests integrate.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "scenario_run.hpp"

namespace lwr::scenarios {
namespace {

struct Collision {
  std::size_t before, after;  ///< the last row without contact before, the first after
};

/// The cradle's energy per row [J]: both blocks' kinetic energy, the spring's (C = 1 m/N) and
/// the contact's elastic energy.
std::vector<double> total_energy(const Result& r) {
  const auto& xs = r["spring_block.x"];
  const auto& vs = r["spring_block.v"];
  const auto& vf = r["free_block.v"];
  const auto& elastic = r["contact.elastic_energy"];
  std::vector<double> e(r.rows());
  for (std::size_t i = 0; i < r.rows(); ++i)
    e[i] = 0.5 * vs[i] * vs[i] + 0.5 * vf[i] * vf[i] + 0.5 * xs[i] * xs[i] + elastic[i];
  return e;
}

std::vector<Collision> collisions_of(const Result& r) {
  const auto& contacts = r["contact.contacts"];
  std::vector<Collision> collisions;
  for (std::size_t i = 1; i < r.rows(); ++i) {
    if (contacts[i] > 0 && contacts[i - 1] == 0) collisions.push_back({i - 1, i});
    if (contacts[i] == 0 && contacts[i - 1] > 0) collisions.back().after = i;
  }
  return collisions;
}

/// Total momentum after minus before the collision, against the spring's impulse
/// -integral x / C dt (C = 1 m/N, trapezoidal over the rows).
void expect_momentum_exchanged(const Result& r, const Collision& c, double tolerance) {
  const auto& t = r["time"];
  const auto& xs = r["spring_block.x"];
  const auto& vs = r["spring_block.v"];
  const auto& vf = r["free_block.v"];
  double spring_impulse = 0.0;
  for (std::size_t i = c.before; i < c.after; ++i) spring_impulse -= 0.5 * (xs[i] + xs[i + 1]) * (t[i + 1] - t[i]);
  const double dp = (vs[c.after] + vf[c.after]) - (vs[c.before] + vf[c.before]);
  EXPECT_NEAR(dp, spring_impulse, tolerance);
}

/// The outcome both runs share: two collisions at the times of the exchange, energy kept
/// exactly between them (the MassSpringDamper steps are exact with no force).
std::vector<Collision> expect_two_collisions(const Result& r, const std::vector<double>& energy) {
  const auto& t = r["time"];
  const std::vector<Collision> collisions = collisions_of(r);
  EXPECT_EQ(collisions.size(), 2u) << "expected exactly two collisions";
  if (collisions.size() != 2) return {};
  // The free block covers the 0.2 m gap at 1 m/s (the contact begins between two rows, up to
  // the rounding of the positions); the spring block returns after pi s.
  EXPECT_LE(t[collisions[0].before], 0.2 + 1e-9);
  EXPECT_GE(t[collisions[0].before + 1], 0.2 - 1e-9);
  EXPECT_NEAR(t[collisions[1].before], 0.2 + M_PI, 0.03);
  for (std::size_t i = collisions[0].after; i < collisions[1].before; ++i)
    EXPECT_NEAR(energy[i], energy[collisions[0].after], 1e-9) << "t = " << t[i];
  return collisions;
}

TEST(NewtonsCradle, FixedStepHeldForceGainsWhatTheZeroOrderHoldPredicts) {
  // The held-force variant as it ships: Gauss-Seidel at 1e-4 s, a row at every step.
  const Result r = run_scenario("newtons_cradle_held");
  const auto& t = r["time"];
  const auto& xs = r["spring_block.x"];
  const auto& vs = r["spring_block.v"];
  const auto& vf = r["free_block.v"];
  const std::vector<double> energy = total_energy(r);
  const std::vector<Collision> collisions = expect_two_collisions(r, energy);
  ASSERT_EQ(collisions.size(), 2u);

  const double h = t[1] - t[0];
  ASSERT_NEAR(h, 1e-4, 1e-12);
  const double w = std::sqrt(2.0 * 1e4 / 1.0);
  for (const Collision& c : collisions) {
    SCOPED_TRACE("collision at t = " + std::to_string(t[c.before]));
    expect_momentum_exchanged(r, c, 1e-6);
    // Energy: the gain the explicit coupling predicts.
    const double v_rel = vf[c.before] - vs[c.before];
    const double predicted = 0.25 * v_rel * v_rel * (std::exp(M_PI * w * h / 2.0) - 1.0);
    const double gain = energy[c.after] - energy[c.before];
    EXPECT_NEAR(gain, predicted, 0.1 * predicted);
  }

  // The outcome: the first collision stops the free block and starts the spring block at
  // 1 m/s; the second sends the free block back at 1 m/s (each up to the 1.1 % energy gain,
  // 0.6 % in speed) and leaves the spring block nearly at rest: what remains of its
  // oscillation is the spring's work during the 22 ms contacts, well under 1 % of the energy.
  EXPECT_NEAR(vf[collisions[0].after], 0.0, 0.01);
  EXPECT_NEAR(vs[collisions[0].after], 1.0, 0.01);
  EXPECT_NEAR(vf.back(), -1.0, 0.015);
  for (std::size_t i = collisions[1].after; i < r.rows(); ++i)
    ASSERT_LT(0.5 * (vs[i] * vs[i] + xs[i] * xs[i]), 0.01 * energy[0]) << "t = " << t[i];
}

/// The numbers of the adaptive algorithm's summary line.
struct Summary {
  long steps = -1;
  double residual_in_all = NAN;  ///< [J]
};

Summary read_summary(const std::string& master_output) {
  static const std::regex line(R"(lwr-cosim: (\d+) steps \(\d+ rejected\).*\(([-+0-9.e]+) J in all\))");
  std::smatch m;
  Summary s;
  if (std::regex_search(master_output, m, line)) {
    s.steps = std::stol(m[1]);
    s.residual_in_all = std::stod(m[2]);
  }
  return s;
}

/// The bar of issue 13 on an adaptive run with rows every 1 ms: momentum exchanged, at most
/// 0.1 % energy change per collision, the exchange within 1 %. Returns the energy change of
/// both collisions [J].
double expect_the_bar(const Result& r) {
  const auto& t = r["time"];
  const auto& xs = r["spring_block.x"];
  const auto& vs = r["spring_block.v"];
  const auto& vf = r["free_block.v"];
  EXPECT_NEAR(t[1] - t[0], 1e-3, 1e-12) << "rows at the output interval";
  const std::vector<double> energy = total_energy(r);
  const std::vector<Collision> collisions = expect_two_collisions(r, energy);
  if (collisions.size() != 2) return NAN;
  double change_in_all = 0.0;
  for (const Collision& c : collisions) {
    SCOPED_TRACE("collision at t = " + std::to_string(t[c.before]));
    // The rows are 1 ms apart here: the trapezoidal spring impulse is good to about 1e-7 N.s.
    expect_momentum_exchanged(r, c, 1e-6);
    const double change = energy[c.after] - energy[c.before];
    EXPECT_LE(std::abs(change), 1e-3 * energy[c.before]);
    change_in_all += change;
  }
  // The exchange, within 1 %: the spring block leaves at 1 m/s, the free block stops; then the
  // free block leaves at -1 m/s and the spring block is at rest (its oscillation's amplitude
  // sqrt(x^2 + v^2) with C = I = 1, in m/s).
  EXPECT_NEAR(vs[collisions[0].after], 1.0, 0.01);
  EXPECT_NEAR(vf[collisions[0].after], 0.0, 0.01);
  EXPECT_NEAR(vf.back(), -1.0, 0.01);
  EXPECT_LT(std::hypot(vs.back(), xs.back()), 0.01);
  return change_in_all;
}

TEST(NewtonsCradle, AdaptiveHeldForceMeetsTheBarOnlyAtATinyTolerance) {
  const Result r = run_scenario("newtons_cradle_held", "--algorithm adaptive --output-interval 1e-3 --energy-tolerance 2e-7",
                                "adaptive");
  const double gain = expect_the_bar(r);
  EXPECT_GT(gain, 0.0) << "the held force only ever gains (0.08 % a collision)";
  // The bond's residual is the energy the held force created (what the rows show, within 5 %);
  // the steps: about 4000 at the output interval between the collisions and 2500 in each
  // (the fixed 1e-4 s step takes 40000).
  const Summary summary = read_summary(r.master_output);
  ASSERT_GT(summary.steps, 0) << "no summary line in:\n" << r.master_output;
  EXPECT_NEAR(summary.residual_in_all, gain, 0.05 * gain);
  EXPECT_LT(summary.steps, 10000);
}

TEST(NewtonsCradle, AsShippedTheContactSlotsMeetTheBarAtTheOutputInterval) {
  const Result r = run_scenario("newtons_cradle");
  expect_the_bar(r);
  // Every contact in a slot: nothing of it held.
  for (std::size_t i = 0; i < r.rows(); ++i) ASSERT_EQ(r["contact.unslotted_contacts"][i], 0.0) << "row " << i;
  // The steps: one per 1 ms row (4000), in the collisions too, and a few the controller split.
  const Summary summary = read_summary(r.master_output);
  ASSERT_GT(summary.steps, 0) << "no summary line in:\n" << r.master_output;
  EXPECT_LE(summary.steps, 4100);
}

}  // namespace
}  // namespace lwr::scenarios
