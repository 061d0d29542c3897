// The integration methods, with the stable integer values and names an FMU parameter uses.
#ifndef LWR_INTEGRATOR_METHOD_H
#define LWR_INTEGRATOR_METHOD_H

#include <optional>
#include <string_view>

namespace lwr::integrator {

/// The integer values are part of the FMUs' interface (an Integer parameter): never renumber,
/// only append.
enum class Method : int {
  cvode_bdf = 0,    ///< CVODE BDF, orders 1..5, dense Newton. For stiff phases (joint-limit walls).
  cvode_adams = 1,  ///< CVODE Adams-Moulton, orders 1..12, fixed-point iteration. Non-stiff.
  arkode_erk = 2,   ///< ARKODE ERKStep, adaptive explicit Runge-Kutta, Cash-Karp 4(5).
  arkode_dirk = 3,  ///< ARKODE ARKStep, adaptive L-stable ESDIRK ARK4(3)6L[2]SA, dense Newton.
  rk4 = 4,          ///< Classical fixed-step Runge-Kutta, order 4.
  euler = 5,        ///< Fixed-step explicit (forward) Euler, order 1.
  /// Adaptive linearly implicit Rosenbrock-W method ROS34PW2 (Rang and Angermann 2005), order
  /// 3 with an embedded order 2, L-stable and stiffly accurate; four right-hand sides and four
  /// solves with the system's approximate Jacobian per step (OdeSystem::provides_linear_solve).
  ros34pw2 = 6,
  /// Cash-Karp 4(5) explicit Runge-Kutta where nothing is stiff, switching step by step to
  /// ros34pw2 where the system's stiff part would hold the explicit step below its accuracy
  /// (OdeSystem::stiff_rate: joint friction near rest, limit walls, contacts). The arm's default.
  ck45_ros34pw2 = 7,
};

/// Every method, in the order of its integer value.
inline constexpr Method kAllMethods[] = {Method::cvode_bdf, Method::cvode_adams, Method::arkode_erk,
                                         Method::arkode_dirk, Method::rk4, Method::euler,
                                         Method::ros34pw2, Method::ck45_ros34pw2};

/// "cvode_bdf", "cvode_adams", "arkode_erk", "arkode_dirk", "rk4", "euler", "ros34pw2",
/// "ck45_ros34pw2".
std::string_view method_name(Method method);

/// The method with this name (as method_name() spells it), or nothing.
std::optional<Method> method_from_name(std::string_view name);

/// The method with this integer value, or nothing.
std::optional<Method> method_from_int(int value);

/// True for the methods with error control (the tolerances apply); false for the fixed-step
/// ones (the fixed step applies).
bool is_adaptive(Method method);

}  // namespace lwr::integrator

#endif  // LWR_INTEGRATOR_METHOD_H
