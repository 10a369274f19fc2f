// Off-screen slices: spheres land where the camera puts them, coloured by the map; the
// slab excludes what lies outside it; the colour bar is there; the frame is never blank.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cstdio>
#include <filesystem>

#include "geometry/shapes.hpp"
#include "render/colormap.hpp"
#include "render/slice.hpp"

using namespace soilbin;

namespace {

struct Rgb {
  int r, g, b;
};

struct Picture {
  int width = 0, height = 0;
  std::vector<std::uint32_t> px;
  Rgb at(int x, int y) const {
    const std::uint32_t p = px[static_cast<std::size_t>(y) * width + x];
    return {static_cast<int>((p >> 16) & 255), static_cast<int>((p >> 8) & 255), static_cast<int>(p & 255)};
  }
};

Picture load(const std::string& path) {
  Picture pic;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    pic.width = cairo_image_surface_get_width(s);
    pic.height = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* d = cairo_image_surface_get_data(s);
    for (int y = 0; y < pic.height; ++y)
      for (int x = 0; x < pic.width; ++x) pic.px.push_back(*reinterpret_cast<const std::uint32_t*>(d + y * stride + 4 * x));
  }
  cairo_surface_destroy(s);
  return pic;
}

bool is_white(const Rgb& c) { return c.r > 245 && c.g > 245 && c.b > 245; }

// Same hue as the map's colour at t, whatever the shading: compare normalised colours.
bool looks_like(const Rgb& c, double t) {
  const auto m = colormap(t);
  const double s = c.r + c.g + c.b + 1e-9, ms = m[0] + m[1] + m[2];
  return std::abs(c.r / s - m[0] / ms) < 0.06 && std::abs(c.g / s - m[1] / ms) < 0.06 &&
         std::abs(c.b / s - m[2] / ms) < 0.06;
}

}  // namespace

TEST(Slice, SpheresAppearWhereAndAsTheyShould) {
  SliceFigure f;
  f.view = "side";
  f.centre = 0.0;
  f.thickness = 0.04;
  f.lo = Vec3(0, -0.1, 0);
  f.hi = Vec3(1.0, 0.1, 0.5);
  f.width = 1000;
  f.height = 600;
  f.title = "test";
  f.field_label = "value";
  // A slow sphere at (0.25, 0, 0.25), a fast one at (0.75, 0, 0.25), and one outside the slab.
  const std::vector<Vec3> x = {Vec3(0.25, 0, 0.25), Vec3(0.75, 0, 0.25), Vec3(0.5, 0.08, 0.25)};
  const std::vector<double> r = {0.05, 0.05, 0.05};
  const std::vector<double> v = {0.0, 1.0, 0.5};
  const std::string path = (std::filesystem::temp_directory_path() / "soilbin_slice.png").string();
  draw_slice(f, x, r, v, TriangleMesh{}, path);
  const Picture pic = load(path);
  ASSERT_EQ(pic.width, 1000);
  // Plot area: left 90, right margin 190, top 70, bottom 70 -> 720 x 460 px; 1.0 x 0.5 m framed
  // at 720 px/m wide (height 460 px holds 0.639 m, centred on z = 0.25).
  const double scale = 720.0, left = 90, top = 70, ph = 460, v0 = 0.25 - 0.5 * ph / scale;
  auto px = [&](double xm, double zm) {
    return std::make_pair(static_cast<int>(left + xm * scale), static_cast<int>(top + ph - (zm - v0) * scale));
  };
  const auto slow = px(0.25, 0.25), fast = px(0.75, 0.25), outside = px(0.5, 0.25);
  EXPECT_TRUE(looks_like(pic.at(slow.first, slow.second), 0.0));
  EXPECT_TRUE(looks_like(pic.at(fast.first, fast.second), 1.0));
  EXPECT_TRUE(is_white(pic.at(outside.first, outside.second))) << "a sphere outside the slab was drawn";
  // Just outside a sphere's rim: background.
  EXPECT_TRUE(is_white(pic.at(slow.first + static_cast<int>(0.06 * scale), slow.second)));
  // The colour bar runs from the map's top colour to its bottom colour.
  const int bar_x = 1000 - 190 + 40 + 14;
  EXPECT_TRUE(looks_like(pic.at(bar_x, 70 + 25), 1.0));
  EXPECT_TRUE(looks_like(pic.at(bar_x, 70 + 460 - 25), 0.0));
  std::remove(path.c_str());
}

TEST(Slice, ToolIsDrawnAndUnknownViewRefused) {
  SliceFigure f;
  f.lo = Vec3(0, -0.1, 0);
  f.hi = Vec3(1.0, 0.1, 0.5);
  f.width = 1000;
  f.height = 600;
  const std::string path = (std::filesystem::temp_directory_path() / "soilbin_slice_tool.png").string();
  draw_slice(f, {}, {}, {}, box_mesh(Vec3(0.4, -0.02, 0.1), Vec3(0.6, 0.02, 0.4)), path);
  const Picture pic = load(path);
  const Rgb c = pic.at(static_cast<int>(90 + 0.5 * 720), 300);
  EXPECT_FALSE(is_white(c));
  EXPECT_LT(std::abs(c.r - c.b), 40) << "the tool is grey";
  f.view = "top";
  EXPECT_THROW(draw_slice(f, {}, {}, {}, TriangleMesh{}, path), std::runtime_error);
  std::remove(path.c_str());
}
