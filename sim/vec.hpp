#pragma once
// Small vocabulary shared by the whole engine.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <cmath>
#include <cstdint>

namespace soilbin {

using Vec3 = Eigen::Vector3d;
using Index = std::uint32_t;

// Springs in series: the contact of two particles whose own stiffnesses are a and b.
inline double in_series(double a, double b) { return (a + b) > 0.0 ? a * b / (a + b) : 0.0; }

// Keep the magnitude of a stored shear vector while removing its component along n:
// this carries shear history into the current contact plane as the plane turns.
inline Vec3 rotate_into_plane(const Vec3& stored, const Vec3& n) {
  const double old2 = stored.squaredNorm();
  if (old2 == 0.0) return stored;
  Vec3 projected = stored - n * n.dot(stored);
  const double new2 = projected.squaredNorm();
  if (new2 == 0.0) return Vec3::Zero();
  return projected * std::sqrt(old2 / new2);
}

}  // namespace soilbin
