// lwr::physics against orocos-kdl at random states of the arm, of the arm with a gripper (a
// fixed joint) and of a generated 14-joint chain with general axes and inertias.
#include <gtest/gtest.h>

#include <iostream>

#include "chain_factory.hpp"
#include "kdl_reference.hpp"

namespace lwr::physics::testing {
namespace {

constexpr double kRelTol = 1e-9;
constexpr int kStates = 120;

double relative_error(const MatrixX& ours, const MatrixX& ref) {
  return (ours - ref).norm() / std::max(1.0, ref.norm());
}

struct Case {
  std::string name;
  RobotDescription description;
};

std::vector<Case> cases() {
  return {{"arm", read_urdf(arm_urdf_path())},
          {"arm_with_gripper", parse_urdf(arm_with_gripper_urdf(), "gripper.urdf")},
          {"chain14", parse_urdf(generated_chain_urdf(14, 7), "chain14.urdf")},
          {"aligned12", parse_urdf(aligned_chain_urdf(12, 3), "aligned12.urdf")}};
}

class AgainstKdl : public ::testing::TestWithParam<int> {};

TEST_P(AgainstKdl, InverseDynamicsMassCoriolisGravityAgree) {
  const Case c = cases()[GetParam()];
  const SerialChain chain = SerialChain::from_description(c.description);
  Workspace ws(chain);
  const KdlReference kdl(c.description, chain.gravity);
  ASSERT_EQ(kdl.dof(), chain.dof()) << c.name;
  std::mt19937 rng(42);
  const int n = chain.dof();
  VectorX tau(n), zero = VectorX::Zero(n), g(n), h(n);
  MatrixX M(n, n);
  std::vector<Wrench> f_ext(n);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  double worst[5] = {0, 0, 0, 0, 0};
  for (int k = 0; k < kStates; ++k) {
    const State x = random_state(chain, rng);
    for (auto& w : f_ext) {
      w.moment = 3.0 * Vec3(uni(rng), uni(rng), uni(rng));
      w.force = 30.0 * Vec3(uni(rng), uni(rng), uni(rng));
    }
    rnea(chain, ws, x.q, x.qd, x.qdd, nullptr, tau);
    worst[0] = std::max(worst[0], relative_error(tau, kdl.inverse_dynamics(x.q, x.qd, x.qdd, nullptr, chain)));
    rnea(chain, ws, x.q, x.qd, x.qdd, f_ext.data(), tau);
    worst[1] = std::max(worst[1], relative_error(tau, kdl.inverse_dynamics(x.q, x.qd, x.qdd, f_ext.data(), chain)));
    crba(chain, ws, x.q, M);
    worst[2] = std::max(worst[2], relative_error(M, kdl.mass_matrix(x.q)));
    gravity_torques(chain, ws, x.q, g);
    worst[3] = std::max(worst[3], relative_error(g, kdl.gravity(x.q)));
    // Coriolis and centrifugal torques: inverse dynamics at zero acceleration, less gravity.
    rnea(chain, ws, x.q, x.qd, zero, nullptr, h);
    worst[4] = std::max(worst[4], relative_error(h - g, kdl.coriolis(x.q, x.qd)));
  }
  std::cout << c.name << " worst relative errors: rnea " << worst[0] << ", rnea+f_ext " << worst[1] << ", M " << worst[2]
            << ", g " << worst[3] << ", C " << worst[4] << "\n";
  EXPECT_LT(worst[0], kRelTol) << c.name << " inverse dynamics";
  EXPECT_LT(worst[1], kRelTol) << c.name << " inverse dynamics with external wrenches";
  EXPECT_LT(worst[2], kRelTol) << c.name << " mass matrix";
  EXPECT_LT(worst[3], kRelTol) << c.name << " gravity torques";
  EXPECT_LT(worst[4], kRelTol) << c.name << " Coriolis torques";
}

TEST_P(AgainstKdl, LinkFramesAgree) {
  const Case c = cases()[GetParam()];
  const SerialChain chain = SerialChain::from_description(c.description);
  Workspace ws(chain);
  const KdlReference kdl(c.description, chain.gravity);
  std::mt19937 rng(3);
  for (int k = 0; k < 20; ++k) {
    const State x = random_state(chain, rng);
    forward_kinematics(chain, ws, x.q, x.qd);
    for (int i = 0; i < chain.dof(); ++i) {
      const Pose ours = ws.X_world_body[i] * chain.links[i].X_body_link;
      const Pose ref = kdl.link_frame(x.q, i);
      EXPECT_LT((ours.p - ref.p).norm(), 1e-12) << c.name << " link " << i;
      EXPECT_LT((ours.R - ref.R).norm(), 1e-12) << c.name << " link " << i;
    }
  }
}

TEST(AgainstKdlControl, DetectsAMillionthOfAKilogram) {
  // The comparison above is sharp enough to see a change far below any modelling error.
  const RobotDescription d = read_urdf(arm_urdf_path());
  SerialChain chain = SerialChain::from_description(d);
  chain.links[4].inertia = chain.links[4].inertia + RigidBodyInertia::from_com(1e-6, Vec3(0, 0, 0.1), Mat3::Zero());
  Workspace ws(chain);
  const KdlReference kdl(d, chain.gravity);
  std::mt19937 rng(42);
  const State x = random_state(chain, rng);
  VectorX tau(7);
  rnea(chain, ws, x.q, x.qd, x.qdd, nullptr, tau);
  const double err = relative_error(tau, kdl.inverse_dynamics(x.q, x.qd, x.qdd, nullptr, chain));
  std::cout << "relative error with 1e-6 kg added to link 5: " << err << "\n";
  EXPECT_GT(err, kRelTol);
}

INSTANTIATE_TEST_SUITE_P(Chains, AgainstKdl, ::testing::Values(0, 1, 2, 3),
                         [](const auto& info) { return cases()[info.param].name; });

}  // namespace
}  // namespace lwr::physics::testing
