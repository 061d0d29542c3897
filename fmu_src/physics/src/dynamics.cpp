// The recursive algorithms. Every body quantity is in its body frame B_i; the joint's
// transformer (twist_to_child, wrench_to_parent, torque, on its Motion at q) and the link's
// ports (momentum, gravity, external wrench) are the only physics they use, so the loops read
// as the bond graph does: twists flow outward through the joints, wrenches flow back inward.
//
// Speed. aba() is the right-hand side of the arm FMU's ODE. Inertias pass through a joint as
// its Motion factors it: a rotation about z (on x-y pairs, after the revolute projection has
// zeroed a row and column), shifts along single axes, and the placement rotation, a
// compile-time signed permutation for axis-aligned arms. The hot functions are flattened:
// GCC otherwise keeps some small Eigen kernels out of line, which doubles their cost.
// Instruction counts (callgrind) and timings are in tests/bench (bench_dynamics).
#include "lwr/physics/dynamics.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <utility>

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
      D_inverse(chain.dof()),
      body(chain.dof()) {}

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

void gravity_torques(const SerialChain& chain, Workspace& ws, ConstVectorRef q, VectorRef tau) {
  const VectorX zero = VectorX::Zero(chain.dof());
  rnea(chain, ws, q, zero, zero, nullptr, tau);
}

