#pragma once
// Simple closed solids built directly (no CGAL): building blocks for tools and tests.
#include <vector>

#include "geometry/mesh.hpp"

namespace soilbin {

// Axis-aligned box, 12 outward triangles.
TriangleMesh box_mesh(const Vec3& lo, const Vec3& hi);

// A flat plate subdivided into cells x cells squares per face, so that a sphere resting on
// it meets shared edges and vertices of coplanar triangles.
TriangleMesh tiled_plate(double size, double thickness, int cells);

}  // namespace soilbin

namespace soilbin {

// A penetrometer: a cone, apex at the origin pointing down (-z), of included angle
// 2 * half_angle_deg and base radius `base_radius` at z = base_radius / tan(half_angle), under a
// coaxial shaft of radius `shaft_radius` (at most the base's) up to z = `top`; closed, outward,
// `segments` facets around.
TriangleMesh penetrometer_mesh(double base_radius, double half_angle_deg, double shaft_radius, double top,
                               int segments);

// Several closed meshes as one (their vertices and faces side by side; they must not meet).
TriangleMesh joined(const std::vector<TriangleMesh>& parts);

}  // namespace soilbin
