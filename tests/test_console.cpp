// The console says what the tables say: the progress line of a pass names as its draft the
// stable-window mean that summary.json and the reports give, and the sample of the moment only
// under its own label.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;

TEST(Console, ThePassLineGivesTheWindowMeanAsTheDraft) {
  const fs::path root = fs::temp_directory_path() / "soilbin_console";
  fs::remove_all(root);
  fs::create_directories(root);
  soilbin::testing::write_tiny_scene(root / "tiny.toml", root / "cache");
  const std::string log = (root / "stderr.txt").string();
  ASSERT_EQ(soilbin::testing::wait_for(soilbin::testing::spawn(
                {SOILBIN_EXE, "run", (root / "tiny.toml").string(), "--threads", "1", "--out", (root / "pass").string()}, 0, log)),
            0) << soilbin::testing::slurp(log);
  const std::string text = soilbin::testing::slurp(log);
  const std::size_t last = text.rfind("pass: done");
  ASSERT_NE(last, std::string::npos) << text;
  const std::string line = text.substr(last, text.find('\n', last) - last);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(line, m, std::regex("draft (-?[0-9]+) N \\(mean over ([0-9.]+)\\.\\.([0-9.]+) m\\), last sample (-?[0-9]+) N")))
      << line;
  const nlohmann::json summary = nlohmann::json::parse(soilbin::testing::slurp(root / "pass" / "summary.json"));
  const double mean = summary.at("draft_mean");
  EXPECT_EQ(std::stod(m[1].str()), std::round(mean)) << line;
  EXPECT_NEAR(std::stod(m[2].str()), summary.at("stable_window")[0].get<double>(), 0.005) << line;
  EXPECT_NEAR(std::stod(m[3].str()), summary.at("stable_window")[1].get<double>(), 0.005) << line;
  // The last sample is force.csv's last row, not the mean (they differ on any real pass).
  const std::string csv = soilbin::testing::slurp(root / "pass" / "force.csv");
  const std::size_t row = csv.rfind('\n', csv.size() - 2) + 1;
  const double fx = std::stod(csv.substr(csv.find(',', csv.find(',', row) + 1) + 1));
  EXPECT_EQ(std::stod(m[4].str()), std::round(-fx)) << line;
  EXPECT_NE(std::round(-fx), std::round(mean)) << "the last sample is the mean: the test cannot tell them apart";
  fs::remove_all(root);
}
