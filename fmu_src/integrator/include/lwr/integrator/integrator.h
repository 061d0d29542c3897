// Advances an OdeSystem from one communication point to the next with a SUNDIALS solver or a
// fixed-step Runge-Kutta method. Knows nothing of robots or of FMI.
#ifndef LWR_INTEGRATOR_INTEGRATOR_H
#define LWR_INTEGRATOR_INTEGRATOR_H

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lwr/integrator/method.h"
#include "lwr/integrator/ode_system.h"

namespace lwr::integrator {

/// When an advance() restarts its method from (t, x) and the step hint (see Integrator).
enum class Restart : int {
  /// At every communication point: correct whatever the inputs do, and (t, x, hint) is then
  /// the whole state of the method. The default.
  every_advance = 0,
  /// Only after notify_input_change(), set_state(), restore(), save() or a failed advance;
  /// otherwise the method keeps its history across the communication point. The caller
  /// promises to call notify_input_change() whenever the right-hand side may have jumped.
  on_input_change = 1,
};

/// How an Integrator integrates. validate() says what is wrong with a bad one.
struct Settings {
  /// ERKStep by default: the cheapest and most accurate method per 1 ms step when inputs jump
  /// at every step and nothing is stiff (see the table at Integrator).
  Method method = Method::arkode_erk;
  /// Relative tolerance of the local error (adaptive methods) [-].
  double relative_tolerance = 1e-6;
  /// Absolute tolerance of the local error, in the units of the states (adaptive methods).
  double absolute_tolerance = 1e-8;
  /// Step of the fixed-step methods [s]. An advance over dt takes the fewest equal steps no
  /// longer than this (give or take 1e-6 of it, so that the roundoff in dt adds no step), and
  /// so ends exactly on the communication point.
  double fixed_step = 1e-4;
  /// Most internal steps one advance() may take before it fails (every method).
  long max_steps_per_advance = 10000;
  /// Largest internal step of the adaptive methods [s]; 0 means no bound.
  double max_step = 0.0;
  Restart restart = Restart::every_advance;

  /// An empty string when the settings are usable, else what is wrong with them.
  std::string validate() const;
};

/// Why an advance() failed.
enum class Failure : int {
  none = 0,
  bad_argument,         ///< t_out before the current time or not finite; the state is unchanged.
  too_much_work,        ///< max_steps_per_advance reached.
  step_size_too_small,  ///< error test failures (or too much accuracy asked) down to roundoff.
  convergence,          ///< the nonlinear (Newton / fixed-point) iteration kept failing.
  rhs_failed,           ///< the right-hand side failed: unrecoverably, or repeatedly recoverably.
  non_finite_state,     ///< the state became NaN or infinite; reverted to the start of the call.
  solver_error,         ///< any other SUNDIALS failure (a bug here, or out of memory).
};

/// The outcome of one advance().
struct AdvanceResult {
  Failure failure = Failure::none;
  /// Time the state now holds [s]: t_out on success, the last point reached on failure.
  double time_reached = 0.0;
  /// Right-hand side evaluations of this call, finite-difference Jacobian columns included.
  long rhs_evaluations = 0;
  /// Internal steps of this call.
  long steps = 0;
  /// Empty on success; on failure what happened, with SUNDIALS' own message when it has one.
  std::string message;

