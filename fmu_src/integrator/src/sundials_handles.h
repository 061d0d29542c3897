// Owning handles for the SUNDIALS objects, so that a constructor that fails half-way frees what
// it made, and the solver's error handler that keeps every message away from stderr.
#ifndef LWR_INTEGRATOR_SUNDIALS_HANDLES_H
#define LWR_INTEGRATOR_SUNDIALS_HANDLES_H

#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include "stepper.h"

namespace lwr::integrator {

/// A SUNContext of its own per integrator: SUNDIALS keeps no other global state.
class SundialsContext {
 public:
  SundialsContext() {
    if (SUNContext_Create(nullptr, &context_) != 0 || context_ == nullptr)
      throw std::runtime_error("SUNDIALS: cannot create a SUNContext");
  }
  ~SundialsContext() { SUNContext_Free(&context_); }
  SundialsContext(const SundialsContext&) = delete;
  SundialsContext& operator=(const SundialsContext&) = delete;
  SUNContext get() const { return context_; }

 private:
  SUNContext context_ = nullptr;
};

struct NVectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct NonlinearSolverDeleter {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};
using NVectorHandle = std::unique_ptr<std::remove_pointer_t<N_Vector>, NVectorDeleter>;
using MatrixHandle = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter>;
using LinearSolverHandle =
    std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter>;
using NonlinearSolverHandle =
    std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverDeleter>;

/// The memory block of a CVODE or ARKODE integrator, freed by its `Free(void**)` function.
class SolverMemory {
 public:
  using FreeFunction = void (*)(void**);
  SolverMemory(void* memory, FreeFunction free_function, const char* what)
      : memory_(memory), free_(free_function) {
    if (memory_ == nullptr) throw std::runtime_error(std::string("SUNDIALS: cannot create ") + what);
  }
  ~SolverMemory() { free_(&memory_); }
  SolverMemory(const SolverMemory&) = delete;
  SolverMemory& operator=(const SolverMemory&) = delete;
  void* get() const { return memory_; }

 private:
  void* memory_;
  FreeFunction free_;
};

/// Throws std::runtime_error naming `what` if `handle` is null (creation failed).
template <typename Handle>
Handle checked(Handle handle, const char* what) {
  if (!handle) throw std::runtime_error(std::string("SUNDIALS: cannot create ") + what);
  return handle;
}

/// Where a solver's messages go (CVErrHandlerFn / ARKErrHandlerFn have this signature).
/// Errors land in the buffer for the AdvanceResult, warnings are counted; nothing is printed.
struct SolverMessages {
  MessageBuffer last_error;
  MessageBuffer last_warning;
  long warnings = 0;
  int warning_code = 0;  // the solvers' "warning" flag (CV_WARNING, ARK_WARNING)

  static void handle(int error_code, const char* module, const char* function, char* message,
                     void* self);
  void clear() {
    last_error.clear();
    last_warning.clear();
    warnings = 0;
  }
};

/// Throws std::runtime_error if a set-up call returned a failure flag (`call` names it).
void check_setup(int flag, const char* call, const SolverMessages& messages);

/// The right-hand side and Jacobian callbacks of CVODE and ARKODE (same signatures in both);
/// user_data is the RhsAdapter. The Jacobian callback is installed whether or not the system
/// provides one: RhsAdapter's differences allocate nothing, SUNDIALS' do.
int sundials_rhs(double t, N_Vector x, N_Vector xdot, void* rhs_adapter);
int sundials_jacobian(double t, N_Vector x, N_Vector xdot, SUNMatrix J, void* rhs_adapter,
                      N_Vector, N_Vector, N_Vector);

}  // namespace lwr::integrator

#endif  // LWR_INTEGRATOR_SUNDIALS_HANDLES_H
