// Assembly of the serial chain from a URDF description: tree checks, folding of fixed joints,
// and the choice of each body frame so that its joint axis is z.
#include "lwr/physics/chain.hpp"

#include <map>
#include <set>

namespace lwr::physics {
namespace {

using JType = JointDescription::Type;

/// Rotation A with A e_z = axis: the body frame B is the link frame L rotated by A.
Mat3 align_z_to(const Vec3& axis) {
  if (axis.z() > 1.0 - 1e-15) return Mat3::Identity();
  if (axis.z() < -1.0 + 1e-15) return rotation_about(Vec3::UnitX(), M_PI);
  return Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis).toRotationMatrix();
}

struct Tree {
  const RobotDescription& d;
  std::map<std::string, const JointDescription*> parent_joint;        // by child link
  std::map<std::string, std::vector<const JointDescription*>> child_joints;  // by parent link

  [[noreturn]] void fail(const std::string& what) const { throw DescriptionError(d.source + ": " + what); }

  explicit Tree(const RobotDescription& desc) : d(desc) {
    for (const auto& j : d.joints) {
      if (parent_joint.count(j.child))
        fail("<joint name=\"" + j.name + "\">: link '" + j.child + "' already has parent joint '" +
             parent_joint[j.child]->name + "' (not a tree: a link may have one parent only)");
      if (j.child == j.parent) fail("<joint name=\"" + j.name + "\">: joins link '" + j.child + "' to itself (a cycle)");
      parent_joint[j.child] = &j;
      child_joints[j.parent].push_back(&j);
    }
  }

  std::string root() const {
    std::vector<std::string> roots;
    for (const auto& l : d.links)
      if (!parent_joint.count(l.name)) roots.push_back(l.name);
    if (roots.empty()) fail("<robot>: no root link, every link has a parent joint (the joints form a cycle)");
    if (roots.size() > 1) {
      std::string names;
      for (const auto& r : roots) names += (names.empty() ? "'" : ", '") + r + "'";
      fail("<robot>: several root links (" + names + "); a serial chain has exactly one");
    }
    return roots.front();
  }

  /// True when some joint below `link` moves.
  bool moves_below(const std::string& link, int depth = 0) const {
    if (depth > static_cast<int>(d.joints.size())) fail("<robot>: the joints form a cycle");
    auto it = child_joints.find(link);
    if (it == child_joints.end()) return false;
    for (const auto* j : it->second)
      if (j->type != JType::Fixed || moves_below(j->child, depth + 1)) return true;
    return false;
  }
};

/// Collects, for one body, every link fixed to `link` (recursively), with its pose in the
/// body's primary link frame. Returns the single joint through which the chain continues.
const JointDescription* fold(const Tree& tree, const std::string& link, const Pose& H_primary_link,
                             std::vector<std::pair<const LinkDescription*, Pose>>& members,
                             const std::string& body_name) {
  members.emplace_back(tree.d.find_link(link), H_primary_link);
  const JointDescription* next = nullptr;
  auto it = tree.child_joints.find(link);
  if (it == tree.child_joints.end()) return nullptr;
  for (const auto* j : it->second) {
    const JointDescription* found = nullptr;
    if (j->type == JType::Fixed) {
      found = fold(tree, j->child, H_primary_link * j->origin, members, body_name);
    } else {
      found = j;
    }
    if (found) {
      if (next)
        tree.fail("<joint name=\"" + found->name + "\">: the chain branches at body '" + body_name +
                  "' (also continued by joint '" + next->name + "'); only serial chains are supported");
      next = found;
    }
  }
  return next;
}

}  // namespace

