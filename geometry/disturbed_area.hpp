#pragma once
// The disturbed region of a slice (docs/paper.md, the disturbed area): the alpha shape (CGAL) of the centres
// of the disturbed particles, widened by their radius, with its area and outline.
#include <array>
#include <vector>

#include "core/vec.hpp"

namespace soilbin {

struct DisturbedRegion {
  double area = 0.0;                          // m^2
  double core_area = 0.0;                     // the alpha shape of the centres alone, m^2
  double perimeter = 0.0;                     // of that alpha shape, m
  std::size_t components = 0;
  std::vector<std::array<Vec2, 2>> outline;   // boundary segments of the alpha shape
};

// `alpha_radius`: the largest circumradius of a triangle kept in the shape (about one and a
// half diameters joins neighbouring particles and no more). The area is the centres' alpha
// shape widened by w = sqrt(3)/2 r, half the row spacing of touching discs, so that each
// particle stands for its share of a dense layer: A + P w + pi w^2 per component (Steiner's
// formula, exact for convex components).
DisturbedRegion disturbed_region(const std::vector<Vec2>& centres, double particle_radius, double alpha_radius);

}  // namespace soilbin
