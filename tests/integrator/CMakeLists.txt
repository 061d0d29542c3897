# Tests of lwr_integrator (fmu_src/integrator), and its benchmark (built only when Google
# Benchmark is found; not run by ctest).
find_package(Threads REQUIRED)

add_executable(test_integrator
  test_accuracy.cpp
  test_failures.cpp
  test_input_jumps.cpp
  test_method.cpp
  test_rosenbrock.cpp
  test_snapshot.cpp
  test_stiff.cpp
)
target_link_libraries(test_integrator PRIVATE lwr::integrator GTest::gtest_main Threads::Threads)
target_compile_options(test_integrator PRIVATE -Wall -Wextra -Wpedantic)
gtest_discover_tests(test_integrator)

# Its own executable: it replaces malloc to count allocations.
add_executable(test_integrator_allocation test_allocation.cpp)
target_link_libraries(test_integrator_allocation PRIVATE lwr::integrator GTest::gtest_main)
target_compile_options(test_integrator_allocation PRIVATE -Wall -Wextra)
gtest_discover_tests(test_integrator_allocation)

find_package(benchmark QUIET)
if(benchmark_FOUND AND (NOT DEFINED LWR_BUILD_BENCHMARKS OR LWR_BUILD_BENCHMARKS))
  add_executable(bench_integrator bench_integrator.cpp)
  target_link_libraries(bench_integrator PRIVATE lwr::integrator benchmark::benchmark)
  target_compile_options(bench_integrator PRIVATE -Wall -Wextra -Wpedantic)
endif()
