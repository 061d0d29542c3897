// Screw algebra of the serial-link model: poses (H-matrices), twists, wrenches, their adjoint
// maps, and rigid-body / articulated inertias.
//
// Conventions, used everywhere in lwr::physics:
// - A pose H_AB = (R_AB, p_AB) is the pose of frame B in frame A: x_A = R_AB x_B + p_AB.
// - A twist T = (omega, v) is angular first: omega the angular velocity, v the velocity of the
//   point at the origin of the frame it is expressed in. Units rad/s and m/s.
// - A wrench W = (tau, F) is moment first: tau the moment about the origin of the frame it is
//   expressed in, F the force. Units N.m and N. The power of a wrench on a twist, both in the
//   same frame, is W . T = tau . omega + F . v [W].
// - Ad_H maps twists from frame B to frame A (T_A = Ad_{H_AB} T_B); its transpose maps wrenches
//   the other way (W_B = Ad_{H_AB}^T W_A), so power is frame independent. These are the
//   modulated transformers of the bond-graph model.
//
// Everything here is fixed-size and allocation free; the 6x6 operators are kept as 3x3 blocks,
// which is both clearer and faster than general 6x6 products for these sparse structures.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#if defined(__GNUC__)
#define LWR_INLINE inline __attribute__((always_inline))
#else
#define LWR_INLINE inline
#endif

