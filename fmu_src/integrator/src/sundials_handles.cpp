#include "sundials_handles.h"

#include <sunmatrix/sunmatrix_dense.h>

namespace lwr::integrator {

void SolverMessages::handle(int error_code, const char* module, const char* function,
                            char* message, void* self) {
  auto& messages = *static_cast<SolverMessages*>(self);
  if (error_code == messages.warning_code) {
    ++messages.warnings;
    messages.last_warning.set("%s (%s): %s", module, function, message);
  } else {
    messages.last_error.set("%s (%s): %s", module, function, message);
  }
}

void check_setup(int flag, const char* call, const SolverMessages& messages) {
  // CVodeGetReturnFlagName and its kin return malloc'ed strings: the flag number will do.
  if (flag != 0)
    throw std::runtime_error(std::string("SUNDIALS: ") + call + " returned " +
                             std::to_string(flag) +
                             (messages.last_error.empty() ? "" : std::string(": ") +
                                                                     messages.last_error.c_str()));
}

int sundials_rhs(double t, N_Vector x, N_Vector xdot, void* rhs_adapter) {
  return static_cast<RhsAdapter*>(rhs_adapter)
      ->derivatives(t, N_VGetArrayPointer(x), N_VGetArrayPointer(xdot));
}

int sundials_jacobian(double t, N_Vector x, N_Vector xdot, SUNMatrix J, void* rhs_adapter,
                      N_Vector work, N_Vector, N_Vector) {
  // SUNDenseMatrix stores its columns one after the other, as Eigen's default does.
  return static_cast<RhsAdapter*>(rhs_adapter)
      ->jacobian(t, N_VGetArrayPointer(x), N_VGetArrayPointer(xdot), SUNDenseMatrix_Data(J),
                 N_VGetArrayPointer(work));
}

}  // namespace lwr::integrator
