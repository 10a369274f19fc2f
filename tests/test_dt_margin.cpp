// [run] dt_margin: the watch of the bed's stability limit as it stands enforces the margin. A
// pass whose step lies above margin x that limit has it lowered there for the rest of the pass,
// still ends with the tool at [run] end_at, and a run killed after the lowering resumes to the
// same bytes (the lowered step and the moved end are in the checkpoint).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using namespace soilbin::testing;

namespace {

// The travel (second column) of force.csv's last row.
double last_travel(const std::string& csv) {
  const std::size_t row = csv.rfind('\n', csv.size() - 2) + 1;
  return std::stod(csv.substr(csv.find(',', row) + 1));
}

}  // namespace

TEST(DtMargin, AStepAboveTheMarginIsLoweredAndThePassStillEndsWhereItShould) {
  const fs::path root = fs::temp_directory_path() / "soilbin_dt_margin";
  fs::remove_all(root);
  fs::create_directories(root);
  write_tiny_scene(root / "tiny.toml", root / "cache");
  // Half the limit: the tiny bed's step (0.2 of the estimate, about 0.66 of the settled limit)
  // lies above it from the first look on.
  std::ofstream(root / "margin.toml") << "include = \"tiny.toml\"\n[run]\ndt_margin = 0.5\ncheckpoint_every = 300\n"
                                         "checkpoint_minutes = 0\n";
  const std::string exe = SOILBIN_EXE, scene = (root / "margin.toml").string(), log = (root / "log.txt").string();
  ASSERT_EQ(wait_for(spawn({exe, "run", (root / "tiny.toml").string(), "--quiet", "--threads", "1", "--out",
                            (root / "plain").string()})), 0);
  ASSERT_EQ(wait_for(spawn({exe, "run", scene, "--threads", "1", "--out", (root / "whole").string()}, 0, log)), 0) << slurp(log);
  EXPECT_NE(slurp(log).find("the pass's step is lowered from"), std::string::npos) << slurp(log);
  const nlohmann::json plain = nlohmann::json::parse(slurp(root / "plain" / "summary.json"));
  const nlohmann::json whole = nlohmann::json::parse(slurp(root / "whole" / "summary.json"));
  const nlohmann::json& checks = whole.at("state_checks");
  EXPECT_EQ(plain.at("state_checks").at("dt_lowered"), 0) << "the default margin (1) leaves the tiny pass alone";
  EXPECT_GE(checks.at("dt_lowered").get<int>(), 1);
  EXPECT_EQ(checks.at("dt_lowered_at_step").get<int>() % 1000, 0) << "lowered at a look";
  EXPECT_EQ(checks.at("dt_at_start_s"), plain.at("dt"));
  const double dt = whole.at("dt"), lowest = checks.at("lowest_stability_limit_s");
  EXPECT_LE(dt, 0.5 * lowest * (1 + 1e-12)) << "at most the margin of the lowest limit seen";
  EXPECT_GT(dt, 0.3 * lowest);
  EXPECT_GT(whole.at("steps").get<double>(), plain.at("steps").get<double>()) << "a shorter step, more of them";
  // The tool still reaches the end (0.30 m, the bin's length): its last row within a step of it.
  const std::string csv = slurp(root / "whole" / "force.csv");
  EXPECT_NEAR(last_travel(csv), last_travel(slurp(root / "plain" / "force.csv")), 0.8 * dt + 1e-9);

  // Killed after the lowering (past the fourth checkpoint, at step 1200) and resumed: the same bytes.
  const fs::path cut = root / "cut";
  const pid_t pid = spawn({exe, "run", scene, "--quiet", "--threads", "2", "--out", cut.string()});
  ino_t seen = 0;
  int checkpoints = 0;
  for (int k = 0; k < 120000 && checkpoints < 5; ++k) {
    const ino_t now = file_inode(cut / "pass.sbck");
    if (now != 0 && now != seen) {
      seen = now;
      ++checkpoints;
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  ASSERT_EQ(checkpoints, 5) << "the run ended before its fifth checkpoint";
  ::kill(pid, SIGKILL);
  ASSERT_EQ(wait_for(pid), -SIGKILL);
  ASSERT_EQ(wait_for(spawn({exe, "run", scene, "--quiet", "--threads", "1", "--resume", "--out", cut.string()})), 0);
  EXPECT_EQ(slurp(cut / "force.csv"), csv);
  EXPECT_EQ(without_timing(nlohmann::json::parse(slurp(cut / "summary.json"))), without_timing(whole));
  fs::remove_all(root);
}
