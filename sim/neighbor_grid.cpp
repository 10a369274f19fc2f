// Neighbour search: a uniform cell grid (cell = largest diameter + skin) sorted by
// counting sort, then for every particle the 27 surrounding cells. Linear in N.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/parallel.hpp"
#include "sim/world.hpp"

namespace soilbin {

namespace {

struct Grid {
  Vec3 origin;
  double cell = 1.0;
  long nx = 1, ny = 1, nz = 1;
  std::vector<Index> start;   // cell c holds sorted[start[c] .. start[c+1])
  std::vector<Index> sorted;  // particle indices grouped by cell, increasing within a cell

  long clampi(double v, long n) const { return std::min(n - 1, std::max(0L, static_cast<long>(v))); }
  long cell_of(const Vec3& x, long& cx, long& cy, long& cz) const {
    cx = clampi((x.x() - origin.x()) / cell, nx);
    cy = clampi((x.y() - origin.y()) / cell, ny);
    cz = clampi((x.z() - origin.z()) / cell, nz);
    return (cz * ny + cy) * nx + cx;
  }
};

Grid build_grid(const Particles& p, double skin) {
  Grid g;
  const std::size_t n = p.size();
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  double rmax = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3& x = p.position[k];
    if (!std::isfinite(x.x()) || !std::isfinite(x.y()) || !std::isfinite(x.z()) || x.cwiseAbs().maxCoeff() > 1e6)
      throw std::runtime_error("particle " + std::to_string(p.id[k]) +
                               " has a non-finite or runaway position: the time step is probably unstable");
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
    rmax = std::max(rmax, p.radius[k]);
  }
  g.cell = std::max(2.0 * rmax + skin, 1e-9);
  // A few runaway particles must not make the grid huge: cap cells at ~4 per particle.
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  for (;;) {
    g.nx = static_cast<long>((hi.x() - lo.x()) / g.cell) + 1;
    g.ny = static_cast<long>((hi.y() - lo.y()) / g.cell) + 1;
    g.nz = static_cast<long>((hi.z() - lo.z()) / g.cell) + 1;
    if (static_cast<double>(g.nx) * g.ny * g.nz <= max_cells) break;
    g.cell *= 1.5;
  }
  g.origin = lo;
  const std::size_t cells = static_cast<std::size_t>(g.nx * g.ny * g.nz);
  std::vector<Index> cell_of(n);
  g.start.assign(cells + 1, 0);
  long cx, cy, cz;
  for (std::size_t k = 0; k < n; ++k) {
    cell_of[k] = static_cast<Index>(g.cell_of(p.position[k], cx, cy, cz));
    ++g.start[cell_of[k] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) g.start[c + 1] += g.start[c];
  g.sorted.resize(n);
  std::vector<Index> fill(g.start.begin(), g.start.end() - 1);
  for (std::size_t k = 0; k < n; ++k) g.sorted[fill[cell_of[k]]++] = static_cast<Index>(k);
  return g;
}

}  // namespace

void build_pair_candidates(const Particles& p, double skin, PairList& out) {
  const std::size_t n = p.size();
  out.clear();
  if (n == 0) return;
  const Grid g = build_grid(p, skin);

  const int threads = omp_get_max_threads();
  std::vector<std::vector<Index>> part_i(threads), part_j(threads);
#pragma omp parallel num_threads(threads) if (static_cast<std::ptrdiff_t>(n) > parallel_threshold())
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    // Contiguous ranges of i per thread, concatenated in thread order: sorted by (i, j).
    const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
    std::vector<Index>& li = part_i[t];
    std::vector<Index>& lj = part_j[t];
    std::vector<Index> found;
    for (std::size_t a = lo; a < hi; ++a) {
      const Vec3& xa = p.position[a];
      const double ra = p.radius[a];
      long cx, cy, cz;
      g.cell_of(xa, cx, cy, cz);
      found.clear();
      for (long z = std::max(0L, cz - 1); z <= std::min(g.nz - 1, cz + 1); ++z)
        for (long y = std::max(0L, cy - 1); y <= std::min(g.ny - 1, cy + 1); ++y)
          for (long x = std::max(0L, cx - 1); x <= std::min(g.nx - 1, cx + 1); ++x) {
            const long c = (z * g.ny + y) * g.nx + x;
            for (Index s = g.start[c]; s < g.start[c + 1]; ++s) {
              const Index b = g.sorted[s];
              if (b <= a) continue;
              const double reach = ra + p.radius[b] + skin;
              if ((p.position[b] - xa).squaredNorm() < reach * reach) found.push_back(b);
            }
          }
      std::sort(found.begin(), found.end());
      for (Index b : found) {
        li.push_back(static_cast<Index>(a));
        lj.push_back(b);
      }
    }
  }
  std::size_t total = 0;
  for (int t = 0; t < threads; ++t) total += part_i[t].size();
  out.resize(total);
  std::size_t at = 0;
  for (int t = 0; t < threads; ++t) {
    std::copy(part_i[t].begin(), part_i[t].end(), out.i.begin() + at);
    std::copy(part_j[t].begin(), part_j[t].end(), out.j.begin() + at);
    at += part_i[t].size();
  }
}

}  // namespace soilbin
