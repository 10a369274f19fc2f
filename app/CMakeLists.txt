add_executable(soilbin main.cpp scene.cpp cmd_bed.cpp progress.cpp)
target_link_libraries(soilbin PRIVATE soilbin_sim toml11::toml11 CLI11::CLI11 nlohmann_json::nlohmann_json)
