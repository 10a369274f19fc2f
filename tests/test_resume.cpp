// A run killed with SIGKILL mid-pass and resumed gives the same force.csv, byte for byte,
// and the same summary.json apart from its timing fields, as an uninterrupted run.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <thread>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

nlohmann::json without_timing(nlohmann::json j) {
  j.erase("wall_seconds");
  j.erase("bed_cached");
  j.erase("threads");
  j.erase("seconds_by_stage");        // this process's share of the run, by the clock
  j.erase("seconds_in_list_builds");
  return j;
}

}  // namespace

TEST(Resume, KilledRunResumesToTheSameBytes) {
  const fs::path root = fs::temp_directory_path() / "soilbin_resume";
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path scene = root / "scene.toml";
  std::ofstream(scene) << "[bin]\nlength = 0.40\nwidth = 0.20\n"
                       << "[bed]\nheight = 0.10\nporosity = 0.40\nseed = 5\n"
                       << "[bed.making]\nexpand_steps = 1000\nsettle_ratio = 1e-3\n"
                       << "[tool]\nkind = \"T2\"\ndepth = 0.05\n"
                       << "[run]\nvtk_every = 0\ncheckpoint_every = 500\ncheckpoint_minutes = 0\n"
                       << "[cache]\ndir = \"" << (root / "cache").string() << "\"\n";
  const std::string exe = SOILBIN_EXE;
  // The bed first, so that both runs start from the cache.
  ASSERT_EQ(wait_for(spawn({exe, "bed", scene.string(), "--quiet", "--out", (root / "bed").string()})), 0);
  ASSERT_EQ(wait_for(spawn({exe, "run", scene.string(), "--quiet", "--threads", "1", "--out", (root / "whole").string()})), 0);

  const fs::path cut = root / "cut";
  const pid_t pid = spawn({exe, "run", scene.string(), "--quiet", "--threads", "1", "--out", cut.string()});
  // Kill it once a checkpoint exists (but before the end, when the checkpoint is removed).
  bool killed = false;
  for (int k = 0; k < 20000 && !killed; ++k) {
    if (fs::exists(cut / "pass.sbck")) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      killed = ::kill(pid, SIGKILL) == 0;
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  const int status = wait_for(pid);
  ASSERT_TRUE(killed);
  ASSERT_EQ(status, -SIGKILL) << "the run ended before it could be killed";
  ASSERT_TRUE(fs::exists(cut / "pass.sbck"));
  ASSERT_EQ(wait_for(spawn({exe, "run", scene.string(), "--quiet", "--threads", "2", "--resume", "--out", cut.string()})), 0);

  const std::string whole_csv = slurp(root / "whole" / "force.csv");
  EXPECT_GT(whole_csv.size(), 1000u);
  EXPECT_EQ(slurp(cut / "force.csv"), whole_csv);
  EXPECT_EQ(without_timing(nlohmann::json::parse(slurp(cut / "summary.json"))),
            without_timing(nlohmann::json::parse(slurp(root / "whole" / "summary.json"))));
  EXPECT_FALSE(fs::exists(cut / "pass.sbck")) << "a finished run removes its checkpoint";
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
  fs::remove_all(root);
}
