#pragma once
// The readers under fuzzing take file names, as users give them: each input is written to a
// private file first. An error of ours (SceneError, GeometryError) is the expected answer to
// a bad input; anything else escaping, a crash or a sanitizer report is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace soilbin_fuzz {

// The one file a fuzzing process writes each input to; removed when the process ends.
struct InputPath {
  std::string path;
  ~InputPath() { std::remove(path.c_str()); }
};

inline std::string input_file(const std::uint8_t* data, std::size_t size, const char* extension) {
  static const InputPath input{"/tmp/soilbin_fuzz_" + std::to_string(::getpid()) + extension};
  const std::string& path = input.path;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size > 0) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

}  // namespace soilbin_fuzz
