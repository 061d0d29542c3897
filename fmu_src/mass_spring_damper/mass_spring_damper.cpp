#include "mass_spring_damper.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <unsupported/Eigen/MatrixFunctions>

namespace lwr::msd {

void ExactStep::prepare(const Parameters& p, double h) {
  if (p.I == parameters_.I && p.C == parameters_.C && p.R == parameters_.R && h == h_) return;

  // exp of the augmented matrix [[A, b], [0, 0]] h holds both Phi (top left) and Gamma (top
  // right): one scaling-and-squaring Pade evaluation, accurate to rounding in every regime
  // (oscillating, overdamped, critically damped, free block with or without damping), where
  // closed forms divide by eigenvalue differences or by the stiffness.
  const double stiffness = p.C > 0.0 ? 1.0 / p.C : 0.0;  // [N/m]
  Eigen::Matrix3d augmented = Eigen::Matrix3d::Zero();
  augmented(0, 1) = 1.0;
  augmented(1, 0) = -stiffness / p.I;
  augmented(1, 1) = -p.R / p.I;
  augmented(1, 2) = 1.0 / p.I;
  const Eigen::Matrix3d exponential = (augmented * h).exp();

  phi_ = exponential.topLeftCorner<2, 2>();
  gamma_ = exponential.topRightCorner<2, 1>();
  parameters_ = p;
  h_ = h;
}

State ExactStep::step(const State& z, double F) const {
  const Eigen::Vector2d next = phi_ * Eigen::Vector2d(z.x, z.v) + gamma_ * F;
  return State{next.x(), next.y()};
}

bool SlotDynamics::begin_step(double t, const State& z) {
  active_ = false;
  for (const contact::ContactSlot& slot : slots) active_ = active_ || slot.active();
  if (!active_) return false;
  if (const std::string why = law.check(); !why.empty())
    throw std::invalid_argument("the contact slots' law (contact_law.*) is unusable: " + why);
  t0_ = t;
  x0_ = z.x;
  offset_ = F - slot_force(t, z.x, z.v).force;
  return true;
}

SlotDynamics::SlotForce SlotDynamics::slot_force(double t, double x, double v) const {
  SlotForce out;
  if (!active_) return out;
  contact::Pose X_WC;  // translated along x, never rotated
  X_WC.p = contact::Vec3(x, 0.0, 0.0);
  const contact::Vec3 p0_offset(x0_, 0.0, 0.0);
  const contact::Vec3 v_C(v, 0.0, 0.0);
  for (const contact::ContactSlot& slot : slots) {
    if (!slot.active()) continue;
    const contact::SlotContact c =
        contact::slot_contact(law, slot, p0_offset + slot.point_C, t - t0_, X_WC, contact::Vec3::Zero(), v_C);
    const double n_x = slot.normal_W.x();
    out.force += c.force.force_on_B.x();
    // The depth falls by n_x per metre along x, and the normal force acts along n: -dF/dx.
    out.stiffness += c.normal_stiffness * n_x * n_x;
    out.damping += c.normal_damping * n_x * n_x + c.friction_damping_across * (1.0 - n_x * n_x);
  }
  return out;
}

double SlotDynamics::applied_force(double t, const State& z) const {
  return active_ ? offset_ + slot_force(t, z.x, z.v).force : F;
}

int SlotDynamics::derivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::VectorXd> zdot) {
  const double force = applied_force(t, State{z[0], z[1]});
  zdot[0] = z[1];
  zdot[1] = (force - parameters.R * z[1] - spring_stiffness() * z[0]) / parameters.I;
  return 0;
}

int SlotDynamics::jacobian(double t, const Eigen::Ref<const Eigen::VectorXd>& z,
                           const Eigen::Ref<const Eigen::VectorXd>& /*zdot*/, Eigen::Ref<Eigen::MatrixXd> J) {
  const SlotForce f = slot_force(t, z[0], z[1]);
  J(0, 0) = 0.0;
  J(0, 1) = 1.0;
  J(1, 0) = -(spring_stiffness() + f.stiffness) / parameters.I;
  J(1, 1) = -(parameters.R + f.damping) / parameters.I;
  return 0;
}

double SlotDynamics::stiff_rate(double t, const Eigen::Ref<const Eigen::VectorXd>& z) {
  const SlotForce f = slot_force(t, z[0], z[1]);
  return std::max(std::sqrt((spring_stiffness() + f.stiffness) / parameters.I), (parameters.R + f.damping) / parameters.I);
}

int SlotDynamics::switching_functions(double t, const Eigen::Ref<const Eigen::VectorXd>& z, Eigen::Ref<Eigen::VectorXd> g) {
  contact::Pose X_WC;
  X_WC.p = contact::Vec3(z[0], 0.0, 0.0);
  const contact::Vec3 p0_offset(x0_, 0.0, 0.0);
  for (int m = 0; m < contact::kContactSlots; ++m) {
    const contact::ContactSlot& slot = slots[static_cast<std::size_t>(m)];
    g[m] = active_ && slot.active()
               ? contact::slot_contact(law, slot, p0_offset + slot.point_C, t - t0_, X_WC, contact::Vec3::Zero(),
                                       contact::Vec3(z[1], 0.0, 0.0))
                     .depth
               : 1.0;
  }
  return 0;
}

}  // namespace lwr::msd
