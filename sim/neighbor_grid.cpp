// Neighbour search: a uniform cell grid (cell = largest diameter + skin) sorted by
// counting sort, then for every particle the 27 surrounding cells. Linear in N.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/parallel.hpp"
#include "sim/world.hpp"

namespace soilbin {

namespace {

struct Grid {
  Vec3 origin;
  double cell = 1.0, inv_cell = 1.0;
  long nx = 1, ny = 1, nz = 1;
  std::vector<Index> start;    // cell c holds sorted[start[c] .. start[c+1])
  std::vector<Index> sorted;   // particle indices grouped by cell, increasing within a cell
  std::vector<Index> cell_of;  // each particle's cell
  std::vector<Index> count;    // per thread and cell, then where that thread's share starts

  // The grid has a layer of empty cells all round, so that the 27 cells about any particle's
  // exist: no bounds checks in the search.
  long clampi(double v, long n) const { return std::min(n - 2, std::max(1L, 1 + static_cast<long>(v))); }
  long cell_at(const Vec3& x) const {
    const long cx = clampi((x.x() - origin.x()) * inv_cell, nx);
    const long cy = clampi((x.y() - origin.y()) * inv_cell, ny);
    const long cz = clampi((x.z() - origin.z()) * inv_cell, nz);
    return (cz * ny + cy) * nx + cx;
  }
};

// Bins the particles by a parallel counting sort: each thread counts and then places its
// own contiguous range, so a cell lists its particles in increasing order whatever the
// thread count. The grid's storage is reused from one build to the next.
void build_grid(const Particles& p, const Vec3* position, const double* radius, double skin, int threads,
                Grid& g) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
  double lox = 1e300, loy = 1e300, loz = 1e300, hix = -1e300, hiy = -1e300, hiz = -1e300, rmax = 0.0;
  std::ptrdiff_t first_bad = n;
#pragma omp parallel for num_threads(threads) schedule(static) \
    reduction(min : lox, loy, loz, first_bad) reduction(max : hix, hiy, hiz, rmax)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const Vec3& x = position[k];
    if (!std::isfinite(x.x()) || !std::isfinite(x.y()) || !std::isfinite(x.z()) || x.cwiseAbs().maxCoeff() > 1e6) {
      first_bad = std::min(first_bad, k);
      continue;
    }
    lox = std::min(lox, x.x()); loy = std::min(loy, x.y()); loz = std::min(loz, x.z());
    hix = std::max(hix, x.x()); hiy = std::max(hiy, x.y()); hiz = std::max(hiz, x.z());
    rmax = std::max(rmax, radius[k]);
  }
  if (first_bad < n)
    throw std::runtime_error("particle " + std::to_string(p.id[static_cast<std::size_t>(first_bad)]) +
                             " has a non-finite or runaway position: the time step is probably unstable");
  g.cell = std::max(2.0 * rmax + skin, 1e-9);
  // A few runaway particles must not make the grid huge: cap cells at ~4 per particle.
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  for (;;) {
    g.nx = static_cast<long>((hix - lox) / g.cell) + 3;
    g.ny = static_cast<long>((hiy - loy) / g.cell) + 3;
    g.nz = static_cast<long>((hiz - loz) / g.cell) + 3;
    if (static_cast<double>(g.nx) * g.ny * g.nz <= max_cells) break;
    g.cell *= 1.5;
  }
  g.inv_cell = 1.0 / g.cell;
  g.origin = Vec3(lox, loy, loz);
  const std::size_t cells = static_cast<std::size_t>(g.nx * g.ny * g.nz);
  g.cell_of.resize(static_cast<std::size_t>(n));
  g.sorted.resize(static_cast<std::size_t>(n));
  g.start.resize(cells + 1);
  g.count.assign(cells * static_cast<std::size_t>(threads), 0);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const std::ptrdiff_t lo = n * t / nt, hi = n * (t + 1) / nt;
    Index* mine = g.count.data() + static_cast<std::size_t>(t) * cells;
    for (std::ptrdiff_t k = lo; k < hi; ++k) {
      const Index c = static_cast<Index>(g.cell_at(position[k]));
      g.cell_of[k] = c;
      ++mine[c];
    }
#pragma omp barrier
#pragma omp single
    {
      // Cell by cell, thread by thread: where each thread's share of each cell starts.
      Index at = 0;
      for (std::size_t c = 0; c < cells; ++c) {
        g.start[c] = at;
        for (int u = 0; u < nt; ++u) {
          Index& slot = g.count[static_cast<std::size_t>(u) * cells + c];
          const Index here = slot;
          slot = at;
          at += here;
        }
      }
      g.start[cells] = at;
    }
    for (std::ptrdiff_t k = lo; k < hi; ++k) g.sorted[mine[g.cell_of[k]]++] = static_cast<Index>(k);
  }
}

}  // namespace

