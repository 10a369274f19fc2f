#pragma once
// Snapshots: what a figure needs of a moment of a run (particles, the force network, the
// tool and its contacts), saved by runs at requested travel positions and read by
// `soilbin render`. A small versioned, checksummed file, not a checkpoint.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"
#include "sim/world.hpp"

namespace soilbin {

constexpr std::uint32_t kSnapshotVersion = 2;  // 2: broken bonds

struct Snapshot {
  // Where and when.
  std::string scene;              // the scene file of the run
  double time = 0.0, tip = 0.0;   // s; x of the tool's tip, m
  double tool_speed = 0.0;        // m/s
  double tool_lateral = 0.0;      // y of the tool's mid-plane, m
  Vec3 bin_lo = Vec3::Zero(), bin_hi = Vec3::Zero();  // the bin up to the bed's surface
  double diameter = 0.0;          // the bed's nominal particle diameter, m
  // Particles.
  std::vector<Vec3> position, start, velocity;
  std::vector<double> radius;
  // The force network: pairs that carry a force (contact or bond), |F| in N.
  std::vector<std::array<Index, 2>> link;
  std::vector<float> link_force;
  std::vector<std::uint8_t> link_bonded;  // 1 if the pair has an intact bond
  std::vector<std::array<Index, 2>> broken_bond;  // bonds of the run's start that are broken now
  // The tool where it is, and its contacts: particle, contact point, |F| in N.
  TriangleMesh tool;
  std::vector<Index> tool_particle;
  std::vector<Vec3> tool_point;
  std::vector<float> tool_force;

  std::size_t size() const { return position.size(); }
};

// The particles and network of `data` after a step, with the tool placed as `placed_tool`
// (bed coordinates; may be empty) and the contacts of data.tools[0] when there is a tool.
// With `bonds_at_start` (the bonds when the run began, as pairs of particle ids), the ones no
// longer intact are listed too. The caller fills in the where-and-when fields.
Snapshot take_snapshot(const Data& data, const TriangleMesh& placed_tool,
                       const std::vector<std::array<Index, 2>>* bonds_at_start = nullptr);

// The intact bonds of `data` as pairs of particle ids (smaller first), sorted.
std::vector<std::array<Index, 2>> bond_ids(const Data& data);

// The bonds of `bonds_at_start` (as bond_ids gave them) that are no longer intact, as pairs of
// particle indices of `data` (bonds of particles no longer there are left out).
std::vector<std::array<Index, 2>> broken_bonds(const Data& data, const std::vector<std::array<Index, 2>>& bonds_at_start);

// Atomic write; the reader refuses (naming the file) a truncated, corrupt or foreign file.
void save_snapshot(const std::string& path, const Snapshot& snapshot);
Snapshot load_snapshot(const std::string& path);

}  // namespace soilbin