namespace {

/// v = (x, y, z) entry by entry: assigning a braced Vec3 builds a temporary on the stack first.
LWR_INLINE void set(Vec3& v, double x, double y, double z) {
  v[0] = x;
  v[1] = y;
  v[2] = z;
}

/// Articulated-inertia blocks like ArticulatedInertia, but left uninitialised: pass 2 writes its
/// scratch in full, and zeroing it first would cost 27 stores per joint.
struct InertiaBlocks {
  Mat3 A, B, C;
};

/// An (x, y) pair: the part of a vector, or of a matrix column, that a rotation about z mixes.
/// Mat3 is column major, so the x-y part of a column is two adjacent doubles.
/// Working on the pairs lets Eigen use one SSE2 operation (baseline x86-64) for both.
using XY = Eigen::Vector2d;
using ConstXYMap = Eigen::Map<const XY, Eigen::Unaligned>;
using XYMap = Eigen::Map<XY, Eigen::Unaligned>;
LWR_INLINE ConstXYMap xy(const Mat3& M, int col) { return ConstXYMap(&M(0, col)); }
LWR_INLINE XYMap xy(Mat3& M, int col) { return XYMap(&M(0, col)); }
LWR_INLINE ConstXYMap xy(const Vec3& v) { return ConstXYMap(v.data()); }
/// Rz(q) applied to an x-y pair, (c x - s y, s x + c y).
LWR_INLINE XY rotate_z(double c, double s, const XY& v) { return c * v + s * XY(-v.y(), v.x()); }

/// Writes column j of M as its x-y pair and its z entry, the widths in which the next pass reads
/// it: a 16-byte load of data just written as two 8-byte stores cannot take the stores' values
/// directly and waits for them to reach the cache (a stall of ~10 cycles on each).
LWR_INLINE void store_column(Mat3& M, int j, double x, double y, double z) {
  xy(M, j) = XY(x, y);
  M(2, j) = z;
}

/// The same for a vector: its x-y pair, then z.
LWR_INLINE void store_vector(Vec3& v, double x, double y, double z) {
  XYMap(v.data()) = XY(x, y);
  v[2] = z;
}

/// The rigid inertia (I_o, h, m) as an articulated inertia, A = I_o, B = [h]x, C = m 1.
LWR_INLINE void store_rigid(const RigidBodyInertia& rigid, ArticulatedInertia& out) {
  const Mat3& Io = rigid.rotational;
  const Vec3& h = rigid.first_moment;
  const double m = rigid.mass;
  for (int j = 0; j < 3; ++j) store_column(out.A, j, Io(0, j), Io(1, j), Io(2, j));
  store_column(out.B, 0, 0.0, h.z(), -h.y());
  store_column(out.B, 1, -h.z(), 0.0, h.x());
  store_column(out.B, 2, h.y(), -h.x(), 0.0);
  store_column(out.C, 0, m, 0.0, 0.0);
  store_column(out.C, 1, 0.0, m, 0.0);
  store_column(out.C, 2, 0.0, 0.0, m);
}

/// The rigid inertia plus the blocks A, B, C (already in the same frame).
LWR_INLINE void store_rigid_plus(const RigidBodyInertia& rigid, const Mat3& A, const Mat3& B, const Mat3& C,
                                 ArticulatedInertia& out) {
  const Mat3& Io = rigid.rotational;
  const Vec3& h = rigid.first_moment;
  const double m = rigid.mass;
  for (int j = 0; j < 3; ++j) store_column(out.A, j, Io(0, j) + A(0, j), Io(1, j) + A(1, j), Io(2, j) + A(2, j));
  store_column(out.B, 0, B(0, 0), B(1, 0) + h.z(), B(2, 0) - h.y());
  store_column(out.B, 1, B(0, 1) - h.z(), B(1, 1), B(2, 1) + h.x());
  store_column(out.B, 2, B(0, 2) + h.y(), B(1, 2) - h.x(), B(2, 2));
  store_column(out.C, 0, C(0, 0) + m, C(1, 0), C(2, 0));
  store_column(out.C, 1, C(0, 1), C(1, 1) + m, C(2, 1));
  store_column(out.C, 2, C(0, 2), C(1, 2), C(2, 2) + m);
}

/// The parent's articulated inertia before its own projection, IA = (its rigid inertia) +
/// R I R^T, and its bias wrench pA += R W, for the child's contribution I, W (about the parent
/// origin, in J's axes) and R the placement rotation.
///
/// For an axis-aligned R (index `rotation` in kAxisRotations) the entries only move and change
/// sign: (R M R^T)(i, j) = sign_i sign_j M(perm_i, perm_j), with every index and sign a constant.
template <int rotation>
void add_through_axis_rotation(const InertiaBlocks& I, const Wrench* W, const RigidBodyInertia& rigid,
                               ArticulatedInertia& out, Wrench* pA) {
  constexpr AxisRotation R = kAxisRotations.rotation[rotation];
  // (R M R^T)(i, j), the entries of column j.
  auto rotated = [&](const Mat3& M, int i, int j) { return R.sign[i] * R.sign[j] * M(R.perm[i], R.perm[j]); };
  const Mat3& Io = rigid.rotational;
  const Vec3& h = rigid.first_moment;
  const double m = rigid.mass;
  for (int j = 0; j < 3; ++j)
    store_column(out.A, j, Io(0, j) + rotated(I.A, 0, j), Io(1, j) + rotated(I.A, 1, j),
                 Io(2, j) + rotated(I.A, 2, j));
  // The rigid part of B and C: B = [h]x, C = m 1.
  store_column(out.B, 0, rotated(I.B, 0, 0), rotated(I.B, 1, 0) + h.z(), rotated(I.B, 2, 0) - h.y());
  store_column(out.B, 1, rotated(I.B, 0, 1) - h.z(), rotated(I.B, 1, 1), rotated(I.B, 2, 1) + h.x());
  store_column(out.B, 2, rotated(I.B, 0, 2) + h.y(), rotated(I.B, 1, 2) - h.x(), rotated(I.B, 2, 2));
  store_column(out.C, 0, rotated(I.C, 0, 0) + m, rotated(I.C, 1, 0), rotated(I.C, 2, 0));
  store_column(out.C, 1, rotated(I.C, 0, 1), rotated(I.C, 1, 1) + m, rotated(I.C, 2, 1));
  store_column(out.C, 2, rotated(I.C, 0, 2), rotated(I.C, 1, 2), rotated(I.C, 2, 2) + m);
  if (!pA) return;
  auto rotated_entry = [&](const Vec3& v, int i) { return R.sign[i] * v[R.perm[i]]; };
  const Vec3& n = W->moment;
  const Vec3& f = W->force;
  store_vector(pA->moment, pA->moment[0] + rotated_entry(n, 0), pA->moment[1] + rotated_entry(n, 1),
               pA->moment[2] + rotated_entry(n, 2));
  store_vector(pA->force, pA->force[0] + rotated_entry(f, 0), pA->force[1] + rotated_entry(f, 1),
               pA->force[2] + rotated_entry(f, 2));
}

/// The same for a general placement rotation.
void add_through_rotation(const Mat3& R, const InertiaBlocks& I, const Wrench* W, const RigidBodyInertia& rigid,
                          ArticulatedInertia& out, Wrench* pA) {
  store_rigid_plus(rigid, detail::rotate_symmetric(R, I.A), detail::rotate_general(R, I.B),
                   detail::rotate_symmetric(R, I.C), out);
  if (!pA) return;
  const Vec3 n = R * W->moment, f = R * W->force;
  store_vector(pA->moment, pA->moment[0] + n[0], pA->moment[1] + n[1], pA->moment[2] + n[2]);
  store_vector(pA->force, pA->force[0] + f[0], pA->force[1] + f[1], pA->force[2] + f[2]);
}

using AddThroughAxisRotation = void (*)(const InertiaBlocks&, const Wrench*, const RigidBodyInertia&,
                                        ArticulatedInertia&, Wrench*);
template <int... k>
constexpr std::array<AddThroughAxisRotation, sizeof...(k)> axis_rotation_kernels(std::integer_sequence<int, k...>) {
  return {&add_through_axis_rotation<k>...};
}
/// One kernel per axis-aligned rotation, indexed like kAxisRotations: a joint costs one
/// indirect call instead of a switch or runtime index arithmetic on 27 entries.
constexpr auto kAddThroughAxisRotation = axis_rotation_kernels(std::make_integer_sequence<int, 24>{});

LWR_INLINE void add_to_parent(const Joint& joint, const InertiaBlocks& I, const Wrench* W,
                              const RigidBodyInertia& rigid, ArticulatedInertia& out, Wrench* pA) {
  if (joint.placement_axis_rotation >= 0)
    kAddThroughAxisRotation[joint.placement_axis_rotation](I, W, rigid, out, pA);
  else
    add_through_rotation(joint.placement.R, I, W, rigid, out, pA);
}

/// Moves the reference point of an articulated inertia and of a wrench (both in the same axes)
/// to a new origin, the old origin being at d e_k [m] from it. With P = [d e_k]x:
///   A' = A - B P - (B P)^T - P C P,  B' = B - (C P)^T,  C' = C,  n' = n + d e_k x F.
/// With k1, k2 the other axes in cyclic order, P e_k1 = d e_k2 and P e_k2 = -d e_k1: only the
/// k1 and k2 rows and columns change (32 flops against 88 for a shift in a general direction).
template <int k>
LWR_INLINE void shift_along_axis(double d, InertiaBlocks& I, Wrench* W) {
  constexpr int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  Mat3& A = I.A;
  Mat3& B = I.B;
  const Mat3& C = I.C;
  const double dd = d * d;
  // A' first: it needs the B before the shift.
  const double a_k_k1 = A(k, k1) - d * B(k, k2);
  const double a_k_k2 = A(k, k2) + d * B(k, k1);
  const double a_k1_k1 = A(k1, k1) - 2.0 * d * B(k1, k2) + dd * C(k2, k2);
  const double a_k2_k2 = A(k2, k2) + 2.0 * d * B(k2, k1) + dd * C(k1, k1);
  const double a_k1_k2 = A(k1, k2) + d * (B(k1, k1) - B(k2, k2)) - dd * C(k1, k2);
  A(k, k1) = A(k1, k) = a_k_k1;
  A(k, k2) = A(k2, k) = a_k_k2;
  A(k1, k1) = a_k1_k1;
  A(k2, k2) = a_k2_k2;
  A(k1, k2) = A(k2, k1) = a_k1_k2;
  for (int j = 0; j < 3; ++j) {
    B(k1, j) -= d * C(j, k2);
    B(k2, j) += d * C(j, k1);
  }
  if (!W) return;
  W->moment[k1] -= d * W->force[k2];
  W->moment[k2] += d * W->force[k1];
}

/// Shift by r [m] (the child origin relative to the parent origin), one axis at a time: the
/// shifts compose, and axis-aligned arms have one non-zero component.
LWR_INLINE void shift_to_parent(const Vec3& r, InertiaBlocks& I, Wrench* W) {
  if (r.x() != 0.0) shift_along_axis<0>(r.x(), I, W);
  if (r.y() != 0.0) shift_along_axis<1>(r.y(), I, W);
  if (r.z() != 0.0) shift_along_axis<2>(r.z(), I, W);
}

/// Rz M Rz^T for the three blocks of an articulated inertia (c = cos q, s = sin q): the rows mix
/// (each column's x-y pair turns), then the x and y columns.
LWR_INLINE void rotate_about_z(double c, double s, const ArticulatedInertia& I, InertiaBlocks& out) {
  const Mat3* in[3] = {&I.A, &I.B, &I.C};
  Mat3* to[3] = {&out.A, &out.B, &out.C};
  for (int k = 0; k < 3; ++k) {
    const Mat3& M = *in[k];
    Mat3& R = *to[k];
    const XY t0 = rotate_z(c, s, xy(M, 0)), t1 = rotate_z(c, s, xy(M, 1)), t2 = rotate_z(c, s, xy(M, 2));
    xy(R, 0) = c * t0 - s * t1;
    xy(R, 1) = s * t0 + c * t1;
    xy(R, 2) = t2;
    R(2, 0) = c * M(2, 0) - s * M(2, 1);
    R(2, 1) = s * M(2, 0) + c * M(2, 1);
    R(2, 2) = M(2, 2);
  }
}

/// Pass 2 for a revolute joint (S = e_z angular): with U = IA S, D = S^T IA S, u = tau - S^T pA,
/// the projected inertia Ia = IA - U U^T / D and bias pa = pA + Ia c + U u / D, rotated by Rz(q)
/// into J's axes and shifted by d [m] along z (see shift_along_axis()).
///
/// Ia S = 0 exactly, so row and column z of Ia.A and row z of Ia.B vanish: the projection and the
/// rotation skip them, and so does the shift along the joint axis, which keeps that pattern. The
/// rest works on x-y pairs of columns, which Rz(q) mixes.
LWR_INLINE void project_revolute(const ArticulatedInertia& IA, const Wrench& pA, const Twist& c_bias, double tau_i,
                                 double c, double s, double d, Wrench& U, double& inv_D, double& u,
                                 InertiaBlocks& I_J, Wrench& pa_J) {
  const XY Um = xy(IA.A, 2);
  const double D = IA.A(2, 2);
  const double Uf0 = IA.B(2, 0), Uf1 = IA.B(2, 1), Uf2 = IA.B(2, 2);
  const double iD = 1.0 / D;
  const double u_i = tau_i - pA.moment.z();
  const XY wm = Um * iD;
  const XY wf = XY(Uf0, Uf1) * iD;
  // Ia, its non-zero part, by x-y pairs of columns.
  const XY a0 = xy(IA.A, 0) - wm * Um.x(), a1 = xy(IA.A, 1) - wm * Um.y();
  const XY b0 = xy(IA.B, 0) - wm * Uf0, b1 = xy(IA.B, 1) - wm * Uf1, b2 = xy(IA.B, 2) - wm * Uf2;
  const XY c0 = xy(IA.C, 0) - wf * Uf0, c1 = xy(IA.C, 1) - wf * Uf1, c2 = xy(IA.C, 2) - wf * Uf2;
  const double Czz = IA.C(2, 2) - Uf2 * iD * Uf2;
  // pa = pA + Ia c + U u / D, c having no z components (c = T x S qd); S^T pa = S^T pA + u = tau.
  const XY ca = xy(c_bias.angular), cl = xy(c_bias.linear);
  const double uD = u_i * iD;
  const XY n = xy(pA.moment) + a0 * ca.x() + a1 * ca.y() + b0 * cl.x() + b1 * cl.y() + Um * uD;
  // The force needs the rows of B's x-y block: B^T ca = ca.x() (b00, b01) + ca.y() (b10, b11).
  const XY f = xy(pA.force) + XY(b0.x(), b1.x()) * ca.x() + XY(b0.y(), b1.y()) * ca.y() + c0 * cl.x() + c1 * cl.y() +
               XY(Uf0, Uf1) * uD;
  const double fz = pA.force.z() + b2.dot(ca) + c2.dot(cl) + Uf2 * uD;
  set(U.moment, Um.x(), Um.y(), D);
  set(U.force, Uf0, Uf1, Uf2);
  inv_D = iD;
  u = u_i;
  // Into J's axes: Rz M Rz^T, rotating the rows (each column pair), then the x and y columns.
  // The symmetric blocks use the double angle instead: their diagonal mean stays and the
  // traceless part turns by 2q.
  const double cos2 = c * c - s * s, sin2 = 2.0 * c * s;
  const double a_mean = 0.5 * (a0.x() + a1.y()), a_half = 0.5 * (a0.x() - a1.y());
  const double a_d = a_half * cos2 - a1.x() * sin2;
  double Axx = a_mean + a_d, Ayy = a_mean - a_d, Axy = a_half * sin2 + a1.x() * cos2;
  const XY rb0 = rotate_z(c, s, b0), rb1 = rotate_z(c, s, b1);
  XY Bx = c * rb0 - s * rb1, By = s * rb0 + c * rb1, Bz = rotate_z(c, s, b2);  // x-y rows of B's columns
  const double c_mean = 0.5 * (c0.x() + c1.y()), c_half = 0.5 * (c0.x() - c1.y());
  const double c_d = c_half * cos2 - c1.x() * sin2;
  const double Cxx = c_mean + c_d, Cyy = c_mean - c_d, Cxy = c_half * sin2 + c1.x() * cos2;
  const XY Cz = rotate_z(c, s, c2);  // (C_xz, C_yz)
  XY nJ = rotate_z(c, s, n);
  const XY fJ = rotate_z(c, s, f);
  if (d != 0.0) {
    // shift_along_axis<2> on the non-zero entries: A first (it needs the B before the shift),
    // then B's rows x and y gain d (-C_yj, C_xj), and the moment d e_z x F.
    const double dd = d * d;
    const double Axx_new = Axx - 2.0 * d * By.x() + dd * Cyy;
    const double Ayy_new = Ayy + 2.0 * d * Bx.y() + dd * Cxx;
    Axy += d * (Bx.x() - By.y()) - dd * Cxy;
    Axx = Axx_new;
    Ayy = Ayy_new;
    Bx += d * XY(-Cxy, Cxx);
    By += d * XY(-Cyy, Cxy);
    Bz += d * XY(-Cz.y(), Cz.x());
    nJ += d * XY(-fJ.y(), fJ.x());
  }
  I_J.A(0, 0) = Axx;
  I_J.A(1, 1) = Ayy;
  I_J.A(0, 1) = I_J.A(1, 0) = Axy;
  I_J.A(0, 2) = I_J.A(2, 0) = I_J.A(1, 2) = I_J.A(2, 1) = I_J.A(2, 2) = 0.0;
  xy(I_J.B, 0) = Bx;
  xy(I_J.B, 1) = By;
  xy(I_J.B, 2) = Bz;
  I_J.B(2, 0) = I_J.B(2, 1) = I_J.B(2, 2) = 0.0;
  I_J.C(0, 0) = Cxx;
  I_J.C(1, 1) = Cyy;
  I_J.C(0, 1) = I_J.C(1, 0) = Cxy;
  xy(I_J.C, 2) = Cz;
  I_J.C(2, 0) = Cz.x();
  I_J.C(2, 1) = Cz.y();
  I_J.C(2, 2) = Czz;
  set(pa_J.moment, nJ.x(), nJ.y(), tau_i);
  set(pa_J.force, fJ.x(), fJ.y(), fz);
}

/// Pass 2 for a prismatic joint (S = e_z linear), in full: U = (B col z, C col z), D = C_zz.
LWR_INLINE void project_prismatic(const ArticulatedInertia& IA, const Wrench& pA, const Twist& c_bias, double tau_i,
                                  Wrench& U, double& inv_D, double& u, InertiaBlocks& Ia, Wrench& pa) {
  U = {IA.B.col(2), IA.C.col(2)};
  inv_D = 1.0 / IA.C(2, 2);
  u = tau_i - pA.force.z();
  const Vec3 Um = U.moment * inv_D, Uf = U.force * inv_D;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) {
      Ia.A(r, k) = IA.A(r, k) - Um[r] * U.moment[k];
      Ia.B(r, k) = IA.B(r, k) - Um[r] * U.force[k];
      Ia.C(r, k) = IA.C(r, k) - Uf[r] * U.force[k];
    }
  pa.moment = pA.moment + Ia.A * c_bias.angular + Ia.B * c_bias.linear + U.moment * (u * inv_D);
  pa.force = pA.force + Ia.B.transpose() * c_bias.angular + Ia.C * c_bias.linear + U.force * (u * inv_D);
}

