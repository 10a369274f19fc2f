#pragma once
// Small scenes built directly in code for the analytic tests.
#include <cmath>
#include <cstring>
#include <vector>

#include "core/constants.hpp"
#include "sim/measure.hpp"
#include "sim/model.hpp"
#include "sim/timestep.hpp"
#include "sim/world.hpp"

namespace soilbin::testing {

// A model with no walls, no gravity and no damping: tests switch on what they need.
inline Model bare_model() {
  Model m;
  m.gravity = Vec3::Zero();
  m.damping.local = 0.0;
  m.damping.viscous = 0.0;
  m.neighbor_skin = 0.002;
  m.walls.clear();
  return m;
}

inline Wall plane(const Vec3& normal, double offset, double kn = 1e9, double friction = 0.5) {
  Wall w;
  w.normal = normal.normalized();
  w.offset = offset;
  w.kn = kn;
  w.ks = kn;
  w.friction = friction;
  return w;
}

// Bitwise equality of two arrays (for the reproducibility tests).
template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(static_cast<const void*>(a.data()), static_cast<const void*>(b.data()),
                                             a.size() * sizeof(T)) == 0;
}

inline double sphere_mass(double r, double density) { return density * 4.0 / 3.0 * kPi * r * r * r; }

}  // namespace soilbin::testing
