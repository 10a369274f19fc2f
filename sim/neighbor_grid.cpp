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

void build_pair_list(const Particles& p, double skin, const BondList& bonds, const PairList& old,
                     PairList& out) {
  const std::size_t n = p.size();
  if (n == 0) {
    out.resize(0);
    return;
  }
  const Grid g = build_grid(p, skin);

  // Per-thread parts, kept between builds so that a rebuild does not page in fresh memory.
  struct Part {
    std::vector<Index> i, j, found;
    std::vector<std::int32_t> bond;
    std::vector<Vec3> shear;
  };
  static thread_local std::vector<Part> kept;  // the calling thread's
  std::vector<Part>& parts = kept;  // named so: inside the team, `kept` would be each worker's own
  const int threads = static_cast<std::ptrdiff_t>(n) > parallel_threshold() ? omp_get_max_threads() : 1;
  if (parts.size() < static_cast<std::size_t>(threads)) parts.resize(static_cast<std::size_t>(threads));
  std::vector<std::size_t> offset(static_cast<std::size_t>(threads) + 1, 0);

  auto pair_less = [](Index ai, Index aj, Index bi, Index bj) { return ai != bi ? ai < bi : aj < bj; };
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    // Contiguous ranges of i per thread, concatenated in thread order: sorted by (i, j).
    const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
    Part& part = parts[static_cast<std::size_t>(t)];
    part.i.clear(); part.j.clear(); part.bond.clear(); part.shear.clear();
    std::vector<Index>& found = part.found;
    // Where this range starts in the old list and in the bonds (both sorted by (i, j)).
    std::size_t o = static_cast<std::size_t>(
        std::lower_bound(old.i.begin(), old.i.end(), static_cast<Index>(lo)) - old.i.begin());
    std::size_t b = static_cast<std::size_t>(
        std::lower_bound(bonds.i.begin(), bonds.i.end(), static_cast<Index>(lo)) - bonds.i.begin());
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
              const Index q = g.sorted[s];
              if (q <= a) continue;
              const double reach = ra + p.radius[q] + skin;
              if ((p.position[q] - xa).squaredNorm() < reach * reach) found.push_back(q);
            }
          }
      std::sort(found.begin(), found.end());
      // Union with a's bonds (a bond stretched beyond the list's reach keeps its pair), and
      // the shear history of pairs the old list had.
      std::size_t f = 0;
      const Index ia = static_cast<Index>(a);
      for (;;) {
        while (b < bonds.size() && bonds.i[b] == ia && !bonds.intact[b]) ++b;
        const bool has_bond = b < bonds.size() && bonds.i[b] == ia;
        if (f == found.size() && !has_bond) break;
        Index j;
        std::int32_t bond = -1;
        if (has_bond && (f == found.size() || bonds.j[b] <= found[f])) {
          j = bonds.j[b];
          bond = static_cast<std::int32_t>(b);
          if (f < found.size() && found[f] == j) ++f;
          ++b;
        } else {
          j = found[f++];
        }
        while (o < old.size() && pair_less(old.i[o], old.j[o], ia, j)) ++o;
        part.i.push_back(ia);
        part.j.push_back(j);
        part.bond.push_back(bond);
        part.shear.push_back(o < old.size() && old.i[o] == ia && old.j[o] == j ? old.shear[o] : Vec3::Zero());
      }
    }
    offset[static_cast<std::size_t>(t) + 1] = part.i.size();
#pragma omp barrier
#pragma omp single
    {
      for (int u = 0; u < nt; ++u) offset[static_cast<std::size_t>(u) + 1] += offset[static_cast<std::size_t>(u)];
      out.resize(offset[static_cast<std::size_t>(nt)]);
    }
    const std::size_t at = offset[static_cast<std::size_t>(t)];
    std::copy(part.i.begin(), part.i.end(), out.i.begin() + at);
    std::copy(part.j.begin(), part.j.end(), out.j.begin() + at);
    std::copy(part.bond.begin(), part.bond.end(), out.bond.begin() + at);
    std::copy(part.shear.begin(), part.shear.end(), out.shear.begin() + at);
    std::fill(out.normal_force.begin() + at, out.normal_force.begin() + at + part.i.size(), 0.0);
    std::fill(out.result.begin() + at, out.result.begin() + at + part.i.size(), PairResult{});
  }
}

void build_pair_candidates(const Particles& p, double skin, PairList& out) {
  build_pair_list(p, skin, BondList{}, PairList{}, out);
}

}  // namespace soilbin