/// T x* (M T): the rate of change of a rigid body's momentum M T carried by its own twist T
/// (about the body origin, in the body frame). About the centre of mass c, with v_c = v + w x c
/// the CoM's velocity, it is (w x I_c w, w x m v_c); moved to the origin, the moment gains
/// c x F (60 flops, against 72 from I_o and m c). For aba(), from the CoM form that
/// Link::set_inertia() keeps.
LWR_INLINE void velocity_product_wrench(const Link& link, const Twist& T, Wrench& W) {
  const double w0 = T.angular[0], w1 = T.angular[1], w2 = T.angular[2];
  const Vec3& c = link.com_B;
  const Mat3& I = link.inertia_at_com_B;
  const double m = link.inertia.mass;
  const double P0 = m * (T.linear[0] + (w1 * c[2] - w2 * c[1]));
  const double P1 = m * (T.linear[1] + (w2 * c[0] - w0 * c[2]));
  const double P2 = m * (T.linear[2] + (w0 * c[1] - w1 * c[0]));
  const double L0 = I(0, 0) * w0 + I(0, 1) * w1 + I(0, 2) * w2;
  const double L1 = I(1, 0) * w0 + I(1, 1) * w1 + I(1, 2) * w2;
  const double L2 = I(2, 0) * w0 + I(2, 1) * w1 + I(2, 2) * w2;
  const double f0 = w1 * P2 - w2 * P1, f1 = w2 * P0 - w0 * P2, f2 = w0 * P1 - w1 * P0;
  set(W.force, f0, f1, f2);
  set(W.moment, (w1 * L2 - w2 * L1) + (c[1] * f2 - c[2] * f1), (w2 * L0 - w0 * L2) + (c[2] * f0 - c[0] * f2),
      (w0 * L1 - w1 * L0) + (c[0] * f1 - c[1] * f0));
}

