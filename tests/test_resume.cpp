// A run killed with SIGKILL at five random steps and resumed each time gives the same
// force.csv and VTK series, byte for byte, and the same summary.json apart from its timing fields, as an
// uninterrupted run; the killed runs' half-written files are cleared on resuming.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>
#include <vector>

#include "tests/cli_helpers.hpp"

namespace fs = std::filesystem;
using namespace soilbin::testing;


TEST(Resume, KilledRunResumesToTheSameBytes) {
  const fs::path root = fs::temp_directory_path() / "soilbin_resume";
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path scene = root / "scene.toml";
  std::ofstream(scene) << "[bin]\nlength = 0.40\nwidth = 0.20\n"
                       << "[bed]\nheight = 0.10\nporosity = 0.40\nseed = 5\n"
                       << "[bed.making]\nexpand_steps = 1000\nsettle_ratio = 1e-3\n"
                       << "[tool]\nkind = \"T2\"\ndepth = 0.05\n"
                       << "[run]\nvtk_every = 0.1\ncheckpoint_every = 300\ncheckpoint_minutes = 0\n"
                       << "[cache]\ndir = \"" << (root / "cache").string() << "\"\n";
  const std::string exe = SOILBIN_EXE;
  // The bed first, so that both runs start from the cache.
  ASSERT_EQ(wait_for(spawn({exe, "bed", scene.string(), "--quiet", "--out", (root / "bed").string()})), 0);
  ASSERT_EQ(wait_for(spawn({exe, "run", scene.string(), "--quiet", "--threads", "1", "--out", (root / "whole").string()})), 0);

  // Killed five times, each at a random moment after the run's latest checkpoint (so at a
  // random step between two), and resumed each time, on one thread or two.
  const fs::path cut = root / "cut";
  std::mt19937 rng(20261217);
  for (int kill = 0; kill < 5; ++kill) {
    const ino_t before = file_inode(cut / "pass.sbck");
    std::vector<std::string> args{exe, "run", scene.string(), "--quiet", "--threads", kill % 2 ? "2" : "1", "--out", cut.string()};
    if (kill > 0) args.push_back("--resume");
    const pid_t pid = spawn(args);
    bool killed = false;
    for (int k = 0; k < 60000 && !killed; ++k) {
      const ino_t now = file_inode(cut / "pass.sbck");
      if (now != 0 && now != before) {  // (each checkpoint is a new file renamed into place)
        std::this_thread::sleep_for(std::chrono::milliseconds(std::uniform_int_distribution<int>(0, 60)(rng)));
        killed = ::kill(pid, SIGKILL) == 0;
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }
    const int status = wait_for(pid);
    ASSERT_TRUE(killed) << "kill " << kill;
    ASSERT_EQ(status, -SIGKILL) << "the run ended before kill " << kill << " could land";
    ASSERT_TRUE(fs::exists(cut / "pass.sbck"));
  }
  ASSERT_EQ(wait_for(spawn({exe, "run", scene.string(), "--quiet", "--threads", "2", "--resume", "--out", cut.string()})), 0);
  for (const auto& e : fs::directory_iterator(cut))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "a killed write left " << e.path();

  const std::string whole_csv = slurp(root / "whole" / "force.csv");
  EXPECT_GT(whole_csv.size(), 1000u);
  EXPECT_EQ(slurp(cut / "force.csv"), whole_csv);
  EXPECT_EQ(without_timing(nlohmann::json::parse(slurp(cut / "summary.json"))),
            without_timing(nlohmann::json::parse(slurp(root / "whole" / "summary.json"))));
  EXPECT_FALSE(fs::exists(cut / "pass.sbck")) << "a finished run removes its checkpoint";
  // The VTK frames and their .pvd series too, frames rewritten after a kill included.
  std::size_t frames = 0;
  for (const auto& e : fs::directory_iterator(root / "whole"))
    if (e.path().extension() == ".vtp" || e.path().extension() == ".pvd") {
      ++frames;
      EXPECT_EQ(slurp(cut / e.path().filename()), slurp(e.path())) << e.path().filename();
    }
  EXPECT_GE(frames, 8u);
  // Nothing left to resume now.
  EXPECT_NE(wait_for(spawn({exe, "run", scene.string(), "--quiet", "--resume", "--out", cut.string()})), 0);
  // The pass left a snapshot at mid-bin; `soilbin render` draws it in every view.
  fs::path snapshot;
  for (const auto& e : fs::directory_iterator(cut))
    if (e.path().extension() == ".sbsn") snapshot = e.path();
  ASSERT_FALSE(snapshot.empty()) << "no snapshot in " << cut;
  for (const std::string view : {"side", "front", "3d"}) {
    const fs::path png = root / ("render_" + view + ".png");
    EXPECT_EQ(wait_for(spawn({exe, "render", snapshot.string(), "--view", view, "--field", "force", "--size", "800x450",
                              "--out", png.string()})), 0) << view;
    EXPECT_GT(fs::exists(png) ? fs::file_size(png) : 0u, 10000u) << view;
  }
  // A damaged snapshot is refused (and nothing is drawn).
  std::ofstream(root / "bad.sbsn") << "not a snapshot";
  EXPECT_NE(wait_for(spawn({exe, "render", (root / "bad.sbsn").string(), "--out", (root / "bad.png").string()})), 0);
  EXPECT_FALSE(fs::exists(root / "bad.png"));
  // A second run into a finished run's folder is refused, and leaves it as it was.
  const std::string cut_summary = slurp(cut / "summary.json");
  EXPECT_NE(wait_for(spawn({exe, "run", scene.string(), "--quiet", "--out", cut.string()})), 0);
  EXPECT_EQ(slurp(cut / "force.csv"), whole_csv);
  EXPECT_EQ(slurp(cut / "summary.json"), cut_summary);
  if (!HasFailure()) fs::remove_all(root);
}
