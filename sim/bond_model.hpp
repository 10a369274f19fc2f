#pragma once
// The parallel bond law (Potyondy & Cundall 2004): an elastic beam of radius
// R = lambda min(Ri, Rj) between two particles, carrying force and moment built up
// incrementally from the relative motion, and broken for good at its strength.
#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "sim/bond_beam.hpp"
#include "sim/contact_list.hpp"
#include "sim/model.hpp"
#include "sim/springs.hpp"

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

// Advances bond k by one step. n points from i to j; v_rel is j's velocity relative to i
// at the bond centre; d_theta = (w_j - w_i) dt. Returns false when the bond breaks (its
// state is then left as it was at breakage); otherwise the bond's force and moment on i.
// Always inlined into the pair kernel (gcc otherwise leaves it a call).
[[gnu::always_inline]] inline bool parallel_bond_step(const BondBeam& bp, BondList& b, std::size_t k, const Vec3& n,
                               const Vec3& v_rel, const Vec3& d_theta, double dt, Vec3& force_on_i,
                               Vec3& moment_on_i) {
  const double inv_area = bp.inv_area;
  const double r_over_i = bp.r_over_i;
  const double vn = v_rel.dot(n);
  const Vec3 d_shear = (v_rel - vn * n) * dt;
  const double d_approach = -vn * dt;
  const double d_twist = d_theta.dot(n);
  const Vec3 d_bend = d_theta - d_twist * n;

  // Increments. Every stored quantity is what acts on i, so the shear force and the
  // moments follow j's motion relative to i (they pull i along; j feels the opposite).
  const double fn = b.normal_force[k] + bp.kn_area * d_approach;  // compression positive
  const Vec3 fs = rotate_into_plane(b.shear_force[k], n) + bp.ks_area * d_shear;
  const double mn = b.twist_moment[k] + bp.ks_polar * d_twist;
  const Vec3 ms = rotate_into_plane(b.bend_moment[k], n) + bp.kn_inertia * d_bend;

  // sigma = -Fn/A + |Ms| R/I >= sigma_c  or  tau = |Fs|/A + |Mn| R/J >= tau_c,
  // compared without square roots: |Ms| R/I >= sigma_c + Fn/A, both sides squared.
  const double sigma_room = bp.normal_strength + fn * inv_area;
  const double tau_room = bp.shear_strength - std::abs(mn) * (0.5 * r_over_i);
  if (sigma_room <= 0.0 || ms.squaredNorm() * (r_over_i * r_over_i) >= sigma_room * sigma_room ||
      tau_room <= 0.0 || fs.squaredNorm() * (inv_area * inv_area) >= tau_room * tau_room)
    return false;

  b.normal_force[k] = fn;
  b.shear_force[k] = fs;
  b.twist_moment[k] = mn;
  b.bend_moment[k] = ms;
  force_on_i = -fn * n + fs;
  moment_on_i = mn * n + ms;
  return true;
}

}  // namespace soilbin
