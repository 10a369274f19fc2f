// `soilbin bed SCENE`: build (or reuse) the settled, bonded bed and summarise it.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/bed_cache.hpp"
#include "app/bed_export.hpp"
#include "app/commands.hpp"
#include "app/resources.hpp"
#include "app/scene.hpp"
#include "core/atomic_file.hpp"
#include "sim/bed_builder.hpp"
#include "sim/checkpoint.hpp"
#include "sim/measure.hpp"
#include "sim/timestep.hpp"

namespace soilbin {

namespace fs = std::filesystem;

int run_bed_command(const BedOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Scene scene = load_scene(o.scene, overlay_from_settings(o.settings), "--set");
  const int threads = o.threads > 0 ? o.threads : scene.threads;
  if (threads > 0) omp_set_num_threads(threads);

  check_requested_time_step(scene);
  // (a bad file name or format is refused before any work)
  const BedFormat format = o.export_file.empty() ? BedFormat::csv : bed_format(o.export_file, o.format);
  if (o.dry_run) {
    const ResourceEstimate e = estimate_resources(scene, false, threads, scene.cache_dir);
    std::printf("%s", o.json ? estimate_json(e).c_str() : describe_estimate(scene, e).c_str());
    return 0;
  }
  Model model = scene.model;
  ObtainedBed bed = obtain_bed(scene, model, o.rebuild, o.quiet);
  Data& data = bed.data;
  const BedReport& report = bed.report;
  const bool cached = bed.cached;
  const std::string& cache_file = bed.cache_file;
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
  std::vector<std::string> exported;
  if (!o.export_file.empty()) {
    if (fs::path(o.export_file).has_parent_path()) fs::create_directories(fs::path(o.export_file).parent_path());
    exported = export_bed(o.export_file, format, data, scene.bed.bin, scene.bed.height);
    j["exported"] = exported;
  }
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
    for (const std::string& f : exported) std::printf("exported %s\n", f.c_str());
  }
  return 0;
}

}  // namespace soilbin
