// The recursive algorithms. Every body quantity is in its body frame B_i; the joint's
// transformer (relative_pose, relative_twist, torque) and the link's ports (momentum, gravity,
// external wrench) are the only physics they use, so the loops read as the bond graph does:
// twists flow outward through the joints, wrenches flow back inward.
//
// The hot functions are flattened (every small Eigen kernel inlined): GCC otherwise keeps some
// 3x3 products out of line, which doubles the cost of aba() on a 7-joint arm.
#include "lwr/physics/dynamics.hpp"

#if defined(__GNUC__) && !defined(__clang__)
#define LWR_FLATTEN __attribute__((flatten))
#else
#define LWR_FLATTEN
#endif

namespace lwr::physics {

Workspace::Workspace(const SerialChain& chain)
    : X_parent_body(chain.dof()),
      X_world_body(chain.dof()),
      twist(chain.dof()),
      bias_acceleration(chain.dof()),
      acceleration(chain.dof()),
      force(chain.dof()),
      articulated(chain.dof()),
      U(chain.dof()),
      D(chain.dof()),
      u(chain.dof()),
      cos_q(chain.dof()),
      sin_q(chain.dof()) {}

LWR_FLATTEN void forward_kinematics(const SerialChain& chain, Workspace& ws, ConstVectorRef q, ConstVectorRef qd) {
  const int n = chain.dof();
  for (int i = 0; i < n; ++i) {
    const Joint& joint = chain.joints[i];
    ws.X_parent_body[i] = joint.relative_pose(q[i]);
    const Pose& X_world_parent = i == 0 ? chain.X_world_base : ws.X_world_body[i - 1];
    ws.X_world_body[i] = X_world_parent * ws.X_parent_body[i];
    const Twist parent_twist = i == 0 ? Twist::Zero() : adjoint_inverse(ws.X_parent_body[i], ws.twist[i - 1]);
    ws.twist[i] = parent_twist + joint.relative_twist(qd[i]);
  }
}

Pose com_pose(const SerialChain& chain, const Workspace& ws, int i) {
  return ws.X_world_body[i] * chain.links[i].X_body_com;
}

Twist com_twist(const SerialChain& chain, const Workspace& ws, int i) {
  return chain.links[i].com_twist(ws.twist[i]);
}

Pose flange_pose(const SerialChain& chain, const Workspace& ws) {
  if (chain.dof() == 0) return chain.X_world_base;
  return ws.X_world_body[chain.dof() - 1] * chain.X_tip_flange;
}

/// Gravity as the acceleration of the base: a fictitious upward acceleration of the base frame
/// gives every link its weight without a separate gravity port in the loop (Featherstone's
/// trick); the results are identical to adding each link's gravity wrench.
static LWR_INLINE Twist base_acceleration(const SerialChain& chain) {
  return {Vec3::Zero(), -(chain.X_world_base.R.transpose() * chain.gravity)};
}

LWR_FLATTEN void rnea(const SerialChain& chain, Workspace& ws, ConstVectorRef q, ConstVectorRef qd,
                      ConstVectorRef qdd, const Wrench* f_ext, VectorRef tau) {
  const int n = chain.dof();
  const Twist a_base = base_acceleration(chain);
  // Outward: twists and accelerations of each body.
  for (int i = 0; i < n; ++i) {
    const Joint& joint = chain.joints[i];
    const Link& link = chain.links[i];
    const Pose X = joint.relative_pose(q[i]);
    ws.X_parent_body[i] = X;
    const Twist T_rel = joint.relative_twist(qd[i]);
    const Twist& T_parent = i == 0 ? Twist::Zero() : ws.twist[i - 1];
    const Twist& a_parent = i == 0 ? a_base : ws.acceleration[i - 1];
    const Twist T = adjoint_inverse(X, T_parent) + T_rel;
    ws.twist[i] = T;
    ws.acceleration[i] = adjoint_inverse(X, a_parent) + joint.relative_twist(qdd[i]) + ad(T, T_rel);
    // Link balance: the joint must deliver M a + T x* (M T) minus what the outside applies.
    ws.force[i] = link.momentum(ws.acceleration[i]) + ad_dual(T, link.momentum(T));
    if (f_ext) ws.force[i] -= link.external_wrench(f_ext[i]);
  }
  // Inward: the joint torque is the axis component of the transmitted wrench; the rest of the
  // wrench is the reaction carried to the parent link.
  for (int i = n - 1; i >= 0; --i) {
    tau[i] = chain.joints[i].torque(ws.force[i]);
    if (i > 0) ws.force[i - 1] += adjoint_dual(ws.X_parent_body[i], ws.force[i]);
  }
}

void gravity_torques(const SerialChain& chain, Workspace& ws, ConstVectorRef q, VectorRef tau) {
  const VectorX zero = VectorX::Zero(chain.dof());
  rnea(chain, ws, q, zero, zero, nullptr, tau);
}

LWR_FLATTEN void crba(const SerialChain& chain, Workspace& ws, ConstVectorRef q, Eigen::Ref<MatrixX> M) {
  const int n = chain.dof();
  for (int i = 0; i < n; ++i) {
    ws.X_parent_body[i] = chain.joints[i].relative_pose(q[i], ws.cos_q[i], ws.sin_q[i]);
    ws.articulated[i] = chain.links[i].inertia_6x6;
  }
  // Composite inertias: each body plus everything beyond it, in its own frame.
  for (int i = n - 1; i > 0; --i) {
    const ArticulatedInertia Ic =
        chain.joints[i].transmit_inertia(ws.X_parent_body[i], ws.cos_q[i], ws.sin_q[i], ws.articulated[i]);
    ws.articulated[i - 1].A += Ic.A;
    ws.articulated[i - 1].B += Ic.B;
    ws.articulated[i - 1].C += Ic.C;
  }
  for (int i = 0; i < n; ++i) {
    // Wrench needed to give the composite body beyond joint i a unit rate of joint i,
    // carried inward; its axis component at joint j is M(i, j).
    Wrench F = ws.articulated[i] * chain.joints[i].relative_twist(1.0);
    M(i, i) = chain.joints[i].torque(F);
    for (int j = i; j > 0; --j) {
      F = adjoint_dual(ws.X_parent_body[j], F);
      M(i, j - 1) = M(j - 1, i) = chain.joints[j - 1].torque(F);
    }
  }
}

LWR_FLATTEN void aba(const SerialChain& chain, Workspace& ws, ConstVectorRef q, ConstVectorRef qd,
                     ConstVectorRef tau, const Wrench* f_ext, VectorRef qdd) {
  const int n = chain.dof();
  // Pass 1, outward: twists, velocity-product accelerations, rigid-body bias wrenches.
  for (int i = 0; i < n; ++i) {
    const Joint& joint = chain.joints[i];
    const Link& link = chain.links[i];
    const Pose X = joint.relative_pose(q[i], ws.cos_q[i], ws.sin_q[i]);
    ws.X_parent_body[i] = X;
    const Twist T_rel = joint.relative_twist(qd[i]);
    const Twist T = i == 0 ? T_rel : adjoint_inverse(X, ws.twist[i - 1]) + T_rel;
    ws.twist[i] = T;
    ws.bias_acceleration[i] = ad(T, T_rel);
    ws.force[i] = ad_dual(T, link.momentum(T));
    if (f_ext) ws.force[i] -= link.external_wrench(f_ext[i]);
    ws.articulated[i] = link.inertia_6x6;
  }
  // Pass 2, inward: articulated inertias and bias wrenches, each joint's free direction
  // projected out before the body is seen through the joint by its parent.
  for (int i = n - 1; i >= 0; --i) {
    const Joint& joint = chain.joints[i];
    const ArticulatedInertia& IA = ws.articulated[i];
    // U = IA S and D = S^T IA S: with S = e_z, a column and a diagonal entry of IA.
    Wrench U;
    if (joint.type == Joint::Type::Revolute) {
      U.moment = IA.A.col(2);
      U.force = IA.B.row(2).transpose();
    } else {
      U.moment = IA.B.col(2);
      U.force = IA.C.col(2);
    }
    const double D = joint.torque(U);
    const double u = tau[i] - joint.torque(ws.force[i]);
    ws.U[i] = U;
    ws.D[i] = D;
    ws.u[i] = u;
    if (i == 0) break;
    const double inv_D = 1.0 / D;
    // Ia = IA - U U^T / D, blockwise, symmetric blocks by their upper triangle.
    ArticulatedInertia Ia;
    const Vec3 Um = U.moment * inv_D, Uf = U.force * inv_D;
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c) {
        Ia.A(r, c) = Ia.A(c, r) = IA.A(r, c) - Um[r] * U.moment[c];
        Ia.C(r, c) = Ia.C(c, r) = IA.C(r, c) - Uf[r] * U.force[c];
      }
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) Ia.B(r, c) = IA.B(r, c) - Um[r] * U.force[c];
    const Wrench pa = ws.force[i] + Ia * ws.bias_acceleration[i] + U * (u * inv_D);
    const Pose& X = ws.X_parent_body[i];
    const ArticulatedInertia Ip = joint.transmit_inertia(X, ws.cos_q[i], ws.sin_q[i], Ia);
    ArticulatedInertia& parent = ws.articulated[i - 1];
    parent.A += Ip.A;
    parent.B += Ip.B;
    parent.C += Ip.C;
    ws.force[i - 1] += adjoint_dual(X, pa);
  }
  // Pass 3, outward: accelerations.
  const Twist a_base = base_acceleration(chain);
  for (int i = 0; i < n; ++i) {
    const Joint& joint = chain.joints[i];
    const Twist& a_parent = i == 0 ? a_base : ws.acceleration[i - 1];
    const Twist a = adjoint_inverse(ws.X_parent_body[i], a_parent) + ws.bias_acceleration[i];
    const Wrench& U = ws.U[i];
    const double qdd_i = (ws.u[i] - (U.moment.dot(a.angular) + U.force.dot(a.linear))) / ws.D[i];
    qdd[i] = qdd_i;
    ws.acceleration[i] = a + joint.relative_twist(qdd_i);
  }
}

