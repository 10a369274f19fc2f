#include "render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/constants.hpp"

namespace soilbin {

namespace {


Eigen::Matrix4d look_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 back = (eye - target).normalized();
  const Vec3 right = up.cross(back).normalized();
  const Vec3 true_up = back.cross(right);
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = right.transpose();
  v.block<1, 3>(1, 0) = true_up.transpose();
  v.block<1, 3>(2, 0) = back.transpose();
  v(0, 3) = -right.dot(eye);
  v(1, 3) = -true_up.dot(eye);
  v(2, 3) = -back.dot(eye);
  return v;
}

Eigen::Matrix4d orthographic(double l, double r, double b, double t, double n, double f) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2 / (r - l);
  p(1, 1) = 2 / (t - b);
  p(2, 2) = -2 / (f - n);
  p(0, 3) = -(r + l) / (r - l);
  p(1, 3) = -(t + b) / (t - b);
  p(2, 3) = -(f + n) / (f - n);
  p(3, 3) = 1;
  return p;
}

}  // namespace

Vec2 Camera::pixel(const Vec3& p) const {
  const Eigen::Vector4d clip = projection * view * Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
  const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
  return Vec2(0.5 * (x + 1.0) * width, 0.5 * (1.0 - y) * height);
}

Camera slice_camera(const std::string& view, const Vec3& lo, const Vec3& hi, int width, int height,
                    double clip_from) {
  Eigen::Matrix3d axes;  // rows: right, up, towards the viewer
  if (view == "side") axes << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  else if (view == "front") axes << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  else throw std::invalid_argument("unknown slice view '" + view + "' (side or front)");
  const Vec3 a = axes * lo, b = axes * hi;
  const Vec3 mn = a.cwiseMin(b), mx = a.cwiseMax(b);
  Camera c;
  c.width = width;
  c.height = height;
  c.pixels_per_metre = std::min(width / std::max(1e-12, mx.x() - mn.x()), height / std::max(1e-12, mx.y() - mn.y()));
  const double uc = 0.5 * (mn.x() + mx.x()), vc = 0.5 * (mn.y() + mx.y());
  c.u0 = uc - 0.5 * width / c.pixels_per_metre;
  c.u1 = uc + 0.5 * width / c.pixels_per_metre;
  c.v0 = vc - 0.5 * height / c.pixels_per_metre;
  c.v1 = vc + 0.5 * height / c.pixels_per_metre;
  // The camera sits 1 m beyond the box on the viewer's side; depth covers the box and 1 m.
  const double w_eye = mx.z() + 1.0;
  c.view = Eigen::Matrix4d::Identity();
  c.view.block<3, 3>(0, 0) = axes;
  c.view(2, 3) = -w_eye;
  // The view's depth coordinate w of the clipping plane: -y (side) or x (front).
  double near_plane = 0.5;
  if (std::isfinite(clip_from)) near_plane = std::max(1e-6, w_eye - (view == "side" ? -clip_from : clip_from));
  c.projection = orthographic(c.u0, c.u1, c.v0, c.v1, near_plane, w_eye - mn.z() + 1.0);
  return c;
}

Camera perspective_camera(const Vec3& eye, const Vec3& target, double fov_degrees, int width, int height,
                          double near_plane, double far_plane) {
  Camera c;
  c.width = width;
  c.height = height;
  c.perspective = true;
  c.view = look_at(eye, target, Vec3(0, 0, 1));
  const double f = 1.0 / std::tan(0.5 * fov_degrees * kPi / 180.0), aspect = static_cast<double>(width) / height;
  c.projection = Eigen::Matrix4d::Zero();
  c.projection(0, 0) = f / aspect;
  c.projection(1, 1) = f;
  c.projection(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  c.projection(2, 3) = 2 * far_plane * near_plane / (near_plane - far_plane);
  c.projection(3, 2) = -1;
  return c;
}

Camera orbit_camera(const Vec3& lo, const Vec3& hi, double azimuth_degrees, double elevation_degrees, double zoom,
                    int width, int height) {
  const Vec3 target = 0.5 * (lo + hi);
  const double radius = 0.5 * (hi - lo).norm();
  const double fov = 30.0;
  const double aspect = static_cast<double>(width) / height;
  const double half = std::atan(std::tan(0.5 * fov * kPi / 180.0) * std::min(1.0, aspect));
  const double distance = radius / std::sin(half) / std::max(1e-3, zoom);
  const double az = azimuth_degrees * kPi / 180.0, el = elevation_degrees * kPi / 180.0;
  const Vec3 towards_eye(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el));
  return perspective_camera(target + distance * towards_eye, target, fov, width, height,
                            std::max(1e-3, distance - 2 * radius), distance + 2 * radius);
}

}  // namespace soilbin
