#include "app/vtk.hpp"

#include <cstdint>
#include <cstring>
#include <string>

#include "core/atomic_file.hpp"
#include "sim/checkpoint.hpp"

namespace soilbin {

namespace {

// Legacy VTK binary data is big-endian.
void put_float(std::string& out, double v) {
  const float f = static_cast<float>(v);
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  for (int k = 3; k >= 0; --k) out.push_back(static_cast<char>((bits >> (8 * k)) & 0xffu));
}

void put_int(std::string& out, std::int32_t v) {
  const auto bits = static_cast<std::uint32_t>(v);
  for (int k = 3; k >= 0; --k) out.push_back(static_cast<char>((bits >> (8 * k)) & 0xffu));
}

template <class Get>
void vectors(std::string& out, const char* name, std::size_t n, Get get) {
  out += std::string("VECTORS ") + name + " float\n";
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 v = get(k);
    put_float(out, v.x()); put_float(out, v.y()); put_float(out, v.z());
  }
  out += "\n";
}

template <class Get>
void scalars(std::string& out, const char* name, std::size_t n, Get get) {
  out += std::string("SCALARS ") + name + " float 1\nLOOKUP_TABLE default\n";
  for (std::size_t k = 0; k < n; ++k) put_float(out, get(k));
  out += "\n";
}

}  // namespace

void write_particles_vtk(const std::string& path, const Data& d) {
  const Particles& p = d.particles;
  const std::size_t n = p.size();
  std::string out = "# vtk DataFile Version 3.0\nsoilbin particles t = " + std::to_string(d.time) +
                    " s\nBINARY\nDATASET POLYDATA\nPOINTS " + std::to_string(n) + " float\n";
  for (std::size_t k = 0; k < n; ++k) {
    put_float(out, p.position[k].x()); put_float(out, p.position[k].y()); put_float(out, p.position[k].z());
  }
  out += "\nVERTICES " + std::to_string(n) + " " + std::to_string(2 * n) + "\n";
  for (std::size_t k = 0; k < n; ++k) {
    put_int(out, 1);
    put_int(out, static_cast<std::int32_t>(k));
  }
  out += "\nPOINT_DATA " + std::to_string(n) + "\n";
  scalars(out, "radius", n, [&](std::size_t k) { return p.radius[k]; });
  scalars(out, "speed", n, [&](std::size_t k) { return p.velocity[k].norm(); });
  scalars(out, "id", n, [&](std::size_t k) { return static_cast<double>(p.id[k]); });
  vectors(out, "velocity", n, [&](std::size_t k) { return p.velocity[k]; });
  vectors(out, "displacement", n, [&](std::size_t k) { return Vec3(p.position[k] - p.start[k]); });
  vectors(out, "force", n, [&](std::size_t k) { return p.force[k]; });
  write_file_atomically(path, out);
}

void write_mesh_vtk(const std::string& path, const TriangleMesh& m) {
  std::string out = "# vtk DataFile Version 3.0\nsoilbin tool\nBINARY\nDATASET POLYDATA\nPOINTS " +
                    std::to_string(m.vertices.size()) + " float\n";
  for (const Vec3& v : m.vertices) {
    put_float(out, v.x()); put_float(out, v.y()); put_float(out, v.z());
  }
  out += "\nPOLYGONS " + std::to_string(m.faces.size()) + " " + std::to_string(4 * m.faces.size()) + "\n";
  for (const auto& f : m.faces) {
    put_int(out, 3);
    for (Index v : f) put_int(out, static_cast<std::int32_t>(v));
  }
  out += "\n";
  write_file_atomically(path, out);
}

}  // namespace soilbin
