#pragma once
// A parallel bond's constants, fixed by the bond parameters and the two radii
// (make_bond_beam in bond_model.hpp).
namespace soilbin {

// The beam's constants for a pair of radii (fixed while the bond lasts, so pairs cache them).
struct BondBeam {
  double kn_area, ks_area;     // kn A, ks A (N/m)
  double ks_polar, kn_inertia; // ks J, kn I (N m)
  double inv_area, r_over_i;   // 1/A, R/I (R/J is half of it)
  double normal_strength, shear_strength;
};

}  // namespace soilbin
