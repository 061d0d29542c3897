// Assembly of the serial chain: body frames with z along the joint axis, folding of fixed
// joints, and the arm's numbers as its README gives them.
#include <gtest/gtest.h>

#include "chain_factory.hpp"

namespace lwr::physics::testing {
namespace {

TEST(SerialChain, TheArmHasSevenJointsAndItsMasses) {
  const SerialChain chain = SerialChain::from_description(read_urdf(arm_urdf_path()));
  ASSERT_EQ(chain.dof(), 7);
  const double masses[] = {2.35, 2.35, 2.35, 2.35, 2.35, 1.1, 0.25};
  for (int i = 0; i < 7; ++i) EXPECT_DOUBLE_EQ(chain.links[i].inertia.mass, masses[i]);
  EXPECT_EQ(chain.base_link, "world");
  EXPECT_EQ(chain.joints[0].name, "lwr_a1_joint");
  EXPECT_EQ(chain.links[6].name, "lwr_7_link");
  // The base cylinder is fixed to the world: it is a base collision shape, not a body.
  EXPECT_EQ(chain.base_collisions.size(), 1u);
}

TEST(SerialChain, BodyFramesPutTheJointAxisAlongZ) {
  const RobotDescription d = read_urdf(arm_urdf_path());
  const SerialChain chain = SerialChain::from_description(d);
  for (int i = 0; i < chain.dof(); ++i) {
    // The URDF axis, in the link frame L, is B's z axis: R_LB e_z = axis.
    const Mat3 R_LB = chain.links[i].X_body_link.R.transpose();
    EXPECT_LT((R_LB * Vec3::UnitZ() - d.joints[i + 1].axis).norm(), 1e-15) << i;
  }
}

TEST(SerialChain, ComFrameKeepsTheInertialOrientation) {
  const SerialChain chain = SerialChain::from_description(parse_urdf(generated_chain_urdf(3, 5), "c3.urdf"));
  const RobotDescription d = parse_urdf(generated_chain_urdf(3, 5), "c3.urdf");
  for (int i = 0; i < 3; ++i) {
    const auto& in = *d.find_link(chain.links[i].name)->inertial;
    const Pose X_link_com = chain.links[i].X_body_link.inverse() * chain.links[i].X_body_com;
    EXPECT_LT((X_link_com.R - in.origin.R).norm(), 1e-14);
    EXPECT_LT((X_link_com.p - in.origin.p).norm(), 1e-15);
    // The inertia about the CoM, in the CoM axes, is the URDF's tensor.
    const RigidBodyInertia I_C = chain.links[i].inertia.expressed_in(chain.links[i].X_body_com.inverse());
    EXPECT_LT((I_C.inertia_at_com() - in.inertia).norm(), 1e-14);
    EXPECT_LT(I_C.com().norm(), 1e-15);
  }
}

TEST(SerialChain, ZeroPoseFlangeHeight) {
  // Standing straight up, the flange (lwr_7_link frame) is at 0.11 + 0.2005 + 0.2 * 3 + 0.19 + 0.078 m.
  const SerialChain chain = SerialChain::from_description(read_urdf(arm_urdf_path()));
  Workspace ws(chain);
  const VectorX zero = VectorX::Zero(7);
  forward_kinematics(chain, ws, zero, zero);
  const Pose flange = flange_pose(chain, ws);
  EXPECT_NEAR(flange.p.z(), 0.11 + 0.2005 + 0.6 + 0.19 + 0.078, 1e-14);
  EXPECT_LT((flange.R - Mat3::Identity()).norm(), 1e-14);
}

TEST(SerialChain, PrismaticJointMovesAlongItsAxis) {
  const std::string xml = R"(<robot name="slider"><link name="base"/>
<joint name="s" type="prismatic"><parent link="base"/><child link="cart"/><axis xyz="1 1 0"/>
<limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
<link name="cart"><inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1"/></inertial></link></robot>)";
  const SerialChain chain = SerialChain::from_description(parse_urdf(xml, "slider.urdf"));
  Workspace ws(chain);
  VectorX q(1), qd(1), qdd(1), tau(1);
  q << 0.5;
  qd << 0.0;
  forward_kinematics(chain, ws, q, qd);
  EXPECT_LT((com_pose(chain, ws, 0).p - Vec3(0.5, 0.5, 0) / std::sqrt(2.0)).norm(), 1e-15);
  // Gravity is perpendicular to the axis: a force of 4 N gives 2 m/s^2.
  tau << 4.0;
  aba(chain, ws, q, qd, tau, nullptr, qdd);
  EXPECT_NEAR(qdd[0], 2.0, 1e-14);
}

TEST(JointEffects, WallPushesBackAndNeverPulls) {
  JointLimitWall wall{true, -1.0, 1.0, 1e4, 10.0};
  EXPECT_EQ(wall.torque(0.5, 3.0), 0.0);
  EXPECT_NEAR(wall.torque(1.01, 0.0), -100.0, 1e-9);
  EXPECT_NEAR(wall.torque(1.01, 2.0), -120.0, 1e-9);  // moving in: damped
  EXPECT_NEAR(wall.torque(1.01, -2.0), -100.0, 1e-9); // moving out: spring only, no glue
  EXPECT_NEAR(wall.torque(-1.02, -1.0), 210.0, 1e-9);
  EXPECT_NEAR(wall.torque(-1.02, 1.0), 200.0, 1e-9);
  EXPECT_NEAR(wall.energy(1.01), 0.5, 1e-9);
  EXPECT_GE(wall.dissipation(1.01, -2.0), 0.0);
  wall.enabled = false;
  EXPECT_EQ(wall.torque(2.0, 1.0), 0.0);
}

TEST(JointEffects, CoulombIsSmoothAndOpposesMotion) {
  JointFriction f{0.5, 2.0, 0.01};
  EXPECT_EQ(f.torque(0.0), 0.0);
  EXPECT_NEAR(f.torque(1.0), -(0.5 + 2.0), 1e-9);
  EXPECT_NEAR(f.torque(-1.0), 0.5 + 2.0, 1e-9);
  // Regularised: half the Coulomb level near tanh^-1(0.5) * velocity scale.
  EXPECT_NEAR(f.torque(std::atanh(0.5) * 0.01) + 0.5 * std::atanh(0.5) * 0.01, -1.0, 1e-12);
}

TEST(JointEffects, StribeckPeakDecaysToTheCoulombLevel) {
  JointFriction f{0.5, 2.0, 0.01};
  f.stribeck = 1.5;
  f.stribeck_velocity = 0.1;
  EXPECT_EQ(f.torque(0.0), 0.0);
  // At break-away (tanh saturated, exp(-(qd/vs)^2) still ~1) the level is coulomb + stribeck ...
  EXPECT_NEAR(f.torque(0.05), -(0.5 * 0.05 + (2.0 + 1.5 * std::exp(-0.25)) * std::tanh(5.0)), 1e-12);
  // ... and well above the Stribeck velocity it is the viscous + Coulomb model.
  JointFriction plain{0.5, 2.0, 0.01};
  EXPECT_NEAR(f.torque(1.0), plain.torque(1.0), 1e-12);
  EXPECT_NEAR(f.torque(-1.0), -f.torque(1.0), 1e-15);
  // The peak: at 0.05 rad/s the friction is higher than at 0.3 rad/s although viscous grows.
  EXPECT_GT(-f.torque(0.05), -f.torque(0.3));
}

TEST(JointEffects, FrictionDerivativeIsTheClosedFormOfTheSlope) {
  // d tau / d qd in closed form against central differences, for viscous + Coulomb and with a
  // Stribeck peak, at rates around the tanh and the Stribeck scales; and the bound max_damping().
  JointFriction with_peak{0.3, 0.8, 0.05};
  with_peak.stribeck = 1.1;
  with_peak.stribeck_velocity = 0.1;
  const JointFriction cases[] = {{0.5, 2.0, 0.01}, {0.0, 0.0, 0.01}, {1.2, 0.0, 0.02}, with_peak};
  for (const JointFriction& f : cases) {
    double largest = 0.0;
    for (double qd = -0.6; qd <= 0.6; qd += 0.0007) {
      const double h = 1e-6;
      const double numeric = (f.torque(qd + h) - f.torque(qd - h)) / (2.0 * h);
      EXPECT_NEAR(f.derivative(qd), numeric, 1e-6 * (1.0 + std::abs(numeric))) << qd;
      EXPECT_LE(f.torque(qd) * qd, 0.0) << qd;  // it always dissipates
      largest = std::max(largest, std::abs(f.derivative(qd)));
      // damping(), the integrator's W-matrix entry: the slope where friction rises, never < 0.
      EXPECT_NEAR(f.damping(qd), std::max(0.0, -f.derivative(qd)), 1e-9 * (1.0 + f.max_damping())) << qd;
    }
    EXPECT_LE(largest, f.max_damping() * (1.0 + 1e-12));
    EXPECT_GE(largest, 0.99 * (f.viscous + (f.coulomb + f.stribeck) / f.velocity_scale));  // attained at qd = 0
  }
  // With the peak the slope turns negative where it decays (the friction curve falls).
  EXPECT_GT(with_peak.derivative(0.09), 0.0);
}

}  // namespace
}  // namespace lwr::physics::testing

namespace lwr::physics::testing {
namespace {

TEST(SerialChain, TheAlignedTestChainTakesTheSpecialisedPaths) {
  // The dynamics tests run this chain to cover the axis-aligned kernels with prismatic joints
  // and offsets along each axis; make sure it really is that chain.
  const SerialChain chain = SerialChain::from_description(parse_urdf(aligned_chain_urdf(12, 5), "aligned12.urdf"));
  int prismatic = 0;
  bool offset_axis[3] = {false, false, false};
  for (const auto& j : chain.joints) {
    EXPECT_TRUE(j.placement_is_permutation) << j.name;
    EXPECT_GE(j.placement_axis_rotation, 0) << j.name;
    if (j.type == Joint::Type::Prismatic) ++prismatic;
    int nonzero = 0, axis = 0;
    for (int k = 0; k < 3; ++k)
      if (j.placement.p[k] != 0.0) {
        ++nonzero;
        axis = k;
      }
    if (nonzero == 1) offset_axis[axis] = true;
  }
  EXPECT_EQ(prismatic, 4);
  EXPECT_TRUE(offset_axis[0] && offset_axis[1] && offset_axis[2]);
}

}  // namespace
}  // namespace lwr::physics::testing
