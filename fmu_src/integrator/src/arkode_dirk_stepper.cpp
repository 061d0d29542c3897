// ARKODE ARKStep with an implicit table only (the L-stable ESDIRK ARK4(3)6L[2]SA) and a dense
// Newton solver. A restart is an ARKStepReInit.
#include <arkode/arkode_arkstep.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>

#include "sundials_handles.h"

namespace lwr::integrator {
namespace {

class DirkStepper final : public Stepper {
 public:
  DirkStepper(RhsAdapter& rhs, const Settings& settings)
      : rhs_(rhs),
        max_steps_(settings.max_steps_per_advance),
        y_(checked(NVectorHandle(N_VNew_Serial(rhs.size(), context_.get())), "an N_Vector")),
        memory_(create(y_.get(), context_.get()), ARKStepFree, "ARKStep") {
    const int n = rhs.size();
    void* ark = memory_.get();
    messages_.warning_code = ARK_WARNING;
    check(ARKStepSetErrHandlerFn(ark, SolverMessages::handle, &messages_), "ARKStepSetErrHandlerFn");
    check(ARKStepSetUserData(ark, &rhs_), "ARKStepSetUserData");
    check(ARKStepSStolerances(ark, settings.relative_tolerance, settings.absolute_tolerance),
          "ARKStepSStolerances");
    // Chosen on the benchmark (integrator.h): in contact with the stiff walls it took half the
    // evaluations of ARKStep's default SDIRK 5(3)4, and as many in free motion.
    check(ARKStepSetTableNum(ark, ARKODE_ARK436L2SA_DIRK_6_3_4, ARKODE_ERK_NONE),
          "ARKStepSetTableNum");
    // ARKStep's Newton test scales the first correction by the convergence rate carried over
    // from earlier stages and steps, and with the default decay (0.3) that rate falls so low
    // that a step whose size changed (as the last one before t_out does) stops after one
    // iteration with a Newton matrix built for the old step: on a harmonic oscillator at
    // rtol 1e-7 that left an error of 3e-4. A decay of 1 keeps the rate at 1 until the next
    // matrix update, so the first correction itself must be small.
    check(ARKStepSetNonlinCRDown(ark, 1.0), "ARKStepSetNonlinCRDown");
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

    int flag = ARK_SUCCESS;
    if (restart) {
      std::copy(x, x + n, y);
      flag = ARKStepReInit(ark, nullptr, sundials_rhs, t, y_.get());
      if (flag == ARK_SUCCESS) flag = ARKStepSetInitStep(ark, step_hint);
    }
    const SolverCounters before = restart ? SolverCounters{} : read_counters();
    if (flag == ARK_SUCCESS) flag = ARKStepSetStopTime(ark, t_out);
    double t_reached = t;
    // One step per call: when a step fails, ARKODE 6.4 returns the time of the failing stage
    // with the state of the last completed step, so the time that belongs to the state is
    // the one of the last call that succeeded. ARK_SUCCESS here: a step, t_out not reached.
    for (long steps = 0; flag == ARK_SUCCESS; ++steps) {
      if (steps == max_steps_) {
        flag = ARK_TOO_MUCH_WORK;
        messages_.last_error.set("ARKStep: %ld steps taken before reaching t_out", max_steps_);
        break;
      }
      double t_step = t_reached;
      flag = ARKStepEvolve(ark, t_out, y_.get(), &t_step, ARK_ONE_STEP);
      if (flag >= 0) t_reached = t_step;
    }
    std::copy(y, y + n, x);
    outcome.t_reached = t_reached;
    add_counter_deltas(before, read_counters(), outcome);
    outcome.warnings = messages_.warnings;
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
