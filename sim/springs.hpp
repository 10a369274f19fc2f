#pragma once
// Two small laws of linear springs shared by the contact and bond models.
#include <cmath>

#include "core/vec.hpp"

namespace soilbin {

// Springs in series: the contact of two particles whose own stiffnesses are a and b.
inline double in_series(double a, double b) { return (a + b) > 0.0 ? a * b / (a + b) : 0.0; }

// Keep the magnitude of a stored shear vector while removing its component along the
// unit normal n: this carries shear history into the current contact plane as the plane
// turns. The plane turns little per step, so the rescaling 1/sqrt(1 - x) is a short series.
inline Vec3 rotate_into_plane(const Vec3& stored, const Vec3& n) {
  const double along = n.dot(stored);
  if (along == 0.0) return stored;
  const double old2 = stored.squaredNorm();
  const double x = along * along / old2;  // sin^2 of the stored vector's tilt out of the plane
  double scale;
  if (x < 1e-4) scale = 1.0 + x * (0.5 + 0.375 * x);  // error below 4e-13
  else if (x < 1.0) scale = 1.0 / std::sqrt(1.0 - x);
  else return Vec3::Zero();
  return (stored - along * n) * scale;
}

}  // namespace soilbin
