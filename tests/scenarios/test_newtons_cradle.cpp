// Scenario newtons_cradle (report 5.2.3): two 1 kg blocks, one on an undamped spring, the
// other free, colliding through the ContactWorld's elastic contact.
//
// Tolerances. The contact world's force is held over a communication step while the blocks
// move, the explicit coupling of every co-simulation without iteration. For the relative
// motion during a collision (reduced mass 1/2 kg, contact spring k, w = sqrt(2 k / 1 kg))
// a step with the force of its start multiplies the energy of that motion by 1 + (w h)^2 / 2
// (the determinant of the step's matrix), so a collision of duration pi / w gains
//   dE = E_rel (exp(pi w h / 2) - 1),   E_rel = (1/2) (1/2 kg) v_rel^2,
// about 1.1 % of the total at k = 1e4 N/m, h = 1e-4 s. The test checks the gain against this
// prediction (within 10 %), so both an unexplained loss and an unexplained gain fail.
// Momentum: the contact forces on the two blocks are equal and opposite at every step, so
// the total momentum changes only by the spring's impulse, which the test integrates.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_run.hpp"

namespace lwr::scenarios {
namespace {

struct Collision {
  std::size_t before, after;  ///< the last row without contact before, the first after
};

TEST(NewtonsCradle, ExchangesMomentumAndKeepsEnergyTwice) {
  const Result r = run_scenario("newtons_cradle");
  const auto& t = r["time"];
  const auto& xs = r["spring_block.x"];
  const auto& vs = r["spring_block.v"];
  const auto& vf = r["free_block.v"];
  const auto& contacts = r["contact.contacts"];
  const auto energy = [&](std::size_t i) {
    return 0.5 * vs[i] * vs[i] + 0.5 * vf[i] * vf[i] + 0.5 * xs[i] * xs[i] + r["contact.elastic_energy"][i];
  };

  std::vector<Collision> collisions;
  for (std::size_t i = 1; i < r.rows(); ++i) {
    if (contacts[i] > 0 && contacts[i - 1] == 0) collisions.push_back({i - 1, i});
    if (contacts[i] == 0 && contacts[i - 1] > 0) collisions.back().after = i;
  }
  ASSERT_EQ(collisions.size(), 2u) << "expected exactly two collisions";
  // The free block covers the 0.2 m gap at 1 m/s; the spring block returns after pi s.
  EXPECT_NEAR(t[collisions[0].before], 0.2, 2e-4);
  EXPECT_NEAR(t[collisions[1].before], 0.2 + M_PI, 0.03);

  const double h = t[1] - t[0];
  const double w = std::sqrt(2.0 * 1e4 / 1.0);
  for (const Collision& c : collisions) {
    SCOPED_TRACE("collision at t = " + std::to_string(t[c.before]));
    // Momentum: p_after - p_before = -integral of the spring force x / C (C = 1 m/N).
    double spring_impulse = 0.0;
    for (std::size_t i = c.before; i < c.after; ++i) spring_impulse -= 0.5 * (xs[i] + xs[i + 1]) * h;
    const double dp = (vs[c.after] + vf[c.after]) - (vs[c.before] + vf[c.before]);
    EXPECT_NEAR(dp, spring_impulse, 1e-6);
    // Energy: the gain the explicit coupling predicts.
    const double v_rel = vf[c.before] - vs[c.before];
    const double predicted = 0.25 * v_rel * v_rel * (std::exp(M_PI * w * h / 2.0) - 1.0);
    const double gain = energy(c.after) - energy(c.before);
    EXPECT_NEAR(gain, predicted, 0.1 * predicted);
  }
  // Between and after the collisions nothing but the exact MassSpringDamper steps: energy kept.
  for (std::size_t i = collisions[0].after; i < collisions[1].before; ++i)
    ASSERT_NEAR(energy(i), energy(collisions[0].after), 1e-9) << "t = " << t[i];

  // The outcome: the first collision stops the free block and starts the spring block at
  // 1 m/s; the second sends the free block back at 1 m/s (each up to the 1.1 % energy gain,
  // 0.6 % in speed) and leaves the spring block nearly at rest: what remains of its
  // oscillation is the spring's work during the 22 ms contacts, well under 1 % of the energy.
  EXPECT_NEAR(vf[collisions[0].after], 0.0, 0.01);
  EXPECT_NEAR(vs[collisions[0].after], 1.0, 0.01);
  EXPECT_NEAR(vf.back(), -1.0, 0.015);
  for (std::size_t i = collisions[1].after; i < r.rows(); ++i)
    ASSERT_LT(0.5 * (vs[i] * vs[i] + xs[i] * xs[i]), 0.01 * energy(0)) << "t = " << t[i];
}

}  // namespace
}  // namespace lwr::scenarios
