// A tool mesh in the engine behaves like the analytic wall it stands for: a sphere bouncing
// off a tilted, finely tiled STL plate leaves it exactly as it leaves the plane; in a
// concave corner it rests on two contacts, on a convex edge on one.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "geometry/mesh_ops.hpp"
#include "geometry/shapes.hpp"
#include "geometry/stl.hpp"
#include "tests/helpers.hpp"

using namespace soilbin;
using namespace soilbin::testing;

namespace {

ToolModel make_tool(const TriangleMesh& mesh, double friction) {
  ToolModel t;
  t.name = "test";
  t.geometry = std::make_shared<ToolGeometry>(mesh);
  t.kn = t.ks = 1e9;
  t.friction = friction;
  return t;
}

struct Bounce { Vec3 velocity, spin; };

// A sphere launched at the surface z' = 0 of a frame turned by `tilt` about y; it lands at
// in-plane position (u, v) of that frame.
Bounce bounce(bool use_mesh, double tilt, double u, double v) {
  Model m = bare_model();
  m.damping.viscous = 0.3;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(tilt, Vec3::UnitY()).toRotationMatrix();
  if (use_mesh) {
    TriangleMesh plate = tiled_plate(0.2, 0.02, 8);  // 25 mm cells, shared edges and diagonals
    plate.transform(R, Vec3::Zero());
    const std::string path = (std::filesystem::temp_directory_path() / "soilbin_plate.stl").string();
    write_stl(path, plate, true);
    m.tools.push_back(make_tool(read_stl(path), 0.3));
    std::remove(path.c_str());
  } else {
    m.walls.push_back(plane(R * Vec3::UnitZ(), 0.0, 1e9, 0.3));
  }
  Data d;
  const double r = 0.01;
  const Vec3 normal = R * Vec3::UnitZ(), along = R * Vec3::UnitX(), side = R * Vec3::UnitY();
  const Vec3 speed = -0.4 * normal + 0.3 * along + 0.1 * side;
  // Start 2 mm above the surface, placed so as to land at (u, v).
  const double t_fly = 0.002 / 0.4;
  const Vec3 landing = u * along + v * side + r * normal;
  d.particles.add(landing - speed * t_fly, r, 2760, 1.1e4, 1.1e4, 0.3);
  d.particles.set_velocity(0, speed);
  choose_time_step(m, d, 0.02, 0.0);
  run_steps(m, d, static_cast<std::uint64_t>(0.03 / m.dt));
  return {d.particles.velocity[0], d.particles.spin[0]};
}

}  // namespace

TEST(Tool, TiltedStlPlateReboundsLikeThePlaneWall) {
  const double tilt = 20.0 * kPi / 180.0;
  // Inside a cell, on a grid edge, on a diagonal, on a shared vertex.
  for (const auto& at : {std::make_pair(0.011, 0.007), std::make_pair(0.0, 0.013), std::make_pair(0.0125, 0.0125),
                         std::make_pair(0.025, 0.025)}) {
    const Bounce wall = bounce(false, tilt, at.first, at.second);
    const Bounce mesh = bounce(true, tilt, at.first, at.second);
    EXPECT_NEAR((mesh.velocity - wall.velocity).norm(), 0.0, 0.01 * wall.velocity.norm())
        << "at " << at.first << ", " << at.second << ": " << mesh.velocity.transpose() << " vs " << wall.velocity.transpose();
    EXPECT_NEAR((mesh.spin - wall.spin).norm(), 0.0, 0.01 * wall.spin.norm());
    // The bounce itself is not trivial: normal restitution below 1, friction changed the spin.
    EXPECT_GT(wall.spin.norm(), 1.0);
  }
}

namespace {

// The L-shaped solid: floor arm z in [0, 0.05], wall arm x in [0, 0.05].
TriangleMesh l_shape() {
  return mesh_union(box_mesh(Vec3(0, -0.1, 0), Vec3(0.2, 0.1, 0.05)), box_mesh(Vec3(0, -0.1, 0), Vec3(0.05, 0.1, 0.2)));
}

struct Rest { std::size_t contacts; Vec3 velocity; Vec3 tool_force; double weight; };

Rest settle_on(const Vec3& start, const Vec3& gravity_direction) {
  Model m = bare_model();
  m.gravity = 9.81 * gravity_direction.normalized();
  m.damping.local = 0.7;
  m.damping.viscous = 0.3;
  m.tools.push_back(make_tool(l_shape(), 0.5));
  Data d;
  d.particles.add(start, 0.01, 2760, 1.1e4, 1.1e4, 0.5);
  choose_time_step(m, d, 0.1, 0.0);
  run_steps(m, d, static_cast<std::uint64_t>(0.5 / m.dt));
  return {d.tools[0].size(), d.particles.velocity[0], d.tools[0].force, 9.81 / d.particles.inv_mass[0]};
}

}  // namespace

TEST(Tool, ConcaveCornerTwoContactsAndRest) {
  const Rest rest = settle_on(Vec3(0.065, 0.0, 0.07), Vec3(-1, 0, -1));
  EXPECT_EQ(rest.contacts, 2u);
  EXPECT_LT(rest.velocity.norm(), 1e-5);
  // The tool carries the sphere's whole weight, along gravity.
  EXPECT_NEAR(rest.tool_force.norm(), rest.weight, 1e-3 * rest.weight);
  EXPECT_NEAR(rest.tool_force.x(), rest.tool_force.z(), 1e-3 * rest.weight);
}

TEST(Tool, ConvexEdgeOneContact) {
  // The floor arm's outer edge at x = 0.2, z = 0.05; gravity along the edge's bisector.
  const Rest rest = settle_on(Vec3(0.2 + 0.0075, 0.0, 0.05 + 0.0075), Vec3(-1, 0, -1));
  EXPECT_EQ(rest.contacts, 1u);
  EXPECT_LT(rest.velocity.norm(), 1e-5);
  EXPECT_NEAR(rest.tool_force.norm(), rest.weight, 1e-3 * rest.weight);
}
