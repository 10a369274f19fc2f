#pragma once
// A closed triangle mesh as plain arrays: what every part of soilbin exchanges. No CGAL
// type appears in geometry's headers; CGAL stays inside geometry/*.cpp.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace soilbin {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<Index, 3>> faces;  // counter-clockwise seen from outside

  Vec3 corner(std::size_t face, int k) const { return vertices[faces[face][k]]; }
  Vec3 face_normal(std::size_t face) const;  // unit, outward for a well-oriented mesh
  double area() const;
  double volume() const;  // signed: positive for an outward-oriented closed mesh
  void bounds(Vec3& lo, Vec3& hi) const;
  // Whether p is inside this closed, outward mesh (winding number by solid angles; O(faces)).
  bool contains(const Vec3& p) const;
  void transform(const Eigen::Matrix3d& rotation, const Vec3& translation);  // x -> R x + t
  void scale(double factor);
  // Merges vertices closer than `tolerance` (m) and drops the triangles this collapses
  // (CGAL's floating-point corefinement can make one intersection point twice, a few ulps
  // apart); returns the number of faces dropped.
  std::size_t weld(double tolerance = 1e-9);
  // Puts the vertices in (x, y, z) order and the faces in order of their corners (each face
  // keeps its orientation): the same mesh, whatever order its maker (CGAL) left it in.
  void canonicalize();
};

// Any failure to read, repair or accept a mesh; the message names the file when there is one.
struct GeometryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace soilbin
