#include "app/output_folder.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace soilbin {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMarker = ".soilbin-output";

void mark(const fs::path& dir) {
  if (fs::exists(dir / kMarker)) return;
  std::ofstream(dir / kMarker) << "This folder was written by soilbin; `--overwrite` may empty it.\n";
}

// A file a killed run was writing when it died: `<name>.tmp<pid>` (every output is written
// to such a file and renamed into place).
bool unfinished_write(const std::string& name) {
  const std::size_t at = name.rfind(".tmp");
  if (at == std::string::npos || at + 4 == name.size()) return false;
  return name.find_first_not_of("0123456789", at + 4) == std::string::npos;
}

}  // namespace

void claim_output_folder(const std::string& dir_name, FolderPolicy policy) {
  const fs::path dir(dir_name);
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw std::runtime_error(dir_name + ": exists and is not a folder; choose another --out");
  std::size_t entries = 0;
  std::string example;
  if (fs::exists(dir))
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().filename() == kMarker) continue;
      if (example.empty()) example = e.path().filename().string();
      ++entries;
    }
  if (entries > 0) {
    const bool ours = fs::exists(dir / kMarker);
    switch (policy) {
      case FolderPolicy::resume: {  // (a killed run's half-written files go)
        std::vector<fs::path> unfinished;
        for (const auto& e : fs::directory_iterator(dir))
          if (unfinished_write(e.path().filename().string())) unfinished.push_back(e.path());
        for (const fs::path& f : unfinished) fs::remove(f);
        break;
      }
      case FolderPolicy::prepared:
        break;
      case FolderPolicy::overwrite:
        if (!ours)
          throw std::runtime_error(dir_name + ": holds " + std::to_string(entries) + " entries (e.g. '" + example +
                                   "') that soilbin did not write; it will not empty it even with --overwrite: "
                                   "choose another --out");
        for (const auto& e : fs::directory_iterator(dir)) fs::remove_all(e.path());
        break;
      case FolderPolicy::refuse:
        throw std::runtime_error(dir_name + ": holds an earlier run's results (" + std::to_string(entries) +
                                 " entries, e.g. '" + example +
                                 "'); nothing was changed. Pass --overwrite to replace them, --resume to continue a "
                                 "killed run, or --out to write elsewhere");
    }
  }
  fs::create_directories(dir);
  mark(dir);
}

}  // namespace soilbin
