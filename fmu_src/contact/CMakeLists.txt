# lwr_contact: collision shapes, distance queries (GJK/EPA), contact points, the compliant
# contact law, the scene file and the contact world. Physics only: it knows nothing of FMI.
add_library(lwr_contact STATIC
  src/shape.cpp
  src/distance.cpp
  src/bounds.cpp
  src/collide.cpp
  src/contact_law.cpp
  src/scene_reader.cpp
  src/world.cpp
)
target_include_directories(lwr_contact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(pugixml REQUIRED)
target_link_libraries(lwr_contact PUBLIC lwr_physics Eigen3::Eigen PRIVATE pugixml::static)
target_compile_options(lwr_contact PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
