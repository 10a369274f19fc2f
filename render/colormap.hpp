#pragma once
// A perceptually ordered colour map of our own: lightness rises evenly in CIELAB from a dark
// blue through teal and green to a light yellow (the family of viridis, computed, not copied).
#include <array>

namespace soilbin {

// t in [0, 1] (clamped) -> sRGB in [0, 1].
std::array<double, 3> colormap(double t);

}  // namespace soilbin
