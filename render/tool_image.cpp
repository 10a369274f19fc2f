#include "render/tool_image.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "render/annotate.hpp"
#include "render/camera.hpp"
#include "render/gl_canvas.hpp"

namespace soilbin {

using annotate::text;

namespace {

constexpr std::array<float, 3> kSteel = {0.55f, 0.60f, 0.68f};

}  // namespace

void draw_tool_figure(const std::vector<ToolPanel>& panels, const std::string& title, const std::string& png_path,
                      int panel_width, int height) {
  if (panels.empty()) throw std::runtime_error("render: no tool to draw for " + png_path);
  std::size_t lines = 0;
  for (const ToolPanel& p : panels) lines = std::max(lines, p.lines.size());
  const int top = 60, gap = 16, text_height = 24 + 19 * static_cast<int>(lines);
  const int view_w = panel_width - 2 * gap;
  const int side_h = (height - top - text_height - 3 * gap) * 3 / 5;
  const int close_h = height - top - text_height - 3 * gap - side_h;
  const int width = panel_width * static_cast<int>(panels.size());
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cairo_t* c = cairo_create(surface);
  cairo_set_source_rgb(c, 1, 1, 1);
  cairo_paint(c);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const ToolPanel& panel = panels[k];
    if (panel.mesh.faces.empty()) throw std::runtime_error("render: tool " + panel.name + " has no triangles");
    const int x0 = static_cast<int>(k) * panel_width + gap;
    Vec3 lo, hi;
    panel.mesh.bounds(lo, hi);
    const Vec3 pad = Vec3::Constant(0.03 * (hi - lo).maxCoeff());
    // The whole tool from the side.
    const Camera side = slice_camera("side", lo - pad, hi + pad, view_w, side_h);
    {
      GlCanvas canvas(view_w, side_h);
      canvas.draw_mesh(side, panel.mesh, kSteel);
      annotate::blit_bottom_up(surface, canvas.pixels(), view_w, side_h, x0, top);
    }
    // A close-up of the point: the lowest 0.14 m (or the whole tool if it is smaller).
    const double top_of_point = std::min(hi.z(), lo.z() + 0.14);
    TriangleMesh point;
    point.vertices = panel.mesh.vertices;
    for (std::size_t f = 0; f < panel.mesh.faces.size(); ++f) {
      bool low = false;
      for (int v = 0; v < 3; ++v) low = low || panel.mesh.corner(f, v).z() <= top_of_point;
      if (low) point.faces.push_back(panel.mesh.faces[f]);
    }
    Vec3 qlo = Vec3::Constant(1e300), qhi = Vec3::Constant(-1e300);
    for (const auto& f : point.faces)
      for (Index v : f) {
        qlo = qlo.cwiseMin(point.vertices[v]);
        qhi = qhi.cwiseMax(point.vertices[v]);
      }
    qhi.z() = std::min(qhi.z(), top_of_point);
    const Camera close = orbit_camera(qlo, qhi, 55.0, 35.0, 1.1, view_w, close_h);
    const int close_y = top + side_h + gap;
    {
      GlCanvas canvas(view_w, close_h);
      canvas.draw_mesh(close, point, kSteel);
      annotate::blit_bottom_up(surface, canvas.pixels(), view_w, close_h, x0, close_y);
    }
    cairo_select_font_face(c, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_source_rgb(c, 0, 0, 0);
    cairo_set_line_width(c, 1.0);
    cairo_rectangle(c, x0 + 0.5, top + 0.5, view_w - 1, side_h - 1);
    cairo_stroke(c);
    cairo_rectangle(c, x0 + 0.5, close_y + 0.5, view_w - 1, close_h - 1);
    cairo_stroke(c);
    // A 0.1 m scale bar on the side view.
    const double bar = 0.1 * side.pixels_per_metre;
    const double by = top + side_h - 18.0;
    cairo_set_line_width(c, 3.0);
    cairo_move_to(c, x0 + 14, by);
    cairo_line_to(c, x0 + 14 + bar, by);
    cairo_stroke(c);
    cairo_set_font_size(c, 13);
    text(c, x0 + 14 + 0.5 * bar, by - 6, "0.1 m", 0.5, 1.0);
    cairo_set_font_size(c, 20);
    text(c, x0 + 0.5 * view_w, top + 10, panel.name, 0.5, 0.0);
    cairo_set_font_size(c, 13);
    text(c, x0 + 0.5 * view_w, close_y + 8, "point, close-up", 0.5, 0.0);
    cairo_set_font_size(c, 14);
    double ty = close_y + close_h + gap;
    for (const std::string& line : panel.lines) {
      text(c, x0 + 6, ty, line, 0.0, 0.0);
      ty += 19;
    }
  }
  cairo_set_source_rgb(c, 0, 0, 0);
  cairo_set_font_size(c, 22);
  text(c, 0.5 * width, 16, title, 0.5, 0.0);
  cairo_destroy(c);
  annotate::write_png_atomically(surface, png_path);
}

}  // namespace soilbin