double kinetic_energy(const SerialChain& chain, const Workspace& ws) {
  double e = 0.0;
  for (int i = 0; i < chain.dof(); ++i) e += 0.5 * power(chain.links[i].momentum(ws.twist[i]), ws.twist[i]);
  return e;
}

double potential_energy(const SerialChain& chain, const Workspace& ws) {
  double e = 0.0;
  for (int i = 0; i < chain.dof(); ++i) {
    const Vec3 com_W = ws.X_world_body[i].transform_point(chain.links[i].inertia.com());
    e -= chain.links[i].inertia.mass * chain.gravity.dot(com_W);
  }
  return e;
}

void link_jacobian(const SerialChain& chain, const Workspace& ws, int i, Eigen::Ref<MatrixX> J) {
  J.setZero();
  const Pose X_world_com = com_pose(chain, ws, i);
  for (int j = 0; j <= i; ++j) {
    // Joint j's unit motion, in W, re-expressed in link i's CoM frame.
    const Twist S_W = adjoint(ws.X_world_body[j], chain.joints[j].relative_twist(1.0));
    const Twist S_C = adjoint_inverse(X_world_com, S_W);
    J.block<3, 1>(0, j) = S_C.angular;
    J.block<3, 1>(3, j) = S_C.linear;
  }
}

JointEffects passive_torques(const SerialChain& chain, ConstVectorRef q, ConstVectorRef qd, VectorRef tau_passive) {
  JointEffects effects;
  for (int i = 0; i < chain.dof(); ++i) {
    const Joint& joint = chain.joints[i];
    const double tf = joint.friction.torque(qd[i]);
    const double tw = joint.limit.torque(q[i], qd[i]);
    tau_passive[i] = tf + tw;
    effects.friction_dissipation -= tf * qd[i];
    effects.wall_dissipation += joint.limit.dissipation(q[i], qd[i]);
    effects.wall_energy += joint.limit.energy(q[i]);
  }
  return effects;
}

}  // namespace lwr::physics
