#pragma once
// From a scene's [tool] table to a tool the engine can move: build (or read) the mesh,
// validate it, put it in the tool frame and mount it in the bed.
#include <string>

#include "app/scene.hpp"
#include "geometry/mesh_ops.hpp"
#include "sim/tool.hpp"

namespace soilbin {

struct PreparedTool {
  TriangleMesh mesh;         // tool frame: front at x = 0, bottom at z = 0, centred on y = 0
  Vec3 mount;                // tool frame
  double point_width = 0.0;  // lateral width of the point (m)
  std::string description;
  MeshCheck check;
  ToolModel model;           // placed at the start of its pass
};

// Throws GeometryError or SceneError naming the scene or STL file.
PreparedTool prepare_tool(const Scene& scene);

// The Table 1 dimensions of a tool of this kind (and of the shank), as lines of text for
// its drawing, e.g. "L1 = 257 mm (body length)".
std::vector<std::string> dimension_lines(const ToolSpec& spec);

}  // namespace soilbin