  bool ok() const { return failure == Failure::none; }
};

/// Running totals since construction (or as restored), for a log line.
struct Statistics {
  long advances = 0;              ///< advance() calls that integrated.
  long failed_advances = 0;       ///< of which failed.
  long restarts = 0;              ///< of which restarted the method.
  long steps = 0;                 ///< accepted internal steps.
  long rhs_evaluations = 0;       ///< including finite-difference Jacobian columns.
  long jacobian_evaluations = 0;  ///< Jacobian (re)builds of the implicit methods.
  long error_test_failures = 0;   ///< rejected steps (local error too large).
  long convergence_failures = 0;  ///< nonlinear-iteration failures (implicit and Adams).
  long solver_warnings = 0;       ///< SUNDIALS warnings (e.g. t + h == t), kept from stderr.
  long stiff_steps = 0;           ///< of the steps, those ck45_ros34pw2 took with ros34pw2.
};

/// The whole state of an Integrator at a communication point, as plain data: restoring it into
/// an Integrator with the same settings makes the next advance() bit-identical to the one the
/// saved integrator would have done.
struct Snapshot {
  double t = 0.0;          ///< [s]
  double step_hint = 0.0;  ///< first internal step of the next advance [s]; 0: solver estimates.
  std::vector<double> x;   ///< the states.
  Statistics statistics;   ///< carried along so that logs continue across a restore.
  /// Which step a switching method takes next (ck45_ros34pw2: 0 explicit, 1 linearly implicit;
  /// 0 for every other method).
  int phase = 0;
};

/// Integrates one OdeSystem between communication points.
///
/// Input jumps. In co-simulation the inputs of the system (held inside the OdeSystem) may jump
/// at every communication point, so by default every advance() restarts its method from
/// (t, x) as a new initial value problem:
/// - CVODE (BDF, Adams) keeps a Nordsieck history of past steps, which across a jump describes
///   the old right-hand side; CVODE's documented remedy is CVodeReInit at the discontinuity,
///   after which it starts again at order 1.
/// - ERKStep keeps f at the end of the last step (the first stage of the next one, and all of
///   it for an FSAL table) computed with the old inputs. ERKStepReInit drops it, and the first
///   stage is evaluated with the new inputs.
///   ReInit rather than ERKStepReset: Reset keeps the step counter, and whether it is zero
///   sets ARKODE's growth limit for the step after the first; after ReInit nothing is left
///   to depend on but (t, x, hint).
/// - ARKStep (DIRK) is restarted with ARKStepReInit for the same reason; its Newton Jacobian
///   is rebuilt at every restart (n finite-difference evaluations unless the system provides
///   jacobian()).
/// - RK4 and Euler carry nothing from one step to the next.
/// After a restart the method depends on nothing but (t, x, step hint) and the settings, so
/// a Snapshot of those three restores it exactly.
///
/// The step hint is the first step of the next restart. CVODE restarts at order 1, so its
/// hint is the step CVODE's controller chose after the first (order-1) step of the previous
/// advance; the ARKODE methods keep their order, so theirs is the step their controller
/// proposed after the last step. Measured on the benchmark in free motion at rtol 1e-6: CVODE
/// BDF takes 25 evaluations per step so, against 26 re-estimating a first step every time and
/// 40 with its last step as the hint; ERKStep one step per millisecond, against two with its
/// last step (the one cut short at t_out) as the hint.
///
/// With Restart::on_input_change the caller says when inputs jumped (notify_input_change());
/// in between the methods keep their history and their last stage, which is what the
/// benchmark's "continued" rows measure against the restart. save() then also makes the next
/// advance of this integrator restart, so that the original and a restored copy continue
/// identically (a save changes the trajectory within the tolerance, never its exactness).
///
/// Measured per 1 ms communication step (tests/integrator/bench_integrator.cpp, medians of 3,
/// CPU time on the shared 2-core machine): a 14-state chain of pendulums whose input torques
/// jump at every step, free or pushed into overdamped joint-limit walls (1e6 /s^2, modes at
/// -100 and -9900 /s); rtol = atol = 1e-6, fixed step 1e-4 s. rhs: evaluations per step
/// (Jacobian columns included); us: time with this cheap rhs (0.04-0.09 us); error: max |x -
/// x_ref| after 1 s; continued: the same without restarts (Restart::on_input_change, never
/// notified), which prices the restart and shows what skipping it does across jumps.
///
///                 free motion                      | walls                            | no rhs
///   method        rhs    us   error   continued    | rhs    us   error   continued    | us
///   cvode_bdf     24.8  30.8  1.0e-2  12.0  4.0e-3 | 40.7  61.0  5.1e-4  30.9  1.1e-3 | 34.4
///   cvode_adams   11.0   9.9  5.6e-3   7.7  9.0e-3 | 23.6  22.9  1.3e-4  22.1  2.9e-3 |  3.8
///   arkode_erk     4.0   2.6  5.6e-7  12.0  3.2e-3 | 29.6  14.5  2.9e-5  43.4  4.9e-4 |  2.0
///   arkode_dirk   31.0  17.7  6.8e-11 15.5  6.1e-7 | 86.1  64.6  7.8e-5  78.1  1.4e-5 | 18.0
///   rk4           40     2.7  4.4e-13              | 40     2.6  8.8e-4              |  1.1
///   euler         10     0.8  1.2e-2               | 10     0.8  5.4e-2              |  0.4
///
/// "no rhs": 14 states whose right-hand side costs nothing, so the time is the solver's and
/// this wrapper's alone; ERKStep driven directly the same way takes 1.87 us against 1.93 us
/// here, so the wrapper adds ~0.1 us and the rest is SUNDIALS (for BDF and DIRK mostly the
/// dense LU and triangular solves of its SUNDlsMat routines). With the arm's ~0.5 us per
/// evaluation, a free-motion step costs about 4 us with arkode_erk, 10 with cvode_adams, 21
/// with rk4, 33 with arkode_dirk and 42 with cvode_bdf.
///
/// What the restart costs: CVODE restarts at order 1 and rebuilds its Jacobian (14 columns
/// for BDF) every step, so it never leaves its start-up phase; its error control is local,
/// and the 5 order-1 steps per millisecond add up to a global error far above rtol (1e-2 at
/// rtol 1e-6 in free motion). ERKStep pays the first stage with the new inputs (it would be
/// the FSAL copy otherwise) and nothing else: one step per millisecond either way, and
/// continuing across the jumps is not cheaper but wrong (its error test sees the stale stage
/// and shrinks the steps). ARKStep pays its Jacobian (14 of its 31 evaluations). So for this
/// use (1 ms, inputs jumping) arkode_erk is the method of choice; cvode_bdf and arkode_dirk
/// only pay off when the walls are stiff enough that an explicit step must be far below
/// 1 ms, and Restart::on_input_change helps CVODE where inputs are held over many steps.
///
/// Every SUNDIALS object is created in the constructor, with its own SUNContext: no global
/// state, so integrators may run in parallel threads (one thread per integrator). The
/// constructor also runs the solver once on dx/dt = 0, because ARKODE allocates its stage
/// vectors on its first step and CVODE its saved Jacobian on its first Newton setup; the
/// Newton Jacobians are built by RhsAdapter's own differences, because SUNDIALS' clone a
/// vector at every build. So advance() allocates no memory unless it fails (the message
/// string), and writes nothing to stdout or stderr (SUNDIALS' messages go into the result).
class Integrator {
 public:
  /// Throws std::invalid_argument if settings.validate() fails, x0 is not of system.size() or
  /// not finite, or t0 is not finite; std::runtime_error if SUNDIALS cannot be set up.
  /// `system` must outlive the Integrator.
  Integrator(OdeSystem& system, const Settings& settings, double t0,
             const Eigen::Ref<const Eigen::VectorXd>& x0);
  ~Integrator();
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  /// Integrates from time() to exactly t_out [s]. The system is never evaluated after t_out.
  /// Never throws; on failure the state is that of result.time_reached and stays finite. (A
  /// failing ARKODE advance is replayed step by step to find that time, so it costs twice.)
  AdvanceResult advance(double t_out);

