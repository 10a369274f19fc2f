#include "app/resources.hpp"

#include "app/bed_file.hpp"

#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "app/bed_cache.hpp"
#include "app/scene_tool.hpp"
#include "core/constants.hpp"
#include "sim/timestep.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

// Measured on the development machine (AMD EPYC VM, 2026-12-16; docs/performance.md): the
// paper's pass peaks at 693 MB with 136 500 spheres, the quick one at 75 MB with 8 800; a
// checkpoint holds 624 bytes a sphere (bonds included), a snapshot 120, a VTK frame 68; a
// pass steps 5.4 M particle-steps/s on 2 threads and about 3.0 M on one.
constexpr double kBytesPerParticle = 5000.0;
constexpr double kBaseBytes = 80e6;
constexpr double kCheckpointBytesPerParticle = 640.0;
constexpr double kSnapshotBytesPerParticle = 125.0;
constexpr double kVtkBytesPerParticle = 90.0;  // a .vtp frame: 88 bytes of arrays, 70 as legacy .vtk
constexpr double kParticleStepsPerSecondOneThread = 3.0e6;
constexpr double kThreadScaling = 0.86;  // rate ~ threads^0.86 (1.8x on 2 threads)
// A settled bed's contacts and bonds make its step this fraction of the six-contact floor of one
// particle (the paper bed 0.70, the quick one 0.76).
constexpr double kSettledBedStepRatio = 0.72;
// A bed's build: the radius expansion, then settling that takes about the same simulated time
// whatever the stiffness: 0.29 s on the paper bed (2 300 + 1 200 steps of 8.28e-5 s at 1.1e4
// N/m); at 1e5 and 1.4e5 N/m the beds took 12 700 and 16 500 steps, 1.2 and 1.3 times this.
constexpr double kTypicalSettleSeconds = 0.29;

double memory_available() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024.0;
  return 0.0;
}

double disk_free(const std::string& dir) {
  fs::path p = fs::absolute(dir.empty() ? "." : dir);
  while (!p.empty() && !fs::exists(p)) p = p.parent_path();
  std::error_code ec;
  const fs::space_info s = fs::space(p.empty() ? fs::path(".") : p, ec);
  return ec ? 0.0 : static_cast<double>(s.available);
}

std::string gb(double bytes) {
  char b[32];
  std::snprintf(b, sizeof b, bytes >= 1e9 ? "%.1f GB" : "%.0f MB", bytes >= 1e9 ? bytes / 1e9 : bytes / 1e6);
  return b;
}

// dt from one particle of the scene's soil with the six-contact floor, scaled to a settled bed.
double time_step(const Scene& s, double factor) {
  if (s.dt_requested > 0) return s.dt_requested;
  return factor * kSettledBedStepRatio * smallest_particle_limits(s).estimate;
}

}  // namespace

ResourceEstimate estimate_resources(const Scene& s, bool with_pass, int threads, const std::string& out_dir) {
  ResourceEstimate e;
  e.threads = threads > 0 ? threads : omp_get_max_threads();
  const double sphere = kPi / 6.0 * std::pow(s.bed.diameter, 3.0);
  e.particles = s.bed.particles > 0
                    ? s.bed.particles
                    : static_cast<std::size_t>((1.0 - s.bed.porosity) * s.bed.bin.length * s.bed.bin.width * s.bed.height / sphere);
  if (!s.bed_from.empty()) {  // a bed read from a file: its rows, and no steps to make it
    if (!fs::exists(s.bed_from)) throw std::runtime_error(s.bed_from + ": no such bed file ([bed] from)");
    e.particles = count_bed_spheres(s.bed_from);
  }
  const double n = static_cast<double>(e.particles);
  e.bed_cached = fs::exists(bed_cache_file(s));
  e.memory_bytes = kBaseBytes + kBytesPerParticle * n;
  e.memory_available = memory_available();
  e.dt = time_step(s, s.bed.dt_factor);
  if (!e.bed_cached && s.bed_from.empty()) {
    const auto settle = static_cast<std::uint64_t>(std::ceil(kTypicalSettleSeconds / e.dt));
    e.bed_steps = s.bed.expand_steps + std::min<std::uint64_t>(settle, 2 * s.bed.max_settle_steps);
  }
  double disk = e.bed_cached ? 0.0 : kCheckpointBytesPerParticle * n;  // the cached bed
  double particle_steps = static_cast<double>(e.bed_steps) * n;
  if (with_pass && s.tool.present) {
    e.dt = time_step(s, s.run.dt_factor);
    const PreparedTool tool = prepare_tool(s);
    const double travel = s.run.end_at - tool.model.start.x();
    e.pass_steps = static_cast<std::uint64_t>(std::ceil(travel / s.tool.speed / e.dt));
    particle_steps += static_cast<double>(e.pass_steps) * n;
    e.snapshots = static_cast<int>(s.figures.snapshots.size());
    e.vtk_frames = s.run.vtk_every > 0 ? static_cast<int>(std::floor(travel / s.run.vtk_every)) + 1 : 0;
    disk += kCheckpointBytesPerParticle * n + e.snapshots * kSnapshotBytesPerParticle * n +
            e.vtk_frames * kVtkBytesPerParticle * n;
  }
  e.disk_bytes = disk;
  e.disk_free = disk_free(out_dir);
  e.seconds = particle_steps / (kParticleStepsPerSecondOneThread * std::pow(static_cast<double>(e.threads), kThreadScaling));
  return e;
}

