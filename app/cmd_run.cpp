// `soilbin run SCENE`: one pass of the scene's tool through its bed.
#include <omp.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "app/commands.hpp"
#include "app/pass.hpp"
#include "app/resources.hpp"

namespace soilbin {

int run_run_command(const RunOptions& o) {
  const Scene scene = load_scene(o.scene, overlay_from_settings(o.settings), "--set");
  const int threads = o.threads > 0 ? o.threads : scene.threads;
  if (threads > 0) omp_set_num_threads(threads);
  namespace fs = std::filesystem;
  const std::string out = o.out.empty() ? (fs::path("output") / fs::path(o.scene).parent_path().filename()).string() +
                                              "-" + fs::path(o.scene).stem().string()
                                        : o.out;
  const ResourceEstimate estimate = estimate_resources(scene, true, threads, out);
  if (o.dry_run) {
    std::printf("%s", o.json ? estimate_json(estimate).c_str() : describe_estimate(scene, estimate).c_str());
    return 0;
  }
  refuse_what_cannot_fit(scene, estimate);
  if (estimate.disk_free > 0 && estimate.disk_bytes > estimate.disk_free && !o.quiet)
    std::fprintf(stderr, "soilbin: warning: the outputs need about %.0f MB and %s has %.0f MB free ([run] vtk_every = 0 "
                 "writes no VTK frames)\n", estimate.disk_bytes / 1e6, out.c_str(), estimate.disk_free / 1e6);
  const PassResult r = run_pass(scene, out, o.quiet,
                                  o.resume      ? FolderPolicy::resume
                                  : o.overwrite ? FolderPolicy::overwrite
                                                : FolderPolicy::refuse);
  if (o.json) {
    std::ifstream in((fs::path(out) / "summary.json").string());
    std::printf("%s", std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()).c_str());
  } else {
    std::printf("%s at %.3f m, %.2f m/s: draft %.1f N (sd %.1f N over %zu samples, travel %.2f..%.2f m); "
                "vertical %.1f N, lateral %.1f N\n",
                scene.tool.kind.c_str(), scene.tool.depth, scene.tool.speed, r.draft_mean, r.draft_std,
                r.stable_samples, scene.run.stable_from, scene.run.stable_to, r.vertical_mean, r.lateral_mean);
    std::printf("%zu particles, dt %.3g s, %llu steps, %.1f s wall; %s/force.csv, summary.json, force.png\n",
                r.particles, r.dt, static_cast<unsigned long long>(r.steps), r.wall_seconds, out.c_str());
  }
  return 0;
}

}  // namespace soilbin
