// One description per scene key: the reader's own defaults, ranges, units and meanings, from
// which docs/scenes.md and `soilbin scene`'s defaults are written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "app/bed_cache.hpp"
#include "app/scene.hpp"
#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using soilbin::testing::slurp;

namespace {

fs::path docs_scenes() { return fs::path(SOILBIN_SCENES).parent_path() / "docs" / "scenes.md"; }

std::string write_scene(const std::string& name, const std::string& text) {
  const fs::path p = fs::path(SOILBIN_TEST_OUT) / name;
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace

// The committed reference is the one the reader writes; a key added, renamed or given another
// default without `soilbin keys --update docs/scenes.md` fails here. SOILBIN_UPDATE_REFERENCES=1
// writes it afresh.
TEST(SceneKeys, DocsScenesMdHoldsWhatTheReaderReads) {
  const std::string text = slurp(docs_scenes());
  ASSERT_FALSE(text.empty()) << docs_scenes();
  const std::string fresh = soilbin::with_scene_keys(text, docs_scenes().string());
  if (std::getenv("SOILBIN_UPDATE_REFERENCES") && fresh != text) std::ofstream(docs_scenes(), std::ios::binary) << fresh;
  EXPECT_EQ(fresh, text) << "docs/scenes.md is stale: run soilbin keys --update docs/scenes.md";
  // Every key of the reader is in it, and its table is there.
  for (const soilbin::SceneKey& k : soilbin::scene_keys()) {
    const std::string key = k.path.substr(k.path.rfind('.') == std::string::npos ? 0 : k.path.rfind('.') + 1);
    EXPECT_NE(fresh.find("| `" + key + "` |"), std::string::npos) << k.path;
  }
}

TEST(SceneKeys, EveryKeyIsDescribedOnce) {
  const std::vector<soilbin::SceneKey> keys = soilbin::scene_keys();
  EXPECT_GT(keys.size(), 90u) << "the reader describes every key it reads, [tool] and [tool.shape] included";
  std::set<std::string> seen;
  for (const soilbin::SceneKey& k : keys) {
    EXPECT_TRUE(seen.insert(k.path).second) << k.path << " twice";
    EXPECT_FALSE(k.meaning.empty()) << k.path << " has no meaning";
  }
  for (const char* must : {"particles.density", "bond.kn", "tool.kn", "solver.reorder_every_steps", "tool.shape.arc_tip_width"})
    EXPECT_TRUE(seen.count(must)) << must;
}

// The documented defaults are the ones the reader applies: a scene that writes every constant
// default out loads to the same bed, model, tool and run as an empty scene.
TEST(SceneKeys, TheDocumentedDefaultsAreTheReadersOwn) {
  std::string all = "[tool]\n";
  std::string explicit_scene;
  for (const soilbin::SceneKey& k : soilbin::scene_keys()) {
    if (!k.constant_default || k.default_value.empty() || k.path == "bed.porosity") continue;
    explicit_scene += k.path + " = " + k.default_value + "\n";
  }
  const soilbin::Scene empty = soilbin::load_scene(write_scene("keys_empty.toml", all));
  const soilbin::Scene full = soilbin::load_scene(write_scene("keys_full.toml", explicit_scene));
  EXPECT_EQ(soilbin::bed_cache_file(empty), soilbin::bed_cache_file(full)) << "the bed cache's key: every bed and model value";
  EXPECT_EQ(empty.tool.kn, full.tool.kn);
  EXPECT_EQ(empty.tool.friction, full.tool.friction);
  EXPECT_EQ(empty.tool.shape.arc_tip_width, full.tool.shape.arc_tip_width);
  EXPECT_EQ(empty.tool.shape.M1, full.tool.shape.M1);
  EXPECT_EQ(empty.tool.shape.arc_segments, full.tool.shape.arc_segments);
  EXPECT_EQ(empty.model.reorder_every_steps, full.model.reorder_every_steps);
  EXPECT_EQ(empty.model.neighbor_skin, full.model.neighbor_skin);
  EXPECT_EQ(empty.run.vtk_every, full.run.vtk_every);
  EXPECT_EQ(empty.figures.images, full.figures.images);
  EXPECT_EQ(empty.figures.width, full.figures.width);
  EXPECT_EQ(empty.figures.azimuth, full.figures.azimuth);
  // And the comparison can fail: one default written otherwise is seen.
  std::string changed = explicit_scene;
  const std::size_t at = changed.find("bond.kn = ");
  ASSERT_NE(at, std::string::npos);
  changed.insert(at, "bond.kn = 4.1e5\n#");
  const soilbin::Scene other = soilbin::load_scene(write_scene("keys_other.toml", changed));
  EXPECT_NE(soilbin::bed_cache_file(empty), soilbin::bed_cache_file(other));
}

// `soilbin scene` names the file and line of what the scene sets and "default" for the rest.
TEST(SceneKeys, SceneCommandShowsEveryKeyWithItsOrigin) {
  const fs::path out = fs::path(SOILBIN_TEST_OUT) / "scene_origins.json";
  const std::string cmd = std::string(SOILBIN_EXE) + " scene " + SOILBIN_SCENES + "/paper/T2.toml --json > " + out.string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const nlohmann::json j = nlohmann::json::parse(slurp(out));
  auto ends_with = [](const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
  };
  EXPECT_TRUE(ends_with(j["tool.kind"]["origin"], "/paper/T2.toml:6")) << j["tool.kind"];
  EXPECT_TRUE(ends_with(j["bond.radius_multiplier"]["origin"], "/paper/bed.toml:34")) << "set in the bed file";
  EXPECT_EQ(j["solver.reorder_every_steps"]["origin"], "default");
  EXPECT_EQ(j["solver.reorder_every_steps"]["value"], "500");
  EXPECT_NE(j["particles.ks"]["origin"].get<std::string>().find("/paper/bed.toml:"), std::string::npos);
  for (const soilbin::SceneKey& k : soilbin::scene_keys())
    if (k.path != "bed.porosity") {
      EXPECT_TRUE(j.contains(k.path)) << k.path;
    }
}

// `soilbin tool --set` builds the tool of the scene with the settings over it: a thicker shank
// meets more soil, and a key the reader does not know is refused.
TEST(SceneKeys, ToolCommandTakesSettings) {
  auto frontal_area = [](const std::string& scene, const std::string& settings) {
    const fs::path out = fs::path(SOILBIN_TEST_OUT) / "tool_settings.json";
    const std::string cmd = std::string(SOILBIN_EXE) + " tool " + SOILBIN_SCENES + "/" + scene + " --json " + settings +
                            " > " + out.string();
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return nlohmann::json::parse(slurp(out))["frontal_area"].get<double>();
  };
  // A flat blade's outline below the surface is its width times the depth, at any rake:
  // 60 mm x 300 mm, then each setting on the command line changes it as that says.
  EXPECT_NEAR(frontal_area("fidelity/blade.toml", ""), 0.060 * 0.30, 1e-9);
  EXPECT_NEAR(frontal_area("fidelity/blade.toml", "--set tool.shape.blade_width=0.09"), 0.090 * 0.30, 1e-9);
  EXPECT_NEAR(frontal_area("fidelity/blade.toml", "--set tool.depth=0.2 --set tool.shape.blade_rake=45"), 0.060 * 0.20, 1e-9);
  // T2: a regression reference, not a derivation (102.4 cm2, `soilbin tool scenes/paper/T2.toml
  // --json` since session 15, docs/fidelity.md "Draft per frontal area"); a thicker shank widens
  // the outline where the shank is below the surface, above the 30 mm point.
  const double base = frontal_area("paper/T2.toml", ""), thick = frontal_area("paper/T2.toml", "--set tool.shape.s=0.04");
  EXPECT_NEAR(base, 0.01024, 1e-4);
  EXPECT_GT(thick, base + 0.002) << "a 40 mm shank is wider than the 30 mm point below the surface";
  EXPECT_LT(thick, base + 0.010 * 0.35) << "no wider than 10 mm more over the whole depth";
  EXPECT_NE(soilbin::testing::run_soilbin("tool " + std::string(SOILBIN_SCENES) + "/paper/T2.toml --set tool.shape.ss=0.04"), 0);
}
