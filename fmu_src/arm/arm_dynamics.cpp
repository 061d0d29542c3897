#include "arm_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lwr::arm {

ArmDynamics::ArmDynamics(physics::SerialChain chain)
    : tau(physics::VectorX::Zero(chain.dof())),
      wrenches(chain.dof()),
      chain_(std::move(chain)),
      ws_(chain_),
      tau_total_(chain_.dof()),
      xdot_(2 * chain_.dof()),
      M_(chain_.dof(), chain_.dof()),
      D_(physics::MatrixX::Zero(chain_.dof(), chain_.dof())),
      K_(physics::MatrixX::Zero(chain_.dof(), chain_.dof())),
      A_(chain_.dof(), chain_.dof()),
      llt_(chain_.dof()),
      rhs_qd_(chain_.dof()) {
  const int n = chain_.dof();
  slots.resize(n);
  p0_.resize(n);
  slot_wrench_.resize(n);
  offset_.resize(n);
  applied_.resize(n);
  link_jacobians_.assign(n, physics::MatrixX::Zero(6, n));
  link_jacobian_valid_.assign(n, 0);
  J_point_.resize(3, n);
  contacts_.resize(n);
  X_C_.resize(n);
  evaluated_x_.resize(2 * n);
  a_.resize(n);
  b_.resize(n);
}

void ArmDynamics::begin_step(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
  const int n = chain_.dof();
  slots_active_ = false;
  for (const auto& link_slots : slots)
    for (const contact::ContactSlot& s : link_slots) slots_active_ = slots_active_ || s.active();
  if (!slots_active_) return;
  if (const std::string why = law.check(); !why.empty())
    throw std::invalid_argument("the contact slots' law (contact_law.*) is unusable: " + why);
  t0_ = t;
  physics::forward_kinematics(chain_, ws_, x.head(n), x.tail(n));
  for (int k = 0; k < n; ++k) {
    const physics::Pose X = physics::com_pose(chain_, ws_, k);
    for (int m = 0; m < contact::kContactSlots; ++m) p0_[k][m] = X.transform_point(slots[k][m].point_C);
  }
  // The slots' wrenches at the start, and the offsets that make the applied wrench the input
  // there; then the applied wrenches exactly as evaluate_slots() would compute them at (t, x),
  // which it may therefore keep.
  for (int k = 0; k < n; ++k) offset_[k] = physics::Wrench{};
  slot_contacts(t);
  for (int k = 0; k < n; ++k) {
    offset_[k].moment = wrenches[k].moment - slot_wrench_[k].moment;
    offset_[k].force = wrenches[k].force - slot_wrench_[k].force;
    applied_[k].moment = offset_[k].moment + slot_wrench_[k].moment;
    applied_[k].force = offset_[k].force + slot_wrench_[k].force;
  }
  evaluated_ = true;
  evaluated_t_ = t;
  evaluated_x_ = x;
}

void ArmDynamics::save_step_start(double* out) const {
  *out++ = slots_active_ ? 1.0 : 0.0;
  *out++ = t0_;
  for (int k = 0; k < chain_.dof(); ++k) {
    for (const physics::Vec3& p : p0_[k]) out = std::copy(p.data(), p.data() + 3, out);
    out = std::copy(offset_[k].moment.data(), offset_[k].moment.data() + 3, out);
    out = std::copy(offset_[k].force.data(), offset_[k].force.data() + 3, out);
  }
}

void ArmDynamics::restore_step_start(const double* in) {
  evaluated_ = false;
  slots_active_ = *in++ != 0.0;
  t0_ = *in++;
  for (int k = 0; k < chain_.dof(); ++k) {
    for (physics::Vec3& p : p0_[k]) {
      std::copy(in, in + 3, p.data());
      in += 3;
    }
    std::copy(in, in + 3, offset_[k].moment.data());
    std::copy(in + 3, in + 6, offset_[k].force.data());
    in += 6;
  }
}

const std::vector<physics::Wrench>& ArmDynamics::applied_wrenches(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (!slots_active_) return wrenches;
  evaluate_slots(t, x);
  return applied_;
}

void ArmDynamics::evaluate_slots(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
  // The stiff rate and the Jacobian are taken at the state the step's first stage was just
  // evaluated at: the kinematics and contacts of that evaluation are kept for them.
  if (evaluated_ && t == evaluated_t_ && x == evaluated_x_) return;
  const int n = chain_.dof();
  physics::forward_kinematics(chain_, ws_, x.head(n), x.tail(n));
  slot_contacts(t);
  evaluated_ = true;
  evaluated_t_ = t;
  evaluated_x_ = x;
}

