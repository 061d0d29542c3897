// The arm as an ODE: the serial chain's forward dynamics with its joint effects, driven by
// held joint torques and collision wrenches. The one place where the physics library meets
// the integrator; it knows nothing of FMI.
//
// State x = (q, qd): joint positions [rad] then rates [rad/s]. Inputs, held over a
// communication step: joint torques tau [N.m] and one wrench per link, applied at the link's
// CoM and expressed in its CoM frame (moment [N.m], force [N]).
#pragma once

#include <vector>

#include <Eigen/Cholesky>

#include "lwr/integrator/ode_system.h"
#include "lwr/physics/dynamics.hpp"

namespace lwr::arm {

/// Power flows and energies of the port-based model at one state [W], [J].
struct EnergyFlows {
  double kinetic = 0.0;             ///< 1/2 qd^T M qd
  double potential = 0.0;           ///< gravity, zero at the world origin
  double wall = 0.0;                ///< stored in the limit walls' springs
  double power_joint_torques = 0.0; ///< tau . qd, into the arm
  double power_collision = 0.0;     ///< sum of wrench . CoM twist, into the arm
  double power_friction = 0.0;      ///< dissipated by viscous + Coulomb friction, >= 0
  double power_walls = 0.0;         ///< dissipated by the walls' dampers, >= 0
};

class ArmDynamics final : public integrator::OdeSystem {
 public:
  explicit ArmDynamics(physics::SerialChain chain);

  int size() const override { return 2 * chain_.dof(); }
  int derivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> xdot) override;

  /// The linear solves of the Rosenbrock-W method (integrator::Method::ros34pw2). The arm's
  /// stiffness is in its joint effects, so W holds only those: with the mass matrix M at the
  /// step's start, the joints' damping D (viscous, the slope of the regularised Coulomb term,
  /// the walls' dampers) and stiffness K (the walls' springs),
  ///   W = [0, I; -M^-1 K, -M^-1 D]   for x = (q, qd),
  /// and (I - gamma_h W) y = b reduces to one 7 x 7 solve with the symmetric positive definite
  ///   (M + gamma_h D + gamma_h^2 K) y_qd = M b_qd - gamma_h K b_q,   y_q = b_q + gamma_h y_qd.
  /// The rigid-body terms (gravity, Coriolis, the configuration dependence of M) stay
  /// explicit: they are slow.
  bool provides_linear_solve() const override { return true; }
  int set_jacobian_point(double t, const Eigen::Ref<const Eigen::VectorXd>& x) override;
  int factor(double gamma_h) override;
  int solve(Eigen::Ref<Eigen::VectorXd> b) override;
  /// The fastest rate of the joint effects [1/s], each joint on its articulated inertia D_j
  /// (from the derivatives() just evaluated at x): the friction's and walls' damping over D_j,
  /// or sqrt(wall stiffness / D_j). What ck45_ros34pw2 compares its explicit step with.
  double stiff_rate(double t, const Eigen::Ref<const Eigen::VectorXd>& x) override;
  /// Two per joint, q - upper and lower - q: positive in a wall. Entering one, the wall's
  /// damper pushes at once (d max(qd, 0) jumps from 0), so f jumps there.
  int switching_function_count() const override { return 2 * chain_.dof(); }
  int switching_functions(double t, const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> g) override;

  physics::SerialChain& chain() { return chain_; }
  const physics::SerialChain& chain() const { return chain_; }
  physics::Workspace& workspace() { return ws_; }

  /// Held inputs (the FMU writes them before each step).
  physics::VectorX tau;
  std::vector<physics::Wrench> wrenches;

  /// The fastest rate [1/s] at which joint j's own dynamics can evolve at x, from its
  /// articulated inertia D_j (the inertia the joint moves with its parent held): the angular
  /// frequency of a limit wall it is in, sqrt(k / D_j), or the decay rate of its dampers,
  /// (viscous + coulomb / velocity_scale + wall damping) / D_j. An explicit fixed-step method
  /// is unstable when step x rate exceeds its stability bound. Returns the rate of the fastest
  /// joint and sets `joint` to it.
  double fastest_joint_rate(const Eigen::Ref<const Eigen::VectorXd>& x, int& joint);

  /// Forward kinematics at x, then the energies and port powers there.
  EnergyFlows energy_flows(const Eigen::Ref<const Eigen::VectorXd>& x);

 private:
  physics::SerialChain chain_;
  physics::Workspace ws_;
  physics::VectorX tau_total_;
  physics::VectorX qdd_;
  Eigen::VectorXd xdot_;  ///< scratch of fastest_joint_rate()

  // The approximate Jacobian at the step's start and its factorisation.
  physics::MatrixX M_, D_, K_, A_;
  bool has_stiffness_ = false;  ///< K != 0 (a joint in its wall)
  double gamma_h_ = 0.0;
  Eigen::LLT<physics::MatrixX> llt_;
  physics::VectorX rhs_qd_;
};

}  // namespace lwr::arm
