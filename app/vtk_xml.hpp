#pragma once
// VTK XML PolyData (.vtp, raw binary appended data, little-endian) and .pvd collections:
// what ParaView opens as one time series. The legacy .vtk writer is app/vtk.hpp.
#include <array>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"
#include "sim/world.hpp"

namespace soilbin {

// Particles as vertices with radius, velocity, speed, displacement since the start, angular
// velocity, unbalanced force, number of contacts (particles, walls, tools), bonds broken since
// `bonds_at_start` (pairs of particle ids, as bond_ids gives them) and id; the time as the
// data set's TimeValue. Written atomically.
void write_particles_vtp(const std::string& path, const Data& data,
                         const std::vector<std::array<Index, 2>>& bonds_at_start);

// A triangle mesh (a tool where it is at `time`).
void write_mesh_vtp(const std::string& path, const TriangleMesh& mesh, double time);

// One frame of a time series: its time (s) and its file, relative to the .pvd's folder.
struct SeriesFrame {
  double time = 0.0;
  std::string file;
};

// A .pvd collection of the frames, in the order given. Written atomically.
void write_pvd(const std::string& path, const std::vector<SeriesFrame>& frames);

// The frames of a .pvd that write_pvd wrote; none if there is no such file.
std::vector<SeriesFrame> read_pvd(const std::string& path);

}  // namespace soilbin
