#include "lwr/integrator/integrator.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <limits>
#include <cstdio>
#include <stdexcept>

#include "stepper.h"

namespace lwr::integrator {

// ---- MessageBuffer, RhsAdapter -------------------------------------------------------------

void MessageBuffer::set(const char* format, ...) {
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(text_.data(), text_.size(), format, arguments);
  va_end(arguments);
}

RhsAdapter::RhsAdapter(OdeSystem& system, double increment_floor)
    : system_(system),
      n_(system.size()),
      provides_jacobian_(system.provides_jacobian()),
      provides_linear_solve_(system.provides_linear_solve()),
      increment_floor_(increment_floor) {}

template <class Call>
int RhsAdapter::guarded(const char* what, double t, Call&& call) {
  int status = 0;
  try {
    status = call();
  } catch (const std::exception& error) {
    failure_.set("%s threw at t = %.17g s: %s", what, t, error.what());
    failed_unrecoverably_ = true;
    return -1;
  } catch (...) {
    failure_.set("%s threw at t = %.17g s", what, t);
    failed_unrecoverably_ = true;
    return -1;
  }
  if (status != 0) {
    failure_.set("%s returned %d (%s) at t = %.17g s", what, status,
                 status > 0 ? "recoverable" : "unrecoverable", t);
    if (status < 0) failed_unrecoverably_ = true;
  }
  return status;
}

int RhsAdapter::set_jacobian_point(double t, const double* x) {
  if (dry_run_) return 0;
  jacobian_time_ = t;
  return guarded("the approximate Jacobian", t, [&] {
    return system_.set_jacobian_point(t, Eigen::Map<const Eigen::VectorXd>(x, n_));
  });
}

int RhsAdapter::factor(double gamma_h) {
  if (dry_run_) return 0;
  return guarded("the factorisation of I - gamma h W", jacobian_time_, [&] { return system_.factor(gamma_h); });
}

double RhsAdapter::stiff_rate(double t, const double* x) {
  if (dry_run_) return -1.0;
  try {
    const double rate = system_.stiff_rate(t, Eigen::Map<const Eigen::VectorXd>(x, n_));
    return std::isfinite(rate) ? rate : -1.0;
  } catch (...) {
    return -1.0;  // an estimate the switching can do without
  }
}

int RhsAdapter::switching_function_count() const {
  try {
    return std::max(0, system_.switching_function_count());
  } catch (...) {
    return 0;
  }
}

int RhsAdapter::switching_functions(double t, const double* x, double* g) {
  if (dry_run_) return 0;
  const int count = switching_function_count();
  const int status = guarded("the switching functions", t, [&] {
    return system_.switching_functions(t, Eigen::Map<const Eigen::VectorXd>(x, n_), Eigen::Map<Eigen::VectorXd>(g, count));
  });
  if (status != 0) return status;
  for (int i = 0; i < count; ++i)
    if (!std::isfinite(g[i])) {
      failure_.set("the switching function %d is %g at t = %.17g s", i, g[i], t);
      return 1;
    }
  return 0;
}

int RhsAdapter::solve(double* b) {
  if (dry_run_) return 0;
  const int status =
      guarded("the solve with I - gamma h W", jacobian_time_, [&] { return system_.solve(Eigen::Map<Eigen::VectorXd>(b, n_)); });
  if (status != 0) return status;
  for (int i = 0; i < n_; ++i)
    if (!std::isfinite(b[i])) {
      failure_.set("the solve with I - gamma h W gave y[%d] = %g at t = %.17g s", i, b[i], jacobian_time_);
      return 1;
    }
  return 0;
}

int RhsAdapter::derivatives(double t, const double* x, double* xdot) {
  if (dry_run_) {
    std::fill(xdot, xdot + n_, 0.0);
    return 0;
  }
  ++evaluations_;
  int status = 0;
  try {
    Eigen::Map<const Eigen::VectorXd> x_map(x, n_);
    Eigen::Map<Eigen::VectorXd> xdot_map(xdot, n_);
    status = system_.derivatives(t, x_map, xdot_map);
  } catch (const std::exception& error) {
    failure_.set("the right-hand side threw at t = %.17g s: %s", t, error.what());
    failed_unrecoverably_ = true;
    return -1;
  } catch (...) {
    failure_.set("the right-hand side threw at t = %.17g s", t);
    failed_unrecoverably_ = true;
    return -1;
  }
  if (status != 0) {
    failure_.set("the right-hand side returned %d (%s) at t = %.17g s", status,
                 status > 0 ? "recoverable" : "unrecoverable", t);
    if (status < 0) failed_unrecoverably_ = true;
    return status;
  }
  // A NaN handed to the solver would spread into the state; reported as recoverable, the
  // solver retries with a smaller step, which is what an overflow in a stiff phase needs.
  if (Eigen::Map<const Eigen::VectorXd>(xdot, n_).allFinite()) return 0;  // one pass; the loop names the entry
  for (int i = 0; i < n_; ++i) {
    if (!std::isfinite(xdot[i])) {
      failure_.set("the right-hand side gave xdot[%d] = %g at t = %.17g s", i, xdot[i], t);
      return 1;
    }
  }
  return 0;
}

int RhsAdapter::jacobian(double t, const double* x, const double* xdot, double* J_column_major,
                         double* work) {
  if (!provides_jacobian_ || dry_run_) return difference_jacobian(t, x, xdot, J_column_major, work);
  int status = 0;
  try {
    Eigen::Map<const Eigen::VectorXd> x_map(x, n_);
    Eigen::Map<const Eigen::VectorXd> xdot_map(xdot, n_);
    Eigen::Map<Eigen::MatrixXd> J(J_column_major, n_, n_);
    status = system_.jacobian(t, x_map, xdot_map, J);
    if (status == 0 && !J.allFinite()) {
      failure_.set("the Jacobian has a non-finite entry at t = %.17g s", t);
      return 1;
    }
  } catch (const std::exception& error) {
    failure_.set("the Jacobian threw at t = %.17g s: %s", t, error.what());
    failed_unrecoverably_ = true;
    return -1;
  } catch (...) {
    failure_.set("the Jacobian threw at t = %.17g s", t);
    failed_unrecoverably_ = true;
    return -1;
  }
  if (status != 0) {
    failure_.set("the Jacobian returned %d at t = %.17g s", status, t);
    if (status < 0) failed_unrecoverably_ = true;
  }
  return status;
}

int RhsAdapter::difference_jacobian(double t, const double* x, const double* xdot, double* J,
                                    double* work) {
  const double root_epsilon = std::sqrt(std::numeric_limits<double>::epsilon());
  std::copy(x, x + n_, work);
  for (int j = 0; j < n_; ++j) {
    double* column = J + static_cast<std::ptrdiff_t>(j) * n_;
    const double increment = root_epsilon * std::max(std::abs(x[j]), increment_floor_);
    work[j] = x[j] + increment;
    const double actual_increment = work[j] - x[j];  // the one representable in double
    if (int status = derivatives(t, work, column)) return status;
    work[j] = x[j];
    for (int i = 0; i < n_; ++i) column[i] = (column[i] - xdot[i]) / actual_increment;
  }
  return 0;
}

// ---- Settings --------------------------------------------------------------------------------

std::string Settings::validate() const {
  if (!method_from_int(static_cast<int>(method)))
    return "unknown integration method " + std::to_string(static_cast<int>(method));
  if (is_adaptive(method)) {
    if (!(relative_tolerance > 0.0 && relative_tolerance < 1.0))
      return "the relative tolerance must be in (0, 1), not " + std::to_string(relative_tolerance);
    if (!(absolute_tolerance > 0.0 && std::isfinite(absolute_tolerance)))
      return "the absolute tolerance must be positive and finite, not " +
             std::to_string(absolute_tolerance);
    if (!(max_step >= 0.0 && std::isfinite(max_step)))
      return "the maximum step must be >= 0 (0: unbounded), not " + std::to_string(max_step);
  } else if (!(fixed_step > 0.0 && std::isfinite(fixed_step))) {
    return "the fixed step must be positive and finite, not " + std::to_string(fixed_step);
  }
  if (restart != Restart::every_advance && restart != Restart::on_input_change)
    return "unknown restart policy " + std::to_string(static_cast<int>(restart));
  if (max_steps_per_advance <= 0)
    return "the maximum number of steps per advance must be positive, not " +
           std::to_string(max_steps_per_advance);
  return {};
}

// ---- Integrator ------------------------------------------------------------------------------

struct Integrator::Engine {
  Engine(OdeSystem& system, double increment_floor) : rhs(system, increment_floor) {}
  RhsAdapter rhs;
  MessageBuffer message;
  std::unique_ptr<Stepper> stepper;
};

namespace {

std::string describe_bad_state(int expected_size, double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (x.size() != expected_size)
    return "the state has " + std::to_string(x.size()) + " values, the system has " +
           std::to_string(expected_size) + " states";
  if (!std::isfinite(t)) return "the time is not finite";
  if (!x.allFinite()) return "the state is not finite";
  return {};
}

}  // namespace

Integrator::Integrator(OdeSystem& system, const Settings& settings, double t0,
                       const Eigen::Ref<const Eigen::VectorXd>& x0)
    : system_(system), settings_(settings) {
  if (std::string problem = settings.validate(); !problem.empty())
    throw std::invalid_argument(problem);
  const int n = system.size();
  if (n <= 0) throw std::invalid_argument("the system has no states");
  if (std::string problem = describe_bad_state(n, t0, x0); !problem.empty())
    throw std::invalid_argument(problem);
  t_ = t0;
  x_ = x0;
  x_start_.resize(n);

  // Only the implicit methods use the floor; the fixed-step ones may have any tolerance.
  const double increment_floor = is_adaptive(settings_.method)
                                     ? settings_.absolute_tolerance / settings_.relative_tolerance
                                     : 1.0;
  engine_ = std::make_unique<Engine>(system_, increment_floor);
  switch (settings_.method) {
    case Method::cvode_bdf:
    case Method::cvode_adams: engine_->stepper = make_cvode_stepper(engine_->rhs, settings_); break;
    case Method::arkode_erk: engine_->stepper = make_erk_stepper(engine_->rhs, settings_); break;
    case Method::arkode_dirk: engine_->stepper = make_dirk_stepper(engine_->rhs, settings_); break;
    case Method::rk4:
    case Method::euler: engine_->stepper = make_fixed_step_stepper(engine_->rhs, settings_); break;
    case Method::ros34pw2: engine_->stepper = make_rosenbrock_stepper(engine_->rhs, settings_, false); break;
    case Method::ck45_ros34pw2: engine_->stepper = make_rosenbrock_stepper(engine_->rhs, settings_, true); break;
  }

  // ARKODE allocates its stage vectors on its first step, CVODE a copy of the Jacobian on its
  // first Newton setup: one dry step of dx/dt = 0 here, so that advance() never allocates.
  // Every advance() restarts from its own (t, x, hint), so nothing of it carries over, and its
  // outcome does not matter (a failure would show again in the first real advance).
  if (is_adaptive(settings_.method)) {
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    engine_->rhs.set_dry_run(true);
    engine_->stepper->advance(0.0, 1e-3, 0.0, true, zero.data(), engine_->message);
    engine_->rhs.set_dry_run(false);
  }
  engine_->message.clear();
}

Integrator::~Integrator() = default;

AdvanceResult Integrator::advance(double t_out) {
  AdvanceResult result;
  result.time_reached = t_;
  if (!std::isfinite(t_out) || t_out < t_) {
    char text[160];
    std::snprintf(text, sizeof text, "cannot advance from t = %.17g s to t = %.17g s", t_, t_out);
    result.failure = Failure::bad_argument;
    result.message = text;
    return result;
  }
  if (t_out == t_) return result;

  RhsAdapter& rhs = engine_->rhs;
  rhs.clear_failure();
  engine_->message.clear();
  const long evaluations_before = rhs.evaluations();
  x_start_ = x_;

  const bool restart = settings_.restart == Restart::every_advance || restart_pending_;
  StepOutcome outcome;
  try {
    outcome = engine_->stepper->advance(t_, t_out, step_hint_, restart, x_.data(),
                                        engine_->message);
  } catch (const std::exception& error) {  // not expected: the steppers do not throw
    outcome.failure = Failure::solver_error;
    outcome.t_reached = t_;
    x_ = x_start_;
    engine_->message.set("%s", error.what());
  } catch (...) {
    outcome.failure = Failure::solver_error;
    outcome.t_reached = t_;
    x_ = x_start_;
    engine_->message.set("unknown exception");
  }
  if (!x_.allFinite()) {
    // Only reachable if a solver accepted a step that overflowed; the start is the last state
    // known to be good.
    x_ = x_start_;
    outcome.failure = Failure::non_finite_state;
    outcome.t_reached = t_;
    engine_->message.set("the state became non-finite; reverted to t = %.17g s", t_);
  }

  if (outcome.failure != Failure::none && outcome.failure != Failure::non_finite_state &&
      rhs.failed_unrecoverably())
    outcome.failure = Failure::rhs_failed;  // the cause, whatever the solver made of it
  result.failure = outcome.failure;
  result.rhs_evaluations = rhs.evaluations() - evaluations_before;
  result.steps = outcome.steps;
  statistics_.advances += 1;
  statistics_.restarts += restart ? 1 : 0;
  restart_pending_ = false;
  statistics_.steps += outcome.steps;
  statistics_.rhs_evaluations += result.rhs_evaluations;
  statistics_.jacobian_evaluations += outcome.jacobian_evaluations;
  statistics_.error_test_failures += outcome.error_test_failures;
  statistics_.convergence_failures += outcome.convergence_failures;
  statistics_.solver_warnings += outcome.warnings;
  statistics_.stiff_steps += outcome.stiff_steps;

  if (outcome.failure == Failure::none) {
    t_ = t_out;  // the solvers return tstop itself, not a value rounded near it
    step_hint_ = outcome.next_step_hint;
  } else {
    statistics_.failed_advances += 1;
    restart_pending_ = true;  // the solver's history ends somewhere before t_out
    t_ = outcome.t_reached;
    step_hint_ = 0.0;  // after a failure, let the solver estimate a step afresh
    result.message = std::string(method_name(settings_.method)) + " failed at t = ";
    char time_text[32];
    std::snprintf(time_text, sizeof time_text, "%.17g s", t_);
    result.message += time_text;
    if (!engine_->message.empty()) result.message += std::string(": ") + engine_->message.c_str();
    if (!rhs.failure().empty())
      result.message += std::string("; last right-hand side failure: ") + rhs.failure().c_str();
  }
  result.time_reached = t_;
  return result;
}

void Integrator::set_state(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (std::string problem = describe_bad_state(static_cast<int>(x_.size()), t, x); !problem.empty())
    throw std::invalid_argument(problem);
  t_ = t;
  x_ = x;
  step_hint_ = 0.0;
  engine_->stepper->set_phase(0);
  restart_pending_ = true;
}

Snapshot Integrator::save() const {
  Snapshot snapshot;
  save(snapshot);
  return snapshot;
}

void Integrator::save(Snapshot& snapshot) const {
  snapshot.t = t_;
  snapshot.step_hint = step_hint_;
  snapshot.x.assign(x_.data(), x_.data() + x_.size());
  snapshot.statistics = statistics_;
  snapshot.phase = engine_->stepper->phase();
  restart_pending_ = true;
}

std::string Integrator::restore(const Snapshot& snapshot) {
  const Eigen::Map<const Eigen::VectorXd> x(snapshot.x.data(),
                                            static_cast<Eigen::Index>(snapshot.x.size()));
  if (std::string problem = describe_bad_state(static_cast<int>(x_.size()), snapshot.t, x);
      !problem.empty())
    return "snapshot refused: " + problem;
  if (!(snapshot.step_hint >= 0.0 && std::isfinite(snapshot.step_hint)))
    return "snapshot refused: the step hint is negative or not finite";
  if (snapshot.phase != 0 && !(snapshot.phase == 1 && settings_.method == Method::ck45_ros34pw2))
    return "snapshot refused: phase " + std::to_string(snapshot.phase) + " is not one of " +
           std::string(method_name(settings_.method));
  t_ = snapshot.t;
  x_ = x;
  step_hint_ = snapshot.step_hint;
  statistics_ = snapshot.statistics;
  engine_->stepper->set_phase(snapshot.phase);
  restart_pending_ = true;
  return {};
}

std::string Integrator::statistics_line() const {
  const Statistics& s = statistics_;
  char text[256];
  std::snprintf(text, sizeof text,
                "%s: %ld advances (%ld failed, %ld restarts), %ld steps, %ld rhs, %ld jac, "
                "%ld etf, %ld ncf, %ld warnings, %ld stiff steps",
                std::string(method_name(settings_.method)).c_str(), s.advances, s.failed_advances,
                s.restarts, s.steps, s.rhs_evaluations, s.jacobian_evaluations, s.error_test_failures,
                s.convergence_failures, s.solver_warnings, s.stiff_steps);
  return text;
}

}  // namespace lwr::integrator