/// The same for rnea(), from the inertia about the body origin (I_o, h = m c, m) as
/// Link::inertia holds it: w x L + v x P and w x P with L = I_o w + h x v, P = m v - h x w.
/// rnea() reads Link::inertia itself, so that a change to it shows at once (the tests rely on it).
LWR_INLINE void velocity_product_wrench(const RigidBodyInertia& M, const Twist& T, Wrench& W) {
  const double w0 = T.angular[0], w1 = T.angular[1], w2 = T.angular[2];
  const double v0 = T.linear[0], v1 = T.linear[1], v2 = T.linear[2];
  const double h0 = M.first_moment[0], h1 = M.first_moment[1], h2 = M.first_moment[2];
  const double m = M.mass;
  const Mat3& I = M.rotational;
  const double L0 = I(0, 0) * w0 + I(0, 1) * w1 + I(0, 2) * w2 + (h1 * v2 - h2 * v1);
  const double L1 = I(1, 0) * w0 + I(1, 1) * w1 + I(1, 2) * w2 + (h2 * v0 - h0 * v2);
  const double L2 = I(2, 0) * w0 + I(2, 1) * w1 + I(2, 2) * w2 + (h0 * v1 - h1 * v0);
  const double P0 = m * v0 - (h1 * w2 - h2 * w1);
  const double P1 = m * v1 - (h2 * w0 - h0 * w2);
  const double P2 = m * v2 - (h0 * w1 - h1 * w0);
  set(W.moment, (w1 * L2 - w2 * L1) + (v1 * P2 - v2 * P1), (w2 * L0 - w0 * L2) + (v2 * P0 - v0 * P2),
      (w0 * L1 - w1 * L0) + (v0 * P1 - v1 * P0));
  set(W.force, w1 * P2 - w2 * P1, w2 * P0 - w0 * P2, w0 * P1 - w1 * P0);
}

