// The frontal profile (geometry/frontal_area.cpp): a tool's outline across the travel below the
// soil's surface, against solids whose projection is known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "geometry/frontal_area.hpp"
#include "geometry/mesh_ops.hpp"
#include "geometry/shapes.hpp"

using namespace soilbin;

namespace {

constexpr double kSurface = 0.5;
constexpr double kCell = 0.001;

TEST(FrontalArea, AnUprightBoxIsItsWidthTimesItsDepth) {
  // 40 mm across the travel, reaching 300 mm below the surface and 200 mm above it: on the
  // raster's grid, so exactly 40 x 300 cells.
  const FrontalProfile p = frontal_profile(box_mesh(Vec3(0.0, -0.02, 0.2), Vec3(0.1, 0.02, 0.7)), kSurface, kCell);
  EXPECT_NEAR(p.area, 0.04 * 0.3, 1e-12);
  EXPECT_NEAR(p.deepest, 0.3, 1e-12);
  ASSERT_EQ(p.width_by_band.size(), 6u);
  for (const double w : p.width_by_band) EXPECT_NEAR(w, 0.04, 1e-12);
}

TEST(FrontalArea, AnOutlineThroughCellCentresCountsOnOneSideOnly) {
  // A small box above the soil moves the raster's origin by half a cell, so that the upright
  // box's sides and bottom pass through cell centres: still 40 cells across, 300 rows.
  const TriangleMesh tools = joined({box_mesh(Vec3(0.0, -0.02, 0.2), Vec3(0.1, 0.02, 0.7)),
                                     box_mesh(Vec3(0.0, -0.0505, 0.1995), Vec3(0.1, -0.0405, 0.7))});
  const FrontalProfile p = frontal_profile(tools, kSurface, kCell);
  // Row centres at z = 0.200, 0.201, ..., 0.499 (the row at the surface is not below it): the
  // marker 10 cells x 300 rows; the box 40 cells (its left side counts, its right side not) x
  // 299 rows (its bottom, through the lowest row's centres, does not count).
  EXPECT_NEAR(p.area, (10 * 300 + 40 * 299) * kCell * kCell, 1e-12);
  ASSERT_EQ(p.width_by_band.size(), 6u);
  EXPECT_NEAR(p.width_by_band[2], 0.05, 1e-12);  // 40 + 10 cells in a row, not 41 + 11
}

TEST(FrontalArea, ADepthOnABandsEdgeGivesNoEmptyBand) {
  // 150 mm below the surface: three bands of 50 mm (0.5 - 0.35 is 0.15000000000000002).
  const FrontalProfile p = frontal_profile(box_mesh(Vec3(0.0, -0.02, 0.35), Vec3(0.1, 0.02, 0.7)), kSurface, kCell);
  ASSERT_EQ(p.width_by_band.size(), 3u);
  for (const double w : p.width_by_band) EXPECT_NEAR(w, 0.04, 1e-12);
  EXPECT_NEAR(p.area, 0.04 * 0.15, 1e-12);
}

TEST(FrontalArea, ATiltedBoxProjectsOnItsRotatedHeight) {
  // The box leaned 30 degrees about the axis across the travel: still 40 mm wide, its lowest
  // corner lower by (L/2) sin 30 + (H/2)(cos 30 - 1) about its centre.
  const double L = 0.1, H = 0.5, angle = 30.0 * kPi / 180.0;
  TriangleMesh box = box_mesh(Vec3(-L / 2, -0.02, -H / 2), Vec3(L / 2, 0.02, H / 2));
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  box.transform(R, Vec3(0.0, 0.0, 0.45));
  const double lowest = 0.45 - (L / 2 * std::sin(angle) + H / 2 * std::cos(angle));
  const FrontalProfile p = frontal_profile(box, kSurface, kCell);
  EXPECT_NEAR(p.deepest, kSurface - lowest, 1e-12);
  // 40 cells across exactly (the y edges are on the grid); the lowest row is partly covered.
  EXPECT_NEAR(p.area, 0.04 * (kSurface - lowest), 0.04 * kCell + 1e-12);
}

TEST(FrontalArea, AWedgeNarrowsWithDepth) {
  // A vertical triangular plate, 100 mm wide at z = 0.6 m, its apex at 0.2 m: below the surface
  // it is a triangle 75 mm wide at the surface and 300 mm deep.
  std::vector<Vec3> corners;
  for (const double x : {0.0, 0.02}) {
    corners.emplace_back(x, -0.05, 0.6);
    corners.emplace_back(x, 0.05, 0.6);
    corners.emplace_back(x, 0.0, 0.2);
  }
  const FrontalProfile p = frontal_profile(convex_hull(corners), kSurface, kCell);
  const double top_width = 0.1 * 0.3 / 0.4;
  EXPECT_NEAR(p.area, 0.5 * top_width * 0.3, 0.5 * (2 * 0.3 + top_width) * kCell);
  ASSERT_EQ(p.width_by_band.size(), 6u);
  EXPECT_NEAR(p.width_by_band.front(), top_width, 2 * kCell);           // the widest row is at the surface
  EXPECT_NEAR(p.width_by_band.back(), 0.1 * 0.05 / 0.4, 2 * kCell);     // 250-300 mm: at most 12.5 mm
  for (std::size_t b = 1; b < p.width_by_band.size(); ++b) EXPECT_LT(p.width_by_band[b], p.width_by_band[b - 1]);
}

TEST(FrontalArea, TwoWingsCountTheirOwnWidthsNotTheGapBetween) {
  const TriangleMesh wings = joined({box_mesh(Vec3(0.0, -0.06, 0.3), Vec3(0.05, -0.04, 0.6)),
                                     box_mesh(Vec3(0.0, 0.04, 0.3), Vec3(0.05, 0.06, 0.6))});
  const FrontalProfile p = frontal_profile(wings, kSurface, kCell);
  for (const double w : p.width_by_band) EXPECT_NEAR(w, 0.04, 1e-12);
  EXPECT_NEAR(p.area, 2 * 0.02 * 0.2, 1e-12);
}

TEST(FrontalArea, AToolAboveTheSoilMeetsNothingAndABadCellIsRefused) {
  const TriangleMesh above = box_mesh(Vec3(0.0, -0.02, 0.55), Vec3(0.1, 0.02, 0.7));
  const FrontalProfile p = frontal_profile(above, kSurface, kCell);
  EXPECT_EQ(p.area, 0.0);
  EXPECT_EQ(p.deepest, 0.0);
  EXPECT_TRUE(p.width_by_band.empty());
  EXPECT_THROW(frontal_profile(above, kSurface, 0.0), GeometryError);
  EXPECT_THROW(frontal_profile(above, kSurface, 0.01, 0.001), GeometryError);
}

}  // namespace
