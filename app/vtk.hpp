#pragma once
// VTK legacy files (binary) that ParaView opens: particles with their fields, and tools.
#include <string>

#include "geometry/mesh.hpp"
#include "sim/world.hpp"

namespace soilbin {

// Particles as points with radius, velocity, speed, displacement since the start, and
// the unbalanced force. Written atomically.
void write_particles_vtk(const std::string& path, const Data& data);

// A triangle mesh (e.g. a tool at its current place).
void write_mesh_vtk(const std::string& path, const TriangleMesh& mesh);

}  // namespace soilbin
