// The CGAL side of meshes: STL reading and writing, validation, hulls and unions.
// (Each CGAL translation unit costs about a minute to compile: keep them few.)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/convex_hull_3.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <fstream>
#include <sstream>

#include "geometry/mesh_ops.hpp"
#include "geometry/stl.hpp"

namespace soilbin {

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Surface = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::vector<Point> to_points(const TriangleMesh& m) {
  std::vector<Point> out;
  out.reserve(m.vertices.size());
  for (const Vec3& v : m.vertices) out.emplace_back(v.x(), v.y(), v.z());
  return out;
}

std::vector<std::vector<std::size_t>> to_polygons(const TriangleMesh& m) {
  std::vector<std::vector<std::size_t>> out;
  out.reserve(m.faces.size());
  for (const auto& f : m.faces) out.push_back({f[0], f[1], f[2]});
  return out;
}

Surface to_surface(const TriangleMesh& m) {
  Surface s;
  PMP::polygon_soup_to_polygon_mesh(to_points(m), to_polygons(m), s);
  return s;
}

TriangleMesh from_surface(const Surface& s) {
  TriangleMesh m;
  std::vector<Index> index(s.number_of_vertices() + s.number_of_removed_vertices(), 0);
  for (auto v : s.vertices()) {
    index[v.idx()] = static_cast<Index>(m.vertices.size());
    const Point& p = s.point(v);
    m.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto f : s.faces()) {
    std::array<Index, 3> tri{};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(s.halfedge(f), s)) {
      if (k < 3) tri[k] = index[v.idx()];
      ++k;
    }
    if (k != 3) throw GeometryError("mesh has a face with " + std::to_string(k) + " corners; triangles only");
    m.faces.push_back(tri);
  }
  return m;
}

bool degenerate(const TriangleMesh& m, std::size_t f) {
  const auto& t = m.faces[f];
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Vec3 e1 = m.corner(f, 1) - m.corner(f, 0), e2 = m.corner(f, 2) - m.corner(f, 0);
  const double scale = std::max(e1.squaredNorm(), e2.squaredNorm());
  return e1.cross(e2).squaredNorm() <= 1e-24 * scale * scale;
}

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace

TriangleMesh read_stl(const std::string& path, double to_metres) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw GeometryError("STL " + path + ": cannot open the file");
  in.seekg(0, std::ios::end);
  const auto size = static_cast<long long>(in.tellg());
  in.seekg(0, std::ios::beg);
  if (size <= 0) throw GeometryError("STL " + path + ": the file is empty");
  // A binary STL announces its triangle count: check it against the file size first,
  // so that a truncated file is named as such (CGAL would fall back to ASCII and fail).
  {
    char head[80];
    std::uint32_t count = 0;
    in.read(head, 80);
    in.read(reinterpret_cast<char*>(&count), 4);
    const bool ascii = std::string(head, std::min<std::size_t>(5, 80)) == "solid";
    in.clear();
    in.seekg(0, std::ios::beg);
    if (!ascii && size >= 84 && size != 84 + 50LL * count)
      throw GeometryError("STL " + path + ": truncated or padded binary file (header says " + std::to_string(count) +
                          " triangles = " + std::to_string(84 + 50LL * count) + " bytes, the file has " +
                          std::to_string(size) + ")");
    // Non-finite coordinates must be caught before CGAL's reader merges equal points
    // (a NaN compares equal to anything there and would silently vanish).
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.clear();
    in.seekg(0, std::ios::beg);
    if (!ascii && size >= 84) {
      for (std::uint32_t t = 0; t < count; ++t)
        for (int k = 3; k < 12; ++k) {
          float value;
          std::memcpy(&value, bytes.data() + 84 + 50 * static_cast<std::size_t>(t) + 4 * k, 4);
          if (!std::isfinite(value))
            throw GeometryError("STL " + path + ": triangle " + std::to_string(t) +
                                " has a non-finite coordinate (NaN or Inf)");
        }
    } else {
      std::istringstream text(bytes);
      std::string word;
      while (text >> word)
        if (word == "vertex")
          for (int k = 0; k < 3 && text >> word; ++k) {
            char* end = nullptr;
            const double value = std::strtod(word.c_str(), &end);
            if (end != word.c_str() && !std::isfinite(value))
              throw GeometryError("STL " + path + ": a vertex has a non-finite coordinate (" + word + ")");
          }
    }
  }
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 3>> facets;
  if (!CGAL::IO::read_STL(in, points, facets, CGAL::parameters::verbose(false)))
    throw GeometryError("STL " + path + ": cannot be parsed as ASCII or binary STL");
  if (facets.empty()) throw GeometryError("STL " + path + ": holds no triangles");
  TriangleMesh m;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& p = points[k];
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw GeometryError("STL " + path + ": vertex " + std::to_string(k) + " has a non-finite coordinate (NaN or Inf)");
    m.vertices.emplace_back(p[0] * to_metres, p[1] * to_metres, p[2] * to_metres);
  }
  for (const auto& f : facets)
    m.faces.push_back({static_cast<Index>(f[0]), static_cast<Index>(f[1]), static_cast<Index>(f[2])});
  return m;
}

