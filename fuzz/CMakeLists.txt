# libFuzzer targets (clang only): configure the whole tree with clang so that the libraries
# are instrumented too; see docs/testing.md for the command and the corpus.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SOILBIN_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
endif()
add_executable(fuzz_stl fuzz_stl.cpp)
target_link_libraries(fuzz_stl PRIVATE soilbin_geometry)
add_executable(fuzz_scene fuzz_scene.cpp)
target_link_libraries(fuzz_scene PRIVATE soilbin_cli)
foreach(t fuzz_stl fuzz_scene)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
