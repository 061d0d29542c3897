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

  // ---- The linear solves of a linearly implicit (Rosenbrock-W) method ------------------------
  //
  // A W-method needs, per step, solves with I - gamma_h W where W is *any* approximation of
  // df/dx (its order does not depend on how good W is; its stability does, for the stiff part
  // of f). A system that knows where its stiffness lives can provide these solves itself, with
  // a structured W and no dense n x n matrix; the others get a dense W from jacobian() (or
  // finite differences) and an LU. Same return codes as derivatives().

  /// Whether the three functions below are implemented.
  virtual bool provides_linear_solve() const { return false; }

  /// Takes the approximate Jacobian W at (t, x): the start of a step. Called once per step.
  virtual int set_jacobian_point(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& /*x*/) {
    return -1;
  }

  /// Factors I - gamma_h W for the W of the last set_jacobian_point() [gamma_h in s]. Called
  /// after set_jacobian_point() and whenever the step changes.
  virtual int factor(double /*gamma_h*/) { return -1; }

  /// Solves (I - gamma_h W) y = b in place (b in, y out), with the last factor().
  virtual int solve(Eigen::Ref<Eigen::VectorXd> /*b*/) { return -1; }

  /// An estimate of the largest rate [1/s] (modulus of an eigenvalue of df/dx) of the system's
  /// stiff part at (t, x), or a negative value when the system has none to give. Called right
  /// after derivatives(t, x), so that a system may use what that evaluation left in its
  /// workspace. The switching method (Method::ck45_ros34pw2) uses it to choose between its
  /// explicit and its linearly implicit step.
  virtual double stiff_rate(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& /*x*/) { return -1.0; }

  /// Switching functions: g_i(t, x) whose sign changes where f jumps (a joint entering a limit
  /// wall whose damper pushes at once). The methods of this project's own steppers
  /// (ros34pw2, ck45_ros34pw2) end a step at a crossing instead of letting the error control
  /// shrink the steps around it. A constant count; 0: none.
  virtual int switching_function_count() const { return 0; }
  virtual int switching_functions(double /*t*/, const Eigen::Ref<const Eigen::VectorXd>& /*x*/,
                                  Eigen::Ref<Eigen::VectorXd> /*g*/) {
    return -1;
  }
};

}  // namespace lwr::integrator

#endif  // LWR_INTEGRATOR_ODE_SYSTEM_H
