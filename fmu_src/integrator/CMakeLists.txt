# lwr_integrator: the SUNDIALS wrapper. SUNDIALS is linked from its static archives so that an
# FMU built on this library carries no libsundials runtime dependency. The Debian archives are
# PIC and each of cvode/arkode bundles the generic SUNDIALS objects; the separate generic,
# nvecserial, sunmatrixdense and sunlinsoldense archives come after them so that the order
# never matters. SUNDIALS' own CMake package is not used: it also drags in MPI, PETSc, hypre.
set(LWR_SUNDIALS_LIBRARY_DIR "/usr/lib/x86_64-linux-gnu" CACHE PATH
    "Directory of the static SUNDIALS archives (libsundials_*.a)")
find_path(LWR_SUNDIALS_INCLUDE_DIR cvode/cvode.h REQUIRED)

set(lwr_sundials_targets)
foreach(component cvode arkode nvecserial sunmatrixdense sunlinsoldense generic)
  set(archive "${LWR_SUNDIALS_LIBRARY_DIR}/libsundials_${component}.a")
  if(NOT EXISTS "${archive}")
    message(FATAL_ERROR "lwr_integrator: ${archive} not found (Debian: libsundials-dev)")
  endif()
  if(NOT TARGET lwr::sundials_${component})
    add_library(lwr::sundials_${component} STATIC IMPORTED)
    set_target_properties(lwr::sundials_${component} PROPERTIES
      IMPORTED_LOCATION "${archive}"
      INTERFACE_INCLUDE_DIRECTORIES "${LWR_SUNDIALS_INCLUDE_DIR}")
  endif()
  list(APPEND lwr_sundials_targets lwr::sundials_${component})
endforeach()

add_library(lwr_integrator STATIC
  src/arkode_dirk_stepper.cpp
  src/arkode_erk_stepper.cpp
  src/arkode_evolve.cpp
  src/cvode_stepper.cpp
  src/fixed_step_stepper.cpp
  src/integrator.cpp
  src/method.cpp
  src/rosenbrock_stepper.cpp
  src/sundials_handles.cpp
)
add_library(lwr::integrator ALIAS lwr_integrator)
target_include_directories(lwr_integrator
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(lwr_integrator PUBLIC cxx_std_17)
target_compile_options(lwr_integrator PRIVATE -O3 -Wall -Wextra -Wpedantic)
# Hidden by default so that an FMU exporting only fmi2* needs nothing more of this library.
set_target_properties(lwr_integrator PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(lwr_integrator PUBLIC Eigen3::Eigen PRIVATE ${lwr_sundials_targets} m)
