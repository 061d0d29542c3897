// ARKODE ERKStep, adaptive explicit Runge-Kutta with the Bogacki-Shampine 3(2) table. A restart
// is an ERKStepReInit, which also drops the last stage that FSAL would reuse.
#include <arkode/arkode_erkstep.h>

#include <algorithm>

#include "sundials_handles.h"

namespace lwr::integrator {
namespace {

class ErkStepper final : public Stepper {
 public:
  ErkStepper(RhsAdapter& rhs, const Settings& settings)
      : rhs_(rhs),
        max_steps_(settings.max_steps_per_advance),
        y_(checked(NVectorHandle(N_VNew_Serial(rhs.size(), context_.get())), "an N_Vector")),
        memory_(create(y_.get(), context_.get()), ERKStepFree, "ERKStep") {
    void* erk = memory_.get();
    messages_.warning_code = ARK_WARNING;
    check(ERKStepSetErrHandlerFn(erk, SolverMessages::handle, &messages_), "ERKStepSetErrHandlerFn");
    check(ERKStepSetUserData(erk, &rhs_), "ERKStepSetUserData");
    check(ERKStepSStolerances(erk, settings.relative_tolerance, settings.absolute_tolerance),
          "ERKStepSStolerances");
    // Chosen on the benchmark (integrator.h): the cheapest table per communication step at
    // the usual tolerances, and FSAL, so a step costs 3 new evaluations.
    check(ERKStepSetTableNum(erk, ARKODE_BOGACKI_SHAMPINE_4_2_3), "ERKStepSetTableNum");
    if (settings.max_step > 0.0) check(ERKStepSetMaxStep(erk, settings.max_step), "ERKStepSetMaxStep");
  }

  StepOutcome advance(double t, double t_out, double step_hint, bool restart, double* x,
                      MessageBuffer& message) override {
    void* erk = memory_.get();
    const int n = rhs_.size();
    double* y = N_VGetArrayPointer(y_.get());
    messages_.clear();
    StepOutcome outcome;

    int flag = ARK_SUCCESS;
    if (restart) {
      // ReInit, not ERKStepReset: Reset keeps the step counter, and whether it is zero sets
      // the growth limit of the step after the first; after ReInit nothing is left to depend
      // on but (t, x, hint).
      std::copy(x, x + n, y);
      flag = ERKStepReInit(erk, sundials_rhs, t, y_.get());
      if (flag == ARK_SUCCESS) flag = ERKStepSetInitStep(erk, step_hint);
    }
    const SolverCounters before = restart ? SolverCounters{} : read_counters();
    if (flag == ARK_SUCCESS) flag = ERKStepSetStopTime(erk, t_out);
    double t_reached = t;
    // One step per call: when a step fails, ARKODE 6.4 returns the time of the failing stage
    // with the state of the last completed step, so the time that belongs to the state is
    // the one of the last call that succeeded. ARK_SUCCESS here: a step, t_out not reached.
    for (long steps = 0; flag == ARK_SUCCESS; ++steps) {
      if (steps == max_steps_) {
        flag = ARK_TOO_MUCH_WORK;
        messages_.last_error.set("ERKStep: %ld steps taken before reaching t_out", max_steps_);
        break;
      }
      double t_step = t_reached;
      flag = ERKStepEvolve(erk, t_out, y_.get(), &t_step, ARK_ONE_STEP);
      if (flag >= 0) t_reached = t_step;
    }
    std::copy(y, y + n, x);
    outcome.t_reached = t_reached;
    add_counter_deltas(before, read_counters(), outcome);
    outcome.warnings = messages_.warnings;
    // The step the controller proposes after the last one (the one cut short at t_out).
    ERKStepGetCurrentStep(erk, &outcome.next_step_hint);

    if (flag < 0) {
      outcome.failure = failure_of(flag);
      if (messages_.last_error.empty())
        message.set("ERKStep returned %d", flag);
      else
        message.set("%s", messages_.last_error.c_str());
    }
    return outcome;
  }

 private:
  static void* create(N_Vector y, SUNContext context) {
    N_VConst(0.0, y);
    return ERKStepCreate(sundials_rhs, 0.0, y, context);
  }

  SolverCounters read_counters() const {
    SolverCounters counters;
    ERKStepGetNumSteps(memory_.get(), &counters.steps);
    ERKStepGetNumErrTestFails(memory_.get(), &counters.error_test_failures);
    return counters;
  }

  static Failure failure_of(int flag) {
    switch (flag) {
      case ARK_TOO_MUCH_WORK: return Failure::too_much_work;
      case ARK_TOO_MUCH_ACC:
      case ARK_ERR_FAILURE: return Failure::step_size_too_small;
      case ARK_RHSFUNC_FAIL:
      case ARK_FIRST_RHSFUNC_ERR:
      case ARK_REPTD_RHSFUNC_ERR:
      case ARK_UNREC_RHSFUNC_ERR: return Failure::rhs_failed;
      default: return Failure::solver_error;
    }
  }

  void check(int flag, const char* call) const { check_setup(flag, call, messages_); }

  // Declared in the order of creation; destroyed in reverse: ERKStep first, the context last.
  SundialsContext context_;
  RhsAdapter& rhs_;
  long max_steps_;
  SolverMessages messages_;
  NVectorHandle y_;
  SolverMemory memory_;
};

}  // namespace

std::unique_ptr<Stepper> make_erk_stepper(RhsAdapter& rhs, const Settings& settings) {
  return std::make_unique<ErkStepper>(rhs, settings);
}

}  // namespace lwr::integrator
