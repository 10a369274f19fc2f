#pragma once
// Checks, repairs and constructions on closed triangle meshes (CGAL inside mesh_cgal.cpp).
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace soilbin {

struct MeshCheck {
  std::size_t faces = 0, degenerate_faces = 0, border_edges = 0;
  bool manifold = false, closed = false, self_intersecting = false, outward = false;
  double area = 0.0, volume = 0.0;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  std::vector<std::string> repairs;  // what validate_tool_mesh changed, in words
};

// Looks at the mesh without changing it.
MeshCheck check_mesh(const TriangleMesh& mesh);

// Accepts a mesh as a tool or throws GeometryError naming `source`: degenerate faces, a
// non-manifold or open surface, self-intersections, and a size no tillage tool has (with
// a hint at the likely unit mistake). An inward-oriented or inconsistently oriented mesh is
// repaired, and the repair is listed in the returned check.
MeshCheck validate_tool_mesh(TriangleMesh& mesh, const std::string& source);

// The convex hull of points, as a closed outward mesh.
TriangleMesh convex_hull(const std::vector<Vec3>& points);

// The union of two closed outward meshes (CGAL corefinement); throws GeometryError if it fails.
TriangleMesh mesh_union(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace soilbin
