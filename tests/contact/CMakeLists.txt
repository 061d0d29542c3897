# Tests of the contact library (fmu_src/contact), one file per source file.
foreach(name test_shape test_distance test_collide test_contact_law test_scene_reader test_world)
  add_executable(contact_${name} ${name}.cpp)
  target_link_libraries(contact_${name} PRIVATE lwr_contact GTest::gtest_main)
  target_compile_definitions(contact_${name} PRIVATE
    LWR_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
  target_compile_options(contact_${name} PRIVATE -Wall -Wextra)
  gtest_discover_tests(contact_${name} TEST_PREFIX "contact." DISCOVERY_TIMEOUT 60)
endforeach()
