#pragma once
// What a run will need, known before any work: particles, peak memory, disk and time, from
// the scene alone and figures measured on the development machine (docs/performance.md). A
// bed that cannot fit in the memory available is refused before anything is allocated.
#include <cstdint>
#include <string>
#include <vector>

#include "app/scene.hpp"

namespace soilbin {

struct ResourceEstimate {
  std::size_t particles = 0;
  bool bed_cached = false;
  double memory_bytes = 0, memory_available = 0;  // peak resident; MemAvailable (0: unknown)
  double disk_bytes = 0, disk_free = 0;           // outputs and checkpoints; free space where they go
  int snapshots = 0, vtk_frames = 0;
  double dt = 0;                                  // the pass's (or the bed's) time step, s
  std::uint64_t bed_steps = 0, pass_steps = 0;    // the bed's typical build (0 when cached)
  double seconds = 0;                             // wall time on `threads` threads
  int threads = 1;
};

// `with_pass`: a tool's pass after the bed (soilbin run); else the bed only (soilbin bed).
// `out_dir`: where the outputs go (its free space is checked).
ResourceEstimate estimate_resources(const Scene& scene, bool with_pass, int threads, const std::string& out_dir);

// Throws, naming the numbers and what would make it fit, when the memory needed exceeds what
// the machine has available.
void refuse_what_cannot_fit(const Scene& scene, const ResourceEstimate& estimate);

// The estimate as text lines, and as JSON.
std::string describe_estimate(const Scene& scene, const ResourceEstimate& estimate);
std::string estimate_json(const ResourceEstimate& estimate);

// One case of a study or sweep, for the estimate of the whole (`--dry-run`).
struct PlannedCase {
  int index = 0;
  std::string what;  // as --list names it
  Scene scene;
  std::string dir;
  bool finished = false;
};

// What the cases not finished will need together: each case's pass (and its bed, counted once
// for the cases that share a bed not yet cached), the peak memory, the disk and the time, as
// text or JSON.
std::string describe_plan(const std::string& title, const std::vector<PlannedCase>& cases, int threads, bool json);

// Before a study or sweep starts: a warning on stderr when the cases left would need more disk
// than their output folder has free.
void warn_if_disk_is_short(const std::vector<PlannedCase>& cases, int threads);

}  // namespace soilbin
