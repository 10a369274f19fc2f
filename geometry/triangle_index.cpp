// CGAL's AABB tree over triangle boxes: the broad phase of sphere-mesh contact.
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Search_traits_3.h>

#include <algorithm>
#include <iterator>

#include "geometry/triangle_index.hpp"

namespace soilbin {

namespace {

// A primitive is a triangle's bounding box, identified by the triangle's number: the narrow
// phase (closest point and feature) is done exactly by sphere_mesh_contacts.
using Kernel = CGAL::Simple_cartesian<double>;

struct BoxPrimitive {
  using Id = Index;
  using Point = Kernel::Point_3;
  using Datum = Kernel::Iso_cuboid_3;
  BoxPrimitive() = default;
  BoxPrimitive(Index id, const Datum& box) : id_(id), box_(box) {}
  // The tree builds its primitives from iterators over the input range.
  template <class Iterator>
  explicit BoxPrimitive(Iterator it) : id_(it->id_), box_(it->box_) {}
  Id id() const { return id_; }
  Datum datum() const { return box_; }
  Point reference_point() const { return box_.min(); }
  Index id_ = 0;
  Datum box_;
};

using Traits = CGAL::AABB_traits<Kernel, BoxPrimitive>;
using Tree = CGAL::AABB_tree<Traits>;

}  // namespace

struct TriangleIndex::Impl {
  Tree tree;
};

TriangleIndex::TriangleIndex(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  std::vector<BoxPrimitive> prims;
  prims.reserve(mesh.faces.size());
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
    Vec3 lo = mesh.corner(f, 0), hi = lo;
    for (int k = 1; k < 3; ++k) {
      lo = lo.cwiseMin(mesh.corner(f, k));
      hi = hi.cwiseMax(mesh.corner(f, k));
    }
    prims.emplace_back(static_cast<Index>(f), Kernel::Iso_cuboid_3(Kernel::Point_3(lo.x(), lo.y(), lo.z()),
                                                                   Kernel::Point_3(hi.x(), hi.y(), hi.z())));
  }
  impl_->tree.insert(prims.begin(), prims.end());
  impl_->tree.build();
}

TriangleIndex::~TriangleIndex() = default;

void TriangleIndex::near(const Vec3& c, double half, std::vector<Index>& out) const {
  const CGAL::Bbox_3 query(c.x() - half, c.y() - half, c.z() - half, c.x() + half, c.y() + half, c.z() + half);
  const std::size_t first = out.size();
  impl_->tree.all_intersected_primitives(query, std::back_inserter(out));
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
}

}  // namespace soilbin