/// M T, the momentum of a rigid body moving with twist T (about the body origin, in the body
/// frame): (I_o w + h x v, m v - h x w).
LWR_INLINE void momentum(const RigidBodyInertia& M, const Twist& T, Wrench& W) {
  const double w0 = T.angular[0], w1 = T.angular[1], w2 = T.angular[2];
  const double v0 = T.linear[0], v1 = T.linear[1], v2 = T.linear[2];
  const double h0 = M.first_moment[0], h1 = M.first_moment[1], h2 = M.first_moment[2];
  const double m = M.mass;
  const Mat3& I = M.rotational;
  set(W.moment, I(0, 0) * w0 + I(0, 1) * w1 + I(0, 2) * w2 + (h1 * v2 - h2 * v1),
      I(1, 0) * w0 + I(1, 1) * w1 + I(1, 2) * w2 + (h2 * v0 - h0 * v2),
      I(2, 0) * w0 + I(2, 1) * w1 + I(2, 2) * w2 + (h0 * v1 - h1 * v0));
  set(W.force, m * v0 - (h1 * w2 - h2 * w1), m * v1 - (h2 * w0 - h0 * w2), m * v2 - (h0 * w1 - h1 * w0));
}

/// relative_pose(q) from the joint's Motion at q, without computing sin and cos again:
/// R = placement.R Rz(c, s), p = placement.R r.
LWR_INLINE Pose pose_from_motion(const Joint& joint, const Joint::Motion& m) {
  const Mat3& P = joint.placement.R;
  Pose X;
  X.R.col(0) = m.c * P.col(0) + m.s * P.col(1);
  X.R.col(1) = m.c * P.col(1) - m.s * P.col(0);
  X.R.col(2) = P.col(2);
  X.p = P * m.r;
  return X;
}

