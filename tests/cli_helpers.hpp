#pragma once
// Helpers for the tests that run the soilbin command itself: a file's bytes, and a run of
// the executable with its exit code.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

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

}  // namespace soilbin::testing
