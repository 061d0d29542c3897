#include "kdl_reference.hpp"

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <map>
#include <stdexcept>

namespace lwr::physics::testing {
namespace {

KDL::Vector kdl(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
KDL::Rotation kdl(const Mat3& R) {
  return {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)};
}
KDL::Frame kdl(const Pose& H) { return {kdl(H.R), kdl(H.p)}; }

KDL::RigidBodyInertia inertia(const LinkDescription& link) {
  if (!link.inertial) return KDL::RigidBodyInertia::Zero();
  const auto& in = *link.inertial;
  const Mat3 Ic = in.origin.R * in.inertia * in.origin.R.transpose();  // in link axes, about the CoM
  return KDL::RigidBodyInertia(in.mass, kdl(in.origin.p),
                               KDL::RotationalInertia(Ic(0, 0), Ic(1, 1), Ic(2, 2), Ic(0, 1), Ic(0, 2), Ic(1, 2)));
}

}  // namespace

KdlReference::KdlReference(const RobotDescription& d, const Vec3& gravity) : gravity_(kdl(gravity)) {
  std::map<std::string, const JointDescription*> child_joint_of;  // parent link -> joint
  std::map<std::string, bool> is_child;
  for (const auto& j : d.joints) {
    child_joint_of[j.parent] = &j;
    is_child[j.child] = true;
  }
  std::string link;
  for (const auto& l : d.links)
    if (!is_child.count(l.name)) link = l.name;
  // Walk the chain from the root; the root link's own inertia is fixed to the world.
  while (child_joint_of.count(link)) {
    const JointDescription& j = *child_joint_of.at(link);
    const KDL::Frame origin = kdl(j.origin);
    KDL::Joint joint;
    const KDL::Vector axis = origin.M * kdl(j.axis);
    switch (j.type) {
      case JointDescription::Type::Fixed:
        joint = KDL::Joint(j.name, KDL::Joint::None);
        break;
      case JointDescription::Type::Prismatic:
        joint = KDL::Joint(j.name, origin.p, axis, KDL::Joint::TransAxis);
        break;
      default:
        joint = KDL::Joint(j.name, origin.p, axis, KDL::Joint::RotAxis);
    }
    if (j.type != JointDescription::Type::Fixed) moving_segment_.push_back(static_cast<int>(chain_.getNrOfSegments()));
    chain_.addSegment(KDL::Segment(j.child, joint, origin, inertia(*d.find_link(j.child))));
    link = j.child;
  }
}

KdlReference::~KdlReference() = default;

int KdlReference::dof() const { return static_cast<int>(chain_.getNrOfJoints()); }

static KDL::JntArray jnt(const VectorX& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  a.data = v;
  return a;
}

VectorX KdlReference::inverse_dynamics(const VectorX& q, const VectorX& qd, const VectorX& qdd, const Wrench* f_ext,
                                       const SerialChain& ours) const {
  KDL::ChainIdSolver_RNE solver(chain_, gravity_);
  KDL::Wrenches wrenches(chain_.getNrOfSegments(), KDL::Wrench::Zero());
  if (f_ext) {
    for (int i = 0; i < dof(); ++i) {
      // KDL takes the wrench in the segment's tip frame (the URDF link frame L), about L's origin.
      const Link& link = ours.links[i];
      const Pose X_link_com = link.X_body_link.inverse() * link.X_body_com;
      const Wrench W_L = adjoint_dual(X_link_com, f_ext[i]);
      wrenches[moving_segment_[i]] = KDL::Wrench(kdl(W_L.force), kdl(W_L.moment));
    }
  }
  KDL::JntArray tau(dof());
  if (solver.CartToJnt(jnt(q), jnt(qd), jnt(qdd), wrenches, tau) < 0) throw std::runtime_error("KDL RNE failed");
  return tau.data;
}

MatrixX KdlReference::mass_matrix(const VectorX& q) const {
  KDL::ChainDynParam dyn(chain_, gravity_);
  KDL::JntSpaceInertiaMatrix M(dof());
  dyn.JntToMass(jnt(q), M);
  return M.data;
}

VectorX KdlReference::coriolis(const VectorX& q, const VectorX& qd) const {
  KDL::ChainDynParam dyn(chain_, gravity_);
  KDL::JntArray c(dof());
  dyn.JntToCoriolis(jnt(q), jnt(qd), c);
  return c.data;
}

VectorX KdlReference::gravity(const VectorX& q) const {
  KDL::ChainDynParam dyn(chain_, gravity_);
  KDL::JntArray g(dof());
  dyn.JntToGravity(jnt(q), g);
  return g.data;
}

Pose KdlReference::link_frame(const VectorX& q, int i) const {
  KDL::ChainFkSolverPos_recursive fk(chain_);
  KDL::Frame F;
  fk.JntToCart(jnt(q), F, moving_segment_[i] + 1);
  Pose H;
  for (int r = 0; r < 3; ++r) {
    H.p[r] = F.p[r];
    for (int c = 0; c < 3; ++c) H.R(r, c) = F.M(r, c);
  }
  return H;
}

}  // namespace lwr::physics::testing
