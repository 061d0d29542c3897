// ARKODE ERKStep, adaptive explicit Runge-Kutta with the Cash-Karp 4(5) table. A restart
// is an ERKStepReInit (arkode_evolve.h), which also drops the last stage FSAL would reuse.
#include <arkode/arkode_erkstep.h>

#include <algorithm>

#include "arkode_evolve.h"
#include "sundials_handles.h"

namespace lwr::integrator {
namespace {

const ArkodeCalls kCalls = {
    [](void* memory, double t, N_Vector y) { return ERKStepReInit(memory, sundials_rhs, t, y); },
    ERKStepSetInitStep, ERKStepSetStopTime, ERKStepEvolve};

class ErkStepper final : public Stepper {
 public:
  ErkStepper(RhsAdapter& rhs, const Settings& settings)
      : rhs_(rhs),
        max_steps_(settings.max_steps_per_advance),
        start_(rhs.size()),
        y_(checked(NVectorHandle(N_VNew_Serial(rhs.size(), context_.get())), "an N_Vector")),
        memory_(create(y_.get(), context_.get()), ERKStepFree, "ERKStep") {
    void* erk = memory_.get();
    messages_.warning_code = ARK_WARNING;
    check(ERKStepSetErrHandlerFn(erk, SolverMessages::handle, &messages_), "ERKStepSetErrHandlerFn");
    check(ERKStepSetUserData(erk, &rhs_), "ERKStepSetUserData");
    check(ERKStepSStolerances(erk, settings.relative_tolerance, settings.absolute_tolerance),
          "ERKStepSStolerances");
    // Cash-Karp 4(5), chosen on the arm FMU's benchmark (tests/bench/bench_arm_fmu, benchmark
    // settings, 1 ms steps). On the report's motion 2, limits on, at rtol 1e-6 it takes 10.8
    // evaluations per step and ends 1.8e-6 rad from the reference, where Bogacki-Shampine 3(2)
    // takes 12.3 and ends 8.8e-6 away (Dormand-Prince 12.5 and 1.3e-5, Zonneveld 18.7 and
    // 1e-7); at rtol 1e-8 11.7 against 20.6. In free motion (10 N.m, no limits) Bogacki-Shampine
    // is cheaper per step (5.3 against 8.2) but ends 2.4e-7 away, Cash-Karp 6e-12: per unit of
    // accuracy Cash-Karp wins there too. Not FSAL: every step evaluates all six stages.
    check(ERKStepSetTableNum(erk, ARKODE_CASH_KARP_6_4_5), "ERKStepSetTableNum");
    // Linear dense output: every advance ends exactly on its stop time, so the interpolant is
    // never evaluated, but the default cubic Hermite one costs a right-hand side at the end of
    // every step of a non-FSAL table (13.97 against 12.97 per step on motion 2, results
    // bit-identical).
    check(ERKStepSetInterpolantDegree(erk, 1), "ERKStepSetInterpolantDegree");
    check(ERKStepSetMaxNumSteps(erk, max_steps_), "ERKStepSetMaxNumSteps");
    if (settings.max_step > 0.0) check(ERKStepSetMaxStep(erk, settings.max_step), "ERKStepSetMaxStep");
  }

  StepOutcome advance(double t, double t_out, double step_hint, bool restart, double* x,
                      MessageBuffer& message) override {
    void* erk = memory_.get();
    const int n = rhs_.size();
    double* y = N_VGetArrayPointer(y_.get());
    messages_.clear();
    StepOutcome outcome;

    if (restart) std::copy(x, x + n, y);
    const SolverCounters before = restart ? SolverCounters{} : read_counters();
    const ArkodeEnd end = arkode_evolve(kCalls, erk, y_.get(), t, t_out, step_hint, restart,
                                        max_steps_, start_, messages_.last_error);
    const int flag = end.flag;
    const double t_reached = end.t_reached;
    std::copy(y, y + n, x);
    outcome.t_reached = t_reached;
    add_counter_deltas(before, read_counters(), outcome);
    outcome.warnings = messages_.warnings;
    // The controller's proposal after the last step (see arkode_evolve.h).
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
  std::vector<double> start_;  // x at the start of a restarted advance, for a replay
  SolverMessages messages_;
  NVectorHandle y_;
  SolverMemory memory_;
};

}  // namespace

std::unique_ptr<Stepper> make_erk_stepper(RhsAdapter& rhs, const Settings& settings) {
  return std::make_unique<ErkStepper>(rhs, settings);
}

}  // namespace lwr::integrator
