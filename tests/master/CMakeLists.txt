# Tests of the co-simulation master, one file per unit of master/.
find_package(libzip REQUIRED)

add_executable(master_tests
  test_algorithm.cpp
  test_execution.cpp
  test_observer.cpp
  test_input.cpp
  test_model_description.cpp
  test_validation.cpp
  test_system_structure.cpp
  test_archive.cpp
)
target_link_libraries(master_tests PRIVATE lwr_master libzip::zip GTest::gtest_main)
gtest_discover_tests(master_tests)
