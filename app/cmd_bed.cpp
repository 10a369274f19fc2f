// `soilbin bed SCENE`: build (or reuse) the settled, bonded bed and summarise it.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/progress.hpp"
#include "app/scene.hpp"
#include "sim/bed_builder.hpp"
#include "sim/checkpoint.hpp"
#include "sim/hash.hpp"
#include "sim/measure.hpp"
#include "sim/timestep.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

// An upper bound of the stable step before anything is built (the six-contact floor
// of the smallest particle), so that an impossible dt is refused at once.
double loose_time_step_limit(const Scene& s) {
  Model m = s.model;
  m.walls.clear();
  Data d;
  const double r = 0.5 * s.bed.diameter * (1.0 - s.bed.diameter_spread);
  d.particles.add(Vec3::Zero(), r, s.bed.material.density, s.bed.material.kn, s.bed.material.ks, 0.0);
  return stable_time_step_limit(m, d);
}

}  // namespace

int run_bed_command(const BedOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Scene scene = load_scene(o.scene);
  const int threads = o.threads > 0 ? o.threads : scene.threads;
  if (threads > 0) omp_set_num_threads(threads);

  if (scene.dt_requested > 0.0) {
    const double limit = loose_time_step_limit(scene);
    if (scene.dt_requested > limit)
      throw std::invalid_argument(scene.file + ": [solver] dt = " + std::to_string(scene.dt_requested) +
                                  " s is above the stability limit " + std::to_string(limit) +
                                  " s; lower it or leave dt unset");
  }

  Model model = scene.model;
  const std::string key_text = bed_cache_text(scene.bed, model);
  const std::uint64_t key = fnv1a(key_text);
  fs::create_directories(scene.cache_dir);
  const std::string cache_file = (fs::path(scene.cache_dir) / ("bed-" + hex64(key) + ".sbck")).string();

  Data data;
  BedReport report;
  bool cached = false;
  if (!o.rebuild && fs::exists(cache_file)) {
    data = load_checkpoint(cache_file, key);
    update_neighbors(model, data);
    report = describe_bed(scene.bed, model, data);
    cached = true;
  } else {
    Progress progress(o.quiet);
    report = build_bed(scene.bed, model, data,
                       [&](const std::string& phase, std::uint64_t step, std::uint64_t budget, double ratio,
                           bool finished) {
                         char extra[64];
                         std::snprintf(extra, sizeof extra, "ratio %.2e", ratio);
                         progress.update(phase, step, budget, extra, phase != "expand", finished);
                       });
    progress.done();
    save_checkpoint(cache_file, data, key);
    write_file_atomically(cache_file.substr(0, cache_file.size() - 5) + ".txt", key_text);
  }
  choose_time_step(model, data, scene.bed.dt_factor, scene.dt_requested);
  const double wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::ordered_json j;
  j["scene"] = scene.file;
  j["particles"] = report.particles;
  j["porosity"] = report.porosity;
  j["solid_fraction"] = 1.0 - report.porosity;
  j["bulk_density"] = report.bulk_density;
  j["coordination_number"] = report.coordination;
  j["bonds"] = report.bonds;
  j["dt"] = model.dt;
  j["dt_limit"] = stable_time_step_limit(model, data);
  j["steps"] = report.steps;
  j["trimmed"] = report.trimmed;
  j["top_of_bed"] = report.top;
  if (!cached) {
    j["solve_ratio"] = report.final_ratio;
    j["converged"] = report.converged;
  }
  j["threads"] = omp_get_max_threads();
  j["wall_seconds"] = wall_seconds;
  j["cached"] = cached;
  j["cache_file"] = cache_file;

  const std::string out = o.out.empty() ? (fs::path("output") / fs::path(o.scene).parent_path().filename()).string() +
                                              "-" + fs::path(o.scene).stem().string()
                                        : o.out;
  fs::create_directories(out);
  write_file_atomically((fs::path(out) / "summary.json").string(), j.dump(2) + "\n");
  if (o.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("bed %s: %zu particles, porosity %.4f (bulk density %.0f kg/m3), coordination %.2f, %zu bonds\n",
                cached ? "(cached)" : "built", report.particles, report.porosity, report.bulk_density,
                report.coordination, report.bonds);
    std::printf("dt %.4g s, %llu steps to build, %.1f s wall, summary in %s/summary.json\n", model.dt,
                static_cast<unsigned long long>(report.steps), wall_seconds, out.c_str());
  }
  return 0;
}

}  // namespace soilbin
