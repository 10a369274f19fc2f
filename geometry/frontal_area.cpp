#include "geometry/frontal_area.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

namespace soilbin {

namespace {

struct Raster {
  double y0 = 0.0, z0 = 0.0, cell = 0.0;
  long ny = 0, nz = 0;
  std::vector<std::uint8_t> on;  // row-major in z, then y
  double y_of(long i) const { return y0 + (static_cast<double>(i) + 0.5) * cell; }
  double z_of(long k) const { return z0 + (static_cast<double>(k) + 0.5) * cell; }
};

// Whether a point on the edge p -> q of a counter-clockwise triangle (y to the right, z up)
// belongs to it: only on its left and top edges, so that a cell centre lying exactly on the
// outline counts on one side of it only (a 30 mm shank is 30 cells wide, not 31).
bool top_or_left(double py, double pz, double qy, double qz) { return qz < pz || (qz == pz && qy < py); }

// Marks the cells whose centres lie in the triangle (a, b, c) of the (y, z) plane.
void fill_triangle(Raster& r, Vec3 a, Vec3 b, Vec3 c) {
  double det = (b.y() - a.y()) * (c.z() - a.z()) - (c.y() - a.y()) * (b.z() - a.z());
  if (std::abs(det) < 1e-18) return;  // seen edge-on: its neighbours cover its outline
  if (det < 0) {
    std::swap(b, c);
    det = -det;
  }
  const Vec3 corner[3] = {a, b, c};
  bool owns_edge[3];
  for (int e = 0; e < 3; ++e)
    owns_edge[e] = top_or_left(corner[e].y(), corner[e].z(), corner[(e + 1) % 3].y(), corner[(e + 1) % 3].z());
  const double lo_y = std::min({a.y(), b.y(), c.y()}), hi_y = std::max({a.y(), b.y(), c.y()});
  const double lo_z = std::min({a.z(), b.z(), c.z()}), hi_z = std::max({a.z(), b.z(), c.z()});
  const long i0 = std::max(0L, static_cast<long>(std::floor((lo_y - r.y0) / r.cell)));
  const long i1 = std::min(r.ny - 1, static_cast<long>(std::floor((hi_y - r.y0) / r.cell)));
  const long k0 = std::max(0L, static_cast<long>(std::floor((lo_z - r.z0) / r.cell)));
  const long k1 = std::min(r.nz - 1, static_cast<long>(std::floor((hi_z - r.z0) / r.cell)));
  const double tolerance = 1e-12 * det;  // a centre this close to an edge lies on it
  for (long k = k0; k <= k1; ++k) {
    const double z = r.z_of(k);
    for (long i = i0; i <= i1; ++i) {
      const double y = r.y_of(i);
      bool inside = true;
      for (int e = 0; e < 3 && inside; ++e) {
        const Vec3& p = corner[e];
        const Vec3& q = corner[(e + 1) % 3];
        // Positive inside a counter-clockwise triangle.
        const double side = (q.y() - p.y()) * (z - p.z()) - (q.z() - p.z()) * (y - p.y());
        inside = side > tolerance || (side >= -tolerance && owns_edge[e]);
      }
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
  // Rows whose centres lie below the surface only (counted, so that no rounding of a division
  // adds or drops the row at the surface).
  while (r.z_of(r.nz) < surface_z) ++r.nz;
  r.on.assign(static_cast<std::size_t>(r.ny * r.nz), 0);
  for (std::size_t f = 0; f < mesh.faces.size(); ++f) fill_triangle(r, mesh.corner(f, 0), mesh.corner(f, 1), mesh.corner(f, 2));

  p.deepest = surface_z - lo.z();
  if (r.nz == 0) return p;  // the tool only grazes the surface, less than half a cell deep
  // Bands from the deepest row's centre (not from p.deepest, which rounding can push past a
  // band's edge: 0.5 - 0.35 is 0.15000000000000002).
  p.width_by_band.assign(static_cast<std::size_t>(std::floor((surface_z - r.z_of(0)) / band)) + 1, 0.0);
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
