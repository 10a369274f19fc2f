// libFuzzer target: the STL reader and the checks a user's tool goes through.
#include <cstdint>

#include "fuzz/fuzz_input.hpp"
#include "geometry/mesh.hpp"
#include "geometry/mesh_ops.hpp"
#include "geometry/stl.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = soilbin_fuzz::input_file(data, size, ".stl");
  try {
    soilbin::TriangleMesh mesh = soilbin::read_stl(path, 1.0);
    // Keep the expensive checks (self-intersection) to meshes of a sensible size.
    if (mesh.faces.size() <= 2000) soilbin::validate_tool_mesh(mesh, path);
  } catch (const soilbin::GeometryError&) {
  }
  return 0;
}
