#pragma once
// The pair kernel's inputs, and the force of one listed pair (contact and bond together),
// written into that pair's result slot. Shared by the scalar loop (pair_force.cpp) and the
// AVX2 loop (pair_force_avx2.cpp), which must give the same bytes (tests/test_pair_kernel.cpp).
#include <cmath>
#include <cstddef>

#include "sim/bond_model.hpp"
#include "sim/contact_model.hpp"
#include "sim/world.hpp"

namespace soilbin {

struct PairKernel {
  const Kinematics* kin;
  const Index* i;
  const Index* j;
  const std::int32_t* bond;
  Vec3* shear;
  double* normal_force;
  PairResult* result;
  const PairLaw* law;
  std::uint32_t classes;  // PairList::law_classes
  BondList* bonds;
  double dt;
  std::ptrdiff_t size;

  PairKernel(const Model& model, Data& d)
      : kin(d.kinematics.data()), i(d.pairs.i.data()), j(d.pairs.j.data()), bond(d.pairs.bond.data()),
        shear(d.pairs.shear.data()), normal_force(d.pairs.normal_force.data()), result(d.pairs.result.data()),
        law(d.pairs.law.data()), classes(d.pairs.law_classes), bonds(&d.bonds), dt(model.dt),
        size(static_cast<std::ptrdiff_t>(d.pairs.size())) {}

  // Pair k's entry in the law table, from its particles' classes.
  std::size_t law_index(std::uint32_t class_i, std::uint32_t class_j, std::ptrdiff_t k) const {
    return classes ? std::size_t{class_i} * classes + class_j : static_cast<std::size_t>(k);
  }
};

// A pair that is apart: the shear spring is forgotten (as in PFC), and the result slot is
// cleared only when needed (most listed pairs stay apart, and stay zero).
inline void pair_apart(const PairKernel& c, std::ptrdiff_t k) {
  c.shear[k].setZero();
  c.normal_force[k] = 0.0;
  PairResult& out = c.result[k];
  if ((out.force_on_i.array() != 0.0f).any() || (out.torque_on_i.array() != 0.0f).any() ||
      (out.torque_on_j.array() != 0.0f).any())
    out = PairResult{};
}

// Pair k's force; returns 1 if its bond broke this step.
inline std::size_t pair_force(const PairKernel& c, std::ptrdiff_t k) {
  const Kinematics& a = c.kin[c.i[k]];
  const Kinematics& b = c.kin[c.j[k]];
  const Vec3 delta(b.x - a.x, b.y - a.y, b.z - a.z);
  const double reach = a.r + b.r;
  const double dist2 = delta.squaredNorm();
  const std::int32_t bond = c.bond[k];
  const bool bonded = bond >= 0 && c.bonds->intact[bond];
  const bool touching = dist2 < reach * reach;
  if (!touching) {
    if (!bonded) {
      pair_apart(c, k);
      return 0;
    }
    c.shear[k].setZero();
    c.normal_force[k] = 0.0;
  }
  const double dist = std::sqrt(dist2);
  const Vec3 n = delta * (1.0 / dist);
  const double overlap = reach - dist;  // negative across a bond's gap
  // The contact point, and a bond's centre, sit mid-way through the overlap (or gap).
  const double arm_i = a.r - 0.5 * overlap;
  const double arm_j = b.r - 0.5 * overlap;
  const PairLaw& law = c.law[c.law_index(a.law_class, b.law_class, k)];
  const Vec3 v_rel = (b.velocity() - b.spin().cross(arm_j * n)) - (a.velocity() + a.spin().cross(arm_i * n));
  Vec3 f = Vec3::Zero(), moment = Vec3::Zero();
  if (touching) f = linear_contact_force(law.contact, n, overlap, v_rel, c.dt, c.shear[k], c.normal_force[k]);
  std::size_t broke = 0;
  if (bonded) {
    Vec3 bond_force, bond_moment;
    if (parallel_bond_step(law.beam, *c.bonds, static_cast<std::size_t>(bond), n, v_rel, (b.spin() - a.spin()) * c.dt,
                           c.dt, bond_force, bond_moment)) {
      f += bond_force;
      moment = bond_moment;
    } else {
      c.bonds->intact[bond] = 0;
      broke = 1;
    }
  }
  const Vec3 n_cross_f = n.cross(f);
  PairResult& out = c.result[k];
  out.force_on_i = f.cast<float>();
  out.torque_on_i = (arm_i * n_cross_f + moment).cast<float>();
  out.torque_on_j = (arm_j * n_cross_f - moment).cast<float>();
  return broke;
}

// The pair list is computed in chunks of this many pairs: a fixed split (a multiple of the
// vector width), so that the work does not depend on the thread count.
constexpr std::ptrdiff_t kPairChunk = 512;

// The same over pairs [begin, end) (at most kPairChunk of them), four at a time with AVX2 (pair_force_avx2.cpp); false
// when this CPU or build has no AVX2 (the caller then runs pair_force).
bool pair_forces_avx2_available();
std::size_t pair_forces_avx2(const PairKernel& c, std::ptrdiff_t begin, std::ptrdiff_t end);

}  // namespace soilbin
