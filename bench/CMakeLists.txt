add_executable(bench_step bench_step.cpp)
target_link_libraries(bench_step PRIVATE soilbin_cli)
add_executable(bench_tool bench_tool.cpp)
target_link_libraries(bench_tool PRIVATE soilbin_cli)
