#include "render/field_image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/figure_frame.hpp"
#include "render/gl_canvas.hpp"

namespace soilbin {

namespace {

constexpr std::array<float, 3> kToolColour = {0.62f, 0.64f, 0.68f};
constexpr std::array<double, 3> kToolContactColour = {0.80, 0.10, 0.65};
constexpr std::array<double, 3> kBrokenColour = {0.90, 0.20, 0.05};

// The q-quantile of the values (0 for none): a colour bar's top that one outlier cannot squash.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char s[200];
  std::snprintf(s, sizeof s, f, a, b, c);
  return s;
}

SegmentInstance segment(const Vec3& a, const Vec3& b, double width, const std::array<double, 3>& c) {
  return {static_cast<float>(a.x()), static_cast<float>(a.y()), static_cast<float>(a.z()),
          static_cast<float>(b.x()), static_cast<float>(b.y()), static_cast<float>(b.z()),
          static_cast<float>(width), static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
}

SphereInstance sphere(const Vec3& x, double r, const std::array<double, 3>& c) {
  return {static_cast<float>(x.x()), static_cast<float>(x.y()), static_cast<float>(x.z()), static_cast<float>(r),
          static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2])};
}

// The bin's edges, for the perspective view.
void bin_edges(const Vec3& lo, const Vec3& hi, double width, std::vector<SegmentInstance>& out) {
  const std::array<double, 3> grey = {0.3, 0.3, 0.3};
  for (int axis = 0; axis < 3; ++axis)
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        Vec3 p = lo, q = hi;
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        p[u] = q[u] = a ? hi[u] : lo[u];
        p[v] = q[v] = b ? hi[v] : lo[v];
        p[axis] = lo[axis];
        q[axis] = hi[axis];
        out.push_back(segment(p, q, width, grey));
      }
}

}  // namespace

std::vector<double> particle_field(const Snapshot& s, const std::string& field) {
  std::vector<double> v;
  if (field == "force") return v;
  v.resize(s.size());
  if (field == "speed")
    for (std::size_t k = 0; k < s.size(); ++k) v[k] = s.velocity[k].norm();
  else if (field == "displacement")
    for (std::size_t k = 0; k < s.size(); ++k) v[k] = (s.position[k] - s.start[k]).norm();
  else
    throw std::invalid_argument("unknown field '" + field + "' (speed, displacement or force)");
  return v;
}

