// Disturbed area (alpha shape of the disturbed particles, widened by their radius) on
// synthetic slices with known answers: a disc, a rectangle, two separate blobs of touching
// particles on a hexagonal lattice. The known answer is the area the particles stand for,
// their number times the lattice cell (2 sqrt(3) r^2).
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"

#include "geometry/disturbed_area.hpp"

using namespace soilbin;

namespace {

constexpr double kR = 0.01;  // particle radius: touching discs on a hexagonal lattice

double cells(std::size_t n) { return static_cast<double>(n) * 2.0 * std::sqrt(3.0) * kR * kR; }

template <class Inside>
std::vector<Vec2> lattice(double x0, double x1, double y0, double y1, Inside inside) {
  std::vector<Vec2> out;
  const double h = 2 * kR, row = h * std::sqrt(3.0) / 2;
  int k = 0;
  for (double y = y0; y <= y1; y += row, ++k)
    for (double x = x0 + (k % 2) * 0.5 * h; x <= x1; x += h)
      if (inside(Vec2(x, y))) out.emplace_back(x, y);
  return out;
}

}  // namespace

TEST(DisturbedArea, DiscRectangleAndTwoBlobs) {
  const double alpha = 1.5 * 2 * kR;
  // A disc of radius 0.15 m: particles whose discs lie inside it.
  const auto disc = lattice(-0.2, 0.2, -0.2, 0.2, [](const Vec2& c) { return c.norm() <= 0.15 - kR; });
  const DisturbedRegion d = disturbed_region(disc, kR, alpha);
  EXPECT_NEAR(d.area, cells(disc.size()), 0.03 * cells(disc.size()));
  EXPECT_EQ(d.components, 1u);
  // A 0.30 x 0.12 m rectangle.
  const auto rect = lattice(-0.2, 0.2, -0.1, 0.1, [](const Vec2& c) {
    return std::abs(c.x()) <= 0.15 - kR && std::abs(c.y()) <= 0.06 - kR;
  });
  const DisturbedRegion r = disturbed_region(rect, kR, alpha);
  EXPECT_NEAR(r.area, cells(rect.size()), 0.03 * cells(rect.size()));
  // Two discs of radius 0.08 m, 0.3 m apart: two components, twice the area.
  const auto blobs = lattice(-0.3, 0.3, -0.1, 0.1, [](const Vec2& c) {
    return (c - Vec2(-0.15, 0)).norm() <= 0.08 - kR || (c - Vec2(0.15, 0)).norm() <= 0.08 - kR;
  });
  const DisturbedRegion b = disturbed_region(blobs, kR, alpha);
  EXPECT_EQ(b.components, 2u);
  EXPECT_NEAR(b.area, cells(blobs.size()), 0.03 * cells(blobs.size()));
  // Each blob alone has half the area: the two are not joined across the gap.
  const auto one = lattice(-0.3, 0.0, -0.1, 0.1, [](const Vec2& c) { return (c - Vec2(-0.15, 0)).norm() <= 0.08 - kR; });
  EXPECT_NEAR(disturbed_region(one, kR, alpha).area, 0.5 * b.area, 0.01 * b.area);
  EXPECT_FALSE(b.outline.empty());
  // Nothing disturbed, nothing drawn.
  EXPECT_EQ(disturbed_region({}, kR, alpha).area, 0.0);
}
