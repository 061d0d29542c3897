// The serial chain: links and one-DOF joints assembled from a robot description.
//
// Body i (i = 0..n-1) is the link moved by joint i; joint 0 sits on the base, which is fixed to
// the world. URDF fixed joints do not become joints: the child link is folded into the body it
// is fixed to (mass, inertia and collision shapes added), so a gripper or tool mounted with a
// fixed joint changes the dynamics, not the number of joints.
#pragma once

#include <string>
#include <vector>

#include "lwr/physics/joint.hpp"
#include "lwr/physics/link.hpp"
#include "lwr/physics/robot_description.hpp"

namespace lwr::physics {

class SerialChain {
 public:
  /// Assembles the chain. Throws DescriptionError (naming the file and the element) when the
  /// description is not a serial chain (branches of moving joints, cycles, several roots),
  /// or a moving body has no mass. Joint friction and damping come from the URDF <dynamics>,
  /// limit walls are disabled until set_limit_walls() is called.
  static SerialChain from_description(const RobotDescription& description);

  int dof() const { return static_cast<int>(joints.size()); }

  /// Enables the limit walls of every joint with URDF limits.
  void set_limit_walls(double stiffness, double damping);

  std::string name;
  std::vector<Joint> joints;   ///< joint i moves links[i]
  std::vector<Link> links;
  /// Pose of the base body frame (the frame joint 0 is placed in) in the world frame W.
  Pose X_world_base;
  /// Pose of the flange in the last body's frame: the URDF frame of the last moving link.
  Pose X_tip_flange;
  std::vector<CollisionShape> base_collisions;  ///< shapes fixed to the world, in the base frame
  std::string base_link;                        ///< the URDF root link
  /// Gravity acceleration in the world frame [m/s^2].
  Vec3 gravity{0.0, 0.0, -9.81};
};

}  // namespace lwr::physics
