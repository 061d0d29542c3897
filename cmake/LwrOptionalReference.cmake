# The independent references (orocos-kdl, MuJoCo, Google Benchmark) are optional: without one
# the product still configures and builds, and what needs it is left out with a message that
# names the Debian package. scripts/setup installs them all, so the full suite normally runs.
#
#   lwr_missing_reference(TEST_NAME WHAT DEBIAN_PACKAGE LEFT_OUT)
# prints the message at configuration and, when TEST_NAME is not empty, adds a ctest test of that
# name which prints it again and is reported as skipped (exit code 77), so that a test run says
# what it did not check instead of passing quietly.
function(lwr_missing_reference test_name what package left_out)
  set(text "${what} not found (Debian package ${package}; scripts/setup installs it): ${left_out} left out")
  message(STATUS "${text}")
  if(test_name AND LWR_BUILD_TESTS)
    add_test(NAME ${test_name} COMMAND sh -c "echo 'skipped: ${text}'; exit 77")
    set_tests_properties(${test_name} PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endfunction()