SerialChain SerialChain::from_description(const RobotDescription& d) {
  const Tree tree(d);
  SerialChain chain;
  chain.name = d.name;
  chain.base_link = tree.root();
  // Visit everything once to catch cycles hanging off the tree (links not reachable).
  tree.moves_below(chain.base_link);

  std::vector<std::pair<const LinkDescription*, Pose>> members;
  const JointDescription* joint = fold(tree, chain.base_link, Pose::Identity(), members, chain.base_link);
  for (const auto& [link, H] : members)
    for (auto s : link->collisions) {
      s.origin = H * s.origin;
      chain.base_collisions.push_back(s);
    }
  // The base frame is the root link frame, which is the world frame.
  chain.X_world_base = Pose::Identity();

  // H_{B_parent, L_primary(joint's parent)} for the joint being placed. For the base the body
  // frame is the root link frame.
  Pose X_parentbody_parentlink = Pose::Identity();
  // Pose of the joint's parent link in the parent's primary link frame (for fixed-folded parents).
  std::map<std::string, Pose> link_in_primary;
  for (const auto& [link, H] : members) link_in_primary[link->name] = H;

  while (joint) {
    const std::string& body_name = joint->child;
    Joint j;
    j.name = joint->name;
    j.type = joint->type == JType::Prismatic ? Joint::Type::Prismatic : Joint::Type::Revolute;
    j.friction.viscous = joint->damping;
    j.friction.coulomb = joint->friction;
    j.effort_limit = joint->effort;
    j.velocity_limit = joint->velocity;
    if (joint->has_limits && joint->type != JType::Continuous) {
      j.limit.lower = joint->lower;
      j.limit.upper = joint->upper;
    }
    const Mat3 A = align_z_to(joint->axis);
    // H_{B_parent, L_child}(0) = H_{B_parent, L_parentprimary} H_{L_parentprimary, L_parent} origin;
    // then the child body frame is L_child rotated by A.
    const Pose H_parent_jointparent = X_parentbody_parentlink * link_in_primary.at(joint->parent);
    Pose placement = H_parent_jointparent * joint->origin;
    placement.R = placement.R * A;
    j.set_placement(placement);

    members.clear();
    const JointDescription* next = fold(tree, body_name, Pose::Identity(), members, body_name);

    Link link;
    link.name = body_name;
    link.X_body_link = Pose{A.transpose(), Vec3::Zero()};
    // Inertia of all members about the primary link frame L, then expressed in B.
    RigidBodyInertia I_L;
    Mat3 com_axes = Mat3::Identity();
    bool have_axes = false;
    for (const auto& [member, H] : members) {
      if (member->name != body_name) link.folded.push_back(member->name);
      for (auto s : member->collisions) {
        s.origin = H * s.origin;
        link.collisions.push_back(s);
      }
      if (!member->inertial) continue;
      const Pose H_L_inertial = H * member->inertial->origin;
      if (!have_axes) {
        com_axes = H_L_inertial.R;
        have_axes = true;
      }
      const Mat3 Ic_L = H_L_inertial.R * member->inertial->inertia * H_L_inertial.R.transpose();
      I_L = I_L + RigidBodyInertia::from_com(member->inertial->mass, H_L_inertial.p, Ic_L);
    }
    if (!(I_L.mass > 0.0))
      throw DescriptionError(d.source + ": <link name=\"" + body_name + "\">: missing or non-positive mass (moved by joint '" +
                             joint->name + "', a moving body needs an <inertial> with a positive <mass>)");
    link.set_inertia(I_L.expressed_in(link.X_body_link));
    link.X_body_com = link.X_body_link * Pose{com_axes, I_L.com()};

    chain.joints.push_back(j);
    chain.links.push_back(std::move(link));
    link_in_primary.clear();
    for (const auto& [member, H] : members) link_in_primary[member->name] = H;
    X_parentbody_parentlink = chain.links.back().X_body_link;
    joint = next;
  }
  if (!chain.links.empty()) chain.X_tip_flange = chain.links.back().X_body_link;
  return chain;
}

void SerialChain::set_limit_walls(double stiffness, double damping) {
  for (auto& j : joints) {
    j.limit.enabled = j.limit.lower < j.limit.upper;
    j.limit.stiffness = stiffness;
    j.limit.damping = damping;
  }
}

}  // namespace lwr::physics
