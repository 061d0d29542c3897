// The algorithms against each other and against physics: ABA inverts RNEA, M is symmetric
// positive definite, gravity compensation holds still, the port-based power balance closes,
// an external wrench acts as J^T W, and a two-link pendulum follows its textbook equations.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "chain_factory.hpp"

namespace lwr::physics::testing {
namespace {

std::vector<std::pair<std::string, SerialChain>> chains() {
  return {{"arm", SerialChain::from_description(read_urdf(arm_urdf_path()))},
          {"arm_with_gripper", SerialChain::from_description(parse_urdf(arm_with_gripper_urdf(), "gripper.urdf"))},
          {"chain14", SerialChain::from_description(parse_urdf(generated_chain_urdf(14, 11), "chain14.urdf"))},
          {"aligned12", SerialChain::from_description(parse_urdf(aligned_chain_urdf(12, 5), "aligned12.urdf"))}};
}

TEST(Dynamics, AbaInvertsRnea) {
  for (const auto& [name, chain] : chains()) {
    Workspace ws(chain);
    std::mt19937 rng(1);
    const int n = chain.dof();
    VectorX tau(n), qdd(n);
    std::vector<Wrench> f_ext(n);
    for (int k = 0; k < 100; ++k) {
      const State x = random_state(chain, rng);
      for (int i = 0; i < n; ++i) f_ext[i] = {Vec3(0.1 * i, -1.0, 2.0), Vec3(5.0, 3.0 - i, -7.0)};
      rnea(chain, ws, x.q, x.qd, x.qdd, f_ext.data(), tau);
      aba(chain, ws, x.q, x.qd, tau, f_ext.data(), qdd);
      EXPECT_LT((qdd - x.qdd).norm(), 1e-9 * std::max(1.0, x.qdd.norm())) << name;
    }
  }
}

TEST(Dynamics, AbaEqualsSolvingTheMassMatrix) {
  for (const auto& [name, chain] : chains()) {
    Workspace ws(chain);
    std::mt19937 rng(2);
    const int n = chain.dof();
    VectorX h(n), qdd(n), zero = VectorX::Zero(n);
    MatrixX M(n, n);
    for (int k = 0; k < 50; ++k) {
      const State x = random_state(chain, rng);
      rnea(chain, ws, x.q, x.qd, zero, nullptr, h);
      crba(chain, ws, x.q, M);
      const VectorX expected = M.ldlt().solve(x.tau - h);
      aba(chain, ws, x.q, x.qd, x.tau, nullptr, qdd);
      EXPECT_LT((qdd - expected).norm(), 1e-9 * std::max(1.0, expected.norm())) << name;
    }
  }
}

TEST(Dynamics, MassMatrixIsSymmetricPositiveDefiniteAndMatchesRnea) {
  for (const auto& [name, chain] : chains()) {
    Workspace ws(chain);
    std::mt19937 rng(3);
    const int n = chain.dof();
    MatrixX M(n, n);
    VectorX tau(n), h(n), zero = VectorX::Zero(n);
    for (int k = 0; k < 50; ++k) {
      const State x = random_state(chain, rng);
      crba(chain, ws, x.q, M);
      EXPECT_LT((M - M.transpose()).norm(), 1e-14 * M.norm()) << name;
      Eigen::LLT<MatrixX> llt(M);
      EXPECT_EQ(llt.info(), Eigen::Success) << name;
      EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixX>(M).eigenvalues().minCoeff(), 0.0) << name;
      // M qdd = rnea(q, qd, qdd) - rnea(q, qd, 0)
      rnea(chain, ws, x.q, x.qd, x.qdd, nullptr, tau);
      rnea(chain, ws, x.q, x.qd, zero, nullptr, h);
      EXPECT_LT((M * x.qdd - (tau - h)).norm(), 1e-9 * std::max(1.0, tau.norm())) << name;
    }
  }
}

TEST(Dynamics, GravityCompensationHoldsStill) {
  for (const auto& [name, chain] : chains()) {
    Workspace ws(chain);
    std::mt19937 rng(4);
    const int n = chain.dof();
    VectorX g(n), qdd(n), zero = VectorX::Zero(n);
    for (int k = 0; k < 50; ++k) {
      const State x = random_state(chain, rng);
      gravity_torques(chain, ws, x.q, g);
      aba(chain, ws, x.q, zero, g, nullptr, qdd);
      EXPECT_LT(qdd.norm(), 1e-9) << name;
      // And without compensation the arm does fall.
      aba(chain, ws, x.q, zero, zero, nullptr, qdd);
      EXPECT_GT(qdd.norm(), 1e-3) << name;
    }
  }
}

/// Total energy stored: kinetic, gravitational and in the limit walls' springs.
double stored_energy(const SerialChain& chain, Workspace& ws, const VectorX& q, const VectorX& qd) {
  forward_kinematics(chain, ws, q, qd);
  VectorX tau_passive(chain.dof());
  const JointEffects e = passive_torques(chain, q, qd, tau_passive);
  return kinetic_energy(chain, ws) + potential_energy(chain, ws) + e.wall_energy;
}

TEST(Dynamics, PortBasedPowerBalanceCloses) {
  // d/dt (E_kin + E_pot + E_wall) = tau . qd - P_dissipated + sum_i W_i . T_i
  // each term computed on its own: the energy rate by differentiating the stored energy along
  // the motion that ABA predicts, the port powers from the port variables.
  for (auto [name, chain] : chains()) {
    chain.set_limit_walls(1e4, 10.0);
    for (auto& j : chain.joints) {
      j.friction.viscous = 0.7;
      j.friction.coulomb = 1.5;
    }
    Workspace ws(chain);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    const int n = chain.dof();
    VectorX qdd(n), tau_passive(n);
    std::vector<Wrench> f_ext(n);
    for (int k = 0; k < 50; ++k) {
      State x = random_state(chain, rng);
      // Push a few joints beyond their limits, so the walls take part.
      if (k % 2 == 0) x.q[0] = chain.joints[0].limit.upper + 0.01;
      if (k % 3 == 0) x.q[n - 1] = chain.joints[n - 1].limit.lower - 0.02;
      for (auto& w : f_ext) w = {2.0 * Vec3(uni(rng), uni(rng), uni(rng)), 20.0 * Vec3(uni(rng), uni(rng), uni(rng))};
      const JointEffects effects = passive_torques(chain, x.q, x.qd, tau_passive);
      aba(chain, ws, x.q, x.qd, x.tau + tau_passive, f_ext.data(), qdd);
      const double eps = 1e-6;
      const double rate = (stored_energy(chain, ws, x.q + eps * x.qd, x.qd + eps * qdd) -
                           stored_energy(chain, ws, x.q - eps * x.qd, x.qd - eps * qdd)) /
                          (2 * eps);
      forward_kinematics(chain, ws, x.q, x.qd);
      double external = 0.0;
      for (int i = 0; i < n; ++i) external += power(f_ext[i], com_twist(chain, ws, i));
      const double actuator = x.tau.dot(x.qd);
      const double balance = actuator - effects.friction_dissipation - effects.wall_dissipation + external;
      EXPECT_NEAR(rate, balance, 1e-6 * (std::abs(actuator) + std::abs(external) + effects.friction_dissipation + 1.0))
          << name << " state " << k;
      EXPECT_GE(effects.friction_dissipation, 0.0);
      EXPECT_GE(effects.wall_dissipation, 0.0);
    }
  }
}

TEST(Dynamics, ExternalWrenchActsAsJacobianTransposeTorques) {
  for (const auto& [name, chain] : chains()) {
    Workspace ws(chain);
    std::mt19937 rng(6);
    const int n = chain.dof();
    VectorX tau_with(n), tau_without(n), qdd_with(n), qdd_equiv(n);
    MatrixX J(6, n);
    for (int k = 0; k < 30; ++k) {
      const State x = random_state(chain, rng);
      const int target = k % n;
      std::vector<Wrench> f_ext(n);
      f_ext[target] = {Vec3(0.3, -1.2, 2.0), Vec3(-10.0, 4.0, 25.0)};
      forward_kinematics(chain, ws, x.q, x.qd);
      link_jacobian(chain, ws, target, J);
      Eigen::Matrix<double, 6, 1> W;
      W << f_ext[target].moment, f_ext[target].force;
      const VectorX tau_ext = J.transpose() * W;
      rnea(chain, ws, x.q, x.qd, x.qdd, f_ext.data(), tau_with);
      rnea(chain, ws, x.q, x.qd, x.qdd, nullptr, tau_without);
      EXPECT_LT((tau_without - tau_with - tau_ext).norm(), 1e-10 * std::max(1.0, tau_ext.norm())) << name;
      aba(chain, ws, x.q, x.qd, x.tau, f_ext.data(), qdd_with);
      aba(chain, ws, x.q, x.qd, x.tau + tau_ext, nullptr, qdd_equiv);
      EXPECT_LT((qdd_with - qdd_equiv).norm(), 1e-9 * std::max(1.0, qdd_equiv.norm())) << name;
      // And the Jacobian gives the CoM twist.
      const Twist T = com_twist(chain, ws, target);
      const VectorX Jqd = J * x.qd;
      EXPECT_LT((Jqd.head<3>() - T.angular).norm(), 1e-12);
      EXPECT_LT((Jqd.tail<3>() - T.linear).norm(), 1e-12);
    }
  }
}

TEST(Dynamics, TwoLinkPendulumFollowsItsEquations) {
  const PendulumParameters p;
  const SerialChain chain = SerialChain::from_description(parse_urdf(pendulum_urdf(p), "pendulum.urdf"));
  ASSERT_EQ(chain.dof(), 2);
  Workspace ws(chain);
  const double g = 9.81;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-3.0, 3.0);
  VectorX tau(2), qdd(2);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector2d q(uni(rng), uni(rng)), qd(uni(rng), uni(rng)), a(uni(rng), uni(rng));
    const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
    Eigen::Matrix2d M;
    M(0, 0) = p.I1 + p.I2 + p.m1 * p.c1 * p.c1 + p.m2 * (p.l1 * p.l1 + p.c2 * p.c2 + 2 * p.l1 * p.c2 * c2);
    M(0, 1) = M(1, 0) = p.I2 + p.m2 * (p.c2 * p.c2 + p.l1 * p.c2 * c2);
    M(1, 1) = p.I2 + p.m2 * p.c2 * p.c2;
    const double hc = p.m2 * p.l1 * p.c2 * s2;
    const Eigen::Vector2d coriolis(-hc * (2 * qd[0] * qd[1] + qd[1] * qd[1]), hc * qd[0] * qd[0]);
    // Hanging along -z, rotating about +y: height z_i = -c_i cos(...), so g(q) = dV/dq.
    const Eigen::Vector2d gravity((p.m1 * p.c1 + p.m2 * p.l1) * g * std::sin(q[0]) + p.m2 * g * p.c2 * std::sin(q[0] + q[1]),
                                  p.m2 * g * p.c2 * std::sin(q[0] + q[1]));
    const Eigen::Vector2d expected = M * a + coriolis + gravity;
    rnea(chain, ws, q, qd, a, nullptr, tau);
    EXPECT_LT((tau - expected).norm(), 1e-12 * std::max(1.0, expected.norm()));
    aba(chain, ws, q, qd, expected, nullptr, qdd);
    EXPECT_LT((qdd - a).norm(), 1e-11 * std::max(1.0, a.norm()));
  }
}