namespace lwr::physics {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// The skew-symmetric matrix [a]x with [a]x b = a x b.
LWR_INLINE Mat3 skew(const Vec3& a) {
  Mat3 m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

/// Twist (omega [rad/s], v [m/s]): angular velocity and velocity of the frame's origin point,
/// both expressed in that frame. Also used for spatial accelerations (rad/s^2, m/s^2).
struct Twist {
  Vec3 angular = Vec3::Zero();
  Vec3 linear = Vec3::Zero();

  static Twist Zero() { return {}; }
  LWR_INLINE Twist operator+(const Twist& o) const { return {angular + o.angular, linear + o.linear}; }
  LWR_INLINE Twist operator-(const Twist& o) const { return {angular - o.angular, linear - o.linear}; }
  LWR_INLINE Twist operator*(double s) const { return {angular * s, linear * s}; }
  LWR_INLINE Twist& operator+=(const Twist& o) {
    angular += o.angular;
    linear += o.linear;
    return *this;
  }
};

/// Wrench (tau [N.m], F [N]): moment about the frame's origin and force, expressed in that frame.
struct Wrench {
  Vec3 moment = Vec3::Zero();
  Vec3 force = Vec3::Zero();

  static Wrench Zero() { return {}; }
  LWR_INLINE Wrench operator+(const Wrench& o) const { return {moment + o.moment, force + o.force}; }
  LWR_INLINE Wrench operator-(const Wrench& o) const { return {moment - o.moment, force - o.force}; }
  LWR_INLINE Wrench operator*(double s) const { return {moment * s, force * s}; }
  LWR_INLINE Wrench& operator+=(const Wrench& o) {
    moment += o.moment;
    force += o.force;
    return *this;
  }
  LWR_INLINE Wrench& operator-=(const Wrench& o) {
    moment -= o.moment;
    force -= o.force;
    return *this;
  }
};

/// Power of a wrench acting on a twist, both expressed in the same frame [W].
LWR_INLINE double power(const Wrench& w, const Twist& t) {
  return w.moment.dot(t.angular) + w.force.dot(t.linear);
}

/// Homogeneous transformation H_AB = (R_AB, p_AB): the pose of frame B in frame A.
struct Pose {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();

  static Pose Identity() { return {}; }
  /// H_AC = H_AB * H_BC.
  LWR_INLINE Pose operator*(const Pose& bc) const { return {R * bc.R, R * bc.p + p}; }
  /// H_BA = H_AB^-1.
  LWR_INLINE Pose inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
  /// A point given in B, expressed in A.
  LWR_INLINE Vec3 transform_point(const Vec3& x_B) const { return R * x_B + p; }
};

/// Ad_{H_AB} T_B: a twist of frame-B coordinates re-expressed in frame A (same body motion).
LWR_INLINE Twist adjoint(const Pose& H_AB, const Twist& T_B) {
  const Vec3 omega = H_AB.R * T_B.angular;
  return {omega, H_AB.R * T_B.linear + H_AB.p.cross(omega)};
}

/// Ad_{H_AB}^-1 T_A = Ad_{H_BA} T_A: a twist in A re-expressed in B.
LWR_INLINE Twist adjoint_inverse(const Pose& H_AB, const Twist& T_A) {
  return {H_AB.R.transpose() * T_A.angular,
          H_AB.R.transpose() * (T_A.linear + T_A.angular.cross(H_AB.p))};
}

/// Ad_{H_AB}^-T W_B: a wrench given in B re-expressed in A (the dual of adjoint()),
/// i.e. moment taken about A's origin.
LWR_INLINE Wrench adjoint_dual(const Pose& H_AB, const Wrench& W_B) {
  const Vec3 force = H_AB.R * W_B.force;
  return {H_AB.R * W_B.moment + H_AB.p.cross(force), force};
}

/// Ad_{H_AB}^T W_A: a wrench given in A re-expressed in B (the transpose of adjoint()).
LWR_INLINE Wrench adjoint_transpose(const Pose& H_AB, const Wrench& W_A) {
  return {H_AB.R.transpose() * (W_A.moment - H_AB.p.cross(W_A.force)),
          H_AB.R.transpose() * W_A.force};
}

/// ad_T S = [T, S], the Lie bracket of twists (velocity-product terms: T x S).
LWR_INLINE Twist ad(const Twist& T, const Twist& S) {
  return {T.angular.cross(S.angular), T.angular.cross(S.linear) + T.linear.cross(S.angular)};
}

/// ad_T^T W, the dual bracket: the rate of change of a momentum wrench W carried by twist T
/// appears as -ad_T^T W. Written here with the sign of Featherstone's T x* W.
LWR_INLINE Wrench ad_dual(const Twist& T, const Wrench& W) {
  return {T.angular.cross(W.moment) + T.linear.cross(W.force), T.angular.cross(W.force)};
}

/// Rigid-body inertia about the origin of the frame it is expressed in: mass m [kg], first
/// moment h = m c [kg.m] (c the centre of mass), rotational inertia I_o about the origin
/// [kg.m^2]. The momentum of a body moving with twist T is M T:
///   angular momentum about o = I_o omega + h x v,   linear momentum = m v - h x omega.
struct RigidBodyInertia {
  double mass = 0.0;
  Vec3 first_moment = Vec3::Zero();
  Mat3 rotational = Mat3::Zero();

  /// From mass, centre of mass c and inertia I_c about the centre of mass (same axes).
  static RigidBodyInertia from_com(double mass, const Vec3& com, const Mat3& inertia_at_com) {
    const Mat3 cx = skew(com);
    return {mass, mass * com, inertia_at_com - mass * cx * cx};
  }
  Vec3 com() const { return mass > 0.0 ? Vec3(first_moment / mass) : Vec3::Zero(); }
  Mat3 inertia_at_com() const {
    const Vec3 c = com();
    const Mat3 cx = skew(c);
    return rotational + mass * cx * cx;
  }

  /// Momentum wrench M T.
  LWR_INLINE Wrench operator*(const Twist& T) const {
    return {rotational * T.angular + first_moment.cross(T.linear),
            mass * T.linear - first_moment.cross(T.angular)};
  }
  RigidBodyInertia operator+(const RigidBodyInertia& o) const {
    return {mass + o.mass, first_moment + o.first_moment, rotational + o.rotational};
  }
  /// The same body expressed in frame A, given the inertia in B and H_AB.
  RigidBodyInertia expressed_in(const Pose& H_AB) const {
    const Vec3 c_A = H_AB.transform_point(com());
    const Mat3 Ic_A = H_AB.R * inertia_at_com() * H_AB.R.transpose();
    return from_com(mass, c_A, Ic_A);
  }
};

/// Articulated-body inertia, a symmetric 6x6 operator kept as blocks
///   [ A   B ]
///   [ B^T C ]   mapping twists (omega, v) to wrenches (tau, F) about the frame's origin.
struct ArticulatedInertia {
  Mat3 A = Mat3::Zero();
  Mat3 B = Mat3::Zero();
  Mat3 C = Mat3::Zero();

  LWR_INLINE static ArticulatedInertia from(const RigidBodyInertia& I) {
    ArticulatedInertia a;
    a.A = I.rotational;
    a.B = skew(I.first_moment);
    a.C = Mat3::Identity() * I.mass;
    return a;
  }
  LWR_INLINE Wrench operator*(const Twist& T) const {
    return {A * T.angular + B * T.linear, B.transpose() * T.angular + C * T.linear};
  }
};

namespace detail {
/// R S R^T for a symmetric S, computing the upper triangle only (45 multiplications).
LWR_INLINE Mat3 rotate_symmetric(const Mat3& R, const Mat3& S) {
  Mat3 RS;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) RS(i, j) = R(i, 0) * S(0, j) + R(i, 1) * S(1, j) + R(i, 2) * S(2, j);
  Mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) out(i, j) = out(j, i) = RS(i, 0) * R(j, 0) + RS(i, 1) * R(j, 1) + RS(i, 2) * R(j, 2);
  return out;
}
/// R M R^T for a general M.
LWR_INLINE Mat3 rotate_general(const Mat3& R, const Mat3& M) {
  Mat3 RM;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) RM(i, j) = R(i, 0) * M(0, j) + R(i, 1) * M(1, j) + R(i, 2) * M(2, j);
  Mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = RM(i, 0) * R(j, 0) + RM(i, 1) * R(j, 1) + RM(i, 2) * R(j, 2);
  return out;
}
/// M [p]x, column by column: column j of M [p]x is M (p x e_j) (18 multiplications).
LWR_INLINE Mat3 times_skew(const Mat3& M, const Vec3& p) {
  Mat3 out;
  out.col(0) = p.z() * M.col(1) - p.y() * M.col(2);
  out.col(1) = p.x() * M.col(2) - p.z() * M.col(0);
  out.col(2) = p.y() * M.col(0) - p.x() * M.col(1);
  return out;
}
}  // namespace detail

