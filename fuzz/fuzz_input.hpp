#pragma once
// The readers under fuzzing take file names, as users give them: each input is written to a
// private file first. An error of ours (SceneError, GeometryError) is the expected answer to
// a bad input; anything else escaping, a crash or a sanitizer report is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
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

// With SOILBIN_FUZZ_VERBOSE set, what became of an input (for whoever writes a seed corpus).
inline void tell(const char* what, const char* detail = "") {
  if (std::getenv("SOILBIN_FUZZ_VERBOSE")) std::fprintf(stderr, "  %s %s\n", what, detail);
}

// A private folder for targets that write several files (removed when the process ends).
struct InputFolder {
  std::string path;
  explicit InputFolder(std::string p) : path(std::move(p)) { std::filesystem::create_directories(path); }
  ~InputFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

inline const std::string& input_folder() {
  static const InputFolder folder{"/tmp/soilbin_fuzz_" + std::to_string(::getpid()) + "_files"};
  return folder.path;
}

inline void write(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (!text.empty()) std::fwrite(text.data(), 1, text.size(), f);
  std::fclose(f);
}

// The file with `text` if `present`, else no such file.
inline void write_or_remove(const std::string& path, const std::string& text, bool present) {
  if (present) write(path, text);
  else std::remove(path.c_str());
}

// The input as scenes/quick/input.toml in a private copy of the repository's `scenes` folder
// (its quick and paper scenes), so that the scenes a study or sweep names relative to itself exist.
inline std::string input_in_scenes(const std::uint8_t* data, std::size_t size, const char* scenes) {
  static const std::string root = [&] {
    const std::string& dir = input_folder();
    for (const char* sub : {"quick", "paper"})
      std::filesystem::copy(std::string(scenes) + "/" + sub, dir + "/" + sub, std::filesystem::copy_options::recursive);
    return dir;
  }();
  const std::string path = root + "/quick/input.toml";
  write(path, std::string(reinterpret_cast<const char*>(data), size));
  return path;
}

}  // namespace soilbin_fuzz
