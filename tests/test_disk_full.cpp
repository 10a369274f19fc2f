// A pass whose output cannot be written (a full disk, here a file-size limit set on the child
// with setrlimit; SIGXFSZ ignored, so the write fails with EFBIG instead of killing it) stops
// with a message naming the file and saying to free space and --resume; it leaves no partial
// file, keeps a fresh checkpoint where one fits (else the last good one), and the resumed run
// writes what had failed and gives the same force.csv, summary and figure as a pass that never
// ran out of room.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using namespace soilbin::testing;

namespace {

// `soilbin <args>` with files limited to `limit` bytes (0: no limit); its stderr into `err`.
int run_limited(const std::vector<std::string>& args, rlim_t limit, const fs::path& err) {
  return wait_for(spawn(args, limit, err.string()));
}

std::vector<std::string> half_written(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp") != std::string::npos) found.push_back(e.path().filename().string());
  return found;
}

}  // namespace

TEST(DiskFull, APassThatRunsOutOfRoomResumesToTheSameBytes) {
  const fs::path root = fs::temp_directory_path() / "soilbin_disk_full";
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path scene = root / "scene.toml";
  // The snapshot's force image at 3000 x 2000 px (about 1 MB) is the largest file the pass
  // writes; its checkpoints (under 0.5 MB) fit beneath the limit.
  std::ofstream(scene) << "[bin]\nlength = 0.30\nwidth = 0.20\n"
                       << "[bed]\nheight = 0.10\nporosity = 0.40\nseed = 5\n"
                       << "[bed.making]\nexpand_steps = 1000\nsettle_ratio = 1e-3\n"
                       << "[tool]\nkind = \"T2\"\ndepth = 0.05\n"
                       << "[run]\nvtk_every = 0\ncheckpoint_every = 200\ncheckpoint_minutes = 0\n"
                       << "[figures]\nimages = [\"side:force\"]\nsize = [3000, 2000]\n"
                       << "[cache]\ndir = \"" << (root / "cache").string() << "\"\n";
  const std::string exe = SOILBIN_EXE;
  const fs::path err = root / "stderr.txt";
  auto run = [&](const fs::path& out, rlim_t limit, bool resume) {
    std::vector<std::string> args{exe, "run", scene.string(), "--quiet", "--threads", "1", "--out", out.string()};
    if (resume) args.push_back("--resume");
    return run_limited(args, limit, err);
  };
  ASSERT_EQ(run_limited({exe, "bed", scene.string(), "--quiet", "--out", (root / "bed").string()}, 0, err), 0) << slurp(err);
  const fs::path whole = root / "whole", cut = root / "cut";
  ASSERT_EQ(run(whole, 0, false), 0) << slurp(err);
  const fs::path image = whole / "force_side_tip0150.png";
  ASSERT_TRUE(fs::exists(image));
  const rlim_t limit = 700000;
  ASSERT_GT(fs::file_size(image), limit) << "the figure must be the file that does not fit";

  // Out of room at the snapshot, half-way: a fresh checkpoint of that step, nothing half-written.
  EXPECT_NE(run(cut, limit, false), 0);
  const std::string message = slurp(err);
  EXPECT_NE(message.find("cannot write " + (cut / "force_side_tip0150.png").string()), std::string::npos) << message;
  EXPECT_NE(message.find("a checkpoint of this step is in"), std::string::npos) << message;
  EXPECT_NE(message.find("Free space in " + cut.string()), std::string::npos) << message;
  EXPECT_NE(message.find("--resume"), std::string::npos) << message;
  EXPECT_TRUE(half_written(cut).empty()) << half_written(cut).front();
  ASSERT_TRUE(fs::exists(cut / "pass.sbck"));
  EXPECT_FALSE(fs::exists(cut / "summary.json"));
  const std::string fresh = slurp(cut / "pass.sbck");

  // Resumed with even less room: not even a checkpoint fits; the last good one is kept as it was.
  EXPECT_NE(run(cut, 300000, true), 0);
  const std::string second = slurp(err);
  EXPECT_NE(second.find("the last good one, of step"), std::string::npos) << second;
  EXPECT_NE(second.find("--resume"), std::string::npos) << second;
  EXPECT_TRUE(half_written(cut).empty()) << half_written(cut).front();
  EXPECT_EQ(slurp(cut / "pass.sbck"), fresh);

  // With room again: the failed figure written, the pass finished, to the same bytes.
  ASSERT_EQ(run(cut, 0, true), 0) << slurp(err);
  EXPECT_EQ(slurp(cut / "force.csv"), slurp(whole / "force.csv"));
  EXPECT_EQ(without_timing(nlohmann::json::parse(slurp(cut / "summary.json"))),
            without_timing(nlohmann::json::parse(slurp(whole / "summary.json"))));
  EXPECT_TRUE(slurp(cut / "force_side_tip0150.png") == slurp(image)) << "the figure drawn on resuming differs";
  EXPECT_FALSE(fs::exists(cut / "pass.sbck"));
  fs::remove_all(root);
}
