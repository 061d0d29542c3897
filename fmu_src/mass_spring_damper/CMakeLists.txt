# The MassSpringDamper FMU (modelIdentifier MassSpringDamper).
include(AddFmu)

add_fmu(NAME MassSpringDamper
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/mass_spring_damper.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/mass_spring_damper_fmu.cpp
  LIBRARIES Eigen3::Eigen)
target_compile_options(MassSpringDamper_model PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
