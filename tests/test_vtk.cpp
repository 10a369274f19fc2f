// VTK legacy output: the header ParaView expects and big-endian float data in place.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "app/vtk.hpp"
#include "geometry/shapes.hpp"

using namespace soilbin;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

float big_endian_float(const std::string& s, std::size_t at) {
  std::uint32_t bits = 0;
  for (int k = 0; k < 4; ++k) bits = (bits << 8) | static_cast<unsigned char>(s[at + k]);
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

}  // namespace

TEST(Vtk, ParticlesFileHasHeaderPointsAndFields) {
  Data d;
  d.particles.add(Vec3(0.25, -0.5, 1.5), 0.01, 2760, 1e4, 1e4, 0.5);
  d.particles.add(Vec3(1, 2, 3), 0.02, 2760, 1e4, 1e4, 0.5);
  d.particles.set_velocity(1, Vec3(0, 0, -2));
  const std::string path = (std::filesystem::temp_directory_path() / "soilbin_particles.vtk").string();
  write_particles_vtk(path, d);
  const std::string s = slurp(path);
  ASSERT_EQ(s.rfind("# vtk DataFile Version 3.0\n", 0), 0u);
  const std::size_t points = s.find("POINTS 2 float\n");
  ASSERT_NE(points, std::string::npos);
  const std::size_t at = points + std::strlen("POINTS 2 float\n");
  EXPECT_FLOAT_EQ(big_endian_float(s, at), 0.25f);
  EXPECT_FLOAT_EQ(big_endian_float(s, at + 4), -0.5f);
  EXPECT_FLOAT_EQ(big_endian_float(s, at + 20), 3.0f);
  for (const char* field : {"SCALARS radius", "SCALARS speed", "VECTORS velocity", "VECTORS displacement", "VECTORS force"})
    EXPECT_NE(s.find(field), std::string::npos) << field;
  const std::size_t speed = s.find("SCALARS speed float 1\nLOOKUP_TABLE default\n");
  EXPECT_FLOAT_EQ(big_endian_float(s, speed + std::strlen("SCALARS speed float 1\nLOOKUP_TABLE default\n") + 4), 2.0f);
  std::remove(path.c_str());
}

TEST(Vtk, MeshFileListsEveryTriangle) {
  const TriangleMesh box = box_mesh(Vec3(0, 0, 0), Vec3(1, 1, 1));
  const std::string path = (std::filesystem::temp_directory_path() / "soilbin_mesh.vtk").string();
  write_mesh_vtk(path, box);
  const std::string s = slurp(path);
  EXPECT_NE(s.find("POINTS 8 float\n"), std::string::npos);
  EXPECT_NE(s.find("POLYGONS 12 48\n"), std::string::npos);
  std::remove(path.c_str());
}
