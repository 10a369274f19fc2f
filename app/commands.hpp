#pragma once
// The soilbin subcommands; each returns the process exit code.
#include <string>

namespace soilbin {

struct BedOptions {
  std::string scene;
  std::string out;       // folder for summary.json (default output/<scene name>)
  int threads = 0;       // 0: scene or OpenMP default
  bool json = false;     // print summary.json on stdout
  bool rebuild = false;  // ignore the cache
  bool quiet = false;
};

int run_bed_command(const BedOptions& options);

}  // namespace soilbin
