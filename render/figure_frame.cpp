#include "render/figure_frame.hpp"

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "core/constants.hpp"
#include "render/annotate.hpp"
#include "render/colormap.hpp"

namespace soilbin {

using annotate::nice_step;
using annotate::text;
using annotate::tick_label;

namespace {


void draw_axes(cairo_t* c, const FrameLayout& l, const FrameAxes& a) {
  const int pw = l.image_width(), ph = l.image_height();
  const double su = pw / (a.u1 - a.u0), sv = ph / (a.v1 - a.v0);
  cairo_set_font_size(c, 14);
  const double us = nice_step(a.u1 - a.u0, 8), vs = nice_step(a.v1 - a.v0, 5);
  for (double u = std::ceil(a.u0 / us) * us; u <= a.u1; u += us) {
    const double x = l.left + (u - a.u0) * su;
    cairo_move_to(c, x, l.top + ph);
    cairo_line_to(c, x, l.top + ph + 6);
    cairo_stroke(c);
    text(c, x, l.top + ph + 10, tick_label(u, us), 0.5, 0.0);
  }
  for (double v = std::ceil(a.v0 / vs) * vs; v <= a.v1; v += vs) {
    const double y = l.top + ph - (v - a.v0) * sv;
    cairo_move_to(c, l.left - 6, y);
    cairo_line_to(c, l.left, y);
    cairo_stroke(c);
    text(c, l.left - 10, y, tick_label(v, vs), 1.0, 0.5);
  }
  cairo_set_font_size(c, 16);
  text(c, l.left + 0.5 * pw, l.height - 24.0, a.u_label, 0.5, 0.5);
  cairo_save(c);
  cairo_translate(c, 24, l.top + 0.5 * ph);
  cairo_rotate(c, -kPi / 2);
  text(c, 0, 0, a.v_label, 0.5, 0.5);
  cairo_restore(c);
}

void draw_colour_bar(cairo_t* c, const FrameLayout& l, const FrameDecor& d) {
  const int ph = l.image_height();
  const double bx = l.width - l.right + 40, bw = 28, by = l.top + 20, bh = ph - 40;
  for (int k = 0; k < static_cast<int>(bh); ++k) {
    const auto col = colormap(1.0 - k / bh);
    cairo_set_source_rgb(c, col[0], col[1], col[2]);
    cairo_rectangle(c, bx, by + k, bw, 1.2);
    cairo_fill(c);
  }
  cairo_set_source_rgb(c, 0, 0, 0);
  cairo_rectangle(c, bx, by, bw, bh);
  cairo_stroke(c);
  cairo_set_font_size(c, 14);
  const double span = d.bar_max - d.bar_min, ts = nice_step(span, 5);
  for (double t = std::ceil(d.bar_min / ts) * ts; t <= d.bar_max + 1e-9 * ts; t += ts) {
    const double y = by + bh - (t - d.bar_min) / span * bh;
    cairo_move_to(c, bx + bw, y);
    cairo_line_to(c, bx + bw + 5, y);
    cairo_stroke(c);
    text(c, bx + bw + 9, y, tick_label(t, ts), 0.0, 0.5);
  }
  cairo_save(c);
  cairo_translate(c, bx - 14, by + 0.5 * bh);
  cairo_rotate(c, -kPi / 2);
  cairo_set_font_size(c, 15);
  text(c, 0, 0, d.bar_label, 0.5, 0.5);
  cairo_restore(c);
}

}  // namespace

void write_framed_png(const std::vector<unsigned char>& rgba, const FrameLayout& l, const FrameDecor& d,
                      const std::string& png_path) {
  const int pw = l.image_width(), ph = l.image_height();
  if (pw < 1 || ph < 1 || rgba.size() != static_cast<std::size_t>(pw) * ph * 4)
    throw std::runtime_error("render: image and frame sizes disagree for " + png_path);
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, l.width, l.height);
  cairo_t* c = cairo_create(surface);
  cairo_set_source_rgb(c, 1, 1, 1);
  cairo_paint(c);
  annotate::blit_bottom_up(surface, rgba, pw, ph, l.left, l.top);
  cairo_select_font_face(c, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(c, 0, 0, 0);
  cairo_set_line_width(c, 1.0);
  cairo_rectangle(c, l.left, l.top, pw, ph);
  cairo_stroke(c);
  if (d.axes.present) draw_axes(c, l, d.axes);
  // The title at 20 pt, smaller if it would not fit the figure's width.
  double title_size = 20;
  for (; title_size > 8; title_size -= 1) {
    cairo_set_font_size(c, title_size);
    cairo_text_extents_t e;
    cairo_text_extents(c, d.title.c_str(), &e);
    if (e.width <= l.width - 20) break;
  }
  text(c, 0.5 * l.width, 24, d.title, 0.5, 0.0);
  if (!d.outline.empty()) {
    cairo_save(c);
    cairo_rectangle(c, l.left, l.top, pw, ph);
    cairo_clip(c);
    cairo_set_source_rgb(c, 0.85, 0.05, 0.05);
    cairo_set_line_width(c, 2.5);
    for (const auto& seg : d.outline) {
      cairo_move_to(c, l.left + seg[0].x(), l.top + seg[0].y());
      cairo_line_to(c, l.left + seg[1].x(), l.top + seg[1].y());
    }
    cairo_stroke(c);
    cairo_restore(c);
  }
  if (!d.notes.empty()) {
    cairo_set_font_size(c, 17);
    double width = 0, line = 0;
    for (const std::string& n : d.notes) {
      cairo_text_extents_t e;
      cairo_text_extents(c, n.c_str(), &e);
      width = std::max(width, e.width);
      line = std::max(line, e.height);
    }
    const double step = line + 8;
    cairo_set_source_rgba(c, 1, 1, 1, 0.85);
    cairo_rectangle(c, l.left + 8, l.top + 8, width + 16, step * d.notes.size() + 6);
    cairo_fill(c);
    cairo_set_source_rgb(c, 0.75, 0.05, 0.05);
    for (std::size_t k = 0; k < d.notes.size(); ++k) text(c, l.left + 16, l.top + 15 + step * k, d.notes[k], 0.0, 0.0);
  }
  if (!d.legend.empty()) {
    cairo_set_font_size(c, 15);
    double y = l.top + ph - 12.0 - 22.0 * (d.legend.size() - 1);
    for (const LegendEntry& e : d.legend) {
      cairo_set_source_rgba(c, 1, 1, 1, 0.85);
      cairo_text_extents_t ext;
      cairo_text_extents(c, e.label.c_str(), &ext);
      cairo_rectangle(c, l.left + 8, y - 10, ext.width + 44, 20);
      cairo_fill(c);
      cairo_set_source_rgb(c, e.colour[0], e.colour[1], e.colour[2]);
      cairo_rectangle(c, l.left + 14, y - 5, 22, 10);
      cairo_fill(c);
      cairo_set_source_rgb(c, 0, 0, 0);
      text(c, l.left + 44, y, e.label, 0.0, 0.5);
      y += 22.0;
    }
  }
  if (d.colour_bar) draw_colour_bar(c, l, d);
  cairo_destroy(c);
  annotate::write_png_atomically(surface, png_path);
}

}  // namespace soilbin
