// CVODE: BDF with a dense Newton solver, or Adams with fixed-point iteration. A restart is a
// CVodeReInit, after which CVODE starts again at order 1 (see integrator.h for what it costs).
#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>

#include "sundials_handles.h"

namespace lwr::integrator {
namespace {

class CvodeStepper final : public Stepper {
 public:
  CvodeStepper(RhsAdapter& rhs, const Settings& settings)
      : rhs_(rhs),
        bdf_(settings.method == Method::cvode_bdf),
        max_steps_(settings.max_steps_per_advance),
        y_(checked(NVectorHandle(N_VNew_Serial(rhs.size(), context_.get())), "an N_Vector")),
        memory_(CVodeCreate(bdf_ ? CV_BDF : CV_ADAMS, context_.get()), CVodeFree, "CVODE") {
    const int n = rhs.size();
    void* cvode = memory_.get();
    messages_.warning_code = CV_WARNING;
    N_VConst(0.0, y_.get());
    // The handler goes in first, so that no later call can print to stderr.
    check(CVodeSetErrHandlerFn(cvode, SolverMessages::handle, &messages_), "CVodeSetErrHandlerFn");
    check(CVodeInit(cvode, sundials_rhs, 0.0, y_.get()), "CVodeInit");
    check(CVodeSetUserData(cvode, &rhs_), "CVodeSetUserData");
    check(CVodeSStolerances(cvode, settings.relative_tolerance, settings.absolute_tolerance),
          "CVodeSStolerances");
    if (settings.max_step > 0.0) check(CVodeSetMaxStep(cvode, settings.max_step), "CVodeSetMaxStep");
    if (bdf_) {
      matrix_ = checked(MatrixHandle(SUNDenseMatrix(n, n, context_.get())), "a dense matrix");
      linear_solver_ = checked(
          LinearSolverHandle(SUNLinSol_Dense(y_.get(), matrix_.get(), context_.get())),
          "a dense linear solver");
      check(CVodeSetLinearSolver(cvode, linear_solver_.get(), matrix_.get()),
            "CVodeSetLinearSolver");
      check(CVodeSetJacFn(cvode, sundials_jacobian), "CVodeSetJacFn");
    } else {
      // Adams is the non-stiff method (stiff phases are BDF's job), so its corrector is the
      // fixed-point iteration: no Jacobian, hence no n finite-difference evaluations at every
      // restart. Measured against Newton on the benchmark: 1.5-5x fewer evaluations per step
      // (free motion at rtol 1e-6: 11 against 25; against the walls: 24 against 37).
      nonlinear_solver_ = checked(
          NonlinearSolverHandle(SUNNonlinSol_FixedPoint(y_.get(), 0, context_.get())),
          "a fixed-point solver");
      check(CVodeSetNonlinearSolver(cvode, nonlinear_solver_.get()), "CVodeSetNonlinearSolver");
    }
  }

  StepOutcome advance(double t, double t_out, double step_hint, bool restart, double* x,
                      MessageBuffer& message) override {
    void* cvode = memory_.get();
    const int n = rhs_.size();
    double* y = N_VGetArrayPointer(y_.get());
    messages_.clear();
    StepOutcome outcome;

    int flag = CV_SUCCESS;
    if (restart) {
      std::copy(x, x + n, y);
      flag = CVodeReInit(cvode, t, y_.get());
      if (flag == CV_SUCCESS) flag = CVodeSetInitStep(cvode, step_hint);
    }
    // A restart zeroes every counter (some only inside the next CVode call).
    const SolverCounters before = restart ? SolverCounters{} : read_counters();
    if (flag == CV_SUCCESS) flag = CVodeSetStopTime(cvode, t_out);
    double t_reached = t;
    long steps_left = max_steps_;
    if (flag == CV_SUCCESS && restart) {
      // The first step alone, to read the step CVODE's controller picks for the order-1
      // method from that step's local error: the hint of the next restart (see integrator.h).
      flag = CVode(cvode, t_out, y_.get(), &t_reached, CV_ONE_STEP);
      if (flag >= 0) CVodeGetCurrentStep(cvode, &next_restart_step_);
      steps_left -= 1;
    }
    if (flag == CV_SUCCESS && steps_left == 0) {
      flag = CV_TOO_MUCH_WORK;
      messages_.last_error.set("CVODE: %ld step taken before reaching t_out", max_steps_);
    }
    // The limit applies to each CVode call; together they take at most max_steps_.
    if (flag == CV_SUCCESS) flag = CVodeSetMaxNumSteps(cvode, steps_left);
    if (flag == CV_SUCCESS) flag = CVode(cvode, t_out, y_.get(), &t_reached, CV_NORMAL);
    std::copy(y, y + n, x);
    outcome.t_reached = t_reached;
    add_counter_deltas(before, read_counters(), outcome);
    outcome.warnings = messages_.warnings;
    outcome.next_step_hint = next_restart_step_;

    if (flag < 0) {
      outcome.failure = failure_of(flag);
      if (messages_.last_error.empty())
        message.set("CVODE returned %d", flag);
      else
        message.set("%s", messages_.last_error.c_str());
    }
    return outcome;
  }

 private:
  SolverCounters read_counters() const {
    void* cvode = memory_.get();
    SolverCounters counters;
    CVodeGetNumSteps(cvode, &counters.steps);
    CVodeGetNumErrTestFails(cvode, &counters.error_test_failures);
    CVodeGetNumNonlinSolvConvFails(cvode, &counters.convergence_failures);
    if (bdf_) CVodeGetNumJacEvals(cvode, &counters.jacobian_evaluations);
    return counters;
  }

  static Failure failure_of(int flag) {
    switch (flag) {
      case CV_TOO_MUCH_WORK: return Failure::too_much_work;
      case CV_TOO_MUCH_ACC:
      case CV_ERR_FAILURE: return Failure::step_size_too_small;
      case CV_CONV_FAILURE:
      case CV_LSETUP_FAIL:
      case CV_LSOLVE_FAIL:
      case CV_NLS_FAIL: return Failure::convergence;
      case CV_RHSFUNC_FAIL:
      case CV_FIRST_RHSFUNC_ERR:
      case CV_REPTD_RHSFUNC_ERR:
      case CV_UNREC_RHSFUNC_ERR: return Failure::rhs_failed;
      default: return Failure::solver_error;
    }
  }

  void check(int flag, const char* call) const { check_setup(flag, call, messages_); }

  // Declared in the order of creation; destroyed in reverse: CVODE first, the context last.
  SundialsContext context_;
  RhsAdapter& rhs_;
  bool bdf_;
  long max_steps_;
  SolverMessages messages_;
  NVectorHandle y_;
  MatrixHandle matrix_;
  LinearSolverHandle linear_solver_;
  NonlinearSolverHandle nonlinear_solver_;
  SolverMemory memory_;
  double next_restart_step_ = 0.0;  // [s]
};

}  // namespace

std::unique_ptr<Stepper> make_cvode_stepper(RhsAdapter& rhs, const Settings& settings) {
  return std::make_unique<CvodeStepper>(rhs, settings);
}

}  // namespace lwr::integrator
