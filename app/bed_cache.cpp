#include "app/bed_cache.hpp"

#include "app/resources.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "app/bed_import.hpp"
#include "app/progress.hpp"
#include "core/atomic_file.hpp"
#include "core/hash.hpp"
#include "sim/checkpoint.hpp"
#include "sim/measure.hpp"
#include "sim/timestep.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

Model bed_model(const Model& model) {
  Model m = model;
  m.tools.clear();  // the bed does not depend on the tool that will cross it
  // Nor on how the pass takes its dashpots: beds are made at their own step (bed.dt_factor)
  // with the lagged ones, so that passes of either scheme start from the same cached bed.
  m.damping.implicit_dashpots = false;
  return m;
}

// What keys the cached bed: all that made it, and a read bed's file contents.
std::string bed_key_text(const Scene& scene, const Model& bed_model) {
  std::string text = bed_cache_text(scene.bed, bed_model);
  if (!scene.bed_from.empty())
    text += "from=" + hex64(fnv1a(bed_file_contents(scene.bed_from))) + "\nfrom_trim=" +
            std::to_string(static_cast<int>(scene.bed_from_trim)) + "\n";
  return text;
}

}  // namespace

std::string bed_cache_file(const Scene& scene) {
  const std::uint64_t key = fnv1a(bed_key_text(scene, bed_model(scene.model)));
  return (fs::path(scene.cache_dir) / ("bed-" + hex64(key) + ".sbck")).string();
}

TimeStepLimits smallest_particle_limits(const Scene& s) {
  Model m = s.model;
  m.walls.clear();
  m.tools.clear();
  Data d;
  const double r = 0.5 * s.bed.diameter * (1.0 - s.bed.diameter_spread);
  d.particles.add(Vec3::Zero(), r, s.bed.material.density, s.bed.material.kn, s.bed.material.ks, 0.0);
  return time_step_limits(m, d);
}

void check_requested_time_step(const Scene& s) {
  if (s.dt_requested <= 0.0) return;
  // An upper bound of the stable step before anything is built: the six-contact floor of
  // the smallest particle.
  const double limit = smallest_particle_limits(s).stable;
  if (s.dt_requested > limit)
    throw std::invalid_argument(s.file + ": [solver] dt = " + std::to_string(s.dt_requested) +
                                " s is above the stability limit " + std::to_string(limit) +
                                " s; lower it or leave dt unset");
}

ObtainedBed obtain_bed(const Scene& scene, const Model& model, bool rebuild, bool quiet) {
  // Before anything is allocated: a bed that cannot fit is refused with the numbers.
  refuse_what_cannot_fit(scene, estimate_resources(scene, false, 1, scene.cache_dir));
  ObtainedBed bed;
  Model m = bed_model(model);
  const std::string key_text = bed_key_text(scene, m);
  const std::uint64_t key = fnv1a(key_text);
  fs::create_directories(scene.cache_dir);
  bed.cache_file = bed_cache_file(scene);
  if (!rebuild && fs::exists(bed.cache_file)) {
    bed.data = load_checkpoint(bed.cache_file, key);
    update_neighbors(m, bed.data);
    bed.report = describe_bed(scene.bed, m, bed.data);
    bed.cached = true;
    return bed;
  }
  if (!scene.bed_from.empty()) {
    // Read, checked and cached; then taken from the cache like any cached bed, so that a pass
    // starts from the same state whether the file was read just now or before.
    save_checkpoint(bed.cache_file, import_bed(scene.bed_from, scene.bed, m, scene.bed_from_trim), key);
    write_file_atomically(bed.cache_file.substr(0, bed.cache_file.size() - 5) + ".txt", key_text);
    bed.data = load_checkpoint(bed.cache_file, key);
    update_neighbors(m, bed.data);
    bed.report = describe_bed(scene.bed, m, bed.data);
    return bed;
  }
  Progress progress(quiet);
  bed.report = build_bed(scene.bed, m, bed.data,
                         [&](const std::string& phase, std::uint64_t step, std::uint64_t budget, double ratio,
                             bool finished) {
                           char extra[64];
                           std::snprintf(extra, sizeof extra, "ratio %.2e", ratio);
                           progress.update(phase, step, budget, extra, phase != "expand", finished);
                         });
  progress.done();
  save_checkpoint(bed.cache_file, bed.data, key);
  write_file_atomically(bed.cache_file.substr(0, bed.cache_file.size() - 5) + ".txt", key_text);
  return bed;
}

}  // namespace soilbin
