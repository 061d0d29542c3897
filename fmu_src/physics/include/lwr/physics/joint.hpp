// The one-DOF joint component of the serial-link model.
//
// In the bond graph a joint is a modulated transformer between the joint port (torque, rate)
// and the relative twist of the two links it connects, plus the constitutive relations of
// whatever acts inside the joint (friction, the limit walls). Here:
//   relative twist   T_rel = S qd           (S the unit motion axis, in the child body frame)
//   joint torque     tau   = S^T W          (W the wrench transmitted to the child body)
// so the power tau qd equals W . T_rel exactly.
//
// Frames. Each moving body carries a body frame B whose z axis is the joint axis (the URDF
// link frame L rotated once, at assembly, so that z points along <axis>). Then S is e_z
// (angular part for revolute, linear part for prismatic) and the joint's motion is Rz(q) or
// Tz(q): the hot loops need no general axis.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "lwr/physics/screw.hpp"
#include "lwr/physics/sincos.hpp"

namespace lwr::physics {

/// Friction inside a joint: viscous damping, Coulomb friction and a Stribeck peak (friction
/// higher at break-away than in steady sliding), regularised with tanh so that the right-hand
/// side of the ODE stays smooth:
///   tau_friction = -(viscous qd + (coulomb + stribeck exp(-(qd / stribeck_velocity)^2)) tanh(qd / velocity_scale)).
/// Below |qd| = velocity_scale [rad/s] the Coulomb part behaves as a viscous damper of
/// (coulomb + stribeck) / velocity_scale, which is how a "stuck" joint creeps under a load below
/// the friction level. The default 0.01 rad/s (0.6 deg/s) is below the speeds of interest of the
/// arm and large enough that the damper it implies (coulomb/0.01) is not stiff for an explicit
/// integrator at the millisecond scale. The Stribeck peak (the real arm's joint 5 breaks away at
/// about twice its sliding friction, docs/identification.md) decays over stribeck_velocity; with
/// stribeck = 0 the model is viscous + Coulomb. Every term opposes the motion (tau qd <= 0).
struct JointFriction {
  double viscous = 0.0;            ///< [N.m.s/rad] or [N.s/m], >= 0
  double coulomb = 0.0;            ///< [N.m] or [N], >= 0
  double velocity_scale = 0.01;    ///< [rad/s] or [m/s], > 0
  double stribeck = 0.0;           ///< [N.m] or [N], >= 0: break-away friction above the Coulomb level
  double stribeck_velocity = 0.1;  ///< [rad/s] or [m/s], > 0: rate over which the Stribeck peak decays

  /// Friction torque acting on the joint [N.m].
  double torque(double qd) const {
    const double level = sliding_level(qd);
    return -(viscous * qd + (level != 0.0 ? level * std::tanh(qd / velocity_scale) : 0.0));
  }

  /// d torque / d qd [N.m.s/rad] in closed form (the Jacobian an implicit integrator needs):
  ///   -(viscous + level (1 - tanh^2) / velocity_scale - 2 stribeck e qd tanh / stribeck_velocity^2)
  /// with e = exp(-(qd / stribeck_velocity)^2), level = coulomb + stribeck e. It is <= 0 except
  /// where the Stribeck peak falls off faster than the viscous term rises.
  double derivative(double qd) const {
    const double level = sliding_level(qd);
    double d = viscous;
    if (level != 0.0) {
      const double th = std::tanh(qd / velocity_scale);
      d += level * (1.0 - th * th) / velocity_scale;
      if (stribeck != 0.0) {
        const double u = qd / stribeck_velocity;
        d -= 2.0 * stribeck * std::exp(-u * u) * u / stribeck_velocity * th;
      }
    }
    return -d;
  }

  /// -d torque / d qd: the damping the friction acts with at qd [N.m.s/rad] or [N.s/m], >= 0
  /// (largest at rest, where the regularised Coulomb term is steepest). Where a Stribeck peak
  /// decays the friction curve falls (derivative() > 0) and this is 0, so that the W-method's
  /// M + gamma h D stays positive definite (it needs only an approximation of the Jacobian).
  double damping(double qd) const {
    if (stribeck != 0.0) return std::max(0.0, -derivative(qd));
    if (coulomb == 0.0) return viscous;
    const double sech = 1.0 / std::cosh(qd / velocity_scale);
    return viscous + coulomb / velocity_scale * sech * sech;
  }

