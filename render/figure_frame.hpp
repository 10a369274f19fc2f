#pragma once
// The frame around a rendered image (cairo): title, axes in metres for slices, a labelled
// colour bar, notes, an outline and a legend drawn over the image, then the PNG.
#include <array>
#include <string>
#include <vector>

#include "core/vec.hpp"

namespace soilbin {

struct FrameLayout {
  int width = 1600, height = 900;                       // the whole figure, pixels
  int left = 90, right = 190, top = 70, bottom = 70;    // margins around the image
  int image_width() const { return width - left - right; }
  int image_height() const { return height - top - bottom; }
};

struct FrameAxes {
  bool present = false;
  double u0 = 0, u1 = 1, v0 = 0, v1 = 1;  // metres at the image's edges (left, right, bottom, top)
  std::string u_label, v_label;
};

struct LegendEntry {
  std::string label;
  std::array<double, 3> colour;
};

struct FrameDecor {
  std::string title;
  std::vector<std::string> notes;                // boxed lines in the image's top-left corner
  FrameAxes axes;
  bool colour_bar = true;
  std::string bar_label;
  double bar_min = 0, bar_max = 1;
  std::vector<std::array<Vec2, 2>> outline;       // segments in image pixels (x right, y down)
  std::vector<LegendEntry> legend;
};

// `rgba` holds image_width x image_height pixels, rows from the bottom (as GL leaves them).
// Throws std::runtime_error naming the file when it cannot be written.
void write_framed_png(const std::vector<unsigned char>& rgba, const FrameLayout& layout, const FrameDecor& decor,
                      const std::string& png_path);

}  // namespace soilbin
