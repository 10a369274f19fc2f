# The only place CGAL is included. Plain-C++ parts (mesh.cpp, sphere_contact.cpp, ...) and three
# CGAL translation units (mesh_cgal.cpp, triangle_index.cpp, disturbed_area.cpp): keep them few, each takes
# about a minute to compile here.
find_package(CGAL REQUIRED)
add_library(soilbin_geometry STATIC
  mesh.cpp
  shapes.cpp
  subsoiler.cpp
  sphere_contact.cpp
  frontal_area.cpp
  mesh_cgal.cpp
  triangle_index.cpp
  disturbed_area.cpp
)
soilbin_export_folder(soilbin_geometry PUBLIC geometry)
target_link_libraries(soilbin_geometry PUBLIC soilbin_core PRIVATE CGAL::CGAL)
# CI's sanitized tree (-DSOILBIN_SANITIZE_CGAL=OFF) compiles the CGAL units without the
# sanitizers: CGAL's templates instrumented cost half of that tree's build (mesh_cgal.cpp alone
# 150 s at -O1), and our code in them is thin glue over CGAL. Everything else stays sanitized.
if(SOILBIN_SANITIZE AND NOT SOILBIN_SANITIZE_CGAL)
  set_source_files_properties(mesh_cgal.cpp triangle_index.cpp disturbed_area.cpp
                              PROPERTIES COMPILE_OPTIONS "-fno-sanitize=all")
endif()
