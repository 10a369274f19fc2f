// Rendering time at the paper's scale: a snapshot of 136 612 particles (a given snapshot
// file, or a synthetic bed of that size with a T1 tool at mid-bin and a lattice force
// network), drawn in every view at 1920 x 1080, each image timed from the snapshot in
// memory to the PNG on disk. Rounds interleave the views so that machine noise hits all.
//
//   bench_render [SNAPSHOT.sbsn] [--size 1920x1080] [--rounds 2] [--out DIR]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app/figures.hpp"
#include "geometry/subsoiler.hpp"
#include "sim/snapshot.hpp"

using namespace soilbin;

namespace {

// 136 612 spheres of 20 mm on a jittered lattice filling 1.5 x 1.2 x 0.5 m, moving around a
// T1 at mid-bin; links to the three forward lattice neighbours.
Snapshot synthetic_bed() {
  Snapshot s;
  s.scene = "synthetic paper-scale bed";
  s.tip = 0.75;
  s.tool_speed = 0.8;
  s.bin_lo = Vec3(0.0, -0.6, 0.0);
  s.bin_hi = Vec3(1.5, 0.6, 0.5);
  s.diameter = 0.02;
  const int nx = 80, ny = 64, nz = 27;  // 138 240 sites, the first 136 612 used
  const double hx = 1.5 / nx, hy = 1.2 / ny, hz = 0.5 / nz;
  const std::size_t target = 136612;
  std::vector<int> site(static_cast<std::size_t>(nx) * ny * nz, -1);
  std::uint64_t state = 12345;
  auto jitter = [&]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (static_cast<double>(state >> 11) / 9007199254740992.0 - 0.5) * 0.2;
  };
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        if (s.position.size() == target) break;
        const Vec3 x((i + 0.5 + jitter()) * hx, -0.6 + (j + 0.5 + jitter()) * hy, (k + 0.5 + jitter()) * hz);
        const double r2 = (x - Vec3(0.75, 0.0, 0.15)).squaredNorm();
        const double speed = 0.8 * std::exp(-r2 / (2 * 0.12 * 0.12));
        site[(static_cast<std::size_t>(k) * nx + i) * ny + j] = static_cast<int>(s.position.size());
        s.position.push_back(x);
        s.velocity.push_back(Vec3(0.8 * speed, 0.1 * speed, 0.6 * speed));
        s.start.push_back(x - Vec3(0.1 * speed, 0.0, 0.05 * speed));
        s.radius.push_back(0.01);
      }
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        const int a = site[(static_cast<std::size_t>(k) * nx + i) * ny + j];
        if (a < 0) continue;
        for (int axis = 0; axis < 3; ++axis) {
          const int ii = i + (axis == 0), jj = j + (axis == 1), kk = k + (axis == 2);
          if (ii >= nx || jj >= ny || kk >= nz) continue;
          const int b = site[(static_cast<std::size_t>(kk) * nx + ii) * ny + jj];
          if (b < 0) continue;
          s.link.push_back({static_cast<Index>(a), static_cast<Index>(b)});
          s.link_force.push_back(static_cast<float>(2.0 + 20.0 * (0.5 - s.position[a].z())));
          s.link_bonded.push_back(1);
        }
      }
  BuiltTool t1 = build_subsoiler("T1", SubsoilerParams{});
  t1.mesh.transform(Eigen::Matrix3d::Identity(), Vec3(0.75, 0.0, 0.15));
  s.tool = t1.mesh;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  std::string snapshot_file, out = "output/bench_render";
  int width = 1920, height = 1080, rounds = 2;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--size" && a + 1 < argc) std::sscanf(argv[++a], "%dx%d", &width, &height);
    else if (arg == "--rounds" && a + 1 < argc) rounds = std::atoi(argv[++a]);
    else if (arg == "--out" && a + 1 < argc) out = argv[++a];
    else if (arg.rfind("--", 0) != 0) snapshot_file = arg;
    else {
      std::fprintf(stderr, "usage: bench_render [SNAPSHOT.sbsn] [--size WxH] [--rounds R] [--out DIR]\n");
      return 2;
    }
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const Snapshot s = snapshot_file.empty() ? synthetic_bed() : load_snapshot(snapshot_file);
    const double prepare = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("snapshot: %s, %zu particles, %zu links (%.2f s to make or read)\n",
                snapshot_file.empty() ? "synthetic" : snapshot_file.c_str(), s.size(), s.link.size(), prepare);
    std::filesystem::create_directories(out);
    FigureSpec spec;
    spec.width = width;
    spec.height = height;
    spec.slab = s.diameter;
    const std::vector<std::pair<std::string, std::string>> images = {
        {"side", "speed"}, {"front", "speed"}, {"3d", "speed"}, {"side", "force"}, {"3d", "force"}};
    std::vector<std::vector<double>> seconds(images.size());
    for (int r = 0; r < rounds; ++r)
      for (std::size_t k = 0; k < images.size(); ++k) {
        ImageRequest q;
        q.view = images[k].first;
        q.field = images[k].second;
        const std::string png = out + "/" + q.field + "_" + q.view + ".png";
        const auto a = std::chrono::steady_clock::now();
        draw_image(s, spec, q, png);
        seconds[k].push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
      }
    double three = 0.0;
    std::printf("%-8s %-8s %s\n", "view", "field", "seconds per image (each round)");
    for (std::size_t k = 0; k < images.size(); ++k) {
      double best = 1e300;
      std::printf("%-8s %-8s", images[k].first.c_str(), images[k].second.c_str());
      for (double t : seconds[k]) {
        std::printf(" %6.2f", t);
        best = std::min(best, t);
      }
      std::printf("\n");
      if (images[k].second == "speed") three += best;
    }
    std::printf("all three views (speed field, best round): %.2f s at %dx%d\n", three, width, height);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_render: %s\n", e.what());
    return 1;
  }
  return 0;
}
