// Dynamics of the serial chain in minimal coordinates: the verbs forward_kinematics, rnea,
// crba, aba, and the energies and Jacobians that the port-based power balance is made of.
//
// Symbols: q joint positions [rad or m], qd rates, qdd accelerations, tau joint torques
// [N.m or N], f_ext one external wrench per link, applied at the link's CoM and expressed in
// its CoM frame C (moment [N.m] then force [N]); M the joint-space mass matrix.
//
// Each algorithm runs in O(n) (crba O(n^2), as it fills an n x n matrix) and allocates nothing:
// all scratch lives in a Workspace made once per chain.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "lwr/physics/chain.hpp"

namespace lwr::physics {

using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;
using ConstVectorRef = Eigen::Ref<const VectorX>;
using VectorRef = Eigen::Ref<VectorX>;

/// Mutable scratch and the results of the last forward_kinematics(), per body.
struct Workspace {
  explicit Workspace(const SerialChain& chain);

  std::vector<Pose> X_parent_body;  ///< H_{B_parent, B_i}(q)
  std::vector<Pose> X_world_body;   ///< H_{W, B_i}(q)
  std::vector<Twist> twist;         ///< twist of body i in B_i
  /// After aba(): 1 / D_i, D_i = S_i^T IA_i S_i the articulated inertia seen by joint i
  /// [kg.m^2 or kg].
  std::vector<double> D_inverse;
  /// Per-body scratch of the recursive algorithms, in one array so that each of their passes
  /// walks a single one.
  struct Body {
    Joint::Motion motion;  ///< the joint's motion at q
    Twist a;               ///< acceleration of the body, in B_i
    Wrench f;              ///< the wrench its joint carries (rnea), its bias wrench pA (aba)
    ArticulatedInertia I;  ///< its composite (crba) or articulated (aba, IA) inertia
    Twist c;               ///< aba: velocity-product acceleration T x S qd
    Wrench U;              ///< aba: IA S
    double u = 0.0;        ///< aba: tau - S^T pA
  };
  std::vector<Body> body;
};

/// Pose of frame B_i in W and twist of each body in B_i, from q and qd.
void forward_kinematics(const SerialChain& chain, Workspace& ws, ConstVectorRef q, ConstVectorRef qd);

/// After forward_kinematics(): pose of link i's CoM frame C in W.
Pose com_pose(const SerialChain& chain, const Workspace& ws, int i);
/// After forward_kinematics(): twist of link i's CoM frame, expressed in C (omega, v of the CoM).
Twist com_twist(const SerialChain& chain, const Workspace& ws, int i);
/// After forward_kinematics(): pose of the flange in W.
Pose flange_pose(const SerialChain& chain, const Workspace& ws);

/// Inverse dynamics (recursive Newton-Euler): tau = M(q) qdd + h(q, qd) - sum J_i^T f_ext_i.
/// Gravity is chain.gravity. f_ext may be null (no external wrenches); else chain.dof() wrenches.
void rnea(const SerialChain& chain, Workspace& ws, ConstVectorRef q, ConstVectorRef qd, ConstVectorRef qdd,
          const Wrench* f_ext, VectorRef tau);

/// Joint-space mass matrix (composite rigid body algorithm). M is dof x dof, symmetric.
void crba(const SerialChain& chain, Workspace& ws, ConstVectorRef q, Eigen::Ref<MatrixX> M);

/// Forward dynamics (articulated body algorithm): qdd = M^-1 (tau - h + sum J_i^T f_ext_i).
/// f_ext may be null.
void aba(const SerialChain& chain, Workspace& ws, ConstVectorRef q, ConstVectorRef qd, ConstVectorRef tau,
         const Wrench* f_ext, VectorRef qdd);

/// Gravity torques g(q): the torques that hold the chain still against gravity.
void gravity_torques(const SerialChain& chain, Workspace& ws, ConstVectorRef q, VectorRef tau);

/// After forward_kinematics(): kinetic energy 1/2 sum T_i . M_i T_i [J].
double kinetic_energy(const SerialChain& chain, const Workspace& ws);
/// After forward_kinematics(): gravitational potential energy -sum m_i g . p_com_i [J] (zero at
/// the world origin).
double potential_energy(const SerialChain& chain, const Workspace& ws);

/// After forward_kinematics(): the Jacobian of link i's CoM frame, J (6 x dof, rows omega then
/// v, both in C), such that com_twist(i) = J qd. Its transpose maps a wrench at the CoM in C to
/// joint torques.
void link_jacobian(const SerialChain& chain, const Workspace& ws, int i, Eigen::Ref<MatrixX> J);

/// What the joints do besides the actuators (friction, limit walls), and the power flows it
/// implies. tau_passive is the torque to add to the actuator torques.
struct JointEffects {
  double friction_dissipation = 0.0;  ///< power dissipated by friction [W], >= 0
  double wall_dissipation = 0.0;      ///< power dissipated by the walls' dampers [W], >= 0
  double wall_energy = 0.0;           ///< energy stored in the walls' springs [J]
};
JointEffects passive_torques(const SerialChain& chain, ConstVectorRef q, ConstVectorRef qd, VectorRef tau_passive);

}  // namespace lwr::physics
