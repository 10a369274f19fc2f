#include "app/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <toml.hpp>

#include "app/scene_tables.hpp"
#include "app/toml_overlay.hpp"
#include "app/toml_table.hpp"
#include "sim/bed_builder.hpp"

namespace soilbin {

using namespace toml_checked;

namespace {

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// One value per entry, keys sorted at every level, with where each was set. `shortest` writes
// a float in the shortest form that reads back to it (for people; the canonical text keeps
// toml11's 17 digits, which the recorded case hashes are made of).
void flatten(const toml::value& v, const std::string& prefix, std::vector<ResolvedValue>& out, bool shortest = false) {
  if (!v.is_table()) {
    const toml::source_location at = v.location();
    out.push_back({prefix, shortest && v.is_floating() ? toml_number(v.as_floating()) : toml::format(v, 0),
                   at.file_name().empty() ? "" : at.file_name() + ":" + std::to_string(at.line())});
    return;
  }
  std::vector<std::string> keys;
  for (const auto& kv : v.as_table()) keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end());
  for (const std::string& k : keys) flatten(v.as_table().at(k), prefix.empty() ? k : prefix + "." + k, out, shortest);
}

// The settings that change how fast a pass runs, never what it computes (the motion is the
// same to the bit: tests/test_neighbors.cpp, test_determinism.cpp). They are left out of a case's
// identity, so that a study may change them without its finished cases going stale.
bool speed_only(const std::string& key) {
  return key == "solver.skin" || key == "solver.partial_rebuilds" || key == "solver.threads";
}

// One `dotted.key = value` line per value that can change the motion: equal documents give
// equal text however their files were split, ordered or commented.
std::string canonical_toml(const toml::value& root) {
  std::vector<ResolvedValue> values;
  flatten(root, "", values);
  std::string out;
  for (const ResolvedValue& r : values)
    if (!speed_only(r.key)) out += r.key + " = " + r.value + "\n";
  return out;
}

std::string chain_text(const std::vector<std::string>& chain) {
  std::string t;
  for (const std::string& f : chain) t += (t.empty() ? "" : " -> ") + f;
  return t;
}

// The scene file with its includes resolved: each included file (relative to the including one,
// resolved the same way) in order, later ones over earlier ones, the file's own keys over them all.
// `text` collects every file's bytes in that order: a checkpoint is tied to all of them.
toml::value resolve_includes(const std::string& path, std::vector<std::string>& chain, std::string& text) {
  namespace fs = std::filesystem;
  std::error_code ec;  // a name too long or unreadable is "cannot open", not an exception of the OS layer
  auto canonical_of = [&](const std::string& p) {
    const fs::path c = fs::weakly_canonical(fs::path(p), ec);
    return ec ? p : c.string();
  };
  const std::string canonical = canonical_of(path);
  for (const std::string& f : chain)
    if (canonical_of(f) == canonical)
      throw SceneError("[error] scene " + path + ": included in a cycle: " + chain_text(chain) + " -> " + path);
  if (!fs::is_regular_file(path, ec))  // also keeps a device or a folder from being read
    throw SceneError("[error] scene " + path + ": cannot open the file" +
                     (chain.empty() ? std::string(fs::exists(path, ec) ? " (not a regular file)" : "")
                                    : " (included by " + chain_text(chain) + ")"));
  chain.push_back(path);
  toml::value own = parse_file(path, "scene");
  std::vector<std::string> includes;
  auto& table = own.as_table();
  if (const auto it = table.find("include"); it != table.end()) {
    const toml::value& inc = it->second;
    auto wrong = [&]() {
      return SceneError(toml::format_error("[error] " + path + ": include must be a file name or a list of them", inc,
                                           "here"));
    };
    if (inc.is_string()) {
      includes.push_back(inc.as_string());
    } else if (inc.is_array()) {
      for (const toml::value& v : inc.as_array()) {
        if (!v.is_string()) throw wrong();
        includes.push_back(v.as_string());
      }
    } else {
      throw wrong();
    }
    table.erase(it);
  }
  toml::value root = toml::table{};
  for (const std::string& inc : includes) {
    const std::string inc_path = (fs::path(path).parent_path() / inc).string();
    merge_over(root, resolve_includes(inc_path, chain, text));
  }
  merge_over(root, own);
  text += (includes.empty() && chain.size() == 1 ? "" : "# file " + fs::path(path).filename().string() + "\n") +
          file_text(path);
  chain.pop_back();
  return root;
}

}  // namespace

namespace {

// The scene file, its includes and the overlay merged; `text` gets every file's bytes.
toml::value resolve(const std::string& path, const std::string& overlay, const std::string& overlay_name,
                    std::string& text) {
  std::vector<std::string> chain;
  toml::value root = resolve_includes(path, chain, text);
  if (!overlay.empty()) {
    std::istringstream in(overlay);
    toml::value over;
    try {
      over = toml::parse(in, overlay_name);
    } catch (const toml::exception& e) {
      throw SceneError(overlay_name + " is not valid TOML:\n" + e.what());
    }
    merge_over(root, over);
    text += "\n# overlay\n" + overlay;  // its content, not its name: the same case from two sweep files is one
  }
  return root;
}

}  // namespace

Scene load_scene(const std::string& path, const std::string& overlay, const std::string& overlay_name) {
  std::string text;
  const toml::value root = resolve(path, overlay, overlay_name, text);
  Scene s = scene_from(root, path);
  s.text = std::move(text);
  s.resolved = canonical_toml(root);
  return s;
}

std::vector<ResolvedValue> resolved_values(const std::string& path, const std::string& overlay,
                                           const std::string& overlay_name) {
  load_scene(path, overlay, overlay_name);  // every key checked first
  std::string text;
  std::vector<ResolvedValue> values;
  flatten(resolve(path, overlay, overlay_name, text), "", values, true);
  return values;
}


std::vector<SceneKey> scene_keys() {
  Schema schema;
  toml::value root = toml::table{};
  root.as_table()["tool"] = toml::table{};  // so that the [tool] keys are read too
  scene_from(root, "the scene file", &schema);
  std::vector<SceneKey> out;
  for (const SchemaEntry& e : schema.entries)
    out.push_back({e.path, e.type, e.default_value, e.range, e.unit, e.meaning, e.constant_default});
  return out;
}

}  // namespace soilbin