void refuse_what_cannot_fit(const Scene& s, const ResourceEstimate& e) {
  if (e.memory_available <= 0 || e.memory_bytes <= e.memory_available) return;
  const double fits = (e.memory_available - kBaseBytes) / kBytesPerParticle;
  const double d_fit = s.bed.diameter * std::cbrt(static_cast<double>(e.particles) / std::max(fits, 1.0));
  std::ostringstream msg;
  msg << s.file << ": the bed of " << e.particles << " spheres would need about " << gb(e.memory_bytes)
      << " of memory and this machine has " << gb(e.memory_available) << " available; nothing was started. "
      << "It would fit with at most " << static_cast<long long>(std::max(fits, 0.0)) << " spheres: [particles] diameter "
      << d_fit << " m or more, a smaller [bin], or a smaller [bed] height or particle count";
  throw std::runtime_error(msg.str());
}

std::string describe_estimate(const Scene& s, const ResourceEstimate& e) {
  std::ostringstream o;
  char line[256];
  o << "estimate for " << s.file << " (before any work; from figures measured on an AMD EPYC VM, docs/performance.md)\n";
  std::snprintf(line, sizeof line, "  particles   %zu%s\n", e.particles, e.bed_cached ? " (the bed is cached)" : "");
  o << line;
  o << "  memory      " << gb(e.memory_bytes) << " at peak (available " << (e.memory_available > 0 ? gb(e.memory_available) : "unknown") << ")\n";
  o << "  disk        " << gb(e.disk_bytes) << " (" << (e.bed_cached ? "" : "the cached bed, ") << "a checkpoint, "
    << e.snapshots << (e.snapshots == 1 ? " snapshot, " : " snapshots, ") << e.vtk_frames << " VTK frames; free " << gb(e.disk_free) << ")\n";
  std::snprintf(line, sizeof line, "  time step   %.3g s; %llu steps to build the bed, %llu for the pass\n", e.dt,
                static_cast<unsigned long long>(e.bed_steps), static_cast<unsigned long long>(e.pass_steps));
  o << line;
  std::snprintf(line, sizeof line, "  time        about %.1f min on %d thread%s\n", e.seconds / 60.0, e.threads, e.threads == 1 ? "" : "s");
  o << line;
  if (e.memory_available > 0 && e.memory_bytes > e.memory_available) o << "  it does not fit in memory\n";
  if (e.disk_free > 0 && e.disk_bytes > e.disk_free) o << "  its outputs do not fit on the disk\n";
  return o.str();
}

std::string estimate_json(const ResourceEstimate& e) {
  nlohmann::ordered_json j;
  j["particles"] = e.particles;
  j["bed_cached"] = e.bed_cached;
  j["memory_bytes"] = e.memory_bytes;
  j["memory_available_bytes"] = e.memory_available;
  j["disk_bytes"] = e.disk_bytes;
  j["disk_free_bytes"] = e.disk_free;
  j["snapshots"] = e.snapshots;
  j["vtk_frames"] = e.vtk_frames;
  j["dt_s"] = e.dt;
  j["bed_steps"] = e.bed_steps;
  j["pass_steps"] = e.pass_steps;
  j["seconds"] = e.seconds;
  j["threads"] = e.threads;
  return j.dump(2) + "\n";
}

