# The MassSpringDamper FMU (modelIdentifier MassSpringDamper). The integrator and the contact
# library serve its contact slots only (the plain step is the exact one).
include(AddFmu)

add_fmu(NAME MassSpringDamper
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/mass_spring_damper.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/mass_spring_damper_fmu.cpp
  LIBRARIES Eigen3::Eigen lwr_integrator lwr_contact)
target_compile_options(MassSpringDamper_model PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
