#pragma once
// Parametric subsoilers: the curved shank, the four points T1..T4 of the study, and the
// arc-shaped calibration subsoiler. Every dimension carries its Table 1 symbol; what the
// paper does not give is marked as an assumption (docs/geometry.md has the drawing).
#include <string>

#include "geometry/mesh.hpp"

namespace soilbin {

struct SubsoilerParams {
  // Table 1 (lengths in m, angles in degrees).
  double alpha = 50;    // T1 wing sweep angle in plan, from the travel direction
  double beta = 30;     // T1 wing lift angle
  double gamma = 75;    // shank mounting angle from the horizontal (straight upper part)
  double w = 0.030;     // width of every point
  double D1 = 0.104;    // T1 wing span at the wings' leading edge
  double D2 = 0.135;    // T1 overall wing span
  double H1 = 0.054;    // T1 wing height
  double L1 = 0.257;    // T1/T2 body length
  double delta = 18;    // lift (rake) angle of the points to the horizontal
  double mu = 30;       // T1/T2 nose included angle in plan
  double L2 = 0.125;    // T4 exposed chisel length (short edge)
  double L3 = 0.175;    // T3 exposed chisel length (long edge)
  double H2 = 0.013;    // T3 chisel thickness
  double phi = 55;      // T3 bevel angle
  double epsilon = 30;  // T4 bevel angle
  double H3 = 0.014;    // T4 chisel thickness
  double L4 = 0.253;    // overall length of the chisel points' mounting body
  double s = 0.030;     // shank thickness (lateral)
  double M1 = 0.780;    // shank length along its centre line
  double M2 = 0.500;    // length of the shank's straight upper part
  double N = 0.090;     // shank chord (fore-aft)
  // Assumptions (not in the paper).
  double point_thickness = 0.020;  // T1/T2 body plate
  double wing_thickness = 0.008;   // T1 wings
  double mount_thickness = 0.025;  // T3/T4 mounting body above the chisel
  double arc_radius = 0.5;         // calibration subsoiler: arc radius
  double arc_lift = 23;            // calibration subsoiler: chisel tip lift, degrees
  double arc_straight = 0.45;      // calibration subsoiler: straight vertical part
  double arc_tip_length = 0.12;    // calibration subsoiler: chisel tip
  double arc_tip_width = 0.060;
  double arc_tip_thickness = 0.015;
  int arc_segments = 24;           // facets along each curved part
  // A flat blade (kind "blade"): not one of the paper's tools, but the classic tine of soil
  // mechanics, for measuring what the rake angle alone does to the draft (docs/fidelity.md).
  double blade_width = 0.060;      // across the travel
  double blade_thickness = 0.015;
  double blade_rake = 90;          // degrees from the horizontal; 90 is upright
  double blade_height = 0.6;       // vertical extent of its face, from the lower edge up
};

struct BuiltTool {
  TriangleMesh mesh;   // tool frame: x forward, z up; front at x = 0, bottom at z = 0
  Vec3 mount;          // top of the shank's centre line (torque reference)
  double point_width;  // lateral width of the point (wings included)
  std::string description;
};

// kind: "T1", "T2", "T3", "T4" (shank + point), "arc" (calibration subsoiler) or "blade" (a
// flat plate at a rake angle, without a shank).
// Throws GeometryError for an unknown kind or parameters that make no solid.
BuiltTool build_subsoiler(const std::string& kind, const SubsoilerParams& p);

}  // namespace soilbin
