# The serial-link dynamics library. It knows nothing of FMI or of integrators.
add_library(lwr_physics STATIC
  src/description_file.cpp
  src/urdf_reader.cpp
  src/chain.cpp
  src/dynamics.cpp
)
target_include_directories(lwr_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(pugixml REQUIRED)
target_link_libraries(lwr_physics PUBLIC Eigen3::Eigen PRIVATE pugixml::static)
# The inlining limits: GCC otherwise leaves Eigen's 3x3 kernels out of line inside the long
# recursive loops of aba() and rnea(), which cost 25-30 % of their time (measured with
# callgrind and tests/bench/bench_dynamics). -O3 saves another 18 % of aba's instructions.
# Neither is CPU specific: the FMU that links this library runs on any x86-64.
target_compile_options(lwr_physics PRIVATE -O3 -Wall -Wextra
  --param=max-inline-insns-single=2000 --param=max-inline-insns-auto=200
  --param=large-function-growth=2000 --param=inline-unit-growth=1000)
