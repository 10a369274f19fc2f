# The fuzz targets of the two readers of user files. With SOILBIN_FUZZ (clang, the whole tree
# instrumented: scripts/fuzz.sh) they link libFuzzer's driver and search for new findings.
# Otherwise each links replay_main.cpp, and the test suite replays its seed corpus once, under
# whatever compiler and sanitizers the tree is built with (docs/testing.md).
if(SOILBIN_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "SOILBIN_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
endif()
add_executable(fuzz_stl fuzz_stl.cpp)
target_link_libraries(fuzz_stl PRIVATE soilbin_geometry)
add_executable(fuzz_scene fuzz_scene.cpp)
target_link_libraries(fuzz_scene PRIVATE soilbin_cli)
foreach(target stl scene)
  soilbin_export_folder(fuzz_${target} PRIVATE fuzz)
  if(SOILBIN_FUZZ)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(fuzz_${target} PRIVATE replay_main.cpp)
    add_test(NAME FuzzCorpus.${target} COMMAND fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  endif()
endforeach()
