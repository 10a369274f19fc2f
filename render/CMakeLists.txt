# Figures. The only place OSMesa and GL may be included (in .cpp files); plots use cairo.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(soilbin_render STATIC plot.cpp)
target_include_directories(soilbin_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(soilbin_render PRIVATE PkgConfig::CAIRO)
