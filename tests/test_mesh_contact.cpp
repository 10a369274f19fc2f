// Sphere-mesh contact: the tree finds what brute force finds, and the contact semantics of
// DESIGN.md section 2 (one contact on flat tiling, one per face in a concave corner, one on a
// convex edge).
#include <gtest/gtest.h>

#include <random>

#include "geometry/mesh_ops.hpp"
#include "geometry/shapes.hpp"
#include "geometry/sphere_contact.hpp"

using namespace soilbin;

namespace {

double brute_force_distance(const TriangleMesh& m, const Vec3& c) {
  double best = 1e300;
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    int region;
    best = std::min(best, (c - closest_point_on_triangle(c, m.corner(f, 0), m.corner(f, 1), m.corner(f, 2), region)).norm());
  }
  return best;
}

// Inside a closed outward mesh: the solid angle it subtends is 4 pi (winding number 1).
bool inside_solid(const TriangleMesh& m, const Vec3& p) {
  double total = 0.0;
  for (std::size_t f = 0; f < m.faces.size(); ++f) {
    const Vec3 a = m.corner(f, 0) - p, b = m.corner(f, 1) - p, c = m.corner(f, 2) - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    total += 2.0 * std::atan2(a.dot(b.cross(c)), la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la);
  }
  return total > 2.0 * 3.14159265358979323846;
}

// An L-shaped solid: a concave edge along y where its two arms meet.
TriangleMesh l_shape() {
  return mesh_union(box_mesh(Vec3(0, -0.1, 0), Vec3(0.2, 0.1, 0.05)), box_mesh(Vec3(0, -0.1, 0), Vec3(0.05, 0.1, 0.2)));
}

void expect_matches_brute_force(const TriangleMesh& mesh, std::uint64_t seed) {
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

}  // namespace

TEST(MeshContact, TreeAndFeaturesAgreeWithBruteForce) {
  expect_matches_brute_force(box_mesh(Vec3(0, 0, 0), Vec3(0.1, 0.05, 0.2)), 1);
  expect_matches_brute_force(tiled_plate(0.2, 0.02, 5), 2);
  expect_matches_brute_force(l_shape(), 3);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> g(0, 0.05);
  std::vector<Vec3> cloud;
  for (int k = 0; k < 60; ++k) cloud.emplace_back(g(rng), g(rng), g(rng));
  expect_matches_brute_force(convex_hull(cloud), 5);
}

TEST(MeshContact, FlatTilingGivesOneContactAlsoOverSharedEdgesAndVertices) {
  const MeshTopology topo = build_topology(tiled_plate(0.2, 0.02, 4));  // 0.05 m cells, top at z = 0
  const TriangleIndex index(topo.mesh);
  std::vector<MeshContact> contacts;
  std::vector<Index> scratch;
  const double r = 0.01, h = 0.008;
  // Over a cell interior, over a grid edge, over a diagonal, over a shared vertex.
  for (const Vec3& c : {Vec3(0.013, 0.021, h), Vec3(0.0, 0.02, h), Vec3(0.025, 0.025, h), Vec3(0.0, 0.0, h),
                        Vec3(0.05, 0.05, h), Vec3(1e-13, 0.03, h)}) {
    sphere_mesh_contacts(topo, index, c, r, contacts, scratch);
    ASSERT_EQ(contacts.size(), 1u) << "at " << c.transpose();
    EXPECT_NEAR(contacts[0].distance, h, 1e-12);
    EXPECT_NEAR(contacts[0].normal.z(), 1.0, 1e-9);
  }
}

TEST(MeshContact, ConcaveCornerOnePerFaceConvexEdgeOne) {
  const TriangleMesh l = l_shape();
  const MeshTopology topo = build_topology(l);
  const TriangleIndex index(topo.mesh);
  std::vector<MeshContact> contacts;
  std::vector<Index> scratch;
  // In the inside corner where the floor z = 0.05 meets the wall x = 0.05.
  sphere_mesh_contacts(topo, index, Vec3(0.058, 0.0, 0.058), 0.01, contacts, scratch);
  ASSERT_EQ(contacts.size(), 2u);
  EXPECT_EQ(contacts[0].feature, ContactFeature::face);
  EXPECT_EQ(contacts[1].feature, ContactFeature::face);
  // On the outer convex edge of the floor arm (x = 0.2, z = 0.05), beyond both faces.
  const Vec3 c(0.205, 0.0, 0.055);
  sphere_mesh_contacts(topo, index, c, 0.01, contacts, scratch);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].feature, ContactFeature::edge);
  EXPECT_NEAR(contacts[0].normal.x(), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(contacts[0].normal.z(), std::sqrt(0.5), 1e-9);
  // On a convex corner of the box: one contact, at the vertex.
  sphere_mesh_contacts(topo, index, Vec3(0.205, 0.105, 0.055), 0.01, contacts, scratch);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].feature, ContactFeature::vertex);
}
