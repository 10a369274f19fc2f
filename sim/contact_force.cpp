// Particle-particle contact forces: one result slot per candidate pair, computed
// independently (so in parallel without atomics) and summed per particle later.
#include <algorithm>
#include <cmath>

#include "sim/contact_model.hpp"
#include "sim/world.hpp"

namespace soilbin {

void compute_contact_forces(const Model& model, Data& d) {
  const Particles& p = d.particles;
  PairList& pl = d.pairs;
  const double dt = model.dt;
  const double beta = model.damping.viscous;
  const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(pl.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < m; ++k) {
    const Index i = pl.i[k], j = pl.j[k];
    PairResult& out = pl.result[k];
    const Vec3 delta = p.position[j] - p.position[i];
    const double reach = p.radius[i] + p.radius[j];
    const double dist2 = delta.squaredNorm();
    if (dist2 >= reach * reach) {
      // Apart: the shear spring is forgotten, as in PFC.
      pl.shear[k].setZero();
      pl.normal_force[k] = 0.0;
      out.force_on_i.setZero();
      out.torque_on_i.setZero();
      out.torque_on_j.setZero();
      continue;
    }
    const double dist = std::sqrt(dist2);
    const Vec3 n = delta / dist;
    const double overlap = reach - dist;
    const double arm_i = p.radius[i] - 0.5 * overlap;
    const double arm_j = p.radius[j] - 0.5 * overlap;
    const Vec3 v_rel = (p.velocity[j] - p.spin[j].cross(arm_j * n)) - (p.velocity[i] + p.spin[i].cross(arm_i * n));
    const double inv_sum = p.inv_mass[i] + p.inv_mass[j];
    // The tangential mode also turns both spheres: its effective mass includes the
    // rotational inertia (2/7 of the reduced mass for equal solid spheres).
    const double inv_shear = inv_sum + arm_i * arm_i * p.inv_inertia[i] + arm_j * arm_j * p.inv_inertia[j];
    const LinearContact law{in_series(p.kn[i], p.kn[j]), in_series(p.ks[i], p.ks[j]),
                            std::min(p.friction[i], p.friction[j]), inv_sum > 0.0 ? 1.0 / inv_sum : 0.0,
                            inv_shear > 0.0 ? 1.0 / inv_shear : 0.0, beta};
    out.force_on_i = linear_contact_force(law, n, overlap, v_rel, dt, pl.shear[k], pl.normal_force[k]);
    const Vec3 n_cross_f = n.cross(out.force_on_i);
    out.torque_on_i = arm_i * n_cross_f;
    out.torque_on_j = arm_j * n_cross_f;
  }
}

}  // namespace soilbin
