#include "geometry/subsoiler.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/constants.hpp"
#include "geometry/mesh_ops.hpp"

namespace soilbin {

namespace {

double rad(double deg) { return deg * kPi / 180.0; }

// A bar of rectangular section (thickness across y, chord in the x-z plane) swept along a
// centre line in the x-z plane, closed by its two end sections.
TriangleMesh swept_bar(const std::vector<Vec3>& centre, const std::vector<Vec3>& tangent, double thickness,
                       double chord) {
  TriangleMesh m;
  for (std::size_t k = 0; k < centre.size(); ++k) {
    const Vec3 t = tangent[k].normalized();
    const Vec3 across(t.z(), 0.0, -t.x());  // in the x-z plane, perpendicular to t
    for (int c = 0; c < 4; ++c) {
      const double a = (c == 0 || c == 3) ? -0.5 : 0.5;  // along y
      const double b = (c < 2) ? -0.5 : 0.5;             // along `across`
      m.vertices.push_back(centre[k] + a * thickness * Vec3::UnitY() + b * chord * across);
    }
  }
  auto v = [](std::size_t ring, int c) { return static_cast<Index>(4 * ring + static_cast<std::size_t>(c)); };
  for (std::size_t k = 0; k + 1 < centre.size(); ++k)
    for (int c = 0; c < 4; ++c) {
      const int d = (c + 1) % 4;
      m.faces.push_back({v(k, c), v(k + 1, c), v(k + 1, d)});
      m.faces.push_back({v(k, c), v(k + 1, d), v(k, d)});
    }
  const std::size_t last = centre.size() - 1;
  // End caps wound against the sides' edges on their rings, so that the surface is consistent.
  m.faces.push_back({v(0, 0), v(0, 1), v(0, 2)});
  m.faces.push_back({v(0, 0), v(0, 2), v(0, 3)});
  m.faces.push_back({v(last, 0), v(last, 2), v(last, 1)});
  m.faces.push_back({v(last, 0), v(last, 3), v(last, 2)});
  if (m.volume() < 0)
    for (auto& f : m.faces) std::swap(f[1], f[2]);
  return m;
}

// Centre line from `start` going in direction `heading` (angle below the horizontal, the
// bar rising backwards): an arc turning from angle a0 to a1 (degrees above the backward
// horizontal) of length `arc`, then a straight part of length `straight`.
void shank_line(const Vec3& start, double a0, double a1, double arc, double straight, int segments,
                std::vector<Vec3>& centre, std::vector<Vec3>& tangent) {
  auto dir = [](double a) { return Vec3(-std::cos(rad(a)), 0.0, std::sin(rad(a))); };
  const double turn = rad(a1 - a0);
  const double radius = std::abs(turn) > 1e-9 ? arc / std::abs(turn) : 0.0;
  Vec3 x = start;
  centre.push_back(x);
  tangent.push_back(dir(a0));
  const int n = std::abs(turn) > 1e-9 ? segments : 1;
  for (int k = 1; k <= n; ++k) {
    const double s0 = (k - 1.0) / n, s1 = static_cast<double>(k) / n;
    const double a_mid = a0 + (a1 - a0) * 0.5 * (s0 + s1);
    const double step = radius > 0 ? 2.0 * radius * std::sin(0.5 * std::abs(turn) / n) : arc / n;
    x += step * dir(a_mid);
    centre.push_back(x);
    tangent.push_back(dir(a0 + (a1 - a0) * s1));
  }
  centre.push_back(x + straight * dir(a1));
  tangent.push_back(dir(a1));
}

// Rotation turning the point's axis (+x) down by the lift angle, nose first.
Eigen::Matrix3d lift(double degrees) { return Eigen::AngleAxisd(rad(degrees), Vec3::UnitY()).toRotationMatrix(); }

TriangleMesh hull(const std::vector<Vec3>& pts, const Eigen::Matrix3d& r) {
  std::vector<Vec3> out;
  for (const Vec3& p : pts) out.push_back(r * p);
  return convex_hull(out);
}

// T1/T2 body: a plate of width w with a nose of included angle mu in plan, nose at x' = 0.
std::vector<Vec3> body_points(const SubsoilerParams& p) {
  const double taper = 0.5 * p.w / std::tan(0.5 * rad(p.mu));
  std::vector<Vec3> pts;
  for (double z : {0.0, p.point_thickness}) {
    pts.emplace_back(0.0, 0.0, z);
    for (double y : {-0.5 * p.w, 0.5 * p.w}) {
      pts.emplace_back(-taper, y, z);
      pts.emplace_back(-p.L1, y, z);
    }
  }
  return pts;
}

// One T1 wing (side = +1 or -1): swept back at alpha in plan from the body's side, its
// surface lifted at beta towards the back so that it rises H1 by the tail.
std::vector<Vec3> wing_points(const SubsoilerParams& p, double side) {
  const double chord = p.H1 / std::tan(rad(p.beta));  // plan length of the rise H1
  const double x_root = -p.L1 + chord;
  const double x_tip = x_root - 0.5 * (p.D1 - p.w) / std::tan(rad(p.alpha));
  const double root_y = 0.5 * p.w - 0.002;  // reach 2 mm into the body so that the union is solid
  auto top = [&](double x) { return p.point_thickness + (x_root - x) * std::tan(rad(p.beta)); };
  std::vector<Vec3> pts;
  const double xs[4] = {x_root, x_tip, -p.L1, -p.L1};
  const double ys[4] = {root_y, 0.5 * p.D1, 0.5 * p.D2, root_y};
  for (int k = 0; k < 4; ++k) {
    const double zt = top(std::min(xs[k], x_root));
    pts.emplace_back(xs[k], side * ys[k], zt);
    pts.emplace_back(xs[k], side * ys[k], zt - p.wing_thickness);
  }
  return pts;
}

// A solid of constant width across y from a side profile (x', z'; y ignored) and a
// triangulation of that profile; the orientation is fixed afterwards from the volume.
TriangleMesh extruded_profile(const std::vector<Vec3>& profile, const std::vector<std::array<Index, 3>>& caps,
                              double width) {
  TriangleMesh m;
  const Index n = static_cast<Index>(profile.size());
  for (double y : {-0.5 * width, 0.5 * width})
    for (const Vec3& q : profile) m.vertices.emplace_back(q.x(), y, q.z());
  for (const auto& c : caps) {
    m.faces.push_back({c[0], c[2], c[1]});
    m.faces.push_back({c[0] + n, c[1] + n, c[2] + n});
  }
  for (Index k = 0; k < n; ++k) {
    const Index a = k, b = (k + 1) % n;
    m.faces.push_back({a, b, b + n});
    m.faces.push_back({a, b + n, a + n});
  }
  if (m.volume() < 0)
    for (auto& f : m.faces) std::swap(f[1], f[2]);
  return m;
}

// T3/T4 in one piece: a chisel of thickness h bevelled at `bevel` degrees at its edge
// (x' = 0), carrying a mounting body that starts `exposed` behind the edge and ends at L4.
TriangleMesh chisel_point(const SubsoilerParams& p, double h, double bevel, double exposed) {
  const double run = h / std::tan(rad(bevel));
  const double top = h + p.mount_thickness;
  const std::vector<Vec3> profile = {Vec3(0, 0, 0),        Vec3(-run, 0, h),   Vec3(-exposed, 0, h),
                                     Vec3(-exposed, 0, top), Vec3(-p.L4, 0, top), Vec3(-p.L4, 0, 0)};
  return extruded_profile(profile, {{0, 1, 2}, {0, 2, 5}, {2, 3, 4}, {2, 4, 5}}, p.w);
}

// Lowest point's front at x = 0 and bottom at z = 0.
void to_tool_frame(BuiltTool& t) {
  Vec3 lo, hi;
  t.mesh.bounds(lo, hi);
  const Vec3 shift(-hi.x(), 0.0, -lo.z());
  t.mesh.transform(Eigen::Matrix3d::Identity(), shift);
  t.mount += shift;
}

// A flat plate whose lower front edge leads and whose face rises backwards at the rake angle:
// the soil ahead rides up its upper face, as up a tine's. Its section is a parallelogram with a
// horizontal bottom, so that the leading edge is the lowest point at every rake and reaches the
// working depth.
BuiltTool build_blade(const SubsoilerParams& p) {
  if (!(p.blade_rake >= 10.0 && p.blade_rake <= 90.0)) throw GeometryError("blade: the rake must be 10 to 90 degrees");
  const double a = rad(p.blade_rake);
  const double rise = p.blade_height / std::tan(a);      // how far behind the edge the face's top is
  const double sole = p.blade_thickness / std::sin(a);   // the bottom's length: the plate's thickness across its face
  const std::vector<Vec3> section = {Vec3(0, 0, 0), Vec3(-rise, 0, p.blade_height), Vec3(-rise - sole, 0, p.blade_height),
                                     Vec3(-sole, 0, 0)};
  BuiltTool t;
  t.mesh = extruded_profile(section, {{0, 1, 2}, {0, 2, 3}}, p.blade_width);
  t.mount = Vec3(-rise - 0.5 * sole, 0.0, p.blade_height);
  t.point_width = p.blade_width;
  char text[96];
  std::snprintf(text, sizeof text, "flat blade at a rake of %.0f deg", p.blade_rake);
  t.description = text;
  to_tool_frame(t);
  return t;
}

}  // namespace

BuiltTool build_subsoiler(const std::string& kind, const SubsoilerParams& p) {
  if (kind == "blade") return build_blade(p);
  if (p.M2 >= p.M1) throw GeometryError("subsoiler: M2 (straight part) must be shorter than M1 (whole shank)");
  if (!(p.gamma > p.delta)) throw GeometryError("subsoiler: gamma must exceed delta (the shank bends forward)");
  BuiltTool t;
  const Eigen::Matrix3d lifted = lift(kind == "arc" ? p.arc_lift : p.delta);
  std::vector<TriangleMesh> parts;
  double top_of_point;  // z' of the surface the shank stands on, and where along x' it stands
  double shank_x;
  if (kind == "T1" || kind == "T2") {
    parts.push_back(hull(body_points(p), lifted));
    if (kind == "T1") {
      parts.push_back(hull(wing_points(p, 1.0), lifted));
      parts.push_back(hull(wing_points(p, -1.0), lifted));
    }
    top_of_point = p.point_thickness;
    shank_x = -p.L1 + 0.5 * p.N;
    t.point_width = kind == "T1" ? p.D2 : p.w;
    t.description = kind == "T1" ? "short face point with wings" : "short face point without wings";
  } else if (kind == "T3" || kind == "T4") {
    const bool long_edge = kind == "T3";
    TriangleMesh point = chisel_point(p, long_edge ? p.H2 : p.H3, long_edge ? p.phi : p.epsilon, long_edge ? p.L3 : p.L2);
    point.transform(lifted, Vec3::Zero());
    parts.push_back(std::move(point));
    top_of_point = (long_edge ? p.H2 : p.H3) + p.mount_thickness;
    shank_x = -p.L4 + 0.5 * p.N;
    t.point_width = p.w;
    t.description = long_edge ? "chisel point with long edge" : "chisel point with short edge";
  } else if (kind == "arc") {
    std::vector<Vec3> tip;
    const double run = p.arc_tip_thickness / std::tan(rad(30.0));
    for (double y : {-0.5 * p.arc_tip_width, 0.5 * p.arc_tip_width}) {
      tip.emplace_back(0.0, y, 0.0);
      tip.emplace_back(-run, y, p.arc_tip_thickness);
      tip.emplace_back(-p.arc_tip_length, y, 0.0);
      tip.emplace_back(-p.arc_tip_length, y, p.arc_tip_thickness);
    }
    parts.push_back(hull(tip, lifted));
    top_of_point = p.arc_tip_thickness;
    shank_x = -p.arc_tip_length + 0.5 * p.N;
    t.point_width = p.arc_tip_width;
    t.description = "arc-shaped standard subsoiler (vertical shank)";
  } else {
    throw GeometryError("unknown tool kind '" + kind + "' (T1, T2, T3, T4, arc, blade or an STL file)");
  }

  // The shank stands on the point's upper surface (its lower face 3 mm into it), tangent to
  // the point's axis, then bends up to its mounting angle.
  std::vector<Vec3> centre, tangent;
  const double a_point = kind == "arc" ? p.arc_lift : p.delta;
  const Vec3 start = lifted * Vec3(shank_x, 0.0, top_of_point + 0.5 * p.N - 0.003);
  if (kind == "arc") {
    const double arc = p.arc_radius * rad(90.0 - p.arc_lift);
    shank_line(start, a_point, 90.0, arc, p.arc_straight, p.arc_segments, centre, tangent);
  } else {
    shank_line(start, a_point, p.gamma, p.M1 - p.M2, p.M2, p.arc_segments, centre, tangent);
  }
  TriangleMesh tool = swept_bar(centre, tangent, p.s, p.N);
  for (const TriangleMesh& part : parts) tool = mesh_union(tool, part);
  // (CGAL's union does not always leave the same order: a resumed pass drew its tool's
  // first frame with another vertex order than an uninterrupted one)
  tool.canonicalize();
  t.mesh = std::move(tool);
  t.mount = centre.back();
  to_tool_frame(t);
  return t;
}

}  // namespace soilbin
