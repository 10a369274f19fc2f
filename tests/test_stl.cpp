// STL input and output, and the validation every tool mesh goes through.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "geometry/mesh_ops.hpp"
#include "geometry/shapes.hpp"
#include "geometry/stl.hpp"

using namespace soilbin;

namespace {

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("soilbin_" + name)).string();
}

std::string data(const std::string& name) { return std::string(SOILBIN_TEST_DATA) + "/stl/" + name; }

// Runs `f` and returns the GeometryError's message ("" if nothing was thrown).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace

TEST(Stl, RoundTripKeepsEveryVertexAsciiAndBinary) {
  TriangleMesh m = tiled_plate(0.3, 0.01, 3);
  m.transform(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix(), Vec3(0.1, -0.2, 0.3));
  for (bool binary : {false, true}) {
    const std::string path = temp(binary ? "round.stl" : "round_ascii.stl");
    write_stl(path, m, binary);
    const TriangleMesh back = read_stl(path);
    ASSERT_EQ(back.vertices.size(), m.vertices.size()) << (binary ? "binary" : "ascii");
    ASSERT_EQ(back.faces.size(), m.faces.size());
    // Binary STL stores floats; ASCII keeps 17 digits.
    const double tol = binary ? 1e-7 : 1e-15;
    for (std::size_t f = 0; f < m.faces.size(); ++f)
      for (int k = 0; k < 3; ++k) EXPECT_NEAR((back.corner(f, k) - m.corner(f, k)).norm(), 0.0, tol);
    std::remove(path.c_str());
  }
}

TEST(Stl, MillimetreFileScalesWithUnits) {
  TriangleMesh m = box_mesh(Vec3(0, 0, 0), Vec3(500, 30, 90));  // a shank written in mm
  const std::string path = temp("mm.stl");
  write_stl(path, m, true);
  TriangleMesh as_metres = read_stl(path);
  const std::string message = error_of([&] { validate_tool_mesh(as_metres, path); });
  EXPECT_TRUE(contains(message, "units = \"mm\"")) << message;
  TriangleMesh scaled = read_stl(path, 0.001);
  EXPECT_TRUE(error_of([&] { validate_tool_mesh(scaled, path); }).empty());
  Vec3 lo, hi;
  scaled.bounds(lo, hi);
  EXPECT_NEAR(hi.x(), 0.5, 1e-9);
  std::remove(path.c_str());
}

TEST(Stl, BrokenFilesAreRefusedNamingTheFile) {
  const char* cases[][2] = {
      {"truncated_binary.stl", "truncated"},
      {"malformed_ascii.stl", "cannot be parsed"},
      {"nan_vertex.stl", "non-finite"},
      {"empty.stl", "empty"},
  };
  for (const auto& c : cases) {
    const std::string message = error_of([&] { read_stl(data(c[0])); });
    EXPECT_TRUE(contains(message, c[1])) << c[0] << ": " << message;
    EXPECT_TRUE(contains(message, c[0])) << "names the file: " << message;
  }
}

TEST(Stl, InvalidToolMeshesAreRefusedOrRepaired) {
  const char* refused[][2] = {
      {"zero_area_face.stl", "degenerate"},
      {"open_box.stl", "not closed"},
      {"non_manifold.stl", "not manifold"},
      {"self_intersecting.stl", "intersects itself"},
  };
  for (const auto& c : refused) {
    TriangleMesh m = read_stl(data(c[0]));
    const std::string message = error_of([&] { validate_tool_mesh(m, data(c[0])); });
    EXPECT_TRUE(contains(message, c[1])) << c[0] << ": " << message;
    EXPECT_TRUE(contains(message, c[0])) << "names the file: " << message;
  }
  // Inside-out and inconsistently oriented boxes are safe to repair, and the repair is said.
  for (const char* name : {"inward_box.stl", "mixed_orientation_box.stl"}) {
    TriangleMesh m = read_stl(data(name));
    MeshCheck check;
    EXPECT_TRUE(error_of([&] { check = validate_tool_mesh(m, data(name)); }).empty()) << name;
    EXPECT_FALSE(check.repairs.empty()) << name;
    EXPECT_TRUE(check.outward) << name;
    EXPECT_GT(m.volume(), 0.0) << name;
  }
}

TEST(Stl, CanonicalMeshIsTheSameWhateverTheOrderItWasMadeIn) {
  TriangleMesh box = box_mesh(Vec3(0, 0, 0), Vec3(1, 2, 3));
  TriangleMesh shuffled = box;
  // Vertices in reverse order, every face's corners rotated, the faces reversed.
  const std::size_t n = box.vertices.size();
  for (std::size_t k = 0; k < n; ++k) shuffled.vertices[k] = box.vertices[n - 1 - k];
  for (std::size_t f = 0; f < box.faces.size(); ++f) {
    const auto& c = box.faces[box.faces.size() - 1 - f];
    const auto at = [&](std::size_t i) { return static_cast<Index>(n - 1 - c[i]); };
    shuffled.faces[f] = {at(1), at(2), at(0)};
  }
  ASSERT_NE(shuffled.vertices, box.vertices);
  box.canonicalize();
  shuffled.canonicalize();
  EXPECT_EQ(shuffled.vertices, box.vertices);
  EXPECT_EQ(shuffled.faces, box.faces);
  EXPECT_NEAR(box.volume(), 6.0, 1e-12) << "the faces keep their outward orientation";
  for (std::size_t k = 1; k < n; ++k)
    EXPECT_TRUE(std::lexicographical_compare(box.vertices[k - 1].data(), box.vertices[k - 1].data() + 3,
                                             box.vertices[k].data(), box.vertices[k].data() + 3));
}