FieldImage render_field(const Snapshot& s, const FieldRequest& q, const std::string& png_path) {
  const bool side = q.view == "side", front = q.view == "front", persp = q.view == "3d";
  if (!side && !front && !persp) throw std::invalid_argument("unknown view '" + q.view + "' (side, front or 3d)");
  const bool force = q.field == "force";
  const std::vector<double> values = particle_field(s, q.field);  // throws for an unknown field

  FieldImage info;
  FrameLayout layout;
  layout.width = q.width;
  layout.height = q.height;
  if (q.width < 400 || q.height < 240)
    throw std::invalid_argument("render: a figure needs at least 400 x 240 pixels, not " + std::to_string(q.width) +
                                " x " + std::to_string(q.height));
  const double d = s.diameter > 0 ? s.diameter : 0.02;
  const Vec3 lo(s.bin_lo.x(), s.bin_lo.y(), s.bin_lo.z());
  const Vec3 hi(s.bin_hi.x(), s.bin_hi.y(), s.bin_hi.z() + 0.05);
  // Which particles (and links) are shown.
  const int axis = side ? 1 : 0;
  info.centre = std::isfinite(q.centre) ? q.centre : side ? s.tool_lateral : front ? s.tip - q.behind : s.tool_lateral;
  // Slices are cut at the slab's face towards the viewer (side: the lower y; front: the larger x).
  const double clip_from = side ? info.centre - 0.5 * q.thickness : info.centre + 0.5 * q.thickness;
  Camera camera = persp ? orbit_camera(lo, hi, q.azimuth, q.elevation, q.zoom, layout.image_width(),
                                       layout.image_height())
                        : slice_camera(q.view, lo, hi, layout.image_width(), layout.image_height(), clip_from);
  auto shown = [&](const Vec3& x) {
    if (persp) return !q.cutaway || x.y() >= info.centre;
    return std::abs(x[axis] - info.centre) <= 0.5 * q.thickness;
  };

  std::vector<SphereInstance> spheres;
  std::vector<SegmentInstance> links, under, tool_links, broken;
  if (!force) {
    std::vector<double> seen;
    for (std::size_t k = 0; k < s.size(); ++k)
      if (shown(s.position[k])) seen.push_back(values[k]);
    info.value_max = q.value_max > 0 ? q.value_max
                     : q.field == "speed" ? (s.tool_speed > 0 ? s.tool_speed : std::max(1e-9, quantile(seen, 0.995)))
                                          : std::max(0.5 * d, quantile(seen, 0.995));
    for (std::size_t k = 0; k < s.size(); ++k)
      if (shown(s.position[k]))
        spheres.push_back(sphere(s.position[k], s.radius[k], colormap(values[k] / info.value_max)));
  } else {
    std::vector<double> seen;
    std::vector<std::size_t> picked;
    for (std::size_t k = 0; k < s.link.size(); ++k) {
      const Vec3 mid = 0.5 * (s.position[s.link[k][0]] + s.position[s.link[k][1]]);
      if (!shown(mid)) continue;
      picked.push_back(k);
      seen.push_back(s.link_force[k]);
    }
    info.value_max = q.value_max > 0 ? q.value_max : std::max(1e-9, quantile(seen, 0.99));
    for (std::size_t k : picked) {
      const Vec3& a = s.position[s.link[k][0]];
      const Vec3& b = s.position[s.link[k][1]];
      const double t = std::min(1.0, s.link_force[k] / info.value_max);
      links.push_back(segment(a, b, d * (0.08 + 0.5 * t), colormap(t)));
      if (q.bonds && s.link_bonded[k]) under.push_back(segment(a, b, 0.06 * d, {0.45, 0.45, 0.45}));
    }
    if (q.bonds)
      for (const auto& b : s.broken_bond) {
        const Vec3& x = s.position[b[0]];
        const Vec3& y = s.position[b[1]];
        if (!shown(0.5 * (x + y))) continue;
        broken.push_back(segment(x, y, 0.12 * d, kBrokenColour));
      }
    for (std::size_t k = 0; k < s.tool_particle.size(); ++k) {
      const Vec3& x = s.position[s.tool_particle[k]];
      if (!persp && !shown(x)) continue;
      const double t = std::min(1.0, s.tool_force[k] / info.value_max);
      tool_links.push_back(segment(x, s.tool_point[k], d * (0.15 + 0.5 * t), kToolContactColour));
    }
    // The particles of a slice as pale discs beneath their network.
    if (!persp)
      for (std::size_t k = 0; k < s.size(); ++k)
        if (shown(s.position[k])) spheres.push_back(sphere(s.position[k], 0.92 * s.radius[k], {0.90, 0.90, 0.88}));
    info.links = links.size();
    info.broken_bonds = broken.size();
  }
  info.particles = force ? 0 : spheres.size();
  if (force && !persp) info.particles = spheres.size();

  GlCanvas canvas(layout.image_width(), layout.image_height());
  canvas.draw_spheres(camera, spheres);
  if (persp) {
    std::vector<SegmentInstance> edges;
    // The bin's edges, of the part left after the cut.
    Vec3 kept_lo = s.bin_lo;
    if (q.cutaway) kept_lo.y() = std::clamp(info.centre, s.bin_lo.y(), s.bin_hi.y());
    bin_edges(kept_lo, s.bin_hi, 0.004 * (s.bin_hi - s.bin_lo).norm(), edges);
    canvas.draw_segments(camera, edges);
  }
  // The tool, in every view (on slices, cut open at the slab's face).
  canvas.draw_mesh(camera, s.tool, kToolColour);
  canvas.draw_segments(camera, under, !persp);
  canvas.draw_segments(camera, links, !persp);
  canvas.draw_segments(camera, tool_links, !persp);
  canvas.draw_segments(camera, broken, !persp);

  FrameDecor decor;
  if (!persp) {
    decor.axes.present = true;
    decor.axes.u0 = camera.u0;
    decor.axes.u1 = camera.u1;
    decor.axes.v0 = camera.v0;
    decor.axes.v1 = camera.v1;
    decor.axes.u_label = side ? "x, travel (m)" : "y, lateral (m)";
    decor.axes.v_label = "z (m)";
  }
  double scale = 1.0;
  if (q.field == "speed") {
    info.unit = "m/s";
    decor.bar_label = "particle speed (m/s)";
  } else if (q.field == "displacement") {
    info.unit = "mm";
    scale = 1000.0;
    decor.bar_label = "displacement since the start (mm)";
  } else {
    info.unit = "N";
    decor.bar_label = "contact force (N)";
    if (!tool_links.empty()) decor.legend.push_back({"contacts with the tool", kToolContactColour});
    if (q.bonds && !under.empty()) decor.legend.push_back({"intact bonds", {0.45, 0.45, 0.45}});
    if (q.bonds && !broken.empty())
      decor.legend.push_back({"bonds broken since the start (" + std::to_string(broken.size()) + ")", kBrokenColour});
  }
  decor.bar_min = 0.0;
  decor.bar_max = info.value_max * scale;
  const char* what = q.field == "speed" ? "Velocity field" : q.field == "displacement" ? "Displacement field"
                                                                                        : "Contact-force network";
  if (!q.title.empty()) info.title = q.title;
  else if (side)
    info.title = std::string(what) + fmt(", side slice y = %.3f m (%.0f mm thick), tip at %.3f m", info.centre,
                                         1000 * q.thickness, s.tip);
  else if (front)
    info.title = std::string(what) + fmt(", front slice x = %.3f m (%.0f mm thick, %.0f mm behind the tip)",
                                         info.centre, 1000 * q.thickness, 1000 * (s.tip - info.centre));
  else
    info.title = std::string(what) + fmt(", cut away at y = %.3f m, tip at %.3f m", info.centre, s.tip);
  decor.title = info.title;
  decor.notes = q.notes;
  for (const auto& seg : q.outline) decor.outline.push_back({camera.pixel(seg[0]), camera.pixel(seg[1])});
  write_framed_png(canvas.pixels(), layout, decor, png_path);
  info.camera = camera;
  info.image_left = layout.left;
  info.image_top = layout.top;
  return info;
}

}  // namespace soilbin