namespace {

// The rows a partial build must search: those of particles in the 27 cells about a moved
// particle's (any pair with a moved particle is among them). `near` is per cell.
void mark_rows_near_moved(const Grid& g, const std::vector<unsigned char>& moved, std::vector<unsigned char>& near) {
  const std::size_t cells = g.start.size() - 1;
  near.assign(cells, 0);
  for (std::size_t k = 0; k < moved.size(); ++k) {
    if (!moved[k]) continue;
    const long home = g.cell_of[k];
    if (near[static_cast<std::size_t>(home)] == 2) continue;  // its neighbourhood is marked already
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          unsigned char& c = near[static_cast<std::size_t>(home + (dz * g.ny + dy) * g.nx + dx)];
          c = std::max<unsigned char>(c, 1);
        }
    near[static_cast<std::size_t>(home)] = 2;
  }
}

}  // namespace

std::size_t build_pair_list(const Particles& p, double skin, const BondList& bonds, const PairList& old,
                            PairList& out, const PartialListBuild* partial) {
  const std::size_t n = p.size();
  if (n == 0) {
    out.resize(0);
    return 0;
  }
  std::size_t copied = 0;  // rows kept from `old`
  const int threads = static_cast<std::ptrdiff_t>(n) > parallel_threshold() ? omp_get_max_threads() : 1;
  static thread_local Grid kept_grid;  // the calling thread's, reused
  Grid& g = kept_grid;
  // A full build searches about the particles where they are; a partial one, where they
  // were at their last refresh (see PartialListBuild).
  const Vec3* position = partial ? partial->reference_position.data() : p.position.data();
  const double* radius = partial ? partial->reference_radius.data() : p.radius.data();
  build_grid(p, position, radius, skin, threads, g);
  // A partial build searches only the rows near moved particles and keeps the others' old
  // candidates (still valid: neither side has moved half the skin since its last search).
  static thread_local std::vector<unsigned char> kept_near;
  std::vector<unsigned char>& near = kept_near;
  if (partial) mark_rows_near_moved(g, partial->moved, near);
  const unsigned char* search_cell = partial ? near.data() : nullptr;
  // The old list's rows: a kept row is copied whole, with its pairs' shear history and bonds
  // (a partial build comes after no renumbering and no compaction of the bonds, so the old
  // bond indices still hold); a searched row takes the history of the pairs it had.
  static thread_local std::vector<Index> kept_old_start, kept_length;
  std::vector<Index>& old_start = kept_old_start;
  std::vector<Index>& length = kept_length;  // of each new row
  row_starts(old.i, n, old_start);
  length.resize(n);

  // Per-thread searched rows, kept between builds so that a rebuild does not page in fresh memory.
  struct Part {
    std::vector<Index> j, found;
    std::vector<std::int32_t> bond;
  };
  static thread_local std::vector<Part> kept;  // the calling thread's
  std::vector<Part>& parts = kept;  // named so: inside the team, `kept` would be each worker's own
  if (parts.size() < static_cast<std::size_t>(threads)) parts.resize(static_cast<std::size_t>(threads));
  std::vector<std::size_t> offset(static_cast<std::size_t>(threads) + 1, 0);
  // The 27 cells about a particle's are 9 runs of 3 cells adjacent in x, and so adjacent in
  // `sorted`: 9 ranges to scan. `row` is the offset of each run's first cell from the home cell.
  long row[9];
  for (int k = 0; k < 9; ++k) row[k] = ((k / 3 - 1) * g.ny + (k % 3 - 1)) * g.nx - 1;
  auto kept_row = [&](std::size_t a) { return search_cell && !search_cell[g.cell_of[a]]; };

#pragma omp parallel num_threads(threads) reduction(+ : copied)
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    // Contiguous ranges of i per thread, concatenated in thread order: sorted by (i, j).
    const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
    Part& part = parts[static_cast<std::size_t>(t)];
    part.j.clear(); part.bond.clear();
    std::vector<Index>& found = part.found;
    // Where this range starts in the bonds (sorted by (i, j)).
    std::size_t b = static_cast<std::size_t>(
        std::lower_bound(bonds.i.begin(), bonds.i.end(), static_cast<Index>(lo)) - bonds.i.begin());
    const Index* start = g.start.data();
    const Index* sorted = g.sorted.data();
    if (found.size() < 64) found.resize(64);
    std::size_t pairs_here = 0;
    // First pass: search the rows to be searched, and count every row.
    for (std::size_t a = lo; a < hi; ++a) {
      if (kept_row(a)) {
        ++copied;
        length[a] = old_start[a + 1] - old_start[a];
        pairs_here += length[a];
        continue;
      }
      const long home = g.cell_of[a];
      Index* hit = found.data();
      std::size_t hits = 0;
      const Vec3 xa = position[a];
      const double ra = radius[a] + skin;
      // Raw writes into `found` (grown when full, which a dense packing never needs) keep
      // the loop free of calls, so the compiler holds the arrays in registers.
      for (long offset_c : row) {
        const long c = home + offset_c;
        for (Index s = start[c], e = start[c + 3]; s < e; ++s) {
          const Index q = sorted[s];
          if (q <= a) continue;
          const double reach = ra + radius[q];
          if ((position[q] - xa).squaredNorm() < reach * reach) {
            if (hits == found.size()) {
              found.resize(2 * found.size());
              hit = found.data();
            }
            hit[hits++] = q;
          }
        }
      }
      std::sort(hit, hit + hits);
      // Union with a's bonds: a bond stretched beyond the list's reach keeps its pair.
      const Index ia = static_cast<Index>(a);
      while (b < bonds.size() && bonds.i[b] < ia) ++b;
      const std::size_t before = part.j.size();
      std::size_t f = 0;
      for (;;) {
        while (b < bonds.size() && bonds.i[b] == ia && !bonds.intact[b]) ++b;
        const bool has_bond = b < bonds.size() && bonds.i[b] == ia;
        if (f == hits && !has_bond) break;
        std::int32_t bond = -1;
        Index j;
        if (has_bond && (f == hits || bonds.j[b] <= hit[f])) {
          j = bonds.j[b];
          bond = static_cast<std::int32_t>(b);
          if (f < hits && hit[f] == j) ++f;
          ++b;
        } else {
          j = hit[f++];
        }
        part.j.push_back(j);
        part.bond.push_back(bond);
      }
      length[a] = static_cast<Index>(part.j.size() - before);
      pairs_here += length[a];
    }
    offset[static_cast<std::size_t>(t) + 1] = pairs_here;
#pragma omp barrier
#pragma omp single
    {
      for (int u = 0; u < nt; ++u) offset[static_cast<std::size_t>(u) + 1] += offset[static_cast<std::size_t>(u)];
      out.resize(offset[static_cast<std::size_t>(nt)]);
    }
    // Second pass: write the rows in place. (The per-step slots, normal force and result,
    // are written by the pair kernel.)
    std::size_t at = offset[static_cast<std::size_t>(t)], taken = 0;
    for (std::size_t a = lo; a < hi; ++a) {
      const std::size_t len = length[a], os = old_start[a], oe = old_start[a + 1];
      const Index ia = static_cast<Index>(a);
      if (kept_row(a)) {
        for (std::size_t k = 0; k < len; ++k) {
          const std::int32_t bond = old.bond[os + k];
          out.i[at + k] = ia;
          out.j[at + k] = old.j[os + k];
          out.bond[at + k] = bond >= 0 && bonds.intact[static_cast<std::size_t>(bond)] ? bond : -1;
          out.shear[at + k] = old.shear[os + k];
        }
      } else {
        std::size_t o = os;  // the old row, walked alongside for the shear history
        for (std::size_t k = 0; k < len; ++k) {
          const Index j = part.j[taken + k];
          out.i[at + k] = ia;
          out.j[at + k] = j;
          out.bond[at + k] = part.bond[taken + k];
          while (o < oe && old.j[o] < j) ++o;
          out.shear[at + k] = o < oe && old.j[o] == j ? old.shear[o] : Vec3::Zero();
        }
        taken += len;
      }
      at += len;
    }
  }
  return n - copied;
}

void build_pair_candidates(const Particles& p, double skin, PairList& out) {
  build_pair_list(p, skin, BondList{}, PairList{}, out);
}

}  // namespace soilbin
