// Particle-particle forces, contact and bond together: one result slot per listed pair,
// computed independently (so in parallel without atomics) and summed per particle later.
#include <algorithm>
#include <cmath>

#include "sim/bond_model.hpp"
#include "sim/contact_model.hpp"
#include "sim/parallel.hpp"
#include "sim/world.hpp"

namespace soilbin {

namespace {

// How many distinct particles a law table may serve (its size is the square of this).
constexpr std::size_t kMaxLawClasses = 16;

PairLaw pair_law(const Model& model, const Particles& p, Index i, Index j) {
  const double inv_sum = p.inv_mass[i] + p.inv_mass[j];
  // The tangential mode also turns both spheres: its effective mass includes their
  // rotational inertia, with the radii as lever arms.
  const double inv_shear = inv_sum + p.radius[i] * p.radius[i] * p.inv_inertia[i] +
                           p.radius[j] * p.radius[j] * p.inv_inertia[j];
  return PairLaw{make_linear_contact(in_series(p.kn[i], p.kn[j]), in_series(p.ks[i], p.ks[j]),
                                     std::min(p.friction[i], p.friction[j]), inv_sum, inv_shear,
                                     model.damping.viscous),
                 make_bond_beam(model.bond, p.radius[i], p.radius[j])};
}

bool same_properties(const Particles& p, Index a, Index b) {
  return p.radius[a] == p.radius[b] && p.inv_mass[a] == p.inv_mass[b] && p.inv_inertia[a] == p.inv_inertia[b] &&
         p.kn[a] == p.kn[b] && p.ks[a] == p.ks[b] && p.friction[a] == p.friction[b];
}

// Classes of particles with identical properties, numbered by first appearance; false if
// there are more than kMaxLawClasses.
bool classify(const Particles& p, std::vector<std::uint32_t>& law_class, std::vector<Index>& representative) {
  const std::size_t n = p.size();
  law_class.assign(n, 0);
  representative.clear();
  if (n == 0) return true;
  representative.push_back(0);
  for (std::size_t k = 1; k < n; ++k) {
    if (same_properties(p, static_cast<Index>(k), representative[law_class[k - 1]])) {
      law_class[k] = law_class[k - 1];  // the common case: the same as the last one
      continue;
    }
    std::size_t c = 0;
    while (c < representative.size() && !same_properties(p, static_cast<Index>(k), representative[c])) ++c;
    if (c == representative.size()) {
      if (representative.size() == kMaxLawClasses) return false;
      representative.push_back(static_cast<Index>(k));
    }
    law_class[k] = static_cast<std::uint32_t>(c);
  }
  return true;
}

}  // namespace

void compute_pair_laws(const Model& model, Data& d) {
  const Particles& p = d.particles;
  PairList& pl = d.pairs;
  std::vector<Index> representative;
  if (classify(p, d.law_class, representative)) {
    const std::size_t c = representative.size();
    pl.law_classes = static_cast<std::uint32_t>(c);
    pl.law.resize(c * c);
    for (std::size_t a = 0; a < c; ++a)
      for (std::size_t b = 0; b < c; ++b) pl.law[a * c + b] = pair_law(model, p, representative[a], representative[b]);
    return;
  }
  d.law_class.assign(p.size(), 0);
  pl.law_classes = 0;
  const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(pl.size());
  pl.law.resize(pl.size());
#pragma omp parallel for schedule(static) if (m > parallel_threshold())
  for (std::ptrdiff_t k = 0; k < m; ++k) pl.law[k] = pair_law(model, p, pl.i[k], pl.j[k]);
}

void compute_pair_forces(const Model& model, Data& d) {
  PairList& pl = d.pairs;
  BondList& bonds = d.bonds;
  const Kinematics* kin = d.kinematics.data();
  const double dt = model.dt;
  const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(pl.size());
  const std::uint32_t classes = pl.law_classes;
  std::size_t broken_now = 0;
#pragma omp parallel for schedule(static) reduction(+ : broken_now) if (m > parallel_threshold())
  for (std::ptrdiff_t k = 0; k < m; ++k) {
    // The partner's line is the latency that bounds this loop: ask for it early.
    if (k + kPrefetchDistance < m) __builtin_prefetch(&kin[pl.j[k + kPrefetchDistance]]);
    const Kinematics& a = kin[pl.i[k]];
    const Kinematics& b = kin[pl.j[k]];
    PairResult& out = pl.result[k];
    const Vec3 delta(b.x - a.x, b.y - a.y, b.z - a.z);
    const double reach = a.r + b.r;
    const double dist2 = delta.squaredNorm();
    const std::int32_t bond = pl.bond[k];
    const bool bonded = bond >= 0 && bonds.intact[bond];
    const bool touching = dist2 < reach * reach;
    if (!touching) {
      // Apart: the shear spring is forgotten, as in PFC.
      pl.shear[k].setZero();
      pl.normal_force[k] = 0.0;
      if (!bonded) {
        // Cleared only when needed (most listed pairs stay apart, and stay zero).
        if ((out.force_on_i.array() != 0.0f).any() || (out.torque_on_i.array() != 0.0f).any() ||
            (out.torque_on_j.array() != 0.0f).any())
          out = PairResult{};
        continue;
      }
    }
    const double dist = std::sqrt(dist2);
    const Vec3 n = delta * (1.0 / dist);
    const double overlap = reach - dist;  // negative across a bond's gap
    // The contact point, and a bond's centre, sit mid-way through the overlap (or gap).
    const double arm_i = a.r - 0.5 * overlap;
    const double arm_j = b.r - 0.5 * overlap;
    const PairLaw& law = classes ? pl.law[a.law_class * classes + b.law_class] : pl.law[k];
    const Vec3 v_rel = (b.velocity() - b.spin().cross(arm_j * n)) - (a.velocity() + a.spin().cross(arm_i * n));
    Vec3 f = Vec3::Zero(), moment = Vec3::Zero();
    if (touching) f = linear_contact_force(law.contact, n, overlap, v_rel, dt, pl.shear[k], pl.normal_force[k]);
    if (bonded) {
      Vec3 bond_force, bond_moment;
      if (parallel_bond_step(law.beam, bonds, static_cast<std::size_t>(bond), n, v_rel, (b.spin() - a.spin()) * dt,
                             dt, bond_force, bond_moment)) {
        f += bond_force;
        moment = bond_moment;
      } else {
        bonds.intact[bond] = 0;
        ++broken_now;
      }
    }
    const Vec3 n_cross_f = n.cross(f);
    out.force_on_i = f.cast<float>();
    out.torque_on_i = (arm_i * n_cross_f + moment).cast<float>();
    out.torque_on_j = (arm_j * n_cross_f - moment).cast<float>();
  }
  bonds.broken_total += broken_now;
}

}  // namespace soilbin
