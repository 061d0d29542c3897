find_package(orocos_kdl REQUIRED)

add_library(lwr_physics_testing STATIC chain_factory.cpp kdl_reference.cpp)
target_include_directories(lwr_physics_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(lwr_physics_testing PUBLIC lwr_physics ${orocos_kdl_LIBRARIES})
target_compile_definitions(lwr_physics_testing PUBLIC
  LWR_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources"
  LWR_SHARED_DIR="${LWR_SHARED_DIR}")

foreach(name test_urdf_reader test_chain test_dynamics_kdl test_dynamics_properties test_sincos)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE lwr_physics_testing GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()
