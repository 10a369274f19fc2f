#include "geometry/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/constants.hpp"

namespace soilbin {

Vec3 TriangleMesh::face_normal(std::size_t f) const {
  const Vec3 n = (corner(f, 1) - corner(f, 0)).cross(corner(f, 2) - corner(f, 0));
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

double TriangleMesh::area() const {
  double a = 0.0;
  for (std::size_t f = 0; f < faces.size(); ++f)
    a += 0.5 * (corner(f, 1) - corner(f, 0)).cross(corner(f, 2) - corner(f, 0)).norm();
  return a;
}

double TriangleMesh::volume() const {
  double v = 0.0;
  for (std::size_t f = 0; f < faces.size(); ++f) v += corner(f, 0).dot(corner(f, 1).cross(corner(f, 2))) / 6.0;
  return v;
}

void TriangleMesh::bounds(Vec3& lo, Vec3& hi) const {
  lo = Vec3::Constant(1e300);
  hi = Vec3::Constant(-1e300);
  for (const Vec3& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
}

bool TriangleMesh::contains(const Vec3& p) const {
  // Each triangle subtends a signed solid angle (Van Oosterom & Strackee); they add up to
  // 4 pi inside and to 0 outside.
  double total = 0.0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Vec3 a = corner(f, 0) - p, b = corner(f, 1) - p, c = corner(f, 2) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    total += 2.0 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return total > 2.0 * kPi;
}

void TriangleMesh::transform(const Eigen::Matrix3d& rotation, const Vec3& translation) {
  for (Vec3& v : vertices) v = rotation * v + translation;
}

void TriangleMesh::canonicalize() {
  std::vector<Index> order(vertices.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<Index>(k);
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) {
    const Vec3 &u = vertices[a], &v = vertices[b];
    return u.x() != v.x() ? u.x() < v.x() : u.y() != v.y() ? u.y() < v.y() : u.z() < v.z();
  });
  std::vector<Index> new_index(vertices.size());
  std::vector<Vec3> sorted(vertices.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    new_index[order[k]] = static_cast<Index>(k);
    sorted[k] = vertices[order[k]];
  }
  vertices = std::move(sorted);
  for (auto& f : faces) {
    for (auto& v : f) v = new_index[v];
    // (a rotation of the corners keeps the orientation)
    while (f[0] > f[1] || f[0] > f[2]) f = {f[1], f[2], f[0]};
  }
  std::sort(faces.begin(), faces.end());
}

std::size_t TriangleMesh::weld(double tolerance) {
  // Vertices closer than `tolerance` become one: a hash on a grid of that spacing, looking
  // in the neighbouring cells too so that a pair straddling a cell boundary is not missed.
  std::map<std::array<long long, 3>, std::vector<Index>> grid;
  std::vector<Index> remap(vertices.size());
  std::vector<Vec3> kept;
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    const Vec3& x = vertices[v];
    const std::array<long long, 3> cell{std::llround(x.x() / tolerance), std::llround(x.y() / tolerance),
                                        std::llround(x.z() / tolerance)};
    Index found = static_cast<Index>(kept.size());
    for (long long dx = -1; dx <= 1 && found == kept.size(); ++dx)
      for (long long dy = -1; dy <= 1 && found == kept.size(); ++dy)
        for (long long dz = -1; dz <= 1 && found == kept.size(); ++dz) {
          auto it = grid.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
          if (it == grid.end()) continue;
          for (Index k : it->second)
            if ((kept[k] - x).norm() <= tolerance) {
              found = k;
              break;
            }
        }
    if (found == kept.size()) {
      kept.push_back(x);
      grid[cell].push_back(found);
    }
    remap[v] = found;
  }
  std::vector<std::array<Index, 3>> out;
  for (auto f : faces) {
    for (auto& v : f) v = remap[v];
    if (f[0] != f[1] && f[1] != f[2] && f[0] != f[2]) out.push_back(f);
  }
  const std::size_t dropped = faces.size() - out.size();
  vertices.swap(kept);
  faces.swap(out);
  return dropped;
}

void TriangleMesh::scale(double factor) {
  for (Vec3& v : vertices) v *= factor;
}

}  // namespace soilbin
