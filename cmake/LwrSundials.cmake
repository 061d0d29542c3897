# lwr_sundials_static: the SUNDIALS static libraries an FMU links (CVODE, ARKODE, serial
# N_Vector, dense matrix and linear solver). An FMU must not need libsundials_*.so at run
# time, and Debian's .a files are position independent, so they go into the FMU binary;
# add_fmu's --exclude-libs,ALL keeps their symbols out of its dynamic symbol table.
#   add_fmu(NAME Arm SOURCES ... LIBRARIES lwr_sundials_static)
include_guard(GLOBAL)

set(lwr_sundials_parts cvode arkode sunlinsoldense sunmatrixdense nvecserial generic)
set(lwr_sundials_libraries)
foreach(part IN LISTS lwr_sundials_parts)
  find_library(LWR_SUNDIALS_${part}_STATIC NAMES libsundials_${part}.a)
  if(LWR_SUNDIALS_${part}_STATIC)
    list(APPEND lwr_sundials_libraries ${LWR_SUNDIALS_${part}_STATIC})
  else()
    list(APPEND lwr_sundials_missing libsundials_${part}.a)
  endif()
endforeach()
find_path(LWR_SUNDIALS_INCLUDE_DIR sundials/sundials_config.h)

if(lwr_sundials_missing OR NOT LWR_SUNDIALS_INCLUDE_DIR)
  message(STATUS "SUNDIALS static libraries not found (${lwr_sundials_missing}): "
                 "no lwr_sundials_static target (install libsundials-dev)")
elseif(NOT TARGET lwr_sundials_static)
  add_library(lwr_sundials_static INTERFACE)
  # Solvers first, then what they use: a static link resolves left to right.
  target_link_libraries(lwr_sundials_static INTERFACE ${lwr_sundials_libraries} m)
  target_include_directories(lwr_sundials_static INTERFACE ${LWR_SUNDIALS_INCLUDE_DIR})
endif()
