# The serial-link dynamics library. It knows nothing of FMI or of integrators.
add_library(lwr_physics STATIC
  src/urdf_reader.cpp
  src/chain.cpp
  src/dynamics.cpp
)
target_include_directories(lwr_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lwr_physics PUBLIC Eigen3::Eigen PRIVATE tinyxml2::tinyxml2)
target_compile_options(lwr_physics PRIVATE -Wall -Wextra)