  /// An upper bound of |d torque / d qd| over every rate [N.m.s/rad]: viscous +
  /// (coulomb + stribeck) / velocity_scale + sqrt(2/e) stribeck / stribeck_velocity (the largest
  /// slope of the Stribeck decay). The fixed-step solvers' stability check uses it.
  double max_damping() const {
    return viscous + (coulomb + stribeck) / velocity_scale + 0.8577638849607068 * stribeck / stribeck_velocity;
  }

 private:
  /// The sliding friction level at a rate [N.m]: coulomb + stribeck exp(-(qd / stribeck_velocity)^2).
  double sliding_level(double qd) const {
    if (stribeck == 0.0) return coulomb;
    const double u = qd / stribeck_velocity;
    return coulomb + stribeck * std::exp(-u * u);
  }
};

/// The joint-limit collision block: beyond a limit a spring-damper wall pushes the joint back,
///   q > upper:  tau = -(stiffness * (q - upper) + damping * max(qd, 0))
///   q < lower:  tau = +(stiffness * (lower - q) + damping * max(-qd, 0))
/// The damper acts only while the joint moves into the wall, so the wall never pulls the joint
/// back towards itself ("glue"), and the torque always points out of the wall.
struct JointLimitWall {
  bool enabled = false;
  double lower = 0.0;        ///< [rad] or [m]
  double upper = 0.0;
  double stiffness = 0.0;    ///< [N.m/rad] or [N/m]
  double damping = 0.0;      ///< [N.m.s/rad] or [N.s/m]

  double torque(double q, double qd) const {
    if (!enabled) return 0.0;
    if (q > upper) return -(stiffness * (q - upper) + damping * std::max(qd, 0.0));
    if (q < lower) return stiffness * (lower - q) + damping * std::max(-qd, 0.0);
    return 0.0;
  }
  /// Whether q is beyond a limit (in a wall).
  bool engaged(double q) const { return enabled && (q > upper || q < lower); }
  /// Energy stored in the wall's spring [J].
  double energy(double q) const {
    if (!enabled) return 0.0;
    const double pen = q > upper ? q - upper : (q < lower ? lower - q : 0.0);
    return 0.5 * stiffness * pen * pen;
  }
  /// Power dissipated by the wall's damper [W], >= 0.
  double dissipation(double q, double qd) const {
    if (!enabled) return 0.0;
    if (q > upper) return damping * std::max(qd, 0.0) * qd;
    if (q < lower) return damping * std::max(-qd, 0.0) * (-qd);
    return 0.0;
  }
};

class Joint {
 public:
  enum class Type { Revolute, Prismatic };

  std::string name;
  Type type = Type::Revolute;
  /// H_{B_parent, B_child} at q = 0: where the joint sits on its parent body (set_placement()).
  Pose placement;
  bool placement_is_permutation = false;
  /// When placement_is_permutation: placement.R(i, placement_perm[i]) = placement_sign[i], the
  /// other entries zero, so (R x)_i = placement_sign[i] x[placement_perm[i]] ...
  int placement_perm[3] = {0, 1, 2};
  double placement_sign[3] = {1.0, 1.0, 1.0};
  /// ... and (R^T x)_k = placement_sign_T[k] x[placement_perm_T[k]].
  int placement_perm_T[3] = {0, 1, 2};
  double placement_sign_T[3] = {1.0, 1.0, 1.0};
  /// When placement_is_permutation: the index of placement.R in kAxisRotations, else -1.
  int placement_axis_rotation = -1;
  /// placement.p expressed in the joint frame J (R^T p): the child origin at q = 0 as seen from
  /// the parent origin, in the axes that the joint's motion is simple in (see Motion).
  Vec3 placement_p_J = Vec3::Zero();
  JointFriction friction;
  JointLimitWall limit;
  double effort_limit = 0.0;     ///< from the URDF, informative [N.m]
  double velocity_limit = 0.0;   ///< from the URDF, informative [rad/s]

