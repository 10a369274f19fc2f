#include "geometry/mesh.hpp"

#include <algorithm>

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

void TriangleMesh::transform(const Eigen::Matrix3d& rotation, const Vec3& translation) {
  for (Vec3& v : vertices) v = rotation * v + translation;
}

void TriangleMesh::scale(double factor) {
  for (Vec3& v : vertices) v *= factor;
}

}  // namespace soilbin
