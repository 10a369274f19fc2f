// The cost of the tool stage: the scene's tool is put with its tip at mid-bin in the cached
// bed (particles inside or touching it are removed, as if it had cut its way there), then
// moved at its speed while every stage is timed. Build the bed first with `soilbin bed`.
//
//   bench_tool SCENE.toml [--steps N] [--threads T] [--skin DIAMETERS] [--warm N] [--implicit 0|1]
//
// --warm N steps the tool untimed first, so that the disturbed zone behind it has grown, as
// it has late in a pass. --implicit 1 takes the dashpots on the new velocity
// (damping.implicit), on the same cached bed.
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/bed_cache.hpp"
#include "app/scene_tool.hpp"
#include "bench/carve_tool.hpp"
#include "core/hash.hpp"
#include "sim/checkpoint.hpp"
#include "sim/measure.hpp"
#include "sim/timestep.hpp"

using namespace soilbin;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_tool SCENE.toml [--steps N] [--threads T]\n");
    return 2;
  }
  long steps = 300;
  int threads = 1;
  double skin = 0.0;  // Verlet skin for the pass, in diameters (0: the scene's)
  int partial = -1;   // partial list builds: 1 on, 0 off, -1 the default
  double refresh = -1.0;  // Model::partial_refresh (-1: the default)
  int vector = -1;    // the AVX2 pair kernel: 1 on, 0 off (scalar), -1 the default
  int reorder = -1;       // Model::reorder_every_steps (-1: the default)
  long warm = 20;         // untimed steps before the clock starts
  int implicit = -1;      // Model::Damping::implicit_dashpots (-1: the scene's)
  for (int a = 2; a + 1 < argc; a += 2) {
    const std::string key = argv[a];
    if (key == "--steps") steps = std::atol(argv[a + 1]);
    if (key == "--threads") threads = std::atoi(argv[a + 1]);
    if (key == "--skin") skin = std::atof(argv[a + 1]);
    if (key == "--partial") partial = std::atoi(argv[a + 1]);
    if (key == "--refresh") refresh = std::atof(argv[a + 1]);
    if (key == "--vector") vector = std::atoi(argv[a + 1]);
    if (key == "--reorder") reorder = std::atoi(argv[a + 1]);
    if (key == "--warm") warm = std::atol(argv[a + 1]);
    if (key == "--implicit") implicit = std::atoi(argv[a + 1]);
  }
  try {
    omp_set_num_threads(threads);
    const Scene scene = load_scene(argv[1]);
    Model model = scene.model;
    const std::string file = bed_cache_file(scene);
    if (!std::filesystem::exists(file)) {
      std::fprintf(stderr, "no cached bed: run `soilbin bed %s` first\n", argv[1]);
      return 1;
    }
    Data d = load_checkpoint(file);
    PreparedTool tool = prepare_tool(scene);
    const std::size_t removed = bench::carve_tool(d, tool, 0.5 * scene.bed.bin.length);  // tip at mid-bin
    model.tools.push_back(tool.model);
    if (skin > 0) {
      model.neighbor_skin = skin * scene.bed.diameter;
      d.lists_stale = true;
    }
    if (partial >= 0) model.partial_rebuilds = partial != 0;
    if (refresh >= 0) model.partial_refresh = refresh;
    if (vector >= 0) model.vector_kernels = vector != 0;
    if (reorder >= 0) model.reorder_every_steps = reorder;
    if (implicit >= 0) model.damping.implicit_dashpots = implicit != 0;
    choose_time_step(model, d, scene.run.dt_factor, scene.dt_requested);
    // Clock starts at 0 with the tool at its carved place.
    d.time = 0.0;
    run_steps(model, d, static_cast<std::uint64_t>(std::max(0L, warm)));
    StageTimes times;
    const std::uint64_t builds_before = d.list_builds;
    const double t0 = omp_get_wtime();
    std::size_t tool_contacts = 0;
    for (long s = 0; s < steps; ++s) {
      step(model, d, &times);
      tool_contacts += d.tools[0].size();
    }
    const double seconds = omp_get_wtime() - t0;
    const double all = times.total();
    std::printf("%s in the paper bed: %zu particles (%zu carved out), %d thread(s), %ld steps after %ld, skin %.1f mm, "
                "%llu list builds while timed\n",
                scene.tool.kind.c_str(), d.particles.size(), removed, threads, steps, warm, 1000 * model.neighbor_skin,
                static_cast<unsigned long long>(d.list_builds - builds_before));
    std::printf("%.2f M particle-steps/s; %.0f tool contacts per step; tool force x %.1f N\n",
                d.particles.size() * steps / seconds / 1e6, static_cast<double>(tool_contacts) / steps,
                d.tools[0].force.x());
    std::printf("share of a step: tool %.1f%%, pairs %.1f%%, advance (gather, damping, integration) %.1f%%, neighbours %.1f%%, "
                "pack %.1f%%, walls %.1f%%\n",
                100 * times.tools / all, 100 * times.pairs / all, 100 * times.advance / all,
                100 * times.neighbors / all, 100 * times.pack / all,
                100 * times.walls / all);
    std::printf("list rebuilds (%llu, %llu partial): reorder %.1f%%, grid and candidates %.1f%%, "
                "incidence %.1f%%, contact laws %.1f%%, walls and copies %.1f%% of all step time\n",
                static_cast<unsigned long long>(times.rebuilds),
                static_cast<unsigned long long>(times.partial_rebuilds), 100 * times.reorder / all,
                100 * times.candidates / all, 100 * times.incidence / all,
                100 * times.laws / all, 100 * times.wall_lists / all);
    std::printf("rows searched: %.1f %% of all rows over the builds\n",
                times.rows ? 100.0 * static_cast<double>(times.rows_searched) / static_cast<double>(times.rows) : 0.0);
    std::size_t bonded = 0;
    for (std::size_t k = 0; k < d.pairs.size(); ++k) bonded += d.pairs.bond[k] >= 0;
    std::printf("interactions: %.2f listed pairs, %.2f touching, %.2f bonded per particle\n",
                static_cast<double>(d.pairs.size()) / d.particles.size(),
                static_cast<double>(touching_pairs(d)) / d.particles.size(),
                static_cast<double>(bonded) / d.particles.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_tool: %s\n", e.what());
    return 1;
  }
  return 0;
}
