#pragma once
// Brute-force references for the sphere-mesh contact tests.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/sphere_contact.hpp"

namespace soilbin::testing {

inline double brute_force_distance(const TriangleMesh& m, const Vec3& c) {
  double best = 1e300;
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    int region;
    best = std::min(best, (c - closest_point_on_triangle(c, m.corner(f, 0), m.corner(f, 1), m.corner(f, 2), region)).norm());
  }
  return best;
}

inline bool inside_solid(const TriangleMesh& m, const Vec3& p) { return m.contains(p); }

inline void expect_matches_brute_force(const TriangleMesh& mesh, std::uint64_t seed) {
  const MeshTopology topo = build_topology(mesh);
  const TriangleIndex index(topo.mesh);
  Vec3 lo, hi;
  mesh.bounds(lo, hi);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<MeshContact> contacts;
  std::vector<Index> scratch;
  int touching = 0;
  for (int s = 0; s < 10000; ++s) {
    const Vec3 c = lo - Vec3::Constant(0.03) + (hi - lo + Vec3::Constant(0.06)).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
    const double r = 0.01;
    const double d = brute_force_distance(mesh, c);
    sphere_mesh_contacts(topo, index, c, r, contacts, scratch);
    double nearest = 1e300;
    for (const MeshContact& k : contacts) {
      nearest = std::min(nearest, k.distance);
      EXPECT_GE(k.distance, d - 1e-12);
      EXPECT_LT(k.distance, r);
    }
    // Outside the solid and within reach, the nearest feature always makes a contact.
    if (d >= r) {
      EXPECT_TRUE(contacts.empty());
    } else if (!inside_solid(mesh, c)) {
      // Outside the solid and within reach: the nearest feature always makes a contact.
      ASSERT_FALSE(contacts.empty()) << "missed a contact at " << c.transpose();
      EXPECT_NEAR(nearest, d, 1e-12);
      ++touching;
    }
  }
  EXPECT_GT(touching, 200);
}

}  // namespace soilbin::testing
