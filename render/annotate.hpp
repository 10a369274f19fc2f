#pragma once
// Small cairo helpers shared by the plots and the slice overlays: tick steps, tick labels,
// aligned text.
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>
#include <unistd.h>

namespace soilbin::annotate {

// A tick step of 1, 2 or 5 times a power of ten giving about `target` ticks over `span`.
inline double nice_step(double span, int target) {
  const double raw = span / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) return m * mag;
  return 10.0 * mag;
}

// v printed with as many decimals as the step needs.
inline std::string tick_label(double v, double step) {
  char b[32];
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(b, sizeof b, "%.*f", decimals, std::abs(v) < 1e-12 * step ? 0.0 : v);
  return b;
}

// Text placed so that (x, y) is at fraction (align_x, align_y) of its box.
inline void text(cairo_t* c, double x, double y, const std::string& s, double align_x, double align_y) {
  cairo_text_extents_t e;
  cairo_text_extents(c, s.c_str(), &e);
  cairo_move_to(c, x - align_x * e.width - e.x_bearing, y - align_y * e.height - e.y_bearing);
  cairo_show_text(c, s.c_str());
}

// Copies an RGBA image whose rows run from the bottom (as GL leaves them) into an RGB24
// surface with its top-left corner at (x0, y0).
inline void blit_bottom_up(cairo_surface_t* surface, const std::vector<unsigned char>& rgba, int w, int h, int x0,
                           int y0) {
  cairo_surface_flush(surface);
  unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const unsigned char* s = &rgba[(static_cast<std::size_t>(h - 1 - y) * w + x) * 4];
      auto* p = reinterpret_cast<std::uint32_t*>(data + (y0 + y) * stride + 4 * (x0 + x));
      *p = (0xffu << 24) | (static_cast<std::uint32_t>(s[0]) << 16) | (static_cast<std::uint32_t>(s[1]) << 8) | s[2];
    }
  cairo_surface_mark_dirty(surface);
}

// Writes the surface as a PNG atomically (a temporary file beside it, then a rename), and
// destroys the surface; throws naming the file when it cannot be written.
inline void write_png_atomically(cairo_surface_t* surface, const std::string& path) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  const cairo_status_t status = cairo_surface_write_to_png(surface, tmp.c_str());
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": " +
                             (status != CAIRO_STATUS_SUCCESS ? cairo_status_to_string(status) : "rename failed"));
  }
}

}  // namespace soilbin::annotate
