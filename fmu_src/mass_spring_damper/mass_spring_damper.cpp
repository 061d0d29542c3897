#include "mass_spring_damper.hpp"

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

}  // namespace lwr::msd
