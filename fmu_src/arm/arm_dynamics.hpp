// The arm as an ODE: the serial chain's forward dynamics with its joint effects, driven by
// held joint torques and collision wrenches. The one place where the physics library meets
// the integrator; it knows nothing of FMI.
//
// State x = (q, qd): joint positions [rad] then rates [rad/s]. Inputs, held over a
// communication step: joint torques tau [N.m] and one wrench per link, applied at the link's
// CoM and expressed in its CoM frame (moment [N.m], force [N]).
//
// Contact slots (lwr/contact/contact_slot.hpp): where the contact world hands over its contact
// points, the contact law is integrated along the step instead of held. The wrench on link k
// at a state x within the step is then
//   W_k(x) = W_k,input + [W_k,slots(x) - W_k,slots(x0)],
// the held input corrected by how the slots' forces changed since the step's start x0. When
// the slots hold every contact of the link, W_k,input = W_k,slots(x0) up to rounding and this
// is the slots' force itself; what the slots do not hold stays held.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Cholesky>

#include "lwr/contact/contact_slot.hpp"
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
  /// Per link, its contact slots (empty ones are inactive), and the law they follow.
  std::vector<std::array<contact::ContactSlot, contact::kContactSlots>> slots;
  contact::ContactLaw law;

  /// At the start of a step at (t, x), after the inputs above were written: the slots' points
  /// and forces there, which the corrections above are taken from. Throws std::invalid_argument
  /// when an active slot's law is unusable.
  void begin_step(double t, const Eigen::Ref<const Eigen::VectorXd>& x);
  /// What begin_step() left (the step's start time, the slots' points and the wrench offsets),
  /// as plain numbers for the FMU state: step_start_size() of them.
  std::size_t step_start_size() const { return 2 + chain_.dof() * (3 * contact::kContactSlots + 6); }
  void save_step_start(double* out) const;
  void restore_step_start(const double* in);
  /// Whether a slot is active (then the wrenches depend on the state within the step).
  bool has_contact_slots() const { return slots_active_; }
  /// The wrench on each link at (t, x) within the step (the held input where no slot is
  /// active); runs forward kinematics at x.
  const std::vector<physics::Wrench>& applied_wrenches(double t, const Eigen::Ref<const Eigen::VectorXd>& x);

  /// The fastest rate [1/s] at which joint j's own dynamics can evolve at x, from its
  /// articulated inertia D_j (the inertia the joint moves with its parent held): the angular
  /// frequency of a limit wall it is in, sqrt(k / D_j), or the decay rate of its dampers,
  /// (viscous + coulomb / velocity_scale + wall damping) / D_j. An explicit fixed-step method
  /// is unstable when step x rate exceeds its stability bound. Returns the rate of the fastest
  /// joint and sets `joint` to it.
  double fastest_joint_rate(double t, const Eigen::Ref<const Eigen::VectorXd>& x, int& joint);

  /// Forward kinematics at x into the workspace (for the FMU's link outputs).
  void forward_kinematics(const Eigen::Ref<const Eigen::VectorXd>& x);

  /// Forward kinematics at x, then the energies and port powers there (the collision power with
  /// the wrenches applied at (t, x)).
  EnergyFlows energy_flows(double t, const Eigen::Ref<const Eigen::VectorXd>& x);

 private:
  physics::SerialChain chain_;
  physics::Workspace ws_;
  physics::VectorX tau_total_;
  Eigen::VectorXd xdot_;  ///< scratch of fastest_joint_rate()

  /// Forward kinematics at x and the slots' contacts at (t, x): contacts_, slot_wrench_ and
  /// applied_ (kept until (t, x) or the slots change).
  void evaluate_slots(double t, const Eigen::Ref<const Eigen::VectorXd>& x);
  /// The contacts' stiffness and damping of the last evaluate_slots() added to K_ and D_.
  void add_slot_jacobian();
  std::vector<std::array<contact::SlotContact, contact::kContactSlots>> contacts_;
  std::vector<physics::Pose> X_C_;  ///< CoM poses of the links with slots, at the evaluated state
  bool evaluated_ = false;
  double evaluated_t_ = 0.0;
  Eigen::VectorXd evaluated_x_;

  bool slots_active_ = false;
  double t0_ = 0.0;  ///< start of the step [s]
  std::vector<std::array<physics::Vec3, contact::kContactSlots>> p0_;  ///< slot points at the start
  std::vector<physics::Wrench> slot_wrench_, offset_, applied_;
  /// The contacts' forces at the kinematics in ws_ (after forward_kinematics): contacts_,
  /// slot_wrench_ and applied_; forgets the link Jacobians.
  void slot_contacts(double t);
  /// Link k's Jacobian at the kinematics in ws_, computed once per evaluated state.
  const physics::MatrixX& link_jacobian(int k);
  std::vector<physics::MatrixX> link_jacobians_;
  std::vector<char> link_jacobian_valid_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> J_point_;  ///< scratch: a point's, in its link's C
  physics::VectorX a_, b_;
  /// J_point_ for the point r_C (in C) of the link whose Jacobian is J_link.
  void point_jacobian(const physics::MatrixX& J_link, const physics::Vec3& r_C);
  /// For every slot of the last evaluate_slots() that presses (an active slot with a positive
  /// normal force): J_point_ at its point, then visit(contact, normal n_C in the link's C).
  template <typename Visit>
  void for_each_pressing_slot(Visit&& visit);

  // The approximate Jacobian at the step's start and its factorisation.
  physics::MatrixX M_, D_, K_, A_;
  bool has_stiffness_ = false;  ///< K != 0 (a joint in its wall)
  double gamma_h_ = 0.0;
  Eigen::LLT<physics::MatrixX> llt_;
  physics::VectorX rhs_qd_;
};

}  // namespace lwr::arm
