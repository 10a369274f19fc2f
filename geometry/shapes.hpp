#pragma once
// Simple closed solids built directly (no CGAL): building blocks for tools and tests.
#include "geometry/mesh.hpp"

namespace soilbin {

// Axis-aligned box, 12 outward triangles.
TriangleMesh box_mesh(const Vec3& lo, const Vec3& hi);

// A flat plate subdivided into cells x cells squares per face, so that a sphere resting on
// it meets shared edges and vertices of coplanar triangles.
TriangleMesh tiled_plate(double size, double thickness, int cells);

}  // namespace soilbin
