# Unit tests of the glue's parts that need no FMU binary: resource URIs, the variable table,
# the interface checks, GUID and modelDescription writer, the state bytes and the
# serialized-state codec. The glue through a real binary is tested in tests/fmus.
add_executable(fmi2_unit_test
  resource_location_test.cpp
  variable_table_test.cpp
  model_description_test.cpp
  state_bytes_test.cpp)
target_link_libraries(fmi2_unit_test PRIVATE lwr_fmi2 tinyxml2::tinyxml2 GTest::gtest_main)
# instance.hpp (private to the glue) declares the serialized-state codec under test.
target_include_directories(fmi2_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/fmu_src/fmi2/src)
target_compile_options(fmi2_unit_test PRIVATE -Wall -Wextra)
gtest_discover_tests(fmi2_unit_test TEST_PREFIX "fmi2." DISCOVERY_TIMEOUT 30)
