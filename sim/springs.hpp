#pragma once
// Springs in series, shared by the contact laws of pairs, walls and tools.
namespace soilbin {

// Springs in series: the contact of two particles whose own stiffnesses are a and b.
inline double in_series(double a, double b) { return (a + b) > 0.0 ? a * b / (a + b) : 0.0; }

}  // namespace soilbin
