# The arm FMU (modelIdentifier LwrArm): the KUKA LWR 4+ from resources/kuka_lwr4plus.urdf.
include(AddFmu)

set(LWR_ARM_JOINTS 7 CACHE STRING "number of joints of the arm FMU's interface")

add_fmu(NAME LwrArm
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/arm_dynamics.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/arm_fmu.cpp
  LIBRARIES lwr_physics lwr_integrator lwr_contact
  RESOURCES ${PROJECT_SOURCE_DIR}/resources/kuka_lwr4plus.urdf)
target_compile_definitions(LwrArm_model PRIVATE LWR_ARM_JOINTS=${LWR_ARM_JOINTS})
target_compile_options(LwrArm_model PRIVATE -Wall -Wextra)
