# The only place CGAL is included. Plain-C++ parts (mesh.cpp, sphere_contact.cpp, ...) and three
# CGAL translation units (mesh_cgal.cpp, triangle_index.cpp, disturbed_area.cpp): keep them few, each takes
# about a minute to compile here.
find_package(CGAL REQUIRED)
add_library(soilbin_geometry STATIC
  mesh.cpp
  shapes.cpp
  subsoiler.cpp
  sphere_contact.cpp
  mesh_cgal.cpp
  triangle_index.cpp
  disturbed_area.cpp
)
target_include_directories(soilbin_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(soilbin_geometry PUBLIC Eigen3::Eigen PRIVATE CGAL::CGAL)
