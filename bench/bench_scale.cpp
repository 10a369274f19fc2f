// Cost per particle-step and peak memory against the size of the bed. A bed of N spheres of
// the paper's material, bonded, on a jittered cubic lattice (six touching neighbours each,
// like the settled bed's coordination of 6.0) filling a bin of the paper's proportions with
// walls and floor, is stepped under gravity; the first steps are not timed. One size per
// process, so that the peak resident memory (getrusage) belongs to that size alone:
//
//   for n in 10000 30000 100000 300000 500000; do bench_scale $n --steps 200 --threads 2; done
#include <omp.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "app/scene.hpp"
#include "sim/bed_builder.hpp"
#include "sim/timestep.hpp"
#include "sim/world.hpp"

using namespace soilbin;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_scale PARTICLES [--steps N] [--threads T] [--scene SCENE.toml]\n");
    return 2;
  }
  const long wanted = std::atol(argv[1]);
  long steps = 200;
  int threads = 1;
  std::string scene_path = std::string(SOILBIN_SCENES) + "/paper/bed.toml";
  for (int a = 2; a + 1 < argc; a += 2) {
    const std::string key = argv[a];
    if (key == "--steps") steps = std::atol(argv[a + 1]);
    else if (key == "--threads") threads = std::atoi(argv[a + 1]);
    else if (key == "--scene") scene_path = argv[a + 1];
  }
  try {
    omp_set_num_threads(threads);
    const Scene scene = load_scene(scene_path);
    Model model = scene.model;
    const double d = scene.bed.diameter;
    // The paper's bin is 1.5 x 1.2 x 0.5 m: keep its proportions, scale to the count.
    const double cells = std::cbrt(static_cast<double>(wanted) / (1.5 * 1.2 * 0.5));
    const long nx = std::lround(1.5 * cells), ny = std::lround(1.2 * cells), nz = std::max(1L, std::lround(0.5 * cells));
    BinSpec bin = scene.bed.bin;
    bin.length = nx * d;
    bin.width = ny * d;
    model.walls = bin_walls(bin);
    Data data;
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> jitter(-0.002 * d, 0.002 * d);
    const Material& m = scene.bed.material;
    for (long z = 0; z < nz; ++z)
      for (long y = 0; y < ny; ++y)
        for (long x = 0; x < nx; ++x) {
          const Vec3 at((x + 0.5) * d + jitter(rng), (y + 0.5) * d - 0.5 * bin.width + jitter(rng),
                        (z + 0.5) * d + jitter(rng));
          data.particles.add(at, 0.5 * d, m.density, m.kn, m.ks, m.friction);
        }
    update_neighbors(model, data);
    const std::size_t bonds = install_bonds(model, data, 0.03 * d);
    choose_time_step(model, data, scene.run.dt_factor, 0.0);
    run_steps(model, data, 20);
    const double t0 = omp_get_wtime();
    run_steps(model, data, static_cast<std::uint64_t>(steps));
    const double seconds = omp_get_wtime() - t0;
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double n = static_cast<double>(data.particles.size());
    std::printf("{\"particles\":%zu,\"bonds\":%zu,\"pairs\":%zu,\"threads\":%d,\"steps\":%ld,\"seconds\":%.4g,"
                "\"ns_per_particle_step\":%.4g,\"peak_rss_bytes_per_particle\":%.0f}\n",
                data.particles.size(), bonds, data.pairs.size(), threads, steps, seconds, seconds / (n * steps) * 1e9,
                static_cast<double>(usage.ru_maxrss) * 1024.0 / n);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_scale: %s\n", e.what());
    return 1;
  }
  return 0;
}
