# chain_factory (the arm, generated chains, random states) is what every other test folder and
# the benchmarks share; kdl_reference is the orocos-kdl cross-check, an optional reference.
add_library(lwr_physics_testing STATIC chain_factory.cpp)
target_include_directories(lwr_physics_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lwr_physics_testing PUBLIC lwr_physics)
target_compile_definitions(lwr_physics_testing PUBLIC
  LWR_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources"
  LWR_SHARED_DIR="${LWR_SHARED_DIR}")

foreach(name test_urdf_reader test_chain test_dynamics_properties test_sincos)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lwr_physics_testing GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  add_library(lwr_kdl_reference STATIC kdl_reference.cpp)
  target_include_directories(lwr_kdl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(lwr_kdl_reference PUBLIC lwr_physics_testing ${orocos_kdl_LIBRARIES})
  add_executable(test_dynamics_kdl test_dynamics_kdl.cpp)
  target_link_libraries(test_dynamics_kdl PRIVATE lwr_kdl_reference GTest::gtest_main)
  gtest_discover_tests(test_dynamics_kdl DISCOVERY_TIMEOUT 60)
else()
  lwr_missing_reference(physics.dynamics_kdl "orocos-kdl" liborocos-kdl-dev
    "the dynamics cross-check against orocos-kdl (tests/physics/test_dynamics_kdl)")
endif()
