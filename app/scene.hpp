#pragma once
// Scene files (TOML). Every key is checked: unknown keys, wrong types and values out of
// range are errors that name the file, the line and the key, before any work starts.
#include <stdexcept>
#include <string>

#include "sim/bed_builder.hpp"
#include "sim/model.hpp"

namespace soilbin {

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Scene {
  std::string file;
  std::string name;
  BedSpec bed;
  Model model;               // damping, bonds, walls, lists; dt chosen later
  double dt_requested = 0.0; // 0: dt_factor x stability limit
  int threads = 0;           // 0: OpenMP's default
  std::string cache_dir = "output/cache";
};

Scene load_scene(const std::string& path);

}  // namespace soilbin
