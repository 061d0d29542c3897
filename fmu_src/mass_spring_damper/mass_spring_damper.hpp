// A mass on a spring and a damper, in one dimension, as a bond-graph 1-junction: the
// inertia I (mass [kg]), the compliance C (of the spring [m/N]) and the resistance R (of the
// damper [N s/m]) share the velocity v and their efforts add up to the applied force F:
//
//   dx/dt = v
//   I dv/dt = F - R v - x / C        (no spring force when C = 0: a free block)
//
// The system is linear, so a step with F held constant (zero-order hold) has an exact
// solution: z(t + h) = Phi(h) z(t) + Gamma(h) F with z = (x, v), Phi = exp(A h) and
// Gamma = integral_0^h exp(A s) ds b. Nothing here knows of FMI.
#pragma once

#include <Eigen/Core>

namespace lwr::msd {

struct Parameters {
  double I = 1.0;  ///< mass [kg], > 0
  double C = 1.0;  ///< spring compliance [m/N], >= 0; 0: no spring
  double R = 1.0;  ///< damping [N s/m], >= 0
};

struct State {
  double x = 0.0;  ///< position of the mass [m], 0 where the spring is relaxed
  double v = 0.0;  ///< velocity [m/s]
};

/// The exact discretization of the system over one step, recomputed only when the
/// parameters or the step size change.
class ExactStep {
 public:
  /// Makes step() advance by h [s] with parameters p.
  void prepare(const Parameters& p, double h);
  /// The state h seconds after z with the force F [N] held constant.
  State step(const State& z, double F) const;

 private:
  Parameters parameters_{0.0, 0.0, 0.0};  // never valid: the first prepare() computes
  double h_ = 0.0;
  Eigen::Matrix2d phi_ = Eigen::Matrix2d::Identity();
  Eigen::Vector2d gamma_ = Eigen::Vector2d::Zero();
};

}  // namespace lwr::msd
