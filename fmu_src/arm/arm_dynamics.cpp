#include "arm_dynamics.hpp"

#include <cmath>

namespace lwr::arm {

ArmDynamics::ArmDynamics(physics::SerialChain chain)
    : tau(physics::VectorX::Zero(chain.dof())),
      wrenches(chain.dof()),
      chain_(std::move(chain)),
      ws_(chain_),
      tau_total_(chain_.dof()),
      qdd_(chain_.dof()),
      xdot_(2 * chain_.dof()),
      M_(chain_.dof(), chain_.dof()),
      D_(physics::MatrixX::Zero(chain_.dof(), chain_.dof())),
      K_(physics::MatrixX::Zero(chain_.dof(), chain_.dof())),
      A_(chain_.dof(), chain_.dof()),
      llt_(chain_.dof()),
      rhs_qd_(chain_.dof()) {}

int ArmDynamics::set_jacobian_point(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& x) {
  const int n = chain_.dof();
  physics::crba(chain_, ws_, x.head(n), M_);
  has_stiffness_ = false;
  for (int j = 0; j < n; ++j) {
    const physics::Joint& joint = chain_.joints[j];
    const double q = x[j], qd = x[n + j];
    // The wall's damper acts only while the joint moves into the wall, but at rest in a wall
    // qd changes sign from stage to stage: W keeps the damper on beyond the limit either way
    // (a W-method needs only an approximation, and the stiff mode is then always in it).
    const bool in_wall = joint.limit.engaged(q);
    D_(j, j) = joint.friction.damping(qd) + (in_wall ? joint.limit.damping : 0.0);
    K_(j, j) = in_wall ? joint.limit.stiffness : 0.0;
    has_stiffness_ = has_stiffness_ || in_wall;
  }
  return 0;
}

double ArmDynamics::stiff_rate(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& x) {
  const int n = chain_.dof();
  double fastest = 0.0;
  for (int j = 0; j < n; ++j) {
    const physics::Joint& joint = chain_.joints[j];
    const double q = x[j], qd = x[n + j];
    const bool in_wall = joint.limit.engaged(q);
    const double damping = joint.friction.damping(qd) + (in_wall ? joint.limit.damping : 0.0);
    const double inverse_inertia = ws_.D_inverse[j];  // 1 / D_j at x
    double rate = damping * inverse_inertia;
    if (in_wall) rate = std::max(rate, std::sqrt(joint.limit.stiffness * inverse_inertia));
    fastest = std::max(fastest, rate);
  }
  return fastest;
}

int ArmDynamics::switching_functions(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& x,
                                     Eigen::Ref<Eigen::VectorXd> g) {
  for (int j = 0; j < chain_.dof(); ++j) {
    const physics::JointLimitWall& wall = chain_.joints[j].limit;
    // Without a wall nothing switches: a constant that never changes sign.
    g[2 * j] = wall.enabled ? x[j] - wall.upper : -1.0;
    g[2 * j + 1] = wall.enabled ? wall.lower - x[j] : -1.0;
  }
  return 0;
}

int ArmDynamics::factor(double gamma_h) {
  gamma_h_ = gamma_h;
  A_ = M_ + gamma_h * D_;
  if (has_stiffness_) A_ += (gamma_h * gamma_h) * K_;
  llt_.compute(A_);
  return llt_.info() == Eigen::Success ? 0 : 1;
}

int ArmDynamics::solve(Eigen::Ref<Eigen::VectorXd> b) {
  const int n = chain_.dof();
  rhs_qd_.noalias() = M_ * b.tail(n);
  if (has_stiffness_) rhs_qd_.noalias() -= gamma_h_ * (K_ * b.head(n));
  llt_.solveInPlace(rhs_qd_);
  b.tail(n) = rhs_qd_;
  b.head(n) += gamma_h_ * rhs_qd_;
  return 0;
}

int ArmDynamics::derivatives(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& x,
                             Eigen::Ref<Eigen::VectorXd> xdot) {
  const int n = chain_.dof();
  const auto q = x.head(n);
  const auto qd = x.tail(n);
  physics::passive_torques(chain_, q, qd, tau_total_);
  tau_total_ += tau;
  physics::aba(chain_, ws_, q, qd, tau_total_, wrenches.data(), qdd_);
  xdot.head(n) = qd;
  xdot.tail(n) = qdd_;
  return 0;
}

double ArmDynamics::fastest_joint_rate(const Eigen::Ref<const Eigen::VectorXd>& x, int& joint) {
  const int n = chain_.dof();
  derivatives(0.0, x, xdot_);  // fills the articulated inertias of ws_ at x
  double fastest = 0.0;
  joint = 0;
  for (int j = 0; j < n; ++j) {
    const physics::Joint& J = chain_.joints[j];
    const double q = x[j];
    const bool in_wall = J.limit.enabled && (q > J.limit.upper || q < J.limit.lower);
    double damping = J.friction.max_damping();
    double stiffness = 0.0;
    if (in_wall) {
      damping += J.limit.damping;
      stiffness = J.limit.stiffness;
    }
    const double D = 1.0 / ws_.D_inverse[j];  // the joint's articulated inertia, S^T IA S
    const double rate = std::max(std::sqrt(stiffness / D), damping / D);
    if (rate > fastest) {
      fastest = rate;
      joint = j;
    }
  }
  return fastest;
}

EnergyFlows ArmDynamics::energy_flows(const Eigen::Ref<const Eigen::VectorXd>& x) {
  const int n = chain_.dof();
  const auto q = x.head(n);
  const auto qd = x.tail(n);
  physics::forward_kinematics(chain_, ws_, q, qd);
  EnergyFlows e;
  const physics::JointEffects effects = physics::passive_torques(chain_, q, qd, tau_total_);
  e.kinetic = physics::kinetic_energy(chain_, ws_);
  e.potential = physics::potential_energy(chain_, ws_);
  e.wall = effects.wall_energy;
  e.power_joint_torques = tau.dot(qd);
  for (int i = 0; i < n; ++i) e.power_collision += physics::power(wrenches[i], physics::com_twist(chain_, ws_, i));
  e.power_friction = effects.friction_dissipation;
  e.power_walls = effects.wall_dissipation;
  return e;
}

}  // namespace lwr::arm
