# Tests of the contact library (fmu_src/contact), one file per source file.
foreach(name test_shape test_distance test_bounds test_collide test_contact_law test_scene_reader test_world)
  add_executable(contact_${name} ${name}.cpp)
  target_link_libraries(contact_${name} PRIVATE lwr_contact GTest::gtest_main)
  target_compile_definitions(contact_${name} PRIVATE
    LWR_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")
  target_compile_options(contact_${name} PRIVATE -Wall -Wextra)
  gtest_discover_tests(contact_${name} TEST_PREFIX "contact." DISCOVERY_TIMEOUT 60)
endforeach()

# The ContactWorld FMU through its binary (dlopen): the generic package checks and its own
# tests, with the FMU test support of tests/fmus,
# which tests/CMakeLists.txt adds after this folder: hence deferred to the end of tests/.
find_package(Threads REQUIRED)
function(lwr_add_contact_world_fmu_test)
  if(NOT TARGET ContactWorld_fmu OR NOT TARGET lwr_fmu_test_support)
    message(STATUS "tests/contact: no ContactWorld_fmu or lwr_fmu_test_support; its FMU test is not built")
    return()
  endif()
  lwr_add_fmu_package_test(ContactWorld)
  add_executable(contact_world_fmu_test ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/test_contact_world_fmu.cpp)
  target_link_libraries(contact_world_fmu_test PRIVATE lwr_fmu_test_support GTest::gtest_main Threads::Threads)
  target_compile_options(contact_world_fmu_test PRIVATE -Wall -Wextra)
  lwr_target_uses_fmu(contact_world_fmu_test ContactWorld)
  gtest_discover_tests(contact_world_fmu_test TEST_PREFIX "contact." DISCOVERY_TIMEOUT 30)
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR}/tests CALL lwr_add_contact_world_fmu_test)
