# Figures. The only place OSMesa and GL may be included (in .cpp files); cairo draws plots,
# overlays and text.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(soilbin_render STATIC plot.cpp colormap.cpp camera.cpp gl_canvas.cpp figure_frame.cpp field_image.cpp tool_image.cpp)
soilbin_export_folder(soilbin_render PUBLIC render)
target_link_libraries(soilbin_render PUBLIC soilbin_sim Eigen3::Eigen PRIVATE PkgConfig::CAIRO PkgConfig::OSMESA)
