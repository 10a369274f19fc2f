#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"

namespace soilbin {

namespace {

double srgb_gamma(double c) { return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }

// CIELAB (D65) to sRGB.
std::array<double, 3> lab_to_srgb(double l, double a, double b) {
  const double fy = (l + 16.0) / 116.0, fx = fy + a / 500.0, fz = fy - b / 200.0;
  auto finv = [](double f) { return f > 6.0 / 29.0 ? f * f * f : 3.0 * (6.0 / 29.0) * (6.0 / 29.0) * (f - 4.0 / 29.0); };
  const double x = 0.95047 * finv(fx), y = finv(fy), z = 1.08883 * finv(fz);
  const double r = 3.2406 * x - 1.5372 * y - 0.4986 * z;
  const double g = -0.9689 * x + 1.8758 * y + 0.0415 * z;
  const double bl = 0.0557 * x - 0.2040 * y + 1.0570 * z;
  return {std::clamp(srgb_gamma(r), 0.0, 1.0), std::clamp(srgb_gamma(g), 0.0, 1.0), std::clamp(srgb_gamma(bl), 0.0, 1.0)};
}

}  // namespace

std::array<double, 3> colormap(double t) {
  t = std::clamp(t, 0.0, 1.0);
  // Lightness evenly from 22 to 92; hue turning from blue-violet (290 deg) to yellow (95 deg)
  // through teal and green, chroma peaking in the middle.
  const double l = 22.0 + 70.0 * t;
  const double hue = (290.0 - 195.0 * t) * kPi / 180.0;
  const double chroma = 38.0 + 40.0 * std::sin(kPi * t) + 10.0 * t;
  return lab_to_srgb(l, chroma * std::cos(hue), chroma * std::sin(hue));
}

}  // namespace soilbin