void write_stl(const std::string& path, const TriangleMesh& mesh, bool binary) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, binary ? std::ios::binary : std::ios::out);
    if (!out) throw GeometryError("STL " + path + ": cannot write");
    std::vector<std::array<double, 3>> points;
    for (const Vec3& v : mesh.vertices) points.push_back({v.x(), v.y(), v.z()});
    std::vector<std::array<std::size_t, 3>> facets;
    for (const auto& f : mesh.faces) facets.push_back({f[0], f[1], f[2]});
    if (!binary) out.precision(17);
    // CGAL's writer wants kernel points.
    std::vector<Point> kernel_points;
    for (const auto& p : points) kernel_points.emplace_back(p[0], p[1], p[2]);
    if (!CGAL::IO::write_STL(out, kernel_points, facets, CGAL::parameters::use_binary_mode(binary).stream_precision(17)))
      throw GeometryError("STL " + path + ": writing failed");
    out.flush();
    if (!out) throw GeometryError("STL " + path + ": writing failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw GeometryError("STL " + path + ": cannot rename the temporary file");
}

MeshCheck check_mesh(const TriangleMesh& m) {
  MeshCheck c;
  c.faces = m.faces.size();
  for (std::size_t f = 0; f < m.faces.size(); ++f) c.degenerate_faces += degenerate(m, f);
  m.bounds(c.lo, c.hi);
  c.area = m.area();
  c.volume = m.volume();
  c.manifold = PMP::is_polygon_soup_a_polygon_mesh(to_polygons(m));
  if (!c.manifold) return c;
  const Surface s = to_surface(m);
  for (auto h : s.halfedges()) c.border_edges += s.is_border(h);
  c.closed = c.border_edges == 0;
  if (c.closed && c.degenerate_faces == 0) {
    c.self_intersecting = PMP::does_self_intersect(s);
    c.outward = !c.self_intersecting && PMP::is_outward_oriented(s);
  }
  return c;
}

MeshCheck validate_tool_mesh(TriangleMesh& m, const std::string& source) {
  const std::string who = "tool mesh " + source + ": ";
  if (m.faces.empty()) throw GeometryError(who + "has no triangles");
  for (std::size_t f = 0; f < m.faces.size(); ++f)
    if (degenerate(m, f))
      throw GeometryError(who + "triangle " + std::to_string(f) + " is degenerate (zero area or a repeated corner)");
  Vec3 lo, hi;
  m.bounds(lo, hi);
  const double size = (hi - lo).norm();
  if (size > 20.0)
    throw GeometryError(who + "is " + fmt(size) + " across, far larger than a tillage tool in metres; if the file is in "
                        "millimetres, set units = \"mm\" in the scene's [tool] table");
  if (size < 0.005)
    throw GeometryError(who + "is only " + fmt(size) + " m across; if the file is in metres already check it, if it is in "
                        "another unit set [tool] units");

  std::vector<std::string> repairs;
  auto polygons = to_polygons(m);
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    auto points = to_points(m);
    const bool oriented = PMP::orient_polygon_soup(points, polygons);
    if (!oriented || !PMP::is_polygon_soup_a_polygon_mesh(polygons))
      throw GeometryError(who + "is not manifold (an edge is shared by more than two triangles, or a vertex joins "
                          "separate sheets)");
    repairs.push_back("made the triangles' orientation consistent");
    TriangleMesh fixed;
    for (const Point& p : points) fixed.vertices.emplace_back(p.x(), p.y(), p.z());
    for (const auto& poly : polygons)
      fixed.faces.push_back({static_cast<Index>(poly[0]), static_cast<Index>(poly[1]), static_cast<Index>(poly[2])});
    m = std::move(fixed);
  }
  Surface s = to_surface(m);
  std::size_t border = 0;
  for (auto h : s.halfedges()) border += s.is_border(h);
  if (border > 0)
    throw GeometryError(who + "is not closed (" + std::to_string(border) + " edges have a triangle on one side only)");
  if (PMP::does_self_intersect(s)) throw GeometryError(who + "intersects itself");
  if (!PMP::is_outward_oriented(s)) {
    PMP::reverse_face_orientations(s);
    repairs.push_back("turned the triangles to face outwards");
    m = from_surface(s);
  }
  MeshCheck c = check_mesh(m);
  c.repairs = repairs;
  return c;
}

TriangleMesh convex_hull(const std::vector<Vec3>& points) {
  std::vector<Point> pts;
  for (const Vec3& p : points) pts.emplace_back(p.x(), p.y(), p.z());
  Surface s;
  CGAL::convex_hull_3(pts.begin(), pts.end(), s);
  return from_surface(s);
}

TriangleMesh mesh_union(const TriangleMesh& a, const TriangleMesh& b) {
  Surface sa = to_surface(a), sb = to_surface(b), out;
  if (!PMP::corefine_and_compute_union(sa, sb, out)) {
    auto describe = [](const TriangleMesh& m) {
      const MeshCheck c = check_mesh(m);
      return std::string(c.closed ? "closed" : "open") + (c.self_intersecting ? ", self-intersecting" : "") +
             (c.outward ? ", outward" : ", not outward") + ", " + std::to_string(c.degenerate_faces) + " degenerate";
    };
    throw GeometryError("mesh union failed (corefinement): first solid " + describe(a) + "; second " + describe(b));
  }
  // Coplanar contact between the parts leaves near-duplicate points and zero-area slivers:
  // weld the points, then let CGAL collapse the slivers (edge flips and collapses).
  TriangleMesh welded = from_surface(out);
  welded.weld();
  Surface clean = to_surface(welded);
  PMP::remove_degenerate_faces(clean);
  clean.collect_garbage();
  return from_surface(clean);
}

}  // namespace soilbin
