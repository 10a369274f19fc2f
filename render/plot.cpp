#include "render/plot.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/constants.hpp"
#include "render/annotate.hpp"

namespace soilbin {

using annotate::nice_step;
using annotate::text;
using annotate::tick_label;

namespace {

struct Rgb {
  double r, g, b;
};

// Distinct colours for series (our own choice, readable on white and in grey print).
const Rgb kPalette[] = {{0.00, 0.35, 0.70}, {0.85, 0.37, 0.01}, {0.10, 0.60, 0.30},
                        {0.60, 0.20, 0.60}, {0.55, 0.55, 0.10}, {0.20, 0.20, 0.20}};

}  // namespace

void draw_plot(const Plot& p, const std::string& png_path) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const PlotSeries& s : p.series)
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
      const double e = k < s.y_error.size() && std::isfinite(s.y_error[k]) ? std::abs(s.y_error[k]) : 0.0;
      x0 = std::min(x0, s.x[k]); x1 = std::max(x1, s.x[k]);
      y0 = std::min(y0, s.y[k] - e); y1 = std::max(y1, s.y[k] + e);
    }
  for (const HorizontalLine& l : p.lines) { y0 = std::min(y0, l.y); y1 = std::max(y1, l.y); }
  if (x0 > x1) { x0 = 0; x1 = 1; y0 = 0; y1 = 1; }
  if (x1 - x0 < 1e-12) x1 = x0 + 1;
  // Points (and their error bars) at the frame's edge would be cut in half: give them room.
  if (std::any_of(p.series.begin(), p.series.end(), [](const PlotSeries& s) { return s.markers; })) {
    const double pad = 0.04 * (x1 - x0);
    x0 -= pad;
    x1 += pad;
  }
  if (y1 - y0 < 1e-12) { y1 += 0.5; y0 -= 0.5; }
  const double xs = nice_step(x1 - x0, 8), ys = nice_step(y1 - y0, 6);
  x0 = std::floor(x0 / xs) * xs; x1 = std::ceil(x1 / xs) * xs;
  y0 = std::floor(y0 / ys) * ys; y1 = std::ceil(y1 / ys) * ys;

  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, p.width, p.height);
  cairo_t* c = cairo_create(surface);
  cairo_set_source_rgb(c, 1, 1, 1);
  cairo_paint(c);
  cairo_select_font_face(c, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  const double left = 100, right = p.width - 30.0, top = 60, bottom = p.height - 80.0;
  auto X = [&](double x) { return left + (x - x0) / (x1 - x0) * (right - left); };
  auto Y = [&](double y) { return bottom - (y - y0) / (y1 - y0) * (bottom - top); };

  if (std::isfinite(p.shade_from) && std::isfinite(p.shade_to)) {
    cairo_set_source_rgb(c, 0.90, 0.93, 0.97);
    cairo_rectangle(c, X(std::max(x0, p.shade_from)), top, X(std::min(x1, p.shade_to)) - X(std::max(x0, p.shade_from)),
                    bottom - top);
    cairo_fill(c);
    cairo_set_source_rgb(c, 0.35, 0.40, 0.50);
    cairo_set_font_size(c, 14);
    text(c, 0.5 * (X(std::max(x0, p.shade_from)) + X(std::min(x1, p.shade_to))), top + 8, p.shade_label, 0.5, 0.0);
  }
  // Grid, ticks and labels.
  cairo_set_font_size(c, 15);
  cairo_set_line_width(c, 1.0);
  for (double x = x0; x <= x1 + 1e-9 * xs; x += xs) {
    cairo_set_source_rgb(c, 0.88, 0.88, 0.88);
    cairo_move_to(c, X(x), top); cairo_line_to(c, X(x), bottom); cairo_stroke(c);
    cairo_set_source_rgb(c, 0, 0, 0);
    text(c, X(x), bottom + 8, tick_label(x, xs), 0.5, 0.0);
  }
  for (double y = y0; y <= y1 + 1e-9 * ys; y += ys) {
    cairo_set_source_rgb(c, 0.88, 0.88, 0.88);
    cairo_move_to(c, left, Y(y)); cairo_line_to(c, right, Y(y)); cairo_stroke(c);
    cairo_set_source_rgb(c, 0, 0, 0);
    text(c, left - 8, Y(y), tick_label(y, ys), 1.0, 0.5);
  }
  cairo_set_source_rgb(c, 0, 0, 0);
  cairo_rectangle(c, left, top, right - left, bottom - top);
  cairo_stroke(c);
  cairo_set_font_size(c, 17);
  text(c, 0.5 * (left + right), p.height - 22.0, p.x_label, 0.5, 1.0);
  cairo_save(c);
  cairo_translate(c, 24, 0.5 * (top + bottom));
  cairo_rotate(c, -kPi / 2);
  text(c, 0, 0, p.y_label, 0.5, 0.5);
  cairo_restore(c);
  cairo_set_font_size(c, 20);
  text(c, 0.5 * (left + right), 18, p.title, 0.5, 0.0);

  // Data, clipped to the frame.
  cairo_save(c);
  cairo_rectangle(c, left, top, right - left, bottom - top);
  cairo_clip(c);
  for (std::size_t s = 0; s < p.series.size(); ++s) {
    const Rgb col = kPalette[s % (sizeof kPalette / sizeof kPalette[0])];
    const PlotSeries& ser = p.series[s];
    cairo_set_source_rgb(c, col.r, col.g, col.b);
    cairo_set_line_width(c, 1.6);
    bool pen = false;
    for (std::size_t k = 0; k < ser.x.size(); ++k) {
      if (!std::isfinite(ser.x[k]) || !std::isfinite(ser.y[k])) { pen = false; continue; }
      if (pen) cairo_line_to(c, X(ser.x[k]), Y(ser.y[k]));
      else cairo_move_to(c, X(ser.x[k]), Y(ser.y[k]));
      pen = true;
    }
    cairo_stroke(c);
    if (ser.markers)
      for (std::size_t k = 0; k < ser.x.size(); ++k) {
        cairo_arc(c, X(ser.x[k]), Y(ser.y[k]), 4.5, 0, 2 * kPi);
        cairo_fill(c);
      }
    cairo_set_line_width(c, 2.0);  // two pixels on a whole-pixel centre: crisp, in the series' own colour
    for (std::size_t k = 0; k < ser.x.size() && k < ser.y_error.size(); ++k) {
      const double e = std::abs(ser.y_error[k]);
      if (!std::isfinite(ser.x[k]) || !std::isfinite(ser.y[k]) || !std::isfinite(e) || e == 0.0) continue;
      const double px = std::round(X(ser.x[k]));
      cairo_move_to(c, px, Y(ser.y[k] - e)); cairo_line_to(c, px, Y(ser.y[k] + e));
      cairo_move_to(c, px - 6, Y(ser.y[k] - e)); cairo_line_to(c, px + 6, Y(ser.y[k] - e));
      cairo_move_to(c, px - 6, Y(ser.y[k] + e)); cairo_line_to(c, px + 6, Y(ser.y[k] + e));
      cairo_stroke(c);
    }
  }
  const double dashes[] = {8.0, 5.0};
  for (std::size_t l = 0; l < p.lines.size(); ++l) {
    const Rgb col = p.lines.size() == p.series.size() ? kPalette[l % 6] : Rgb{0.75, 0.05, 0.05};
    cairo_set_source_rgb(c, col.r, col.g, col.b);
    cairo_set_dash(c, dashes, 2, 0);
    cairo_set_line_width(c, 1.4);
    cairo_move_to(c, left, Y(p.lines[l].y));
    cairo_line_to(c, right, Y(p.lines[l].y));
    cairo_stroke(c);
    cairo_set_dash(c, nullptr, 0, 0);
    cairo_set_font_size(c, 14);
    text(c, right - 8, Y(p.lines[l].y) - 4, p.lines[l].label, 1.0, 1.0);
  }
  cairo_restore(c);

  // Legend.
  cairo_set_font_size(c, 15);
  double ly = top + 14;
  for (std::size_t s = 0; s < p.series.size(); ++s) {
    if (p.series[s].label.empty()) continue;
    const Rgb col = kPalette[s % 6];
    cairo_set_source_rgb(c, col.r, col.g, col.b);
    cairo_set_line_width(c, 3);
    cairo_move_to(c, left + 14, ly + 24); cairo_line_to(c, left + 44, ly + 24); cairo_stroke(c);
    cairo_set_source_rgb(c, 0, 0, 0);
    text(c, left + 52, ly + 24, p.series[s].label, 0.0, 0.5);
    ly += 22;
  }
  cairo_destroy(c);
  annotate::write_png_atomically(surface, png_path);
}

}  // namespace soilbin