  /// Sets the placement and what the recursive loops derive from it (so set it only here):
  /// whether its rotation is a signed permutation (axes aligned, as in most arms), which lets
  /// them skip the constant rotation, its index in kAxisRotations, and placement_p_J.
  void set_placement(const Pose& H) {
    placement = H;
    // Offsets below 1e-15 |p| are the rounding residue of the URDF's rotations (cos(pi/2) is
    // 6e-17, not 0); exact zeros let the recursive loops skip whole single-axis shifts.
    const double p_scale = 1e-15 * H.p.norm();
    for (int i = 0; i < 3; ++i)
      if (std::abs(placement.p[i]) <= p_scale) placement.p[i] = 0.0;
    placement_is_permutation = true;
    for (int i = 0; i < 3; ++i) {
      int nonzero = 0;
      for (int j = 0; j < 3; ++j) {
        const double v = H.R(i, j);
        if (std::abs(std::abs(v) - 1.0) < 1e-15) {
          placement_perm[i] = j;
          placement_sign[i] = v > 0 ? 1.0 : -1.0;
          ++nonzero;
        } else if (std::abs(v) > 1e-15) {
          nonzero = 2;
        }
      }
      if (nonzero != 1) placement_is_permutation = false;
    }
    if (placement_is_permutation) {
      // Snap to the exact permutation, so both code paths use the same rotation.
      placement.R.setZero();
      for (int i = 0; i < 3; ++i) placement.R(i, placement_perm[i]) = placement_sign[i];
      for (int i = 0; i < 3; ++i) {
        placement_perm_T[placement_perm[i]] = i;
        placement_sign_T[placement_perm[i]] = placement_sign[i];
      }
    }
    placement_axis_rotation = -1;
    for (int k = 0; placement_is_permutation && k < 24; ++k) {
      const AxisRotation& r = kAxisRotations.rotation[k];
      bool same = true;
      for (int i = 0; i < 3; ++i) same = same && r.perm[i] == placement_perm[i] && r.sign[i] == placement_sign[i];
      if (same) placement_axis_rotation = k;
    }
    placement_p_J = placement.R.transpose() * placement.p;
  }

  /// The joint's motion at one q in the factored form the recursive loops use. With J the joint
  /// frame (the child frame at q = 0, H_{B_parent, J} = placement), relative_pose(q) is
  ///   R_{parent,child} = placement.R Rz(c, s),   p_{parent,child} = placement.R r,
  /// where Rz(c, s) is the rotation about z with c = cos q, s = sin q (identity for a prismatic
  /// joint) and r [m] is the child origin relative to the parent origin in J's axes (placement_p_J,
  /// plus q e_z for a prismatic joint). Every transformation through the joint then splits into
  /// a rotation about z (4 multiplications per vector), a shift by r, and the constant placement
  /// rotation (a signed permutation in most arms: no arithmetic at all).
  struct Motion {
    double c = 1.0;
    double s = 0.0;
    Vec3 r = Vec3::Zero();
  };
  LWR_INLINE void motion(double q, Motion& m) const {
    m.r[0] = placement_p_J[0];
    m.r[1] = placement_p_J[1];
    if (type == Type::Revolute) {
      sin_cos(q, m.s, m.c);
      m.r[2] = placement_p_J[2];
    } else {
      m.c = 1.0;
      m.s = 0.0;
      m.r[2] = placement_p_J[2] + q;
    }
  }

  /// placement.R x, by picking and negating coordinates when the placement is axis aligned.
  LWR_INLINE Vec3 placement_rotate(const Vec3& x) const {
    if (!placement_is_permutation) return placement.R * x;
    return {placement_sign[0] * x[placement_perm[0]], placement_sign[1] * x[placement_perm[1]],
            placement_sign[2] * x[placement_perm[2]]};
  }
  /// placement.R^T x.
  LWR_INLINE Vec3 placement_unrotate(const Vec3& x) const {
    if (!placement_is_permutation) return placement.R.transpose() * x;
    return {placement_sign_T[0] * x[placement_perm_T[0]], placement_sign_T[1] * x[placement_perm_T[1]],
            placement_sign_T[2] * x[placement_perm_T[2]]};
  }

  /// The parent's twist (in B_parent) seen in the child frame, Ad^-1 T_parent with
  /// Ad = Ad_{H_{B_parent, B_child}(q)}: the same as adjoint_inverse(relative_pose(q), T_parent).
  LWR_INLINE Twist twist_to_child(const Motion& m, const Twist& T_parent) const {
    // In J's axes: omega_J = R^T omega, v_J = R^T v + omega_J x r (the velocity of the point
    // that is the child origin); then into the child axes with Rz^T.
    const Vec3 w = placement_unrotate(T_parent.angular);
    const Vec3 u = placement_unrotate(T_parent.linear);
    const double v0 = u[0] + (w[1] * m.r[2] - w[2] * m.r[1]);
    const double v1 = u[1] + (w[2] * m.r[0] - w[0] * m.r[2]);
    const double v2 = u[2] + (w[0] * m.r[1] - w[1] * m.r[0]);
    Twist T;
    T.angular[0] = m.c * w[0] + m.s * w[1];
    T.angular[1] = m.c * w[1] - m.s * w[0];
    T.angular[2] = w[2];
    T.linear[0] = m.c * v0 + m.s * v1;
    T.linear[1] = m.c * v1 - m.s * v0;
    T.linear[2] = v2;
    return T;
  }