  /// The right-hand side may have jumped at the current time (an input changed): the next
  /// advance() restarts the method. Needed only with Restart::on_input_change.
  void notify_input_change() { restart_pending_ = true; }

  /// Current time [s] and state.
  double time() const { return t_; }
  const Eigen::VectorXd& state() const { return x_; }
  /// First internal step the next advance() will try [s] (0: the solver estimates it).
  double step_hint() const { return step_hint_; }

  /// Sets time and state (e.g. when the FMU's start values change); forgets the step hint.
  /// Throws std::invalid_argument on a wrong size or a non-finite value.
  void set_state(double t, const Eigen::Ref<const Eigen::VectorXd>& x);

  /// The state as plain data (save(Snapshot&) reuses the snapshot's storage). With
  /// Restart::on_input_change the next advance() then restarts (see above).
  Snapshot save() const;
  void save(Snapshot& snapshot) const;
  /// Restores a saved state. Returns an empty string, or why the snapshot is refused (wrong
  /// size, non-finite values), in which case nothing changes.
  std::string restore(const Snapshot& snapshot);

  const Settings& settings() const { return settings_; }
  const Statistics& statistics() const { return statistics_; }
  /// One line for a logSolver-style log category, e.g.
  /// "cvode_bdf: 1000 advances (0 failed, 1000 restarts), 4998 steps, 24819 rhs, 1000 jac,
  /// 996 etf, 0 ncf, 0 warnings".
  std::string statistics_line() const;

 private:
  OdeSystem& system_;
  Settings settings_;
  double t_ = 0.0;
  Eigen::VectorXd x_;
  Eigen::VectorXd x_start_;  // x at the start of the running advance(), for a revert
  double step_hint_ = 0.0;
  // The next advance() restarts the method. Mutable because save() sets it: a saved state is
  // a restart point for the original as much as for the copy.
  mutable bool restart_pending_ = true;
  Statistics statistics_;
  struct Engine;  // the solver and what it needs, in src/integrator.cpp
  std::unique_ptr<Engine> engine_;
};

}  // namespace lwr::integrator

#endif  // LWR_INTEGRATOR_INTEGRATOR_H
