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

}  // namespace soilbin::testing
