# Hard use of the FMUs and the master (README.md): instances in parallel threads, every error
# path of lwr-cosim, and a short version of the long run (scripts/long_run).
find_package(Threads REQUIRED)

if(TARGET LwrArm_fmu AND TARGET ContactWorld_fmu AND TARGET lwr_fmu_test_support)
  add_executable(hard_use_threads_test threads_test.cpp)
  target_link_libraries(hard_use_threads_test PRIVATE lwr_fmu_test_support GTest::gtest_main Threads::Threads)
  target_compile_options(hard_use_threads_test PRIVATE -Wall -Wextra)
  lwr_target_uses_fmu(hard_use_threads_test LwrArm)
  lwr_target_uses_fmu(hard_use_threads_test ContactWorld)
  gtest_discover_tests(hard_use_threads_test TEST_PREFIX "hard_use." DISCOVERY_TIMEOUT 30)
endif()

if(TARGET lwr-cosim AND TARGET GlueProbe_fmu AND TARGET LwrArm_fmu)
  add_executable(hard_use_master_error_paths_test master_error_paths_test.cpp)
  target_link_libraries(hard_use_master_error_paths_test PRIVATE GTest::gtest_main)
  target_compile_options(hard_use_master_error_paths_test PRIVATE -Wall -Wextra)
  target_compile_definitions(hard_use_master_error_paths_test PRIVATE LWR_COSIM_EXE="$<TARGET_FILE:lwr-cosim>")
  lwr_target_uses_fmu(hard_use_master_error_paths_test GlueProbe)
  lwr_target_uses_fmu(hard_use_master_error_paths_test LwrArm)
  add_dependencies(hard_use_master_error_paths_test lwr-cosim)
  gtest_discover_tests(hard_use_master_error_paths_test TEST_PREFIX "hard_use." DISCOVERY_TIMEOUT 30)
endif()

# The long run, short: 20 s of simulated time (scripts/long_run 3600 is the hour, by hand).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND AND TARGET lwr-cosim AND TARGET LwrArm_fmu AND TARGET ContactWorld_fmu)
  add_test(NAME hard_use.long_run_20s
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/long_run 20 --no-build
            --build-dir ${CMAKE_BINARY_DIR} --output ${CMAKE_CURRENT_BINARY_DIR}/long_run_20s)
  set_tests_properties(hard_use.long_run_20s PROPERTIES TIMEOUT 600)
endif()
