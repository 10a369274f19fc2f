#pragma once
// Figures of a snapshot: the particles coloured by a field (speed, displacement) or the
// contact-force network, seen as a side slice, a front slice or in perspective with a
// cut-away, with the tool, a colour bar, axes and notes.
#include <array>
#include <limits>
#include <string>
#include <vector>

#include "render/camera.hpp"
#include "sim/snapshot.hpp"

namespace soilbin {

struct FieldRequest {
  std::string view = "side";    // side (x-z slab), front (y-z slab), 3d (perspective, cut away)
  std::string field = "speed";  // speed, displacement, force
  int width = 1600, height = 900;
  // Slices: the slab's middle (side: y, default the tool's mid-plane; front: x, default
  // `behind` metres behind the tip) and its thickness.
  double centre = std::numeric_limits<double>::quiet_NaN();
  double thickness = 0.04;
  double behind = 0.05;
  // 3d: the camera around the bin (degrees; azimuth 0 looks along +y), and the cut-away:
  // particles nearer the camera than the tool's mid-plane are left out.
  double azimuth = 35.0, elevation = 25.0, zoom = 1.0;
  bool cutaway = true;
  bool bonds = false;         // force field: intact bonds as thin grey lines beneath, broken ones in red
  double value_max = 0.0;     // top of the colour bar (0: automatic)
  std::string title;          // empty: automatic
  std::vector<std::string> notes;
  std::vector<std::array<Vec3, 2>> outline;  // drawn in red (bed coordinates)
};

struct FieldImage {
  std::string title;
  double centre = 0.0;        // the slab's middle as used
  double value_max = 0.0;     // the colour bar's top as used
  std::string unit;           // of the field
  std::size_t particles = 0;  // drawn
  std::size_t links = 0;      // force segments drawn (force field)
  std::size_t broken_bonds = 0;  // broken bonds drawn (force field with bonds)
  Camera camera;              // how the image inside the frame was taken
  int image_left = 0, image_top = 0;  // where that image sits in the figure
  // Pixel of a point (bed coordinates) in the whole figure.
  Vec2 figure_pixel(const Vec3& p) const { return camera.pixel(p) + Vec2(image_left, image_top); }
};

// Throws std::invalid_argument for an unknown view or field, std::runtime_error when the
// image cannot be made or written.
FieldImage render_field(const Snapshot& snapshot, const FieldRequest& request, const std::string& png_path);

// The value of `field` per particle (speed m/s, displacement m); empty for "force".
std::vector<double> particle_field(const Snapshot& snapshot, const std::string& field);

}  // namespace soilbin
