// libFuzzer target: the scene and study readers (TOML, then every key's checks).
#include <cstdint>

#include "app/scene.hpp"
#include "fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = soilbin_fuzz::input_file(data, size, ".toml");
  try {
    soilbin::load_scene(path);
  } catch (const soilbin::SceneError&) {
  }
  try {
    soilbin::load_study(path);
  } catch (const soilbin::SceneError&) {
  }
  return 0;
}