TEST(Dynamics, FixedGripperAddsMassButNoJoint) {
  const SerialChain arm = SerialChain::from_description(read_urdf(arm_urdf_path()));
  const SerialChain gripped = SerialChain::from_description(parse_urdf(arm_with_gripper_urdf(), "gripper.urdf"));
  ASSERT_EQ(arm.dof(), 7);
  ASSERT_EQ(gripped.dof(), 7);
  EXPECT_NEAR(gripped.links[6].inertia.mass - arm.links[6].inertia.mass, 0.5, 1e-15);
  ASSERT_EQ(gripped.links[6].folded.size(), 1u);
  EXPECT_EQ(gripped.links[6].folded[0], "gripper_link");
  EXPECT_EQ(gripped.links[6].collisions.size(), arm.links[6].collisions.size() + 1);
  // Holding the gripper up costs more torque at the shoulder when the arm is stretched sideways.
  Workspace ws_a(arm), ws_g(gripped);
  VectorX q = VectorX::Zero(7), ga(7), gg(7);
  q[1] = 1.2;
  gravity_torques(arm, ws_a, q, ga);
  gravity_torques(gripped, ws_g, q, gg);
  EXPECT_GT(std::abs(gg[1]) - std::abs(ga[1]), 0.5 * 9.81 * 0.5);
}

TEST(Dynamics, EnergyOfTheArmMatchesItsDefinition) {
  const SerialChain chain = SerialChain::from_description(read_urdf(arm_urdf_path()));
  Workspace ws(chain);
  std::mt19937 rng(8);
  MatrixX M(7, 7);
  for (int k = 0; k < 20; ++k) {
    const State x = random_state(chain, rng);
    forward_kinematics(chain, ws, x.q, x.qd);
    const double ke = kinetic_energy(chain, ws);
    crba(chain, ws, x.q, M);
    EXPECT_NEAR(ke, 0.5 * x.qd.dot(M * x.qd), 1e-12 * std::max(1.0, ke));
  }
  // At q = 0 the arm stands straight up: its potential energy is m g z_com summed.
  VectorX zero = VectorX::Zero(7);
  forward_kinematics(chain, ws, zero, zero);
  double expected = 0.0;
  for (int i = 0; i < 7; ++i) expected += chain.links[i].inertia.mass * 9.81 * com_pose(chain, ws, i).p.z();
  EXPECT_NEAR(potential_energy(chain, ws), expected, 1e-12);
  EXPECT_GT(expected, 0.0);
}

}  // namespace
}  // namespace lwr::physics::testing
