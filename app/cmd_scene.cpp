// `soilbin scene SCENE`: the resolved scene, each value with the file and line that set it (or
// "default"); `soilbin keys`: every scene key's reference, as docs/scenes.md holds it.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/scene.hpp"
#include "core/atomic_file.hpp"
#include "sim/checkpoint.hpp"

namespace soilbin {

int run_scene_command(const SceneOptions& o) {
  std::vector<ResolvedValue> values = resolved_values(o.scene, overlay_from_settings(o.settings), "--set");
  // Every key the scene does not set, with its default (in words where it depends on others).
  const bool has_tool = std::any_of(values.begin(), values.end(), [](const ResolvedValue& v) { return v.key.rfind("tool.", 0) == 0; });
  std::vector<ResolvedValue> defaults;
  for (const SceneKey& k : scene_keys()) {
    if (k.path.rfind("tool.", 0) == 0 && !has_tool) continue;
    if (std::any_of(values.begin(), values.end(), [&](const ResolvedValue& v) { return v.key == k.path; })) continue;
    if (k.path == "bed.particles" || k.path == "bed.porosity")  // one of the pair is the scene's choice
      if (std::any_of(values.begin(), values.end(), [](const ResolvedValue& v) { return v.key == "bed.particles" || v.key == "bed.porosity"; }))
        continue;
    defaults.push_back({k.path, k.default_value.empty() ? "none" : k.default_value, k.constant_default ? "default" : "default (depends on other keys)"});
  }
  if (o.json) {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const ResolvedValue& v : values) j[v.key] = {{"value", v.value}, {"origin", v.origin}};
    for (const ResolvedValue& v : defaults) j[v.key] = {{"value", v.value}, {"origin", v.origin}};
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::size_t width = 0;
  for (const ResolvedValue& v : values) width = std::max(width, v.key.size() + 3 + v.value.size());
  for (const ResolvedValue& v : defaults) width = std::max(width, v.key.size() + 3 + v.value.size());
  std::printf("# %s resolved: every value the file and its includes set, and where; then every other key\n"
              "# with its default (docs/scenes.md)\n",
              o.scene.c_str());
  for (const ResolvedValue& v : values) {
    const std::string line = v.key + " = " + v.value;
    std::printf("%-*s  # %s\n", static_cast<int>(width), line.c_str(), v.origin.c_str());
  }
  std::printf("\n# defaults\n");
  for (const ResolvedValue& v : defaults) {
    // A default in words (it depends on other keys) is shown as a comment, not as TOML.
    const std::string line = (v.origin == "default" ? "" : "# ") + v.key + " = " + v.value;
    std::printf("%-*s  # %s\n", static_cast<int>(width), line.c_str(), v.origin.c_str());
  }
  return 0;
}

int run_keys_command(const KeysOptions& o) {
  if (o.update.empty()) {
    std::printf("%s", scene_keys_markdown().c_str());
    return 0;
  }
  std::ifstream in(o.update, std::ios::binary);
  if (!in) throw std::runtime_error(o.update + ": cannot open the file");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string updated = with_scene_keys(text, o.update);
  if (updated == text) {
    std::printf("%s: the scene keys are up to date\n", o.update.c_str());
    return 0;
  }
  write_file_atomically(o.update, updated);
  std::printf("%s: the scene keys written afresh\n", o.update.c_str());
  return 0;
}

}  // namespace soilbin
