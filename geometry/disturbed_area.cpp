// Alpha shapes with CGAL (a third CGAL translation unit; it compiles in about a minute).
#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <map>
#include <numeric>

#include "core/constants.hpp"
#include "geometry/disturbed_area.hpp"

namespace soilbin {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Alpha_shape_vertex_base_2<K>;
using Fb = CGAL::Alpha_shape_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Delaunay = CGAL::Delaunay_triangulation_2<K, Tds>;
using AlphaShape = CGAL::Alpha_shape_2<Delaunay>;

std::size_t root(std::vector<std::size_t>& parent, std::size_t x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

DisturbedRegion disturbed_region(const std::vector<Vec2>& centres, double particle_radius, double alpha_radius) {
  DisturbedRegion region;
  if (centres.size() < 3) {
    region.components = centres.size();
    region.area = static_cast<double>(centres.size()) * kPi * particle_radius * particle_radius;
    return region;
  }
  std::vector<K::Point_2> points;
  points.reserve(centres.size());
  for (const Vec2& c : centres) points.emplace_back(c.x(), c.y());
  AlphaShape shape(points.begin(), points.end(), K::FT(alpha_radius * alpha_radius), AlphaShape::REGULARIZED);
  // Interior triangles: their area, and their components (joined across shared edges).
  std::map<AlphaShape::Face_handle, std::size_t> index;
  for (auto f = shape.finite_faces_begin(); f != shape.finite_faces_end(); ++f)
    if (shape.classify(f) == AlphaShape::INTERIOR) {
      const std::size_t id = index.size();
      index[f] = id;
      region.core_area += std::abs(CGAL::to_double(K::Triangle_2(f->vertex(0)->point(), f->vertex(1)->point(),
                                                                 f->vertex(2)->point()).area()));
    }
  std::vector<std::size_t> parent(index.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (const auto& [face, id] : index)
    for (int k = 0; k < 3; ++k) {
      const auto other = face->neighbor(k);
      const auto it = index.find(other);
      if (it != index.end()) parent[root(parent, id)] = root(parent, it->second);
    }
  for (std::size_t k = 0; k < parent.size(); ++k) region.components += root(parent, k) == k;
  for (auto e = shape.alpha_shape_edges_begin(); e != shape.alpha_shape_edges_end(); ++e) {
    const auto segment = shape.segment(*e);
    const Vec2 a(segment.source().x(), segment.source().y()), b(segment.target().x(), segment.target().y());
    region.outline.push_back({a, b});
    region.perimeter += (b - a).norm();
  }
  const double widen = 0.5 * std::sqrt(3.0) * particle_radius;
  region.area = region.core_area + region.perimeter * widen +
                static_cast<double>(region.components) * kPi * widen * widen;
  return region;
}

}  // namespace soilbin