namespace detail {
/// Rz(theta) M Rz(theta)^T with c = cos(theta), s = sin(theta): only rows and columns 0 and 1 mix.
LWR_INLINE Mat3 rotate_about_z(double c, double s, const Mat3& M) {
  Mat3 T;
  T.row(0) = c * M.row(0) - s * M.row(1);
  T.row(1) = s * M.row(0) + c * M.row(1);
  T.row(2) = M.row(2);
  Mat3 out;
  out.col(0) = c * T.col(0) - s * T.col(1);
  out.col(1) = s * T.col(0) + c * T.col(1);
  out.col(2) = T.col(2);
  return out;
}
/// Q M Q^T for a signed permutation Q (Q(i, perm[i]) = sign[i]): no arithmetic but signs.
LWR_INLINE Mat3 permute(const int* perm, const double* sign, const Mat3& M) {
  Mat3 out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = sign[i] * sign[j] * M(perm[i], perm[j]);
  return out;
}
/// Shift of the reference point of a (rotated) articulated inertia by p, the position of the
/// old origin in the new frame: with P = [p]x,
///   A' = A - B P - (B P)^T - P C P,  B' = B + P C = B - (C P)^T,  C' = C.
LWR_INLINE ArticulatedInertia shift(const Vec3& p, const Mat3& A, const Mat3& B, const Mat3& C) {
  const Mat3 BP = times_skew(B, p);
  const Mat3 CP = times_skew(C, p);
  // P (C P), upper triangle: row i of P M is (p x) applied to the rows of M.
  Mat3 PCP;
  PCP(0, 0) = p.y() * CP(2, 0) - p.z() * CP(1, 0);
  PCP(0, 1) = p.y() * CP(2, 1) - p.z() * CP(1, 1);
  PCP(0, 2) = p.y() * CP(2, 2) - p.z() * CP(1, 2);
  PCP(1, 1) = p.z() * CP(0, 1) - p.x() * CP(2, 1);
  PCP(1, 2) = p.z() * CP(0, 2) - p.x() * CP(2, 2);
  PCP(2, 2) = p.x() * CP(1, 2) - p.y() * CP(0, 2);
  ArticulatedInertia out;
  for (int i = 0; i < 3; ++i)
    for (int j = i; j < 3; ++j) out.A(i, j) = out.A(j, i) = A(i, j) - BP(i, j) - BP(j, i) - PCP(i, j);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.B(i, j) = B(i, j) - CP(j, i);
  out.C = C;
  return out;
}
}  // namespace detail

