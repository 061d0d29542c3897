// The rigid link component of the serial-link model.
//
// In the bond graph a link is an inertia (I-element) on the link's twist, with ports: the
// joint reaction wrenches at both ends (the joint that moves it, and the joint it carries),
// gravity, and one external wrench (the collision port). All body quantities are in the link's
// body frame B (its joint axis along z, see joint.hpp). Besides B a link has:
//   - L, the URDF link frame (where the URDF's collision shapes and child joints are given),
//   - C, the centre-of-mass frame: origin at the CoM, axes of the URDF inertial origin. External
//     wrenches arrive expressed in C about its origin; the FMU's link pose and twist outputs are
//     those of C.
#pragma once

#include <string>
#include <vector>

#include "lwr/physics/robot_description.hpp"
#include "lwr/physics/screw.hpp"

namespace lwr::physics {

class Link {
 public:
  std::string name;               ///< the URDF link moved by this body's joint
  std::vector<std::string> folded;  ///< URDF links fixed to it and folded into it
  RigidBodyInertia inertia;       ///< about B's origin, in B (all folded links included)
  ArticulatedInertia inertia_6x6; ///< the same as a 6x6 operator (set with set_inertia())
  /// The same about the centre of mass, as aba() uses it (set with set_inertia()): the CoM in
  /// B [m] and the rotational inertia about it in B's axes [kg.m^2].
  Vec3 com_B = Vec3::Zero();
  Mat3 inertia_at_com_B = Mat3::Zero();
  Pose X_body_com;                ///< H_BC
  Pose X_body_link;               ///< H_BL
  std::vector<CollisionShape> collisions;  ///< shapes posed in the link frame L

  void set_inertia(const RigidBodyInertia& I) {
    inertia = I;
    inertia_6x6 = ArticulatedInertia::from(I);
    com_B = I.com();
    inertia_at_com_B = I.inertia_at_com();
  }

  /// Momentum port: the wrench M T of the link moving with twist T (in B).
  LWR_INLINE Wrench momentum(const Twist& T_B) const { return inertia * T_B; }

  /// Gravity port: the gravity wrench on the link, about B's origin in B, given the gravity
  /// acceleration g_B [m/s^2] expressed in B.
  LWR_INLINE Wrench gravity_wrench(const Vec3& g_B) const {
    const Vec3 force = inertia.mass * g_B;
    return {inertia.first_moment.cross(g_B), force};
  }

  /// External (collision) port: a wrench applied at the CoM and expressed in C, as seen in B.
  LWR_INLINE Wrench external_wrench(const Wrench& W_C) const { return adjoint_dual(X_body_com, W_C); }

  /// Twist of the CoM frame expressed in C, given the body twist in B.
  LWR_INLINE Twist com_twist(const Twist& T_B) const { return adjoint_inverse(X_body_com, T_B); }
};

}  // namespace lwr::physics
