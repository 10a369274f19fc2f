#pragma once
// A small deterministic snapshot for the rendering tests: a lattice of spheres in a
// 0.30 x 0.20 x 0.12 m bin, moving and displaced around a box-shaped tool, with a force
// network between lattice neighbours and a few tool contacts. Nothing here is random.
#include <cmath>

#include "geometry/shapes.hpp"
#include "sim/snapshot.hpp"

namespace soilbin::testing {

inline Snapshot lattice_snapshot() {
  Snapshot s;
  s.scene = "synthetic";
  s.time = 0.2;
  s.tip = 0.19;
  s.tool_speed = 0.8;
  s.tool_lateral = 0.0;
  s.bin_lo = Vec3(0.0, -0.1, 0.0);
  s.bin_hi = Vec3(0.3, 0.1, 0.12);
  s.diameter = 0.02;
  const double d = 0.02;
  const int nx = 15, ny = 10, nz = 6;
  auto index = [&](int i, int j, int k) { return static_cast<Index>((i * ny + j) * nz + k); };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        const Vec3 x(0.01 + d * i, -0.09 + d * j, 0.01 + d * k);
        // Fast near the tool's point (0.19, 0, 0.07), still far from it.
        const double r2 = (x - Vec3(0.19, 0.0, 0.07)).squaredNorm();
        const double speed = 0.8 * std::exp(-r2 / (2 * 0.04 * 0.04));
        s.position.push_back(x);
        s.velocity.push_back(Vec3(speed * 0.8, 0.0, speed * 0.6));
        s.start.push_back(x - Vec3(0.05 * speed, 0.0, 0.03 * speed));
        s.radius.push_back(0.5 * d);
      }
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
        for (int axis = 0; axis < 3; ++axis) {
          const int a = i + (axis == 0), b = j + (axis == 1), c = k + (axis == 2);
          if (a >= nx || b >= ny || c >= nz) continue;
          s.link.push_back({index(i, j, k), index(a, b, c)});
          // Heavier links lower down and near the tool; bonded every third.
          const double f = 2.0 + 3.0 * (nz - k) + 20.0 * std::exp(-std::pow(i - 9.0, 2) / 8.0);
          s.link_force.push_back(static_cast<float>(f));
          s.link_bonded.push_back((i + j + k) % 3 == 0 ? 1 : 0);
        }
  // Three bonds broken in front of the tool.
  for (int k = 1; k < 4; ++k) s.broken_bond.push_back({index(10, 5, k), index(10, 5, k + 1)});
  s.tool = box_mesh(Vec3(0.19, -0.015, 0.05), Vec3(0.23, 0.015, 0.20));
  for (int k = 2; k < 5; ++k) {
    const Index p = index(9, 5, k);
    s.tool_particle.push_back(p);
    s.tool_point.push_back(Vec3(0.19, s.position[p].y(), s.position[p].z()));
    s.tool_force.push_back(15.0f);
  }
  return s;
}

}  // namespace soilbin::testing