/// F <- the wrench F on body j (about its origin) as its parent sees it: Joint::wrench_to_parent()
/// for an axis-aligned placement, adjoint_dual() of the whole pose X otherwise (fewer operations
/// than the factored form when the placement rotation is general). Both store F entry by entry,
/// so that the next step's loads always match the stores (see store_column()).
LWR_INLINE void carry_wrench(const Joint& joint, const Joint::Motion& m, const Pose& X, Wrench& F) {
  double n0, n1, n2, f0, f1, f2;
  if (joint.placement_axis_rotation >= 0) {
    const Wrench W = joint.wrench_to_parent(m, F);
    n0 = W.moment[0], n1 = W.moment[1], n2 = W.moment[2];
    f0 = W.force[0], f1 = W.force[1], f2 = W.force[2];
  } else {
    const Mat3& R = X.R;
    const Vec3& p = X.p;
    const Vec3& n = F.moment;
    const Vec3& f = F.force;
    f0 = R(0, 0) * f[0] + R(0, 1) * f[1] + R(0, 2) * f[2];
    f1 = R(1, 0) * f[0] + R(1, 1) * f[1] + R(1, 2) * f[2];
    f2 = R(2, 0) * f[0] + R(2, 1) * f[1] + R(2, 2) * f[2];
    n0 = R(0, 0) * n[0] + R(0, 1) * n[1] + R(0, 2) * n[2] + (p[1] * f2 - p[2] * f1);
    n1 = R(1, 0) * n[0] + R(1, 1) * n[1] + R(1, 2) * n[2] + (p[2] * f0 - p[0] * f2);
    n2 = R(2, 0) * n[0] + R(2, 1) * n[1] + R(2, 2) * n[2] + (p[0] * f1 - p[1] * f0);
  }
  set(F.moment, n0, n1, n2);
  set(F.force, f0, f1, f2);
}

/// True when every entry is +0.0, tested on the bits (one OR instead of six comparisons): an
/// idle collision port sends exact zeros. Anything else (-0.0 and NaN included) is transformed.
LWR_INLINE bool is_exactly_zero(const Wrench& W) {
  std::uint64_t bits[6];
  std::memcpy(&bits[0], W.moment.data(), 3 * sizeof(double));
  std::memcpy(&bits[3], W.force.data(), 3 * sizeof(double));
  return (bits[0] | bits[1] | bits[2] | bits[3] | bits[4] | bits[5]) == 0;
}

}  // namespace

