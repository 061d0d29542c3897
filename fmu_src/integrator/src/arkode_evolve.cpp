#include "arkode_evolve.h"

#include <arkode/arkode.h>

#include <algorithm>

namespace lwr::integrator {
namespace {

int restart_at(const ArkodeCalls& calls, void* memory, N_Vector y, double t, double t_out,
               double step_hint) {
  int flag = calls.reinit(memory, t, y);
  if (flag == ARK_SUCCESS) flag = calls.set_init_step(memory, step_hint);
  if (flag == ARK_SUCCESS) flag = calls.set_stop_time(memory, t_out);  // ReInit cleared it
  return flag;
}

ArkodeEnd step_by_step(const ArkodeCalls& calls, void* memory, N_Vector y, double t, double t_out,
                       long max_steps, MessageBuffer& last_error) {
  ArkodeEnd end{ARK_SUCCESS, t};
  // ARK_SUCCESS: a step was taken and t_out is not reached (that is ARK_TSTOP_RETURN).
  for (long steps = 0; end.flag == ARK_SUCCESS; ++steps) {
    if (steps == max_steps) {
      end.flag = ARK_TOO_MUCH_WORK;
      last_error.set("ARKODE: %ld steps taken before reaching t_out", max_steps);
      break;
    }
    double t_step = end.t_reached;
    end.flag = calls.evolve(memory, t_out, y, &t_step, ARK_ONE_STEP);
    if (end.flag >= 0) end.t_reached = t_step;
  }
  return end;
}

}  // namespace

ArkodeEnd arkode_evolve(const ArkodeCalls& calls, void* memory, N_Vector y, double t, double t_out,
                        double step_hint, bool restart, long max_steps,
                        std::vector<double>& start, MessageBuffer& last_error) {
  if (!restart) {
    const int flag = calls.set_stop_time(memory, t_out);
    if (flag != ARK_SUCCESS) return {flag, t};
    return step_by_step(calls, memory, y, t, t_out, max_steps, last_error);
  }
  double* y_data = N_VGetArrayPointer(y);
  std::copy(y_data, y_data + start.size(), start.begin());
  int flag = restart_at(calls, memory, y, t, t_out, step_hint);
  if (flag != ARK_SUCCESS) return {flag, t};
  double t_reached = t;
  flag = calls.evolve(memory, t_out, y, &t_reached, ARK_NORMAL);
  if (flag >= 0) return {flag, t_out};  // ARKODE returns t_out itself

  std::copy(start.begin(), start.end(), y_data);
  flag = restart_at(calls, memory, y, t, t_out, step_hint);
  if (flag != ARK_SUCCESS) return {flag, t};
  return step_by_step(calls, memory, y, t, t_out, max_steps, last_error);
}

}  // namespace lwr::integrator
