// What a run will need, known before it starts: a bed that cannot fit is refused at once with
// the numbers, and the estimate's step count is the pass's own.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using soilbin::testing::slurp;

namespace {

int run(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(SOILBIN_EXE) + " " + args + " > " + log.string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

// 30 x 30 x 5 m of 20 mm spheres at porosity 0.364: about 680 million, terabytes of memory.
TEST(Resources, ABedThatCannotFitIsRefusedAtOnceWithTheNumbers) {
  const fs::path root = fs::path(SOILBIN_TEST_OUT) / "resources_huge";
  fs::remove_all(root);
  fs::create_directories(root);
  std::ofstream(root / "huge.toml") << "[bin]\nlength = 30.0\nwidth = 30.0\nwall_height = 6.0\n"
                                    << "[bed]\nheight = 5.0\nporosity = 0.364\n"
                                    << "[cache]\ndir = \"" << (root / "cache").string() << "\"\n";
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(run("bed " + (root / "huge.toml").string(), root / "huge.log"), 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string log = slurp(root / "huge.log");
  EXPECT_NE(log.find("683252170 spheres"), std::string::npos) << log;
  EXPECT_NE(log.find("GB of memory"), std::string::npos) << log;
  EXPECT_NE(log.find("diameter"), std::string::npos) << "says what would make it fit: " << log;
  EXPECT_LT(seconds, 5.0) << "refused before any work";
  EXPECT_FALSE(fs::exists(root / "cache")) << "nothing made";
  // --dry-run says the same without failing.
  EXPECT_EQ(run("bed " + (root / "huge.toml").string() + " --dry-run", root / "dry.log"), 0) << slurp(root / "dry.log");
  EXPECT_NE(slurp(root / "dry.log").find("does not fit in memory"), std::string::npos) << slurp(root / "dry.log");
}

// The dry run's particles and steps against the pass itself on a small scene.
TEST(Resources, TheDryRunCountsWhatThePassDoes) {
  const fs::path root = fs::path(SOILBIN_TEST_OUT) / "resources_pass";
  fs::remove_all(root);
  fs::create_directories(root);
  soilbin::testing::write_tiny_scene(root / "tiny.toml", root / "cache", "0.1");
  const std::string scene = (root / "tiny.toml").string();
  ASSERT_EQ(run("run " + scene + " --dry-run --json --out " + (root / "pass").string(), root / "dry.json"), 0)
      << slurp(root / "dry.json");
  const nlohmann::json e = nlohmann::json::parse(slurp(root / "dry.json"));
  EXPECT_FALSE(e["bed_cached"].get<bool>());
  EXPECT_GT(e["bed_steps"].get<double>(), 0.0);
  EXPECT_FALSE(fs::exists(root / "pass")) << "a dry run writes nothing";
  ASSERT_EQ(run("run " + scene + " --threads 1 --quiet --out " + (root / "pass").string(), root / "run.log"), 0)
      << slurp(root / "run.log");
  const nlohmann::json s = nlohmann::json::parse(slurp(root / "pass/summary.json"));
  const double particles = s["particles"], steps = s["steps"];
  EXPECT_NEAR(e["particles"].get<double>(), particles, 0.1 * particles);
  EXPECT_NEAR(e["pass_steps"].get<double>(), steps, 0.15 * steps) << "the time step estimated without the bed";
  int frames = 0;
  for (const auto& f : fs::directory_iterator(root / "pass"))
    frames += f.path().filename().string().rfind("particles_", 0) == 0 && f.path().extension() == ".vtp" ? 1 : 0;
  EXPECT_EQ(e["vtk_frames"].get<int>(), frames);
  // Once the bed is cached, the estimate says so and counts no bed steps.
  ASSERT_EQ(run("run " + scene + " --dry-run --json", root / "dry2.json"), 0);
  const nlohmann::json e2 = nlohmann::json::parse(slurp(root / "dry2.json"));
  EXPECT_TRUE(e2["bed_cached"].get<bool>());
  EXPECT_EQ(e2["bed_steps"].get<double>(), 0.0);
}

// A sweep's dry run: every case not finished with its pass, each bed not cached counted once
// (the cases on one bed share it), the totals the sum of the cases, and nothing written.
TEST(Resources, ASweepsDryRunCountsEachBedOnce) {
  const fs::path root = fs::path(SOILBIN_TEST_OUT) / "resources_sweep";
  fs::remove_all(root);
  fs::create_directories(root);
  soilbin::testing::write_tiny_scene(root / "tiny.toml", root / "cache");
  std::ofstream(root / "sweep.toml") << "scenes = [\"tiny.toml\"]\nseeds = [1, 2]\n"
                                     << "[[vary]]\nkey = \"tool.friction\"\nvalues = [0.3]\nseeds = [1]\n"
                                     << "[[vary]]\nkey = \"particles.kn\"\nvalues = [2.2e4]\nseeds = [1]\n";
  const std::string out = (root / "out").string();
  ASSERT_EQ(run("sweep " + (root / "sweep.toml").string() + " --dry-run --json --out " + out, root / "dry.json"), 0)
      << slurp(root / "dry.json");
  const nlohmann::json e = nlohmann::json::parse(slurp(root / "dry.json"));
  EXPECT_EQ(e["cases"].get<int>(), 4);
  EXPECT_EQ(e["to_run"].get<int>(), 4);
  EXPECT_EQ(e["beds_to_build"].get<int>(), 3) << "seeds 1 and 2, and the stiffer bed; the friction case shares seed 1's";
  double seconds = 0, disk = 0;
  int with_bed = 0;
  for (const auto& c : e["by_case"]) {
    seconds += c["seconds"].get<double>();
    disk += c["disk_bytes"].get<double>();
    with_bed += c["bed_seconds"].get<double>() > 0 ? 1 : 0;
    EXPECT_GT(c["seconds"].get<double>(), 0.0) << c.dump();
  }
  EXPECT_EQ(with_bed, 3);
  EXPECT_NEAR(e["seconds"].get<double>(), seconds, 1e-9 * seconds);
  EXPECT_NEAR(e["disk_bytes"].get<double>(), disk, 1e-9 * disk);
  EXPECT_FALSE(fs::exists(out)) << "a dry run writes nothing";
  EXPECT_FALSE(fs::exists(root / "cache")) << "and builds no bed";
  // The text form names every case.
  ASSERT_EQ(run("sweep " + (root / "sweep.toml").string() + " --dry-run --out " + out, root / "dry.txt"), 0);
  const std::string text = slurp(root / "dry.txt");
  EXPECT_NE(text.find("4 cases, 4 to run, 3 beds to build"), std::string::npos) << text;
  EXPECT_NE(text.find("tool.friction"), std::string::npos) << text;
}