LWR_FLATTEN void rnea(const SerialChain& chain, Workspace& ws, ConstVectorRef q, ConstVectorRef qd,
                      ConstVectorRef qdd, const Wrench* f_ext, VectorRef tau) {
  const int n = chain.dof();
  if (n == 0) return;
  const Joint* joints = chain.joints.data();
  const Link* links = chain.links.data();
  Workspace::Body* body = ws.body.data();
  Twist* twist = ws.twist.data();
  const Twist a_base = base_acceleration(chain);
  // Outward: twists and accelerations of each body.
  for (int i = 0; i < n; ++i) {
    const Joint& joint = joints[i];
    Workspace::Body& b = body[i];
    joint.motion(q[i], b.motion);
    Twist T = i == 0 ? Twist::Zero() : joint.twist_to_child(b.motion, twist[i - 1]);
    Twist a = joint.twist_to_child(b.motion, i == 0 ? a_base : body[i - 1].a);
    // T += S qd, a += S qdd + T x S qd, with S = e_z: (omega x e_z) qd = (omega_y, -omega_x, 0) qd.
    const double qd_i = qd[i];
    if (joint.type == Joint::Type::Revolute) {
      T.angular.z() += qd_i;
      a.angular.x() += T.angular.y() * qd_i, a.angular.y() -= T.angular.x() * qd_i, a.angular.z() += qdd[i];
      a.linear.x() += T.linear.y() * qd_i, a.linear.y() -= T.linear.x() * qd_i;
    } else {
      T.linear.z() += qd_i;
      a.linear.x() += T.angular.y() * qd_i, a.linear.y() -= T.angular.x() * qd_i, a.linear.z() += qdd[i];
    }
    twist[i] = T;
    b.a = a;
    // Link balance: the joint must deliver M a + T x* (M T) minus what the outside applies.
    Wrench velocity_product;
    momentum(links[i].inertia, a, b.f);
    velocity_product_wrench(links[i].inertia, T, velocity_product);
    b.f += velocity_product;
    if (f_ext && !is_exactly_zero(f_ext[i])) b.f -= links[i].external_wrench(f_ext[i]);
  }
  // Inward: the joint torque is the axis component of the transmitted wrench; the rest of the
  // wrench is the reaction carried to the parent link.
  for (int i = n - 1; i >= 0; --i) {
    tau[i] = joints[i].torque(body[i].f);
    if (i > 0) body[i - 1].f += joints[i].wrench_to_parent(body[i].motion, body[i].f);
  }
}

LWR_FLATTEN void crba(const SerialChain& chain, Workspace& ws, ConstVectorRef q, Eigen::Ref<MatrixX> M) {
  const int n = chain.dof();
  if (n == 0) return;
  const Joint* joints = chain.joints.data();
  const Link* links = chain.links.data();
  Workspace::Body* body = ws.body.data();
  // Composite inertias: each body plus everything beyond it, in its own frame (body[i].I).
  store_rigid(links[n - 1].inertia, body[n - 1].I);
  for (int i = n - 1; i > 0; --i) {
    const Joint& joint = joints[i];
    Joint::Motion& m = body[i].motion;
    joint.motion(q[i], m);
    if (joint.placement_axis_rotation >= 0) {
      // Rotated by Rz(q) into J's axes, shifted to the parent origin, then rotated into the
      // parent's axes (an axis permutation) and added to its rigid inertia.
      InertiaBlocks I;
      rotate_about_z(m.c, m.s, body[i].I, I);
      shift_to_parent(m.r, I, nullptr);
      add_to_parent(joint, I, nullptr, links[i - 1].inertia, body[i - 1].I, nullptr);
    } else {
      // A general placement: one rotation by the whole placement.R Rz(q), then the shift. The
      // pose is kept for the mass matrix below, where it is also the cheaper form.
      ws.X_parent_body[i] = pose_from_motion(joint, m);
      const ArticulatedInertia Ic = transform_to_parent(ws.X_parent_body[i], body[i].I);
      store_rigid_plus(links[i - 1].inertia, Ic.A, Ic.B, Ic.C, body[i - 1].I);
    }
  }
  for (int i = 0; i < n; ++i) {
    // Wrench needed to give the composite body beyond joint i a unit rate of joint i,
    // carried inward; its axis component at joint j is M(i, j).
    const ArticulatedInertia& I = body[i].I;
    Wrench F = joints[i].type == Joint::Type::Revolute ? Wrench{I.A.col(2), I.B.row(2).transpose()}
                                                       : Wrench{I.B.col(2), I.C.col(2)};
    M(i, i) = joints[i].torque(F);
    for (int j = i; j > 0; --j) {
      carry_wrench(joints[j], body[j].motion, ws.X_parent_body[j], F);
      M(i, j - 1) = M(j - 1, i) = joints[j - 1].torque(F);
    }
  }
}

