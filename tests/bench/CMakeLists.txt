# Benchmarks: built with the project, run by hand or by scripts/bench (not by ctest).
find_package(benchmark REQUIRED)
find_package(mujoco REQUIRED)

add_library(lwr_mujoco_reference STATIC mujoco_reference.cpp)
target_include_directories(lwr_mujoco_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lwr_mujoco_reference PUBLIC lwr_physics mujoco::mujoco)

add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE lwr_physics_testing lwr_mujoco_reference benchmark::benchmark)

# The arm FMU through its C API, side by side with MuJoCo stepping the same URDF.
if(TARGET lwr_arm_testing)
  add_executable(bench_arm_fmu bench_arm_fmu.cpp)
  target_link_libraries(bench_arm_fmu PRIVATE lwr_arm_testing lwr_physics_testing lwr_mujoco_reference benchmark::benchmark)
  lwr_target_uses_fmu(bench_arm_fmu LwrArm)
endif()
