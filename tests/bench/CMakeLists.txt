# Benchmarks: built with the project, run by hand or by scripts/bench (not by ctest).
find_package(benchmark REQUIRED)
find_package(mujoco REQUIRED)

add_library(lwr_mujoco_reference STATIC mujoco_reference.cpp)
target_include_directories(lwr_mujoco_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lwr_mujoco_reference PUBLIC lwr_physics mujoco::mujoco)

add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE lwr_physics_testing lwr_mujoco_reference benchmark::benchmark)
