#pragma once
// The readers under fuzzing take file names, as users give them: each input is written to a
// private file first. An error of ours (SceneError, GeometryError) is the expected answer to
// a bad input; anything else escaping, a crash or a sanitizer report is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace soilbin_fuzz {

inline std::string input_file(const std::uint8_t* data, std::size_t size, const char* extension) {
  static const std::string path = "/tmp/soilbin_fuzz_" + std::to_string(::getpid()) + extension;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size > 0) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

}  // namespace soilbin_fuzz