void ArmDynamics::slot_contacts(double t) {
  const int n = chain_.dof();
  for (int k = 0; k < n; ++k) {
    link_jacobian_valid_[k] = 0;
    physics::Wrench& W = slot_wrench_[k];
    W.moment.setZero();
    W.force.setZero();
    bool any = false;
    for (const contact::ContactSlot& s : slots[k]) any = any || s.active();
    if (any) {
      X_C_[k] = physics::com_pose(chain_, ws_, k);
      const physics::Twist T = physics::com_twist(chain_, ws_, k);
      for (int m = 0; m < contact::kContactSlots; ++m) {
        const contact::ContactSlot& s = slots[k][m];
        contact::SlotContact& c = contacts_[k][m];
        if (!s.active()) {
          c = contact::SlotContact{};
          continue;
        }
        c = contact::slot_contact(law, s, p0_[k][m], t - t0_, X_C_[k], T.angular, T.linear);
        if (!(c.depth > 0.0)) continue;
        // The force at the slot's point, as a wrench about the CoM in C.
        const physics::Vec3 F_C = X_C_[k].R.transpose() * c.force.force_on_B;
        W.force += F_C;
        W.moment += s.point_C.cross(F_C);
      }
    }
    applied_[k].moment = offset_[k].moment + W.moment;
    applied_[k].force = offset_[k].force + W.force;
  }
}

const physics::MatrixX& ArmDynamics::link_jacobian(int k) {
  if (!link_jacobian_valid_[k]) {
    physics::link_jacobian(chain_, ws_, k, link_jacobians_[k]);
    link_jacobian_valid_[k] = 1;
  }
  return link_jacobians_[k];
}

void ArmDynamics::point_jacobian(const physics::MatrixX& J_link, const physics::Vec3& r_C) {
  // The point's velocity in C is v + omega x r = (J_v - [r]x J_omega) qd.
  J_point_.noalias() = J_link.bottomRows(3) - physics::skew(r_C) * J_link.topRows(3);
}

template <typename Visit>
void ArmDynamics::for_each_pressing_slot(Visit&& visit) {
  const int n = chain_.dof();
  for (int k = 0; k < n; ++k) {
    const physics::Pose& X = X_C_[k];
    for (int m = 0; m < contact::kContactSlots; ++m) {
      const contact::ContactSlot& s = slots[k][m];
      const contact::SlotContact& c = contacts_[k][m];
      if (!s.active() || c.force.normal_force <= 0.0) continue;
      point_jacobian(link_jacobian(k), s.point_C);
      visit(c, X, physics::Vec3(X.R.transpose() * s.normal_W));
    }
  }
}

void ArmDynamics::add_slot_jacobian() {
  for_each_pressing_slot([this](const contact::SlotContact& c, const physics::Pose& X, const physics::Vec3& n_C) {
    a_.noalias() = J_point_.transpose() * n_C;  // d depth / d q = -a
    K_.noalias() += c.normal_stiffness * (a_ * a_.transpose());
    D_.noalias() += c.normal_damping * (a_ * a_.transpose());
    // Friction as a damper in the tangent plane, J^T (I - n n^T) J = J^T J - a a^T across
    // the sliding direction e, and along it (b = J^T e) with its own slope.
    D_.noalias() += c.friction_damping_across * (J_point_.transpose() * J_point_);
    D_.noalias() -= c.friction_damping_across * (a_ * a_.transpose());
    if (!c.sliding_direction_W.isZero(0.0)) {
      b_.noalias() = J_point_.transpose() * (X.R.transpose() * c.sliding_direction_W);
      D_.noalias() += (c.friction_damping_along - c.friction_damping_across) * (b_ * b_.transpose());
    }
    has_stiffness_ = true;
  });
}

namespace {

// A joint's damping as the W-method's Jacobian and its stiffness estimate take it: the
// friction's slope at qd, and the wall's damper wherever the joint is beyond its limit (the
// damper acts only while the joint moves into the wall, but at rest in a wall qd changes sign
// from stage to stage; a W-method needs only an approximation, and the stiff mode is then
// always in it).
double stiff_damping(const physics::Joint& joint, double q, double qd) {
  return joint.friction.damping(qd) + (joint.limit.engaged(q) ? joint.limit.damping : 0.0);
}

}  // namespace

int ArmDynamics::set_jacobian_point(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
  const int n = chain_.dof();
  physics::crba(chain_, ws_, x.head(n), M_);
  has_stiffness_ = false;
  if (slots_active_) {
    D_.setZero();
    K_.setZero();
  }
  for (int j = 0; j < n; ++j) {
    const physics::Joint& joint = chain_.joints[j];
    const double q = x[j], qd = x[n + j];
    const bool in_wall = joint.limit.engaged(q);
    D_(j, j) = stiff_damping(joint, q, qd);
    K_(j, j) = in_wall ? joint.limit.stiffness : 0.0;
    has_stiffness_ = has_stiffness_ || in_wall;
  }
  if (slots_active_) {
    // The contacts' springs, dampers and friction, through each point's Jacobian.
    evaluate_slots(t, x);
    add_slot_jacobian();
  }
  return 0;
}

