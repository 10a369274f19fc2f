#include "geometry/shapes.hpp"

#include <cmath>
#include <map>
#include <tuple>
#include <vector>

#include "core/constants.hpp"

namespace soilbin {

TriangleMesh box_mesh(const Vec3& lo, const Vec3& hi) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  // Each quad counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.faces.push_back({static_cast<Index>(q[0]), static_cast<Index>(q[1]), static_cast<Index>(q[2])});
    m.faces.push_back({static_cast<Index>(q[0]), static_cast<Index>(q[2]), static_cast<Index>(q[3])});
  }
  return m;
}

TriangleMesh tiled_plate(double size, double thickness, int cells) {
  // A box whose six faces are each a cells x cells grid (shared vertices, closed).
  TriangleMesh m;
  std::map<std::tuple<int, int, int>, Index> index;
  const double h = size / cells;
  auto vertex = [&](int i, int j, int k) {
    const auto key = std::make_tuple(i, j, k);
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const Index id = static_cast<Index>(m.vertices.size());
    m.vertices.emplace_back(-0.5 * size + i * h, -0.5 * size + j * h, k == 0 ? -thickness : 0.0);
    index.emplace(key, id);
    return id;
  };
  // Top (z = 0, normal +z) and bottom (z = -t, normal -z) grids.
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j) {
      const Index a = vertex(i, j, 1), b = vertex(i + 1, j, 1), c = vertex(i + 1, j + 1, 1), d = vertex(i, j + 1, 1);
      m.faces.push_back({a, b, c});
      m.faces.push_back({a, c, d});
      const Index e = vertex(i, j, 0), f = vertex(i + 1, j, 0), g = vertex(i + 1, j + 1, 0), q = vertex(i, j + 1, 0);
      m.faces.push_back({e, g, f});
      m.faces.push_back({e, q, g});
    }
  // Four side strips joining the grids' borders.
  for (int s = 0; s < cells; ++s) {
    auto side = [&](Index top0, Index top1, Index bot0, Index bot1) {
      m.faces.push_back({bot0, bot1, top1});
      m.faces.push_back({bot0, top1, top0});
    };
    side(vertex(s, 0, 1), vertex(s + 1, 0, 1), vertex(s, 0, 0), vertex(s + 1, 0, 0));                  // y = -size/2
    side(vertex(cells, s, 1), vertex(cells, s + 1, 1), vertex(cells, s, 0), vertex(cells, s + 1, 0));  // x = +size/2
    side(vertex(s + 1, cells, 1), vertex(s, cells, 1), vertex(s + 1, cells, 0), vertex(s, cells, 0));  // y = +size/2
    side(vertex(0, s + 1, 1), vertex(0, s, 1), vertex(0, s + 1, 0), vertex(0, s, 0));                  // x = -size/2
  }
  return m;
}

}  // namespace soilbin

namespace soilbin {

TriangleMesh penetrometer_mesh(double base_radius, double half_angle_deg, double shaft_radius, double top,
                               int segments) {
  if (!(shaft_radius > 0.0 && shaft_radius <= base_radius) || segments < 3)
    throw GeometryError("penetrometer: the shaft must be thinner than the cone's base, with 3 or more facets");
  const double base_z = base_radius / std::tan(half_angle_deg * kPi / 180.0);
  if (!(top > base_z)) throw GeometryError("penetrometer: the shaft's top must lie above the cone's base");
  TriangleMesh m;
  const Index apex = 0;
  m.vertices.emplace_back(0.0, 0.0, 0.0);
  // Rings: the cone's base, the shaft's foot (on the base plane), the shaft's top.
  const bool shoulder = shaft_radius < base_radius;
  auto ring = [&](double r, double z) {
    const Index first = static_cast<Index>(m.vertices.size());
    for (int k = 0; k < segments; ++k) {
      const double a = 2.0 * kPi * k / segments;
      m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
    return first;
  };
  const Index base = ring(base_radius, base_z);
  const Index foot = shoulder ? ring(shaft_radius, base_z) : base;
  const Index head = ring(shaft_radius, top);
  const Index lid = static_cast<Index>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, top);
  auto at = [&](Index first, int k) { return first + static_cast<Index>((k + segments) % segments); };
  for (int k = 0; k < segments; ++k) {
    m.faces.push_back({apex, at(base, k + 1), at(base, k)});  // cone, seen from outside (below)
    if (shoulder) {  // the flat shoulder, facing up
      m.faces.push_back({at(base, k), at(base, k + 1), at(foot, k + 1)});
      m.faces.push_back({at(base, k), at(foot, k + 1), at(foot, k)});
    }
    m.faces.push_back({at(foot, k), at(foot, k + 1), at(head, k + 1)});  // shaft
    m.faces.push_back({at(foot, k), at(head, k + 1), at(head, k)});
    m.faces.push_back({lid, at(head, k), at(head, k + 1)});  // lid, facing up
  }
  return m;
}

TriangleMesh joined(const std::vector<TriangleMesh>& parts) {
  TriangleMesh out;
  for (const TriangleMesh& p : parts) {
    const Index offset = static_cast<Index>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), p.vertices.begin(), p.vertices.end());
    for (const auto& f : p.faces) out.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
  }
  return out;
}

}  // namespace soilbin
