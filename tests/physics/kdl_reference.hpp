// orocos-kdl as an independent reference: a KDL chain built from the same URDF description
// (KDL does its own kinematics from the raw URDF joints, fixed joints included, so it shares
// none of the chain assembly, frame alignment or folding of lwr::physics).
#pragma once

#include <kdl/chain.hpp>
#include <memory>

#include "lwr/physics/dynamics.hpp"

namespace lwr::physics::testing {

class KdlReference {
 public:
  explicit KdlReference(const RobotDescription& description, const Vec3& gravity);
  ~KdlReference();

  int dof() const;
  const KDL::Chain& chain() const { return chain_; }
  /// Inverse dynamics with f_ext at each moving link's CoM, in its CoM frame (may be null).
  VectorX inverse_dynamics(const VectorX& q, const VectorX& qd, const VectorX& qdd, const Wrench* f_ext,
                           const SerialChain& ours) const;
  MatrixX mass_matrix(const VectorX& q) const;
  VectorX coriolis(const VectorX& q, const VectorX& qd) const;
  VectorX gravity(const VectorX& q) const;
  /// Pose of the tip of the segment of moving link i (its URDF link frame) in the world.
  Pose link_frame(const VectorX& q, int i) const;

 private:
  KDL::Chain chain_;
  std::vector<int> moving_segment_;  // KDL segment index of each moving link
  KDL::Vector gravity_;
};

}  // namespace lwr::physics::testing
