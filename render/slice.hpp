#pragma once
// Headless figures of the particles on a slice (OSMesa inside render/*.cpp only): real
// shaded spheres coloured by a field, the tool drawn shaded, a labelled colour bar and title.
#include <array>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace soilbin {

struct SliceFigure {
  std::string view = "side";      // "side": x-z slab at y = centre; "front": y-z slab at x = centre
  double centre = 0.0;            // y (side) or x (front) of the slab's middle, m
  double thickness = 0.04;        // slab thickness, m
  Vec3 lo = Vec3::Zero(), hi = Vec3::Ones();  // region to frame (bed coordinates)
  std::string title, field_label; // e.g. "speed (m/s)"
  double value_min = 0.0, value_max = 1.0;
  int width = 1600, height = 900;
  std::vector<std::array<Vec3, 2>> outline;  // segments drawn over the image (bed coordinates)
  std::string note;                          // printed in the frame's corner (e.g. an area)
};

// positions, radii and values of the particles (all of them; the slab is selected here);
// `tool` in bed coordinates (may be empty). Writes a PNG; throws std::runtime_error on failure.
void draw_slice(const SliceFigure& figure, const std::vector<Vec3>& positions, const std::vector<double>& radii,
                const std::vector<double>& values, const TriangleMesh& tool, const std::string& png_path);

}  // namespace soilbin
