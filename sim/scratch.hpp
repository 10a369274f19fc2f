#pragma once
// Working memory of the stages, owned by Data and reused from one step (or list build) to the
// next, so that a warmed-up run allocates nothing per step. Its contents mean nothing between
// stages: it is neither saved nor compared, and a copy of Data may start with any of it.
#include <vector>

#include "core/vec.hpp"
#include "sim/tool.hpp"

namespace soilbin {

// A uniform cell grid over the particles (neighbor_grid.cpp), with a layer of empty cells all
// round so that the 27 cells about any particle's exist: no bounds checks in the search.
struct CellGrid {
  Vec3 origin = Vec3::Zero();
  double cell = 1.0, inv_cell = 1.0;
  long nx = 1, ny = 1, nz = 1;
  std::vector<Index> start;    // cell c holds sorted[start[c] .. start[c+1])
  std::vector<Index> sorted;   // particle indices grouped by cell, increasing within a cell
  std::vector<Index> cell_of;  // each particle's cell
  std::vector<Index> count;    // per thread and cell, then where that thread's share starts

  long clampi(double v, long n) const { return std::min(n - 2, std::max(1L, 1 + static_cast<long>(v))); }
  long cell_at(const Vec3& x) const {
    const long cx = clampi((x.x() - origin.x()) * inv_cell, nx);
    const long cy = clampi((x.y() - origin.y()) * inv_cell, ny);
    const long cz = clampi((x.z() - origin.z()) * inv_cell, nz);
    return (cz * ny + cy) * nx + cx;
  }
};

// The rows one thread searched in a pair-list build: each row's partners and their bonds.
struct SearchedRows {
  std::vector<Index> j, found;
  std::vector<std::int32_t> bond;
};

struct PairListScratch {
  CellGrid grid;
  std::vector<unsigned char> near;   // per cell: 0 kept, 1 searched, 2 holds a moved particle
  std::vector<Index> old_start;      // the old list's row starts
  std::vector<Index> length;         // each new row's length
  std::vector<SearchedRows> threads; // one per thread
};

// One thread's tool contacts of this step, and its search's own buffers.
struct ToolContactsFound {
  ToolState contacts;
  std::vector<MeshContact> mesh;
  std::vector<Index> candidates;
  std::vector<Index> in_box;  // the particles of this thread's range inside the tool's box
};

struct ToolScratch {
  std::vector<ToolContactsFound> threads;
  std::vector<Index> in_box;      // every thread's, joined in particle order: shared out evenly
  std::vector<ToolState> spare;  // per tool: last step's lists, whose storage the next step reuses
};

struct Scratch {
  PairListScratch pair_list;
  ToolScratch tools;
};

}  // namespace soilbin
