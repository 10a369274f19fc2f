#pragma once
// Cameras: bed coordinates to the image. A slice camera looks straight along an axis
// (orthographic, metres square on the image); a perspective camera looks from an eye at a
// target. Both give the matrices the GL canvas draws with and the pixel of any point, so
// that cairo overlays land where GL drew.
#include <Eigen/Dense>
#include <limits>
#include <string>

#include "core/vec.hpp"

namespace soilbin {

struct Camera {
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();        // bed -> camera (x right, y up, z to the viewer)
  Eigen::Matrix4d projection = Eigen::Matrix4d::Identity();  // camera -> clip
  bool perspective = false;
  int width = 0, height = 0;  // pixels of the rendered image

  // Pixel (x right, y down, from the image's top-left corner) of a point in bed coordinates.
  Vec2 pixel(const Vec3& p) const;
  // Orthographic cameras: pixels per metre; the visible rectangle in view coordinates.
  double pixels_per_metre = 0.0;
  double u0 = 0, u1 = 0, v0 = 0, v1 = 0;
};

// "side": looking along +y (x to the right, z up); "front": looking along -x (y to the
// right, z up). Frames the box [lo, hi] (bed coordinates) in width x height pixels, centred,
// metres square. With a finite `clip_from`, nothing nearer the viewer than that coordinate
// along the view (y for side, x for front) is drawn: a slab's front face cuts the tool open
// instead of letting it hide the slab. Throws std::invalid_argument for another view.
Camera slice_camera(const std::string& view, const Vec3& lo, const Vec3& hi, int width, int height,
                    double clip_from = std::numeric_limits<double>::quiet_NaN());

// Looking from `eye` at `target`, z up, vertical field of view in degrees.
Camera perspective_camera(const Vec3& eye, const Vec3& target, double fov_degrees, int width, int height,
                          double near_plane, double far_plane);

// A perspective camera around the box [lo, hi]: azimuth measured from -y towards +x (0: seen
// from the side the side slice is seen from), elevation above the horizon, `zoom` > 1 closer.
Camera orbit_camera(const Vec3& lo, const Vec3& hi, double azimuth_degrees, double elevation_degrees, double zoom,
                    int width, int height);

}  // namespace soilbin
