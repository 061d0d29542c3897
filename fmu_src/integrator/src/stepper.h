// What the Integrator asks of one method family, and the pieces every family shares: the
// adapter that calls the OdeSystem on behalf of a solver and the sink for solver messages.
#ifndef LWR_INTEGRATOR_STEPPER_H
#define LWR_INTEGRATOR_STEPPER_H

#include <array>
#include <cstddef>
#include <memory>

#include "lwr/integrator/integrator.h"

namespace lwr::integrator {

/// Fixed-size text buffer: a message must be storable from inside a C callback without
/// allocating or throwing.
class MessageBuffer {
 public:
  void clear() { text_[0] = '\0'; }
  bool empty() const { return text_[0] == '\0'; }
  const char* c_str() const { return text_.data(); }
  /// printf-style; truncates silently (a message is for a human).
  void set(const char* format, ...) __attribute__((format(printf, 2, 3)));

 private:
  std::array<char, 512> text_{};
};

/// Calls the OdeSystem for a solver: counts evaluations, turns a non-finite derivative into a
/// recoverable failure and an exception into an unrecoverable one (with a message), so that
/// nothing but an int crosses back into C.
class RhsAdapter {
 public:
  /// `increment_floor`: the smallest |x_j| the finite-difference Jacobian scales its
  /// perturbation of x_j by (atol / rtol: below it a state's digits do not matter).
  RhsAdapter(OdeSystem& system, double increment_floor);

  int derivatives(double t, const double* x, double* xdot);
  /// The system's Jacobian if it provides one, else forward differences, column j from
  /// f(x + delta_j e_j) with delta_j = sqrt(eps) max(|x_j|, increment_floor). `work` holds n
  /// values. Allocates nothing (SUNDIALS' own difference quotients clone a vector each time).
  int jacobian(double t, const double* x, const double* xdot, double* J_column_major,
               double* work);
  bool provides_jacobian() const { return provides_jacobian_; }
  int size() const { return n_; }

  /// The system's own linear solves (OdeSystem::provides_linear_solve), behind the same
  /// firewall as derivatives(): an exception is an unrecoverable failure with a message.
  bool provides_linear_solve() const { return provides_linear_solve_; }
  int set_jacobian_point(double t, const double* x);
  int factor(double gamma_h);
  int solve(double* b);
  /// OdeSystem::stiff_rate, negative when unknown or when it throws or is not finite.
  double stiff_rate(double t, const double* x);
  /// OdeSystem::switching_function_count (0 when it throws) and switching_functions.
  int switching_function_count() const;
  int switching_functions(double t, const double* x, double* g);

  long evaluations() const { return evaluations_; }

  /// While set, the system is not called: derivatives and Jacobians are zero and not counted.
  /// For the dry run that makes the solvers allocate their lazily created work space.
  void set_dry_run(bool dry_run) { dry_run_ = dry_run; }
  /// Why the last failing call failed (empty if none failed since clear_failure()).
  const MessageBuffer& failure() const { return failure_; }
  /// Whether a call failed unrecoverably (< 0 or an exception) since clear_failure(): a
  /// solver may go on and report its failure as something else (CVODE's fixed-point
  /// iteration turns it into step reductions).
  bool failed_unrecoverably() const { return failed_unrecoverably_; }
  void clear_failure() {
    failure_.clear();
    failed_unrecoverably_ = false;
  }

 private:
  int difference_jacobian(double t, const double* x, const double* xdot, double* J, double* work);

  /// Runs `call` (returning a status) with the firewall; `what` names it in a message.
  template <class Call>
  int guarded(const char* what, double t, Call&& call);

  OdeSystem& system_;
  int n_;
  bool provides_jacobian_;
  bool provides_linear_solve_;
  double increment_floor_;
  long evaluations_ = 0;
  MessageBuffer failure_;
  bool failed_unrecoverably_ = false;
  bool dry_run_ = false;
  double jacobian_time_ = 0.0;  ///< t of the last set_jacobian_point(), for messages
};

/// What one Stepper::advance() did.
struct StepOutcome {
  Failure failure = Failure::none;
  double t_reached = 0.0;  // [s]
  double next_step_hint = 0.0;  // [s], for the next advance
  long steps = 0;
  long jacobian_evaluations = 0;
  long error_test_failures = 0;
  long convergence_failures = 0;
  long warnings = 0;
  long stiff_steps = 0;
};

/// One method family. advance() integrates to exactly t_out and leaves in x the state at
/// t_reached. With `restart`, the method starts afresh at (t, x) with the first step
/// `step_hint` (0: estimate); without, it continues from where its previous advance ended
/// (t and x are then the values it returned, and step_hint is unused). The message of a
/// failure goes into `message` (the RhsAdapter's message is added by the caller).
class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual StepOutcome advance(double t, double t_out, double step_hint, bool restart, double* x,
                              MessageBuffer& message) = 0;
  /// The part of a switching method's state beyond (t, x, hint); see Snapshot::phase.
  virtual int phase() const { return 0; }
  virtual void set_phase(int /*phase*/) {}
};

/// The counters a SUNDIALS stepper reads before and after an advance.
struct SolverCounters {
  long steps = 0;
  long error_test_failures = 0;
  long convergence_failures = 0;
  long jacobian_evaluations = 0;
};

/// Fills the per-advance counts of `outcome` from counters read before and after.
inline void add_counter_deltas(const SolverCounters& before, const SolverCounters& after,
                               StepOutcome& outcome) {
  outcome.steps = after.steps - before.steps;
  outcome.error_test_failures = after.error_test_failures - before.error_test_failures;
  outcome.convergence_failures = after.convergence_failures - before.convergence_failures;
  outcome.jacobian_evaluations = after.jacobian_evaluations - before.jacobian_evaluations;
}

std::unique_ptr<Stepper> make_cvode_stepper(RhsAdapter& rhs, const Settings& settings);
std::unique_ptr<Stepper> make_erk_stepper(RhsAdapter& rhs, const Settings& settings);
std::unique_ptr<Stepper> make_dirk_stepper(RhsAdapter& rhs, const Settings& settings);
std::unique_ptr<Stepper> make_fixed_step_stepper(RhsAdapter& rhs, const Settings& settings);
/// ros34pw2, or with `switching` ck45_ros34pw2.
std::unique_ptr<Stepper> make_rosenbrock_stepper(RhsAdapter& rhs, const Settings& settings, bool switching);

}  // namespace lwr::integrator

#endif  // LWR_INTEGRATOR_STEPPER_H
