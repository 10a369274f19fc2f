#pragma once
// An off-screen GL canvas (OSMesa, llvmpipe). Draws spheres as ray-cast impostors with exact
// depth, segments as ribbons, and triangle meshes shaded, through a Camera. No GL or OSMesa
// type appears here.
#include <array>
#include <memory>
#include <vector>

#include "geometry/mesh.hpp"
#include "render/camera.hpp"

namespace soilbin {

struct SphereInstance {
  float x, y, z, radius;
  float r, g, b;
};

struct SegmentInstance {
  float ax, ay, az, bx, by, bz;
  float width;  // m
  float r, g, b;
};

class GlCanvas {
 public:
  GlCanvas(int width, int height);  // throws std::runtime_error when no context can be made
  ~GlCanvas();
  GlCanvas(const GlCanvas&) = delete;
  GlCanvas& operator=(const GlCanvas&) = delete;

  void clear(float r = 1, float g = 1, float b = 1);
  void draw_spheres(const Camera& camera, const std::vector<SphereInstance>& spheres);
  // With `over` the segments ignore depth (a network drawn over its particles).
  void draw_segments(const Camera& camera, const std::vector<SegmentInstance>& segments, bool over = false);
  void draw_mesh(const Camera& camera, const TriangleMesh& mesh, const std::array<float, 3>& colour);
  // RGBA, rows from the bottom; finishes drawing first. Throws on a GL error.
  const std::vector<unsigned char>& pixels();
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
};

}  // namespace soilbin
