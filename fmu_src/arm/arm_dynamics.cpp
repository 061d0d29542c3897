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
      xdot_(2 * chain_.dof()) {}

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
