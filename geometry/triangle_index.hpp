#pragma once
// A search structure over a mesh's triangles (CGAL's AABB tree, hidden behind this header).
#include <memory>
#include <vector>

#include "geometry/mesh.hpp"

namespace soilbin {

class TriangleIndex {
 public:
  explicit TriangleIndex(const TriangleMesh& mesh);
  ~TriangleIndex();
  TriangleIndex(const TriangleIndex&) = delete;
  TriangleIndex& operator=(const TriangleIndex&) = delete;

  // Triangles whose bounding box meets the axis-aligned cube of half-size `half` around c
  // (appended to `out`, in increasing order). Safe to call from several threads at once.
  void near(const Vec3& c, double half, std::vector<Index>& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace soilbin
