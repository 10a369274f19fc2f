#include "geometry/frontal_area.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace soilbin {

namespace {

struct Raster {
  double y0 = 0.0, z0 = 0.0, cell = 0.0;
  long ny = 0, nz = 0;
  std::vector<std::uint8_t> on;  // row-major in z, then y
  double y_of(long i) const { return y0 + (static_cast<double>(i) + 0.5) * cell; }
  double z_of(long k) const { return z0 + (static_cast<double>(k) + 0.5) * cell; }
};

// Marks the cells whose centres lie in the triangle (a, b, c) of the (y, z) plane.
void fill_triangle(Raster& r, const Vec3& a, const Vec3& b, const Vec3& c) {
  const double ay = a.y(), az = a.z(), by = b.y(), bz = b.z(), cy = c.y(), cz = c.z();
  const double det = (by - ay) * (cz - az) - (cy - ay) * (bz - az);
  if (std::abs(det) < 1e-18) return;  // seen edge-on: its neighbours cover its outline
  const double lo_y = std::min({ay, by, cy}), hi_y = std::max({ay, by, cy});
  const double lo_z = std::min({az, bz, cz}), hi_z = std::max({az, bz, cz});
  const long i0 = std::max(0L, static_cast<long>(std::floor((lo_y - r.y0) / r.cell)));
  const long i1 = std::min(r.ny - 1, static_cast<long>(std::floor((hi_y - r.y0) / r.cell)));
  const long k0 = std::max(0L, static_cast<long>(std::floor((lo_z - r.z0) / r.cell)));
  const long k1 = std::min(r.nz - 1, static_cast<long>(std::floor((hi_z - r.z0) / r.cell)));
  const double tolerance = 1e-12 * std::abs(det);
  for (long k = k0; k <= k1; ++k) {
    const double z = r.z_of(k);
    for (long i = i0; i <= i1; ++i) {
      const double y = r.y_of(i);
      // Barycentric weights of (y, z), each of the sign of det inside the triangle.
      const double wb = (y - ay) * (cz - az) - (cy - ay) * (z - az);
      const double wc = (by - ay) * (z - az) - (y - ay) * (bz - az);
      const double wa = det - wb - wc;
      const bool inside = det > 0 ? (wa >= -tolerance && wb >= -tolerance && wc >= -tolerance)
                                  : (wa <= tolerance && wb <= tolerance && wc <= tolerance);
      if (inside) r.on[static_cast<std::size_t>(k * r.ny + i)] = 1;
    }
  }
}

}  // namespace

FrontalProfile frontal_profile(const TriangleMesh& mesh, double surface_z, double cell, double band) {
  if (!(cell > 0.0) || !(band >= cell)) throw GeometryError("frontal_profile: the cell must be > 0 and the band at least a cell");
  FrontalProfile p;
  p.cell = cell;
  p.band = band;
  if (mesh.faces.empty()) return p;
  Vec3 lo, hi;
  mesh.bounds(lo, hi);
  if (lo.z() >= surface_z) return p;
  Raster r;
  r.cell = cell;
  r.y0 = lo.y();
  r.z0 = lo.z();
  r.ny = static_cast<long>(std::ceil((hi.y() - lo.y()) / cell)) + 1;
  // Rows whose centres lie below the surface only.
  r.nz = std::max(0L, static_cast<long>(std::ceil((surface_z - lo.z()) / cell - 0.5)));
  r.on.assign(static_cast<std::size_t>(r.ny * r.nz), 0);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) fill_triangle(r, mesh.corner(f, 0), mesh.corner(f, 1), mesh.corner(f, 2));

  p.deepest = surface_z - lo.z();
  p.width_by_band.assign(static_cast<std::size_t>(std::ceil(p.deepest / band)), 0.0);
  long cells_on = 0;
  for (long k = 0; k < r.nz; ++k) {
    long in_row = 0;
    for (long i = 0; i < r.ny; ++i) in_row += r.on[static_cast<std::size_t>(k * r.ny + i)];
    cells_on += in_row;
    const double depth = surface_z - r.z_of(k);
    const std::size_t b = std::min(p.width_by_band.size() - 1, static_cast<std::size_t>(depth / band));
    p.width_by_band[b] = std::max(p.width_by_band[b], static_cast<double>(in_row) * cell);
  }
  p.area = static_cast<double>(cells_on) * cell * cell;
  return p;
}

}  // namespace soilbin
