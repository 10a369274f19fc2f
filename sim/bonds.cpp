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
  const Particles& p = d.particles;
  BondList& b = d.bonds;
  const BondParams& bp = model.bond;
  const double dt = model.dt;
  const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(b.size());
  std::size_t broken_now = 0;
#pragma omp parallel for schedule(static) reduction(+ : broken_now)
  for (std::ptrdiff_t k = 0; k < m; ++k) {
    PairResult& out = b.result[k];
    if (!b.intact[k]) {
      out = PairResult{};
      continue;
    }
    const Index i = b.i[k], j = b.j[k];
    const Vec3 delta = p.position[j] - p.position[i];
    const double dist = delta.norm();
    const Vec3 n = delta / dist;
    const double r_bar = bp.radius_multiplier * std::min(p.radius[i], p.radius[j]);
    const double area = kPi * r_bar * r_bar;
    const double inertia = 0.25 * kPi * r_bar * r_bar * r_bar * r_bar;
    const double polar = 2.0 * inertia;
    // The bond's centre sits in the middle of the gap (or of the overlap).
    const double half_gap = 0.5 * (dist - p.radius[i] - p.radius[j]);
    const double arm_i = p.radius[i] + half_gap;
    const double arm_j = p.radius[j] + half_gap;
    const Vec3 v_rel = (p.velocity[j] - p.spin[j].cross(arm_j * n)) - (p.velocity[i] + p.spin[i].cross(arm_i * n));
    const double vn = v_rel.dot(n);
    const Vec3 d_shear = (v_rel - vn * n) * dt;
    const double d_approach = -vn * dt;
    const Vec3 d_theta = (p.spin[j] - p.spin[i]) * dt;
    const double d_twist = d_theta.dot(n);
    const Vec3 d_bend = d_theta - d_twist * n;

    // Increments. Signs: every quantity is what acts on i, so the shear force and the
    // moments follow j's motion relative to i (they pull i along; j feels the opposite).
    b.normal_force[k] += bp.kn * area * d_approach;
    b.shear_force[k] = rotate_into_plane(b.shear_force[k], n) + (bp.ks * area) * d_shear;
    b.twist_moment[k] += bp.ks * polar * d_twist;
    b.bend_moment[k] = rotate_into_plane(b.bend_moment[k], n) + (bp.kn * inertia) * d_bend;

    const double sigma = -b.normal_force[k] / area + b.bend_moment[k].norm() * r_bar / inertia;
    const double tau = b.shear_force[k].norm() / area + std::abs(b.twist_moment[k]) * r_bar / polar;
    if (sigma >= bp.normal_strength || tau >= bp.shear_strength) {
      b.intact[k] = 0;
      out = PairResult{};
      ++broken_now;
      continue;
    }
    out.force_on_i = -b.normal_force[k] * n + b.shear_force[k];
    const Vec3 moment_on_i = b.twist_moment[k] * n + b.bend_moment[k];
    const Vec3 n_cross_f = n.cross(out.force_on_i);
    out.torque_on_i = arm_i * n_cross_f + moment_on_i;
    out.torque_on_j = arm_j * n_cross_f - moment_on_i;
  }
  b.broken_total += broken_now;
}

}  // namespace soilbin
