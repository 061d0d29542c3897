// How the two ARKODE steppers (ERKStep, ARKStep) integrate one advance: a restart and one
// evolve to t_out, or, when a step fails or no restart is wanted, one step per call.
#ifndef LWR_INTEGRATOR_ARKODE_EVOLVE_H
#define LWR_INTEGRATOR_ARKODE_EVOLVE_H

#include <vector>

#include <nvector/nvector_serial.h>

#include "stepper.h"

namespace lwr::integrator {

/// The ERKStep or ARKStep functions the routine below needs.
struct ArkodeCalls {
  int (*reinit)(void* memory, double t, N_Vector y);  // ERKStepReInit / ARKStepReInit
  int (*set_init_step)(void* memory, double h);
  int (*set_stop_time)(void* memory, double t);
  int (*evolve)(void* memory, double t_out, N_Vector y, double* t_reached, int task);
};

/// Where an advance ended: the last ARKODE flag (< 0: failure) and the time of the state in y.
struct ArkodeEnd {
  int flag;
  double t_reached;  // [s]
};

/// Advances `memory` from t (with the state in y) to t_out; see Stepper::advance.
///
/// With a restart: ReInit (not Reset: Reset keeps the step counter, and whether it is zero
/// sets the growth limit of the step after the first; after ReInit nothing is left to depend
/// on but (t, x, hint)) and one evolve in ARK_NORMAL mode. That mode ends on the branch that
/// reached t_out, the one that leaves the controller's proposal for the next step in
/// GetCurrentStep (the stop-time branch of ARK_ONE_STEP leaves the step just cut short at
/// t_out there, and hints made of those alternate between two steps per advance).
///
/// When that evolve fails, ARKODE 6.4 returns the time of the failing stage with the state
/// of the last completed step, so the advance is replayed from its start one step per call:
/// the time of the last call that succeeded is the one of the state. (Deterministic, so the
/// replay fails where the first run did; a failed advance costs twice.) Without a restart it
/// goes one step per call from the start, as there is no start to replay from.
///
/// `start` holds n values; `max_steps` bounds the steps of the step-by-step loop (the
/// ARK_NORMAL evolve has the same limit through Set*MaxNumSteps).
ArkodeEnd arkode_evolve(const ArkodeCalls& calls, void* memory, N_Vector y, double t, double t_out,
                        double step_hint, bool restart, long max_steps,
                        std::vector<double>& start, MessageBuffer& last_error);

}  // namespace lwr::integrator

#endif  // LWR_INTEGRATOR_ARKODE_EVOLVE_H