namespace {

struct CaseEstimate {
  const PlannedCase* planned;
  ResourceEstimate estimate;
  double bed_seconds;  // the bed's build when this case makes it (0: cached, or an earlier case's)
};

struct PlanEstimate {
  std::vector<CaseEstimate> cases;  // those not finished
  int beds_to_build = 0;
  double seconds = 0, disk = 0, memory = 0, memory_available = 0, disk_free = 0;
};

// Each case not finished, its pass and the bed it builds; a bed that several cases share and
// that is not cached is counted with the first of them.
PlanEstimate estimate_plan(const std::vector<PlannedCase>& cases, int threads) {
  PlanEstimate p;
  std::set<std::string> beds;
  for (const PlannedCase& c : cases) {
    if (c.finished) continue;
    ResourceEstimate e = estimate_resources(c.scene, true, threads, c.dir);
    double bed_seconds = 0;
    if (!e.bed_cached) {
      const ResourceEstimate bed = estimate_resources(c.scene, false, threads, c.dir);
      if (beds.insert(bed_cache_file(c.scene)).second) {
        bed_seconds = bed.seconds;
        ++p.beds_to_build;
      } else {  // built by an earlier case
        e.seconds -= bed.seconds;
        e.disk_bytes -= bed.disk_bytes;
      }
    }
    p.seconds += e.seconds;
    p.disk += e.disk_bytes;
    p.memory = std::max(p.memory, e.memory_bytes);
    p.memory_available = e.memory_available;
    p.disk_free = e.disk_free;
    p.cases.push_back({&c, e, bed_seconds});
  }
  return p;
}

}  // namespace

std::string describe_plan(const std::string& title, const std::vector<PlannedCase>& cases, int threads, bool json) {
  const PlanEstimate p = estimate_plan(cases, threads);
  const int to_run = static_cast<int>(p.cases.size());
  const int shown_threads = threads > 0 ? threads : omp_get_max_threads();
  if (json) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const CaseEstimate& c : p.cases)
      rows.push_back({{"case", c.planned->index}, {"what", c.planned->what}, {"particles", c.estimate.particles},
                      {"seconds", c.estimate.seconds}, {"bed_seconds", c.bed_seconds},
                      {"memory_bytes", c.estimate.memory_bytes}, {"disk_bytes", c.estimate.disk_bytes}});
    nlohmann::ordered_json j;
    j["title"] = title;
    j["cases"] = cases.size();
    j["to_run"] = to_run;
    j["beds_to_build"] = p.beds_to_build;
    j["seconds"] = p.seconds;
    j["peak_memory_bytes"] = p.memory;
    j["memory_available_bytes"] = p.memory_available;
    j["disk_bytes"] = p.disk;
    j["disk_free_bytes"] = p.disk_free;
    j["threads"] = shown_threads;
    j["by_case"] = rows;
    return j.dump(2) + "\n";
  }
  std::ostringstream o;
  char line[320];
  o << "estimate for " << title << " (before any work; from figures measured on an AMD EPYC VM, docs/performance.md)\n";
  o << "  " << cases.size() << " cases, " << to_run << " to run, " << p.beds_to_build << " bed"
    << (p.beds_to_build == 1 ? "" : "s") << " to build\n";
  if (to_run > 0) o << "  case  what                                             particles   minutes\n";
  for (const CaseEstimate& c : p.cases) {
    const std::string bed =
        c.bed_seconds > 0 ? "  (bed " + std::to_string(static_cast<int>(std::lround(c.bed_seconds / 60.0))) + " min)" : "";
    std::snprintf(line, sizeof line, "%6d  %-48s %9zu  %8.1f%s\n", c.planned->index, c.planned->what.c_str(),
                  c.estimate.particles, c.estimate.seconds / 60.0, bed.c_str());
    o << line;
  }
  o << "  memory      " << gb(p.memory) << " at peak, one case at a time (available "
    << (p.memory_available > 0 ? gb(p.memory_available) : "unknown") << ")\n";
  o << "  disk        " << gb(p.disk) << " (free " << gb(p.disk_free) << ")\n";
  std::snprintf(line, sizeof line, "  time        about %.1f h on %d thread%s\n", p.seconds / 3600.0, shown_threads,
                shown_threads == 1 ? "" : "s");
  o << line;
  if (p.memory_available > 0 && p.memory > p.memory_available) o << "  a case does not fit in memory\n";
  if (p.disk_free > 0 && p.disk > p.disk_free) o << "  the outputs do not fit on the disk\n";
  return o.str();
}

void warn_if_disk_is_short(const std::vector<PlannedCase>& cases, int threads) {
  const PlanEstimate p = estimate_plan(cases, threads);
  if (p.disk_free > 0 && p.disk > p.disk_free)
    std::fprintf(stderr, "soilbin: warning: the %zu cases left need about %s of disk and their folder has %s free "
                 "([run] vtk_every = 0 writes no VTK frames)\n", p.cases.size(), gb(p.disk).c_str(), gb(p.disk_free).c_str());
}

}  // namespace soilbin
