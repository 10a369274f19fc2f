#pragma once
// The constants of a parallel bond (Potyondy & Cundall 2004): an elastic beam of radius
// R = lambda min(Ri, Rj) between two particles, carrying force and moment built up
// incrementally from the relative motion (bond_step in sim/pair_law.inc), and broken for good
// at its strength.
#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "sim/bond_beam.hpp"
#include "sim/contact_list.hpp"
#include "sim/model.hpp"
#include "sim/pair_law.hpp"

namespace soilbin {

inline BondBeam make_bond_beam(const BondParams& bp, double r_i, double r_j) {
  const double r_bar = bp.radius_multiplier * std::min(r_i, r_j);
  const double inv_r = 1.0 / r_bar;
  const double area = kPi * r_bar * r_bar;
  const double inertia = 0.25 * area * r_bar * r_bar;
  const double polar = 2.0 * inertia;
  const double inv_area = inv_r * inv_r * (1.0 / kPi);
  return BondBeam{bp.kn * area, bp.ks * area, bp.ks * polar, bp.kn * inertia,
                  inv_area, 4.0 * inv_area * inv_r, bp.normal_strength, bp.shear_strength};
}

// The beam's constants as the law's (sim/pair_law.inc) scalar lanes read them.
inline scalar_law::BeamConstants<double> law_constants(const BondBeam& b) {
  return {b.kn_area, b.ks_area, b.ks_polar, b.kn_inertia, b.inv_area, b.r_over_i, b.normal_strength, b.shear_strength};
}

}  // namespace soilbin
