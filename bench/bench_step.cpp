// Stepping throughput on a cached bed: particle-steps per second at several thread
// counts, interleaved (A B A B) so that machine noise hits every count alike, and a
// profile of the stages. Build the bed first with `soilbin bed SCENE`.
//
//   bench_step SCENE.toml [--steps N] [--threads 1,2] [--rounds R]
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "app/bed_cache.hpp"
#include "core/hash.hpp"
#include "sim/checkpoint.hpp"
#include "sim/measure.hpp"
#include "sim/timestep.hpp"

using namespace soilbin;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_step SCENE.toml [--steps N] [--threads 1,2] [--rounds R]\n");
    return 2;
  }
  std::string scene_path = argv[1];
  long steps = 200;
  int rounds = 2;
  std::vector<int> thread_counts = {1, 2};
  for (int a = 2; a + 1 < argc; a += 2) {
    const std::string key = argv[a];
    if (key == "--steps") steps = std::atol(argv[a + 1]);
    else if (key == "--rounds") rounds = std::atoi(argv[a + 1]);
    else if (key == "--threads") {
      thread_counts.clear();
      std::stringstream ss(argv[a + 1]);
      for (std::string t; std::getline(ss, t, ',');) thread_counts.push_back(std::atoi(t.c_str()));
    }
  }
  try {
    const Scene scene = load_scene(scene_path);
    Model model = scene.model;
    const std::string file = bed_cache_file(scene);
    if (!std::filesystem::exists(file)) {
      std::fprintf(stderr, "no cached bed for %s: run `soilbin bed %s` first\n", scene_path.c_str(), scene_path.c_str());
      return 1;
    }
    const Data bed = load_checkpoint(file);
    Data probe = bed;
    choose_time_step(model, probe, scene.bed.dt_factor, scene.dt_requested);
    std::printf("bed: %zu particles, %zu candidate pairs, %zu bonds, dt %.3g s, %ld steps per measurement\n",
                bed.particles.size(), probe.pairs.size(), intact_bonds(probe), model.dt, steps);
    std::vector<std::vector<double>> rates(thread_counts.size());
    std::vector<StageTimes> profiles(thread_counts.size());
    for (int r = 0; r < rounds; ++r)
      for (std::size_t t = 0; t < thread_counts.size(); ++t) {
        omp_set_num_threads(thread_counts[t]);
        Data d = bed;
        run_steps(model, d, 10);  // warm-up: lists built, caches filled
        StageTimes times;
        const double t0 = omp_get_wtime();
        for (long s = 0; s < steps; ++s) step(model, d, &times);
        const double seconds = omp_get_wtime() - t0;
        rates[t].push_back(static_cast<double>(d.particles.size()) * steps / seconds);
        profiles[t] = times;
      }
    for (std::size_t t = 0; t < thread_counts.size(); ++t) {
      const double best = *std::max_element(rates[t].begin(), rates[t].end());
      const StageTimes& p = profiles[t];
      const double all = p.total();
      std::printf("threads %d: %.2f M particle-steps/s (best of %d; runs:", thread_counts[t], best / 1e6, rounds);
      for (double v : rates[t]) std::printf(" %.2f", v / 1e6);
      std::printf(")\n  profile: neighbours %.0f%%, pack %.0f%%, pairs (contacts + bonds) %.0f%%, walls %.0f%%, "
                  "advance (gather, damping, integration) %.0f%%\n",
                  100 * p.neighbors / all, 100 * p.pack / all, 100 * p.pairs / all, 100 * p.walls / all,
                  100 * p.advance / all);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_step: %s\n", e.what());
    return 1;
  }
  return 0;
}
