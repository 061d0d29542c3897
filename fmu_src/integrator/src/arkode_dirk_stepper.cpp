// ARKODE ARKStep with an implicit table only (the L-stable ESDIRK ARK4(3)6L[2]SA) and a dense
// Newton solver. A restart is an ARKStepReInit (arkode_evolve.h).
#include <arkode/arkode_arkstep.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>

#include "arkode_evolve.h"
#include "sundials_handles.h"

namespace lwr::integrator {
namespace {

const ArkodeCalls kCalls = {
    [](void* memory, double t, N_Vector y) {
      return ARKStepReInit(memory, nullptr, sundials_rhs, t, y);
    },
    ARKStepSetInitStep, ARKStepSetStopTime, ARKStepEvolve};

class DirkStepper final : public Stepper {
 public:
  DirkStepper(RhsAdapter& rhs, const Settings& settings)
      : rhs_(rhs),
        max_steps_(settings.max_steps_per_advance),
        start_(rhs.size()),
        y_(checked(NVectorHandle(N_VNew_Serial(rhs.size(), context_.get())), "an N_Vector")),
        memory_(create(y_.get(), context_.get()), ARKStepFree, "ARKStep") {
    const int n = rhs.size();
    void* ark = memory_.get();
    messages_.warning_code = ARK_WARNING;
    check(ARKStepSetErrHandlerFn(ark, SolverMessages::handle, &messages_), "ARKStepSetErrHandlerFn");
    check(ARKStepSetUserData(ark, &rhs_), "ARKStepSetUserData");
    check(ARKStepSStolerances(ark, settings.relative_tolerance, settings.absolute_tolerance),
          "ARKStepSStolerances");
    // Chosen on the benchmark (integrator.h) among ARKStep's 4th- and 3rd-order tables:
    // with the stiff walls at rtol 1e-6 it took 82 evaluations per step where the default
    // SDIRK 5(3)4 took 107; in free motion as many as the others (31, one step, of which 14
    // for the Jacobian). ESDIRK4(3)6L[2]SA cost the same with a smaller error, but one of its
    // stages lies at 1.04 h, past t_out, where the inputs no longer hold; here every c <= 1.
    check(ARKStepSetTableNum(ark, ARKODE_ARK436L2SA_DIRK_6_3_4, ARKODE_ERK_NONE),
          "ARKStepSetTableNum");
    // ARKStep's Newton test scales the first correction by a convergence rate carried over
    // from earlier stages and steps (reset only when the Newton matrix is rebuilt), and that
    // rate can fall so low that a step whose size changed by less than the default 20% (as
    // the last one before t_out often does) stops after one iteration with the matrix of the
    // old step: on a harmonic oscillator at rtol 1e-7 that left an error of 3e-4 (10^4 tol).
    // Rebuilding the matrix at every change of step size (from the stored Jacobian, so no
    // extra evaluations) resets the rate. Measured: the error back to ~80 tol, and with the
    // walls as many evaluations as without (85 per step; a convergence-rate decay of 1, the
    // other remedy, doubled them).
    check(ARKStepSetDeltaGammaMax(ark, 1e-12), "ARKStepSetDeltaGammaMax");
    check(ARKStepSetMaxNumSteps(ark, max_steps_), "ARKStepSetMaxNumSteps");
    if (settings.max_step > 0.0) check(ARKStepSetMaxStep(ark, settings.max_step), "ARKStepSetMaxStep");
    matrix_ = checked(MatrixHandle(SUNDenseMatrix(n, n, context_.get())), "a dense matrix");
    linear_solver_ = checked(
        LinearSolverHandle(SUNLinSol_Dense(y_.get(), matrix_.get(), context_.get())),
        "a dense linear solver");
    check(ARKStepSetLinearSolver(ark, linear_solver_.get(), matrix_.get()), "ARKStepSetLinearSolver");
    check(ARKStepSetJacFn(ark, sundials_jacobian), "ARKStepSetJacFn");
  }

  StepOutcome advance(double t, double t_out, double step_hint, bool restart, double* x,
                      MessageBuffer& message) override {
    void* ark = memory_.get();
    const int n = rhs_.size();
    double* y = N_VGetArrayPointer(y_.get());
    messages_.clear();
    StepOutcome outcome;

    if (restart) std::copy(x, x + n, y);
    const SolverCounters before = restart ? SolverCounters{} : read_counters();
    const ArkodeEnd end = arkode_evolve(kCalls, ark, y_.get(), t, t_out, step_hint, restart,
                                        max_steps_, start_, messages_.last_error);
    const int flag = end.flag;
    const double t_reached = end.t_reached;
    std::copy(y, y + n, x);
    outcome.t_reached = t_reached;
    add_counter_deltas(before, read_counters(), outcome);
    outcome.warnings = messages_.warnings;
    // The controller's proposal after the last step (see arkode_evolve.h).
    ARKStepGetCurrentStep(ark, &outcome.next_step_hint);

    if (flag < 0) {
      outcome.failure = failure_of(flag);
      if (messages_.last_error.empty())
        message.set("ARKStep returned %d", flag);
      else
        message.set("%s", messages_.last_error.c_str());
    }
    return outcome;
  }

 private:
  static void* create(N_Vector y, SUNContext context) {
    N_VConst(0.0, y);
    return ARKStepCreate(nullptr, sundials_rhs, 0.0, y, context);
  }

  SolverCounters read_counters() const {
    void* ark = memory_.get();
    SolverCounters counters;
    ARKStepGetNumSteps(ark, &counters.steps);
    ARKStepGetNumErrTestFails(ark, &counters.error_test_failures);
    ARKStepGetNumNonlinSolvConvFails(ark, &counters.convergence_failures);
    ARKStepGetNumJacEvals(ark, &counters.jacobian_evaluations);
    return counters;
  }

  static Failure failure_of(int flag) {
    switch (flag) {
      case ARK_TOO_MUCH_WORK: return Failure::too_much_work;
      case ARK_TOO_MUCH_ACC:
      case ARK_ERR_FAILURE: return Failure::step_size_too_small;
      case ARK_CONV_FAILURE:
      case ARK_LSETUP_FAIL:
      case ARK_LSOLVE_FAIL: return Failure::convergence;
      case ARK_RHSFUNC_FAIL:
      case ARK_FIRST_RHSFUNC_ERR:
      case ARK_REPTD_RHSFUNC_ERR:
      case ARK_UNREC_RHSFUNC_ERR: return Failure::rhs_failed;
      default: return Failure::solver_error;
    }
  }

  void check(int flag, const char* call) const { check_setup(flag, call, messages_); }

  // Declared in the order of creation; destroyed in reverse: ARKStep first, the context last.
  SundialsContext context_;
  RhsAdapter& rhs_;
  long max_steps_;
  std::vector<double> start_;  // x at the start of a restarted advance, for a replay
  SolverMessages messages_;
  NVectorHandle y_;
  MatrixHandle matrix_;
  LinearSolverHandle linear_solver_;
  SolverMemory memory_;
};

}  // namespace

std::unique_ptr<Stepper> make_dirk_stepper(RhsAdapter& rhs, const Settings& settings) {
  return std::make_unique<DirkStepper>(rhs, settings);
}

}  // namespace lwr::integrator
