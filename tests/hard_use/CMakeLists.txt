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
# Its checks on made-up master output (a stuck controller, a lost summary, an unrecovered discard).
if(Python3_Interpreter_FOUND)
  add_test(NAME hard_use.long_run_checks COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/long_run_checks_test.py)
endif()

# In a sanitized build (scripts/sanitize): each sanitizer reports a deliberate defect, so that a
# run which lost its instrumentation cannot pass unnoticed. The names match the run's ctest
# filters (ASan: everything; TSan: "Threads").
set(lwr_sanitizers "${CMAKE_CXX_FLAGS}")
if(lwr_sanitizers MATCHES "-fsanitize=[a-z,]*(address|thread|undefined)")
  add_executable(sanitizer_canary sanitizer_canary.cpp)
  target_link_libraries(sanitizer_canary PRIVATE Threads::Threads)
  set(lwr_canaries)
  if(lwr_sanitizers MATCHES "-fsanitize=[a-z,]*thread")
    list(APPEND lwr_canaries "Threads.ARaceIsReported|race|ThreadSanitizer: data race")
  endif()
  if(lwr_sanitizers MATCHES "-fsanitize=[a-z,]*address")
    list(APPEND lwr_canaries "AHeapOverflowIsReported|overflow|AddressSanitizer: heap-buffer-overflow"
                             "ALeakIsReported|leak|LeakSanitizer: detected memory leaks")
  endif()
  if(lwr_sanitizers MATCHES "-fsanitize=[a-z,]*undefined")
    list(APPEND lwr_canaries "AnOversizedShiftIsReported|shift|runtime error: shift exponent")
  endif()
  foreach(canary IN LISTS lwr_canaries)
    string(REPLACE "|" ";" parts "${canary}")
    list(GET parts 0 name)
    list(GET parts 1 mode)
    list(GET parts 2 report)
    add_test(NAME sanitizer.${name} COMMAND sanitizer_canary ${mode})
    # The report decides; a sanitizer that aborts would be a crash to ctest, whatever it printed.
    set_tests_properties(sanitizer.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${report}"
      ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=halt_on_error=1")
  endforeach()
endif()
