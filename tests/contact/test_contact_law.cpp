#include <gtest/gtest.h>

#include <random>

#include "lwr/contact/contact_law.hpp"

namespace lwr::contact {
namespace {

ContactLaw law() {
  ContactLaw l;
  l.stiffness = 2e5;
  l.exponent = 1.5;
  l.damping = 0.8;
  l.friction_coefficient = 0.6;
  l.friction_velocity = 0.01;
  return l;
}

TEST(ContactLaw, StaticForceIsTheSpring) {
  const ContactForce f = contact_force(law(), 0.004, Vec3::UnitZ(), Vec3::Zero());
  EXPECT_DOUBLE_EQ(f.normal_force, 2e5 * std::pow(0.004, 1.5));
  EXPECT_TRUE(f.force_on_B.isApprox(f.normal_force * Vec3::UnitZ()));
  EXPECT_DOUBLE_EQ(f.elastic_energy, 2e5 * std::pow(0.004, 2.5) / 2.5);
  EXPECT_EQ(f.dissipated_power, 0.0);
}

TEST(ContactLaw, NoForceWithoutOverlap) {
  EXPECT_EQ(contact_force(law(), 0.0, Vec3::UnitZ(), Vec3(1, 2, -3)).force_on_B, Vec3::Zero());
  EXPECT_EQ(contact_force(law(), -0.1, Vec3::UnitZ(), Vec3(1, 2, -3)).normal_force, 0.0);
}

TEST(ContactLaw, DampingAddsWhileApproachingAndNeverPulls) {
  const double spring = 2e5 * std::pow(0.004, 1.5);
  // B moving towards A (against the normal) at 0.5 m/s: the depth grows at 0.5 m/s.
  EXPECT_DOUBLE_EQ(contact_force(law(), 0.004, Vec3::UnitZ(), Vec3(0, 0, -0.5)).normal_force, spring * (1 + 0.8 * 0.5));
  EXPECT_DOUBLE_EQ(contact_force(law(), 0.004, Vec3::UnitZ(), Vec3(0, 0, 0.5)).normal_force, spring * (1 - 0.8 * 0.5));
  // Parting faster than 1/c: the damper would pull; the force is zero instead.
  EXPECT_EQ(contact_force(law(), 0.004, Vec3::UnitZ(), Vec3(0, 0, 2.0)).normal_force, 0.0);
}

TEST(ContactLaw, FrictionOpposesSlidingUpToTheCoulombLimit) {
  const Vec3 n = Vec3::UnitZ();
  const ContactForce slow = contact_force(law(), 0.004, n, Vec3(0.001, 0, 0));
  const ContactForce fast = contact_force(law(), 0.004, n, Vec3(0, -2.0, 0));
  const double limit = 0.6 * slow.normal_force;
  EXPECT_LT(slow.force_on_B.x(), 0.0);
  EXPECT_NEAR(slow.force_on_B.x(), -limit * std::tanh(0.1), 1e-9 * limit);
  EXPECT_NEAR(fast.force_on_B.y(), limit, 1e-9 * limit);  // saturated: tanh(200) = 1
  EXPECT_NEAR(fast.force_on_B.x(), 0.0, 1e-12);
  EXPECT_EQ(contact_force(law(), 0.004, n, Vec3::Zero()).force_on_B.x(), 0.0);
}

TEST(ContactLaw, PowerSplitsIntoElasticRateAndDissipation) {
  // Along a motion of the contact, -f.v_rel = dE/dt + dissipation, with dE/dt from finite
  // differences of the elastic energy; and the dissipation is never negative.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 n = Vec3(0.3, -0.2, 1.0).normalized();
  for (int i = 0; i < 200; ++i) {
    const double depth = 0.002 + 0.002 * u(rng);
    const Vec3 v_rel(u(rng), u(rng), 0.8 * u(rng));
    const ContactForce f = contact_force(law(), depth, n, v_rel);
    const double depth_rate = -n.dot(v_rel);
    const double dt = 1e-7;
    const double dE = (contact_force(law(), depth + depth_rate * dt, n, v_rel).elastic_energy -
                       contact_force(law(), depth - depth_rate * dt, n, v_rel).elastic_energy) / (2 * dt);
    EXPECT_NEAR(-f.force_on_B.dot(v_rel), dE + f.dissipated_power, 1e-6 * (1 + std::abs(dE)));
    EXPECT_GE(f.dissipated_power, 0.0);
  }
}

TEST(ContactLaw, CheckRefusesUnusableParameters) {
  EXPECT_EQ(law().check(), "");
  ContactLaw l = law();
  l.stiffness = 0;
  EXPECT_NE(l.check(), "");
  l = law();
  l.exponent = 0.5;
  EXPECT_NE(l.check(), "");
  l = law();
  l.damping = -1;
  EXPECT_NE(l.check(), "");
  l = law();
  l.friction_coefficient = std::nan("");
  EXPECT_NE(l.check(), "");
  l = law();
  l.friction_velocity = 0;
  EXPECT_NE(l.check(), "");
}

}  // namespace
}  // namespace lwr::contact
