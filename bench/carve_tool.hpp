#pragma once
// Benchmarks with a tool already in the bed: the tool is put with its tip at `tip_x`, and
// the particles inside or touching it are removed, as if it had cut its way there.
#include <vector>

#include "app/scene_tool.hpp"
#include "geometry/sphere_contact.hpp"
#include "sim/world.hpp"

namespace soilbin::bench {

// Moves `tool` to start at tip_x and removes the particles it overlaps; returns how many.
inline std::size_t carve_tool(Data& d, PreparedTool& tool, double tip_x) {
  tool.model.start.x() = tip_x;
  const ToolGeometry& geo = *tool.model.geometry;
  std::vector<unsigned char> doomed(d.particles.size(), 0);
  std::vector<MeshContact> contacts;
  std::vector<Index> scratch;
  for (std::size_t k = 0; k < d.particles.size(); ++k) {
    const Vec3 c = d.particles.position[k] - tool.model.start;
    const double r = d.particles.radius[k];
    if ((c.array() < (geo.lo.array() - r)).any() || (c.array() > (geo.hi.array() + r)).any()) continue;
    sphere_mesh_contacts(geo.topology, geo.index, c, r, contacts, scratch);
    doomed[k] = !contacts.empty() || geo.topology.mesh.contains(c);
  }
  std::size_t removed = 0;
  for (unsigned char x : doomed) removed += x;
  remove_particles(d, doomed);
  return removed;
}

}  // namespace soilbin::bench
