#pragma once
// Numbers used across the libraries, defined once.

namespace soilbin {

constexpr double kPi = 3.14159265358979323846;

constexpr double sphere_volume(double radius) { return 4.0 / 3.0 * kPi * radius * radius * radius; }
constexpr double radians(double degrees) { return degrees * kPi / 180.0; }
constexpr double degrees(double radians) { return radians * 180.0 / kPi; }

}  // namespace soilbin