  /// A wrench on the child (in B_child, about its origin) seen by the parent, about the parent
  /// origin in B_parent: the same as adjoint_dual(relative_pose(q), W_child), the dual of
  /// twist_to_child().
  LWR_INLINE Wrench wrench_to_parent(const Motion& m, const Wrench& W_child) const {
    // Into J's axes with Rz, the moment taken about the parent origin (+ r x F), then R.
    const Vec3& n = W_child.moment;
    const Vec3& f = W_child.force;
    const double f0 = m.c * f[0] - m.s * f[1], f1 = m.s * f[0] + m.c * f[1], f2 = f[2];
    const double n0 = m.c * n[0] - m.s * n[1] + (m.r[1] * f2 - m.r[2] * f1);
    const double n1 = m.s * n[0] + m.c * n[1] + (m.r[2] * f0 - m.r[0] * f2);
    const double n2 = n[2] + (m.r[0] * f1 - m.r[1] * f0);
    return {placement_rotate(Vec3(n0, n1, n2)), placement_rotate(Vec3(f0, f1, f2))};
  }

  /// H_{B_parent, B_child}(q) = placement * Rz(q)  (or * Tz(q) for a prismatic joint).
  /// Also returns cos q and sin q (1 and 0 for a prismatic joint) for transmit_inertia().
  LWR_INLINE Pose relative_pose(double q, double& c, double& s) const {
    Pose H;
    if (type == Type::Revolute) {
      sin_cos(q, s, c);
      // placement.R * Rz(q): only the first two columns change.
      H.R.col(0) = c * placement.R.col(0) + s * placement.R.col(1);
      H.R.col(1) = -s * placement.R.col(0) + c * placement.R.col(1);
      H.R.col(2) = placement.R.col(2);
      H.p = placement.p;
    } else {
      c = 1.0;
      s = 0.0;
      H.R = placement.R;
      H.p = placement.p + placement.R.col(2) * q;
    }
    return H;
  }
  LWR_INLINE Pose relative_pose(double q) const {
    double c, s;
    return relative_pose(q, c, s);
  }

  /// The articulated inertia of the child, about its origin in B_child, as seen by the parent
  /// through this joint: Ad^-T I Ad^-1 with Ad = Ad_{H_{B_parent, B_child}(q)}. X is
  /// relative_pose(q, c, s). With an axis-aligned placement the rotation costs only Rz(q).
  LWR_INLINE ArticulatedInertia transmit_inertia(const Pose& X, double c, double s, const ArticulatedInertia& I) const {
    if (!placement_is_permutation) return transform_to_parent(X, I);
    const int* perm = placement_perm;
    const double* sign = placement_sign;
    if (type == Type::Revolute) {
      return detail::shift(X.p, detail::permute(perm, sign, detail::rotate_about_z(c, s, I.A)),
                           detail::permute(perm, sign, detail::rotate_about_z(c, s, I.B)),
                           detail::permute(perm, sign, detail::rotate_about_z(c, s, I.C)));
    }
    return detail::shift(X.p, detail::permute(perm, sign, I.A), detail::permute(perm, sign, I.B),
                         detail::permute(perm, sign, I.C));
  }

  /// The joint's transformer from rate to twist: T_rel = S qd, in the child body frame.
  LWR_INLINE Twist relative_twist(double qd) const {
    Twist T;
    if (type == Type::Revolute) T.angular.z() = qd;
    else T.linear.z() = qd;
    return T;
  }

  /// The transpose of the same transformer: the joint torque that a wrench W (in the child
  /// body frame, about its origin) exerts along the joint axis, tau = S^T W.
  LWR_INLINE double torque(const Wrench& W) const {
    return type == Type::Revolute ? W.moment.z() : W.force.z();
  }

  /// Torque of everything inside the joint besides the actuator: friction and limit walls.
  double passive_torque(double q, double qd) const { return friction.torque(qd) + limit.torque(q, qd); }
};

}  // namespace lwr::physics
