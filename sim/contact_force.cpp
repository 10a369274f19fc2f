// Particle-particle contact forces: one result slot per candidate pair, computed
// independently (so in parallel without atomics) and summed per particle later.
#include <algorithm>
#include <cmath>

#include "sim/contact_model.hpp"
#include "sim/world.hpp"

namespace soilbin {

void compute_pair_laws(const Model& model, Data& d) {
  const Particles& p = d.particles;
  PairList& pl = d.pairs;
  const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(pl.size());
  pl.law.resize(pl.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < m; ++k) {
    const Index i = pl.i[k], j = pl.j[k];
    const double inv_sum = p.inv_mass[i] + p.inv_mass[j];
    // The tangential mode also turns both spheres: its effective mass includes their
    // rotational inertia, with the radii as lever arms.
    const double inv_shear = inv_sum + p.radius[i] * p.radius[i] * p.inv_inertia[i] +
                             p.radius[j] * p.radius[j] * p.inv_inertia[j];
    pl.law[k] = make_linear_contact(in_series(p.kn[i], p.kn[j]), in_series(p.ks[i], p.ks[j]),
                                    std::min(p.friction[i], p.friction[j]), inv_sum, inv_shear,
                                    model.damping.viscous);
  }
}

void compute_contact_forces(const Model& model, Data& d) {
  PairList& pl = d.pairs;
  const Kinematics* kin = d.kinematics.data();
  const double dt = model.dt;
  const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(pl.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < m; ++k) {
    // The partner's line is the latency that bounds this loop: ask for it early.
    if (k + kPrefetchDistance < m) __builtin_prefetch(&kin[pl.j[k + kPrefetchDistance]]);
    const Kinematics& a = kin[pl.i[k]];
    const Kinematics& b = kin[pl.j[k]];
    PairResult& out = pl.result[k];
    const Vec3 delta(b.x - a.x, b.y - a.y, b.z - a.z);
    const double reach = a.r + b.r;
    const double dist2 = delta.squaredNorm();
    if (dist2 >= reach * reach) {
      // Apart: the shear spring is forgotten, as in PFC.
      if (pl.normal_force[k] != 0.0 || out.force_on_i.squaredNorm() != 0.0f) {
        pl.shear[k].setZero();
        pl.normal_force[k] = 0.0;
        out = PairResult{};
      }
      continue;
    }
    const double dist = std::sqrt(dist2);
    const Vec3 n = delta * (1.0 / dist);
    const double overlap = reach - dist;
    const double arm_i = a.r - 0.5 * overlap;
    const double arm_j = b.r - 0.5 * overlap;
    const Vec3 v_rel = (b.velocity() - b.spin().cross(arm_j * n)) - (a.velocity() + a.spin().cross(arm_i * n));
    const Vec3 f = linear_contact_force(pl.law[k], n, overlap, v_rel, dt, pl.shear[k], pl.normal_force[k]);
    const Vec3 n_cross_f = n.cross(f);
    out.force_on_i = f.cast<float>();
    out.torque_on_i = (arm_i * n_cross_f).cast<float>();
    out.torque_on_j = (arm_j * n_cross_f).cast<float>();
  }
}

}  // namespace soilbin
