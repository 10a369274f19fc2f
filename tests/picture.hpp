#pragma once
// PNG files read back for the rendering tests (cairo's reader), with the checks every
// figure must pass, and the golden-image comparison.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "render/colormap.hpp"

namespace soilbin::testing {

struct Rgb {
  int r, g, b;
};

struct Picture {
  int width = 0, height = 0;
  std::vector<std::uint32_t> px;  // 0xAARRGGBB
  Rgb at(int x, int y) const {
    const std::uint32_t p = px[static_cast<std::size_t>(y) * width + x];
    return {static_cast<int>((p >> 16) & 255), static_cast<int>((p >> 8) & 255), static_cast<int>(p & 255)};
  }
  bool empty() const { return px.empty(); }
};

inline Picture load_png(const std::string& path) {
  Picture pic;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(s);
    pic.width = cairo_image_surface_get_width(s);
    pic.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* d = cairo_image_surface_get_data(s);
    for (int y = 0; y < pic.height; ++y)
      for (int x = 0; x < pic.width; ++x)
        pic.px.push_back(*reinterpret_cast<const std::uint32_t*>(d + y * stride + 4 * x) | 0xff000000u);
  }
  cairo_surface_destroy(s);
  return pic;
}

inline void save_png(const Picture& pic, const std::string& path) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, pic.width, pic.height);
  cairo_surface_flush(s);
  unsigned char* d = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < pic.height; ++y)
    for (int x = 0; x < pic.width; ++x)
      *reinterpret_cast<std::uint32_t*>(d + y * stride + 4 * x) = pic.px[static_cast<std::size_t>(y) * pic.width + x];
  cairo_surface_mark_dirty(s);
  cairo_surface_write_to_png(s, path.c_str());
  cairo_surface_destroy(s);
}

inline bool is_white(const Rgb& c) { return c.r > 245 && c.g > 245 && c.b > 245; }

// Same hue as the map's colour at t, whatever the shading: compare normalised colours.
inline bool looks_like(const Rgb& c, double t) {
  const auto m = colormap(t);
  const double s = c.r + c.g + c.b + 1e-9, ms = m[0] + m[1] + m[2];
  return std::abs(c.r / s - m[0] / ms) < 0.06 && std::abs(c.g / s - m[1] / ms) < 0.06 &&
         std::abs(c.b / s - m[2] / ms) < 0.06;
}

// What makes a figure not blank: more than a handful of colours, not one dominant colour
// over 99 % of the frame, and a colour bar (a column at the bar's place whose colours run
// from the map's top at the top to its bottom at the bottom). Empty when fine, else why.
inline std::string blank_figure_reason(const Picture& p, bool expect_colour_bar = true, int right_margin = 190) {
  if (p.empty()) return "the PNG cannot be read";
  std::size_t most = 0, count = 0;
  std::uint32_t previous = p.px[0];
  std::vector<std::uint32_t> sorted = p.px;
  std::sort(sorted.begin(), sorted.end());
  std::size_t distinct = 0;
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    if (k == 0 || sorted[k] != previous) {
      ++distinct;
      count = 0;
    }
    previous = sorted[k];
    most = std::max(most, ++count);
  }
  if (distinct < 16) return "fewer than 16 colours";
  if (most > 0.99 * p.px.size()) return "one colour covers more than 99 % of the frame";
  // The rendered image inside the frame (margins 90, right_margin, 70, 70) must hold something.
  std::size_t drawn = 0, inside = 0;
  for (int y = 72; y < p.height - 72; ++y)
    for (int x = 92; x < p.width - right_margin - 2; ++x, ++inside)
      if (!is_white(p.at(x, y))) ++drawn;
  if (inside > 0 && drawn < 0.01 * inside) return "the image inside the frame is empty";
  if (expect_colour_bar) {
    // The bar: 28 px wide, 40 px right of the image, from 20 px below its top to 20 px above its bottom.
    const int x = p.width - right_margin + 40 + 14;
    const double by = 70 + 20, bh = p.height - 140 - 40;
    for (const int y : {static_cast<int>(by) + 5, static_cast<int>(by + bh) - 5})
      if (!looks_like(p.at(x, y), 1.0 - (y - by) / bh)) return "no colour bar running from the map's top to its bottom";
  }
  return "";
}

// Golden comparison: the fraction of pixels whose largest channel difference exceeds
// `tolerance` (of 255). Writes the difference (red where off, grey elsewhere) to diff_path.
inline double fraction_off(const Picture& a, const Picture& b, int tolerance, const std::string& diff_path) {
  if (a.width != b.width || a.height != b.height) return 1.0;
  Picture diff = a;
  std::size_t off = 0;
  for (std::size_t k = 0; k < a.px.size(); ++k) {
    int worst = 0;
    for (int shift : {0, 8, 16}) {
      const int ca = static_cast<int>((a.px[k] >> shift) & 255), cb = static_cast<int>((b.px[k] >> shift) & 255);
      worst = std::max(worst, std::abs(ca - cb));
    }
    const auto grey = static_cast<std::uint32_t>((((a.px[k] >> 16) & 255) + ((a.px[k] >> 8) & 255) + (a.px[k] & 255)) / 6 + 128);
    if (worst > tolerance) {
      ++off;
      diff.px[k] = 0xffff0000u;
    } else {
      diff.px[k] = 0xff000000u | (grey << 16) | (grey << 8) | grey;
    }
  }
  if (off > 0 && !diff_path.empty()) save_png(diff, diff_path);
  return static_cast<double>(off) / a.px.size();
}

}  // namespace soilbin::testing
