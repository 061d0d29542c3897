// Robot descriptions the physics tests share: the KUKA arm from resources/, the arm with a
// gripper fixed to its flange, a two-link pendulum with known equations, and generated chains
// of any length.
#pragma once

#include <random>
#include <string>

#include "lwr/physics/dynamics.hpp"

namespace lwr::physics::testing {

std::string arm_urdf_path();
std::string read_text(const std::string& path);

/// The arm's URDF with a 0.5 kg gripper (a box with its CoM 0.06 m beyond the flange) added to
/// lwr_7_link by a fixed joint.
std::string arm_with_gripper_urdf();

struct PendulumParameters {
  double m1 = 1.3, m2 = 0.7;     // [kg]
  double l1 = 0.5;               // joint 1 to joint 2 [m]
  double c1 = 0.2, c2 = 0.3;     // joint to CoM [m]
  double I1 = 0.02, I2 = 0.011;  // about the CoM, about the joint axis [kg m^2]
};
/// Two links hanging along -z at q = 0, both joints about +y.
std::string pendulum_urdf(const PendulumParameters& p);

/// A chain of n revolute joints with axes cycling z, y, x, -y and link inertias with
/// off-diagonal terms and rotated inertial frames (seeded, so every run is the same).
std::string generated_chain_urdf(int n, unsigned seed);

/// A chain of n joints, every third one prismatic, with axes along +-x, +-y, +-z, origins offset
/// along one axis and rotated by multiples of 90 deg: the axis-aligned placements the
/// dynamics specialise (each offset axis x, y, z occurs), with general inertias.
std::string aligned_chain_urdf(int n, unsigned seed);

/// A random state within the joint limits of the chain.
struct State {
  VectorX q, qd, qdd, tau;
};
State random_state(const SerialChain& chain, std::mt19937& rng);

}  // namespace lwr::physics::testing
