// Force regressions: the draft of a short, fixed pass (the quick bed, T2), and the drafts of
// the quick study's five scenes as they stand (whole passes, figures off), are pinned to
// stored references. The engine is deterministic, so on this platform the numbers repeat
// exactly; the tolerance (1 %) allows other compilers and CPUs. A deliberate change of the
// physics updates the references:
//   SOILBIN_UPDATE_REFERENCES=1 ./build/tests/soilbin_tests --gtest_filter='*Regression*'
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/pass.hpp"

using namespace soilbin;
namespace fs = std::filesystem;

namespace {

// Runs the scene's pass in a scratch folder (its own bed cache) and compares it with
// tests/reference/<name>.json, or writes that file when asked to.
void expect_matches_reference(Scene scene, const std::string& name, double least_draft) {
  const fs::path root = fs::temp_directory_path() / ("soilbin_regression_" + name);
  scene.cache_dir = (root / "cache").string();
  scene.figures.snapshots.clear();
  scene.run.vtk_every = 0.0;
  const PassResult r = run_pass(scene, (root / "pass").string(), true, FolderPolicy::overwrite);
  fs::remove_all(root);
  const std::string reference_file = std::string(SOILBIN_REFERENCES) + "/" + name + ".json";
  if (std::getenv("SOILBIN_UPDATE_REFERENCES")) {
    nlohmann::ordered_json j;
    // (the scene's path from the repository's root: nothing of this machine's in the file)
    std::size_t root_end = 0;
    for (const char* top : {"/scenes/", "/tests/"})
      if (scene.file.find(top) != std::string::npos) root_end = scene.file.find(top) + 1;
    j["scene"] = scene.file.substr(root_end);
    j["draft_mean"] = r.draft_mean;
    j["draft_std"] = r.draft_std;
    j["vertical_mean"] = r.vertical_mean;
    j["particles"] = r.particles;
    j["steps"] = r.steps;
    std::ofstream(reference_file) << j.dump(2) << "\n";
    GTEST_SKIP() << "reference written to " << reference_file;
  }
  std::ifstream in(reference_file);
  ASSERT_TRUE(in) << "no reference " << reference_file;
  const nlohmann::json ref = nlohmann::json::parse(in);
  EXPECT_EQ(r.particles, ref.at("particles").get<std::size_t>());
  EXPECT_EQ(r.steps, ref.at("steps").get<std::uint64_t>());
  const double draft = ref.at("draft_mean"), vertical = ref.at("vertical_mean");
  EXPECT_GT(r.draft_mean, least_draft) << "the tool must meet the soil";
  EXPECT_NEAR(r.draft_mean, draft, 0.01 * std::abs(draft)) << name;
  EXPECT_NEAR(r.vertical_mean, vertical, 0.01 * std::abs(vertical) + 5.0) << name;
}

class QuickSceneRegression : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST(Regression, QuickT2DraftMatchesTheReference) {
  expect_matches_reference(load_scene(std::string(SOILBIN_TEST_DATA) + "/regression_T2.toml"), "regression_T2", 100.0);
}

TEST_P(QuickSceneRegression, DraftMatchesTheReference) {
  const std::string name = GetParam();
  expect_matches_reference(load_scene(std::string(SOILBIN_SCENES) + "/quick/" + name + ".toml"), "quick_" + name,
                           200.0);
}

INSTANTIATE_TEST_SUITE_P(QuickScenes, QuickSceneRegression,
                         ::testing::Values("calibration", "T1", "T2", "T3", "T4"));
