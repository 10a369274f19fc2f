#pragma once
// Helpers for the tests that run the soilbin command itself: a file's bytes, and a run of
// the executable with its exit code.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace soilbin::testing {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// `soilbin <args>`, its output discarded; the exit code (-1 if it did not exit).
inline int run_soilbin(const std::string& args) {
  const int status = std::system((std::string(SOILBIN_EXE) + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Starts `args` (args[0] the executable) in a child process, its stdout discarded and its
// stderr written to `stderr_path` (discarded when empty); with `file_limit` > 0 its files are
// limited to that many bytes (setrlimit RLIMIT_FSIZE, SIGXFSZ ignored: a write past the limit
// fails with EFBIG, as on a full disk).
inline pid_t spawn(const std::vector<std::string>& args, rlim_t file_limit = 0, const std::string& stderr_path = "") {
  const pid_t pid = fork();
  if (pid == 0) {
    if (file_limit > 0) {
      const rlimit lim{file_limit, file_limit};
      setrlimit(RLIMIT_FSIZE, &lim);
      signal(SIGXFSZ, SIG_IGN);
    }
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    dup2(::open("/dev/null", O_WRONLY), 1);
    dup2(stderr_path.empty() ? ::open("/dev/null", O_WRONLY) : ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// A file's inode (0: no such file): a checkpoint is a new file renamed into place, so a new
// inode is a new checkpoint.
inline ino_t file_inode(const std::filesystem::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 ? st.st_ino : 0;
}

// The child's exit code, or minus the signal that ended it.
inline int wait_for(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

// A pass's summary.json without what depends on the clock and the process (for comparing a
// resumed pass with an uninterrupted one). The state checks stay: a resumed pass must have seen
// the lowest stability limit, the fastest particle and the step above the limit the whole one saw.
inline nlohmann::json without_timing(nlohmann::json j) {
  for (const char* key : {"wall_seconds", "bed_cached", "threads", "seconds_by_stage", "seconds_in_list_builds"})
    j.erase(key);
  return j;
}

// A bed of a few hundred spheres and a short T2 pass (seconds a pass), its bed cached in
// `cache_dir`; VTK frames every `vtk_every` m of travel (0: none).
inline void write_tiny_scene(const std::filesystem::path& file, const std::filesystem::path& cache_dir,
                             const std::string& vtk_every = "0") {
  std::ofstream(file) << "[bin]\nlength = 0.30\nwidth = 0.20\n"
                      << "[bed]\nheight = 0.10\nporosity = 0.40\nseed = 5\n"
                      << "[bed.making]\nexpand_steps = 1000\nsettle_ratio = 1e-3\n"
                      << "[tool]\nkind = \"T2\"\ndepth = 0.05\nfriction = 0.5\n"
                      << "[run]\nvtk_every = " << vtk_every << "\n[figures]\nimages = []\n"
                      << "[cache]\ndir = \"" << cache_dir.string() << "\"\n";
}

// A scene in `root` whose bed is read from `bed_file` (beside it), in a 0.30 x 0.20 m bin,
// 0.10 m high, its cache in root/cache: for the tests of bad bed files.
inline void write_bed_reading_scene(const std::filesystem::path& root, const std::string& bed_file) {
  std::ofstream(root / "scene.toml") << "[bin]\nlength = 0.30\nwidth = 0.20\n[bed]\nheight = 0.10\nfrom = \"" << bed_file
                                     << "\"\n[cache]\ndir = \"" << (root / "cache").string() << "\"\n";
}

// `soilbin bed` on that scene with `text` as the bed file: its exit code, its stderr in `log`.
inline int bed_from_text(const std::filesystem::path& root, const std::string& bed_file, const std::string& text,
                         const std::string& log) {
  std::ofstream(root / bed_file) << text;
  return wait_for(spawn({SOILBIN_EXE, "bed", (root / "scene.toml").string(), "--quiet", "--out", (root / "bed").string()}, 0, log));
}

}  // namespace soilbin::testing
