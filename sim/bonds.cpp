// Parallel bonds (Potyondy & Cundall 2004): an elastic beam of radius
// R = lambda min(Ri, Rj) between two particles, carrying force and moment, built up
// incrementally from the relative motion and broken for good at its strength.
#include <algorithm>
#include <cmath>

#include "sim/world.hpp"

namespace soilbin {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::size_t install_bonds(const Model& model, Data& d, double gap_tolerance) {
  (void)model;
  const Particles& p = d.particles;
  std::size_t added = 0;
  std::vector<std::pair<Index, Index>> existing;
  for (std::size_t b = 0; b < d.bonds.size(); ++b)
    existing.emplace_back(std::min(d.bonds.i[b], d.bonds.j[b]), std::max(d.bonds.i[b], d.bonds.j[b]));
  std::sort(existing.begin(), existing.end());
  for (std::size_t k = 0; k < d.pairs.size(); ++k) {
    const Index i = d.pairs.i[k], j = d.pairs.j[k];
    const double gap = (p.position[j] - p.position[i]).norm() - p.radius[i] - p.radius[j];
    if (gap > gap_tolerance) continue;
    if (std::binary_search(existing.begin(), existing.end(), std::make_pair(i, j))) continue;
    const std::size_t b = d.bonds.size();
    d.bonds.resize(b + 1);
    d.bonds.i[b] = i;
    d.bonds.j[b] = j;
    ++added;
  }
  d.bond_incidence.build(p.size(), d.bonds.i, d.bonds.j);
  return added;
}

void drop_broken_bonds(Data& d) {
  BondList& b = d.bonds;
  std::size_t keep = 0;
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (!b.intact[k]) continue;
    if (keep != k) {
      b.i[keep] = b.i[k];
      b.j[keep] = b.j[k];
      b.normal_force[keep] = b.normal_force[k];
      b.shear_force[keep] = b.shear_force[k];
      b.twist_moment[keep] = b.twist_moment[k];
      b.bend_moment[keep] = b.bend_moment[k];
      b.intact[keep] = 1;
      b.result[keep] = b.result[k];
    }
    ++keep;
  }
  b.resize(keep);
}

void compute_bond_forces(const Model& model, Data& d) {
  const Kinematics* kin = d.kinematics.data();
  BondList& b = d.bonds;
  const BondParams& bp = model.bond;
  const double dt = model.dt;
  const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(b.size());
  std::size_t broken_now = 0;
#pragma omp parallel for schedule(static) reduction(+ : broken_now)
  for (std::ptrdiff_t k = 0; k < m; ++k) {
    if (k + kPrefetchDistance < m) {
      __builtin_prefetch(&kin[b.j[k + kPrefetchDistance]]);
      __builtin_prefetch(&kin[b.i[k + kPrefetchDistance]]);
    }
    PairResult& out = b.result[k];
    if (!b.intact[k]) {
      out = PairResult{};
      continue;
    }
    const Kinematics& pi = kin[b.i[k]];
    const Kinematics& pj = kin[b.j[k]];
    const Vec3 delta(pj.x - pi.x, pj.y - pi.y, pj.z - pi.z);
    const double dist = delta.norm();
    const Vec3 n = delta * (1.0 / dist);
    const double r_bar = bp.radius_multiplier * std::min(pi.r, pj.r);
    const double area = kPi * r_bar * r_bar;
    const double inertia = 0.25 * area * r_bar * r_bar;
    const double polar = 2.0 * inertia;
    const double inv_r = 1.0 / r_bar;
    const double inv_area = inv_r * inv_r * (1.0 / kPi);
    const double r_over_i = 4.0 * inv_area * inv_r;  // R / I = 4 / (pi R^3)
    // The bond's centre sits in the middle of the gap (or of the overlap).
    const double half_gap = 0.5 * (dist - pi.r - pj.r);
    const double arm_i = pi.r + half_gap;
    const double arm_j = pj.r + half_gap;
    const Vec3 v_rel = (pj.velocity() - pj.spin().cross(arm_j * n)) - (pi.velocity() + pi.spin().cross(arm_i * n));
    const double vn = v_rel.dot(n);
    const Vec3 d_shear = (v_rel - vn * n) * dt;
    const double d_approach = -vn * dt;
    const Vec3 d_theta = (pj.spin() - pi.spin()) * dt;
    const double d_twist = d_theta.dot(n);
    const Vec3 d_bend = d_theta - d_twist * n;

    // Increments. Signs: every quantity is what acts on i, so the shear force and the
    // moments follow j's motion relative to i (they pull i along; j feels the opposite).
    const double fn = b.normal_force[k] + bp.kn * area * d_approach;
    const Vec3 fs = rotate_into_plane(b.shear_force[k], n) + (bp.ks * area) * d_shear;
    const double mn = b.twist_moment[k] + bp.ks * polar * d_twist;
    const Vec3 ms = rotate_into_plane(b.bend_moment[k], n) + (bp.kn * inertia) * d_bend;
    b.normal_force[k] = fn;
    b.shear_force[k] = fs;
    b.twist_moment[k] = mn;
    b.bend_moment[k] = ms;

    // sigma = -Fn/A + |Ms| R/I >= sigma_c  or  tau = |Fs|/A + |Mn| R/J >= tau_c,
    // compared without square roots: |Ms| R/I >= sigma_c + Fn/A, both sides squared.
    const double sigma_room = bp.normal_strength + fn * inv_area;
    const double bend_stress2 = ms.squaredNorm() * (r_over_i * r_over_i);
    const double tau_room = bp.shear_strength - std::abs(mn) * (0.5 * r_over_i);  // R / J = R / (2 I)
    const double shear_stress2 = fs.squaredNorm() * (inv_area * inv_area);
    const bool breaks = sigma_room <= 0.0 || bend_stress2 >= sigma_room * sigma_room || tau_room <= 0.0 ||
                        shear_stress2 >= tau_room * tau_room;
    if (breaks) {
      b.intact[k] = 0;
      out = PairResult{};
      ++broken_now;
      continue;
    }
    const Vec3 f = -fn * n + fs;
    const Vec3 moment_on_i = mn * n + ms;
    const Vec3 n_cross_f = n.cross(f);
    out.force_on_i = f.cast<float>();
    out.torque_on_i = (arm_i * n_cross_f + moment_on_i).cast<float>();
    out.torque_on_j = (arm_j * n_cross_f - moment_on_i).cast<float>();
  }
  b.broken_total += broken_now;
}

}  // namespace soilbin
