// Plots are real images: the right size, never a uniform frame, the data drawn where it
// belongs (a rising line leaves its colour low on the left and high on the right).
#include <gtest/gtest.h>

#include <cairo.h>

#include <cstdio>
#include <filesystem>

#include "render/plot.hpp"
#include "tests/picture.hpp"

using namespace soilbin;
using namespace soilbin::testing;

namespace {

// Whether a pixel of the first series' colour (a blue) lies in the given region.
bool blue_in(const Picture& img, int x0, int x1, int y0, int y1) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const Rgb c = img.at(x, y);
      if (c.b > 140 && c.r < 40 && c.g < 120) return true;
    }
  return false;
}

}  // namespace

TEST(Plot, DrawsTheSeriesWhereItBelongs) {
  Plot plot;
  plot.title = "a rising line";
  plot.x_label = "travel (m)";
  plot.y_label = "force (N)";
  PlotSeries line;
  line.label = "T1";
  for (int k = 0; k <= 100; ++k) {
    line.x.push_back(0.01 * k);
    line.y.push_back(1000.0 * 0.01 * k);
  }
  plot.series.push_back(line);
  plot.shade_from = 0.4;
  plot.shade_to = 0.8;
  plot.lines.push_back({"mean 500 N", 500.0});
  const std::string path = (std::filesystem::temp_directory_path() / "soilbin_plot.png").string();
  draw_plot(plot, path);
  const Picture img = load_png(path);
  ASSERT_EQ(img.width, plot.width);
  ASSERT_EQ(img.height, plot.height);
  std::size_t differing = 0;
  for (std::uint32_t p : img.px) differing += p != img.px[0];
  EXPECT_GT(differing, img.px.size() / 100) << "a nearly uniform frame";
  // Frame: x from 100 to width - 30, y from 60 to height - 80 (plot.cpp). The line rises
  // from the lower left to the upper right.
  EXPECT_TRUE(blue_in(img, 100, 160, img.height - 140, img.height - 80));
  EXPECT_TRUE(blue_in(img, img.width - 90, img.width - 30, 60, 120));
  EXPECT_FALSE(blue_in(img, img.width - 90, img.width - 30, img.height - 140, img.height - 80));
  std::remove(path.c_str());
}

TEST(Plot, UnwritablePathIsAnError) {
  Plot plot;
  EXPECT_THROW(draw_plot(plot, "/nonexistent/folder/plot.png"), std::runtime_error);
}

TEST(Plot, ErrorBarsSpanTheirHalfHeight) {
  // One point in the middle of a 0..100 range, its error bar +-40: blue reaches far above and
  // below the point, and without the bar it does not.
  auto draw = [](bool bars) {
    Plot plot;
    // The line crosses the middle of the frame only at 50; the bar reaches 10..90 there.
    PlotSeries s{"", {0.0, 1.0, 2.0}, {0.0, 50.0, 100.0}, true, {}};
    if (bars) s.y_error = {0.0, 40.0, 0.0};
    plot.series.push_back(s);
    plot.lines.push_back({"", 0.0});
    plot.lines.push_back({"", 100.0});
    const std::string path = (std::filesystem::temp_directory_path() / "soilbin_plot_bars.png").string();
    draw_plot(plot, path);
    const Picture img = load_png(path);
    std::remove(path.c_str());
    return img;
  };
  const Picture with = draw(true), without = draw(false);
  const int mid = (100 + with.width - 30) / 2, top = 60, bottom = with.height - 80;  // frame: plot.cpp
  const int y_high = top + (bottom - top) * 15 / 100;  // value 85: inside the bar (50 + 40 = 90)
  const int y_low = top + (bottom - top) * 85 / 100;   // value 15
  EXPECT_TRUE(blue_in(with, mid - 3, mid + 3, y_high - 2, y_high + 2));
  EXPECT_TRUE(blue_in(with, mid - 3, mid + 3, y_low - 2, y_low + 2));
  EXPECT_FALSE(blue_in(without, mid - 3, mid + 3, y_high - 2, y_high + 2));
  EXPECT_FALSE(blue_in(without, mid - 3, mid + 3, y_low - 2, y_low + 2));
}
