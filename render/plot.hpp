#pragma once
// Line plots drawn with cairo into PNG files: force against travel (the paper's Figure 7),
// simulated draft against stiffness (Table 3). No GL here; the 3D views are elsewhere in render/.
#include <limits>
#include <string>
#include <vector>

namespace soilbin {

struct PlotSeries {
  std::string label;
  std::vector<double> x, y;
  bool markers = false;  // draw points as well as the line
  std::vector<double> y_error;  // half-height of each point's error bar (empty: none)
};

struct HorizontalLine {
  std::string label;
  double y;
};

struct Plot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  double shade_from = std::numeric_limits<double>::quiet_NaN();  // shaded x window (NaN: none)
  double shade_to = std::numeric_limits<double>::quiet_NaN();
  std::string shade_label;
  std::vector<HorizontalLine> lines;  // e.g. each series' mean, or a measured value
  int width = 1200, height = 700;
};

// Writes the plot as PNG; throws std::runtime_error naming the file if it cannot.
void draw_plot(const Plot& plot, const std::string& png_path);

}  // namespace soilbin
