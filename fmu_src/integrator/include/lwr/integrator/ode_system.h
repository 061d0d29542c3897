// The right-hand side an Integrator advances: dx/dt = f(t, x), with the inputs of the model held
// inside the system (they are constant between two communication points).
#ifndef LWR_INTEGRATOR_ODE_SYSTEM_H
#define LWR_INTEGRATOR_ODE_SYSTEM_H

#include <Eigen/Core>

namespace lwr::integrator {

/// An ordinary differential equation dx/dt = f(t, x) of fixed dimension.
///
/// Return codes follow SUNDIALS: 0 success; > 0 a recoverable failure (the solver retries with a
/// smaller step: a NaN, a state outside the model's domain); < 0 unrecoverable (the integration
/// stops and the failure is reported). The integrator also treats a non-finite derivative as a
/// recoverable failure and a thrown exception as an unrecoverable one, so an implementation
/// need not check for either. Implementations may keep a mutable workspace (hence non-const);
/// one system belongs to one integrator.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;

  /// Number of states n (constant over the lifetime of the system).
  virtual int size() const = 0;

  /// xdot = f(t, x). t [s]; x and xdot have size(); xdot is in the units of x per second.
  virtual int derivatives(double t, const Eigen::Ref<const Eigen::VectorXd>& x,
                          Eigen::Ref<Eigen::VectorXd> xdot) = 0;

  /// Whether jacobian() is implemented. When false, the implicit methods build the Jacobian by
  /// finite differences (n extra derivative evaluations per Jacobian).
  virtual bool provides_jacobian() const { return false; }

  /// J = df/dx at (t, x), an n x n matrix, J(i, j) = d xdot_i / d x_j [1/s]. xdot = f(t, x) is
  /// given because it is at hand. Same return codes as derivatives().
  virtual int jacobian(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& /*x*/,
                       const Eigen::Ref<const Eigen::VectorXd>& /*xdot*/,
                       Eigen::Ref<Eigen::MatrixXd> /*J*/) {
    return -1;
  }
};

}  // namespace lwr::integrator

#endif  // LWR_INTEGRATOR_ODE_SYSTEM_H