double ArmDynamics::stiff_rate(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
  const int n = chain_.dof();
  double fastest = 0.0;
  for (int j = 0; j < n; ++j) {
    const physics::Joint& joint = chain_.joints[j];
    const double q = x[j], qd = x[n + j];
    const bool in_wall = joint.limit.engaged(q);
    const double damping = stiff_damping(joint, q, qd);
    const double inverse_inertia = ws_.D_inverse[j];  // 1 / D_j at x
    double rate = damping * inverse_inertia;
    if (in_wall) rate = std::max(rate, std::sqrt(joint.limit.stiffness * inverse_inertia));
    fastest = std::max(fastest, rate);
  }
  if (!slots_active_) return fastest;
  // A contact on the joints' articulated inertias: its inverse mass along a direction u of the
  // point taken as sum_j (J_j . u)^2 / D_j.
  evaluate_slots(t, x);
  for_each_pressing_slot([&](const contact::SlotContact& c, const physics::Pose&, const physics::Vec3& n_C) {
    double normal_inverse_mass = 0.0, tangent_inverse_mass = 0.0;
    for (int j = 0; j < n; ++j) {
      const double along = J_point_.col(j).dot(n_C);
      normal_inverse_mass += along * along * ws_.D_inverse[j];
      tangent_inverse_mass += (J_point_.col(j).squaredNorm() - along * along) * ws_.D_inverse[j];
    }
    fastest = std::max({fastest, std::sqrt(std::max(0.0, c.normal_stiffness) * normal_inverse_mass),
                        c.normal_damping * normal_inverse_mass,
                        std::max(c.friction_damping_along, c.friction_damping_across) * tangent_inverse_mass});
  });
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

int ArmDynamics::derivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                             Eigen::Ref<Eigen::VectorXd> xdot) {
  const int n = chain_.dof();
  const auto q = x.head(n);
  const auto qd = x.tail(n);
  const physics::Wrench* f_ext = slots_active_ ? applied_wrenches(t, x).data() : wrenches.data();
  // The joints' own torques (friction, walls) and the held ones, without the energy
  // bookkeeping of passive_torques(), which the right-hand side never reads.
  const physics::Joint* joints = chain_.joints.data();
  for (int j = 0; j < n; ++j) tau_total_[j] = joints[j].passive_torque(q[j], qd[j]) + tau[j];
  physics::aba(chain_, ws_, q, qd, tau_total_, f_ext, xdot.tail(n));
  xdot.head(n) = qd;
  return 0;
}

double ArmDynamics::fastest_joint_rate(double t, const Eigen::Ref<const Eigen::VectorXd>& x, int& joint) {
  const int n = chain_.dof();
  derivatives(t, x, xdot_);  // fills the articulated inertias of ws_ at x
  double fastest = 0.0;
  joint = 0;
  for (int j = 0; j < n; ++j) {
    const physics::Joint& J = chain_.joints[j];
    const double q = x[j];
    const bool in_wall = J.limit.engaged(q);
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

void ArmDynamics::forward_kinematics(const Eigen::Ref<const Eigen::VectorXd>& x) {
  const int n = chain_.dof();
  physics::forward_kinematics(chain_, ws_, x.head(n), x.tail(n));
  // At another state the kept contacts and link Jacobians no longer match the workspace.
  if (evaluated_ && x != evaluated_x_) evaluated_ = false;
}

EnergyFlows ArmDynamics::energy_flows(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
  const int n = chain_.dof();
  const auto q = x.head(n);
  const auto qd = x.tail(n);
  const std::vector<physics::Wrench>& applied = applied_wrenches(t, x);
  forward_kinematics(x);
  EnergyFlows e;
  const physics::JointEffects effects = physics::passive_torques(chain_, q, qd, tau_total_);
  e.kinetic = physics::kinetic_energy(chain_, ws_);
  e.potential = physics::potential_energy(chain_, ws_);
  e.wall = effects.wall_energy;
  e.power_joint_torques = tau.dot(qd);
  for (int i = 0; i < n; ++i) e.power_collision += physics::power(applied[i], physics::com_twist(chain_, ws_, i));
  e.power_friction = effects.friction_dissipation;
  e.power_walls = effects.wall_dissipation;
  return e;
}

}  // namespace lwr::arm