LWR_FLATTEN void aba(const SerialChain& chain, Workspace& ws, ConstVectorRef q, ConstVectorRef qd,
                     ConstVectorRef tau, const Wrench* f_ext, VectorRef qdd) {
  const int n = chain.dof();
  if (n == 0) return;
  const Joint* joints = chain.joints.data();
  const Link* links = chain.links.data();
  Workspace::Body* body = ws.body.data();
  Twist* twist = ws.twist.data();
  double* inv_D = ws.D_inverse.data();
  // body[i].I is IA_i, body[i].f is pA_i.
  // The joints' motions first, in a loop of their own: each sin and cos is a chain of
  // dependent multiplications, and apart from the twists' recursion the joints can overlap.
  for (int i = 0; i < n; ++i) joints[i].motion(q[i], body[i].motion);
  // Pass 1, outward: twists, velocity-product accelerations, rigid-body bias wrenches.
  for (int i = 0; i < n; ++i) {
    const Joint& joint = joints[i];
    Workspace::Body& b = body[i];
    Twist T = i == 0 ? Twist::Zero() : joint.twist_to_child(b.motion, twist[i - 1]);
    const double qd_i = qd[i];
    // c = T x (S qd): with S = e_z, (omega x e_z) qd = (omega_y, -omega_x, 0) qd.
    if (joint.type == Joint::Type::Revolute) {
      T.angular.z() += qd_i;
      set(b.c.angular, T.angular.y() * qd_i, -T.angular.x() * qd_i, 0.0);
      set(b.c.linear, T.linear.y() * qd_i, -T.linear.x() * qd_i, 0.0);
    } else {
      T.linear.z() += qd_i;
      set(b.c.angular, 0.0, 0.0, 0.0);
      set(b.c.linear, T.angular.y() * qd_i, -T.angular.x() * qd_i, 0.0);
    }
    // Entry by entry (set()): a struct copy moves 16-byte pairs, which cannot take the values
    // of the 8-byte stores that just built T (a store-forwarding stall on each).
    set(twist[i].angular, T.angular[0], T.angular[1], T.angular[2]);
    set(twist[i].linear, T.linear[0], T.linear[1], T.linear[2]);
    velocity_product_wrench(links[i], T, b.f);
    // The collision port: a zero wrench (the usual case) needs no transformation.
    if (f_ext && !is_exactly_zero(f_ext[i])) b.f -= links[i].external_wrench(f_ext[i]);
  }
  // Pass 2, inward: articulated inertias and bias wrenches, each joint's free direction
  // projected out before the body is seen through the joint by its parent.
  // The tip body: its rigid inertia, copied from the 6x6 form kept with the link (the same
  // numbers as store_rigid(), which would build pairs with a zero through the stack and make
  // the projection just after wait for them).
  body[n - 1].I = links[n - 1].inertia_6x6;
  for (int i = n - 1; i > 0; --i) {
    const Joint& joint = joints[i];
    Workspace::Body& b = body[i];
    Workspace::Body& parent = body[i - 1];
    const Joint::Motion& m = b.motion;
    InertiaBlocks Ia;
    Wrench pa;
    // Into J's axes, shifted to the parent origin; then rotated into the parent's axes and
    // added to what the parent already carries.
    if (joint.type == Joint::Type::Revolute) {
      project_revolute(b.I, b.f, b.c, tau[i], m.c, m.s, m.r.z(), b.U, inv_D[i], b.u, Ia, pa);
      if (m.r.x() != 0.0) shift_along_axis<0>(m.r.x(), Ia, &pa);
      if (m.r.y() != 0.0) shift_along_axis<1>(m.r.y(), Ia, &pa);
    } else {
      project_prismatic(b.I, b.f, b.c, tau[i], b.U, inv_D[i], b.u, Ia, pa);
      shift_to_parent(m.r, Ia, &pa);
    }
    add_to_parent(joint, Ia, &pa, links[i - 1].inertia, parent.I, &parent.f);
  }
  {
    // Joint 0 has no parent body to pass its inertia to: pass 3 needs only its U, D and u.
    Workspace::Body& b = body[0];
    const bool revolute = joints[0].type == Joint::Type::Revolute;
    b.U = revolute ? Wrench{b.I.A.col(2), b.I.B.row(2).transpose()} : Wrench{b.I.B.col(2), b.I.C.col(2)};
    inv_D[0] = 1.0 / joints[0].torque(b.U);
    b.u = tau[0] - joints[0].torque(b.f);
  }
  // Pass 3, outward: accelerations.
  const Twist a_base = base_acceleration(chain);
  for (int i = 0; i < n; ++i) {
    const Joint& joint = joints[i];
    Workspace::Body& b = body[i];
    Twist a = joint.twist_to_child(b.motion, i == 0 ? a_base : body[i - 1].a);
    // + c, which has no z components.
    a.angular.x() += b.c.angular.x(), a.angular.y() += b.c.angular.y();
    a.linear.x() += b.c.linear.x(), a.linear.y() += b.c.linear.y();
    // The dot products written out (in Eigen's order), and b.a stored entry by entry: both
    // would otherwise load a's entries in 16-byte pairs just after their 8-byte stores.
    const Vec3& Um = b.U.moment;
    const Vec3& Uf = b.U.force;
    const double U_a = (Um[0] * a.angular[0] + Um[1] * a.angular[1] + Um[2] * a.angular[2]) +
                       (Uf[0] * a.linear[0] + Uf[1] * a.linear[1] + Uf[2] * a.linear[2]);
    const double qdd_i = (b.u - U_a) * inv_D[i];
    qdd[i] = qdd_i;
    if (joint.type == Joint::Type::Revolute) a.angular.z() += qdd_i;
    else a.linear.z() += qdd_i;
    set(b.a.angular, a.angular[0], a.angular[1], a.angular[2]);
    set(b.a.linear, a.linear[0], a.linear[1], a.linear[2]);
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