/// Congruence transform of an articulated inertia from child frame B into frame A:
/// returns Ad_{H_AB}^-T I_B Ad_{H_AB}^-1 (the inertia as seen through the joint's transformer).
/// Written out by hand: it is the inner loop of aba() and crba(), and exploiting the symmetry
/// of A and C and the skew structure of the shift halves its cost against plain 3x3 products.
LWR_INLINE ArticulatedInertia transform_to_parent(const Pose& H_AB, const ArticulatedInertia& I_B) {
  const Mat3& R = H_AB.R;
  return detail::shift(H_AB.p, detail::rotate_symmetric(R, I_B.A), detail::rotate_general(R, I_B.B),
                       detail::rotate_symmetric(R, I_B.C));
}

/// The 24 rotations that map coordinate axes onto coordinate axes: signed permutation matrices
/// R(i, perm[i]) = sign[i] with det R = +1. Joints whose placement is one of them (most arms)
/// are transformed by code specialised to it at compile time (see dynamics.cpp), where the
/// rotation costs nothing but sign flips.
struct AxisRotation {
  int perm[3];
  double sign[3];
};
namespace detail {
constexpr int permutation_parity(int a, int b, int c) { return (a < b) + (a < c) + (b < c); }
struct AxisRotationTable {
  AxisRotation rotation[24];
  constexpr AxisRotationTable() : rotation{} {
    int n = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c) {
          if (a == b || b == c || a == c) continue;
          // det = sign(perm) s0 s1 s2; an even number of inversions keeps the sign.
          const double perm_sign = (3 - permutation_parity(a, b, c)) % 2 == 0 ? 1.0 : -1.0;
          for (int bits = 0; bits < 8; ++bits) {
            const double s0 = bits & 1 ? -1.0 : 1.0, s1 = bits & 2 ? -1.0 : 1.0, s2 = bits & 4 ? -1.0 : 1.0;
            if (perm_sign * s0 * s1 * s2 < 0.0) continue;
            rotation[n++] = AxisRotation{{a, b, c}, {s0, s1, s2}};
          }
        }
  }
};
}  // namespace detail
inline constexpr detail::AxisRotationTable kAxisRotations{};

/// Rotation about a unit axis by an angle [rad] (Rodrigues).
inline Mat3 rotation_about(const Vec3& unit_axis, double angle) {
  return Eigen::AngleAxisd(angle, unit_axis).toRotationMatrix();
}

/// URDF roll-pitch-yaw [rad]: R = Rz(yaw) Ry(pitch) Rx(roll).
inline Mat3 rotation_from_rpy(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

}  // namespace lwr::physics
