// The particles' advance over one step, in one pass over them: each particle's forces summed
// (sim/gather.hpp), local (non-viscous) damping, and central-difference integration. One pass
// instead of two keeps a particle's state in cache between the sum and the update.
#include <cmath>

#include "core/parallel.hpp"
#include "sim/dashpot_block.hpp"
#include "sim/gather.hpp"
#include "sim/world.hpp"

namespace soilbin {

namespace {

// PFC local damping per degree of freedom: Fd = -alpha |F| sign(v).
inline Vec3 locally_damped(const Vec3& f, const Vec3& v, double alpha) {
  Vec3 out = f;
  for (int c = 0; c < 3; ++c) {
    // (The sign as a number, without a branch: a settling bed's velocities change sign at
    // random, and a branch on them is mispredicted half the time.)
    const double s = static_cast<double>((v[c] > 0.0) - (v[c] < 0.0));
    out[c] -= alpha * std::abs(f[c]) * s;
  }
  return out;
}

}  // namespace

void advance_particles(const Model& model, Data& d) {
  Particles& p = d.particles;
  const double dt = model.dt;
  const double alpha = model.damping.local;
  const Vec3 g = model.gravity;
  const bool implicit = model.damping.dashpots_implicit();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) if (n > parallel_threshold())
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    // The results of the pairs in which a particle a few ahead is j lie scattered over the
    // list: ask for them early, as the pair kernel does for its partners.
    if (k + kGatherAhead < n) prefetch_pairs_as_j(d, static_cast<std::size_t>(k + kGatherAhead));
    Vec3 force, torque;
    DashpotBlock own;  // (the dashpots' hold on the particle's own motion, when implicit)
    if (implicit) {
      gathered_force(d, g, static_cast<std::size_t>(k), force, torque,
                     [&](Index q, bool as_i) { add_pair_dashpot(own, d.pairs.dashpot[q], as_i); });
      add_boundary_dashpots(model, d, static_cast<std::size_t>(k), own);
    } else {
      gathered_force(d, g, static_cast<std::size_t>(k), force, torque);
    }
    p.force[k] = force;  // (kept: measurements and figures read them after the step)
    p.torque[k] = torque;
    if (p.inv_mass[k] > 0.0) {
      // v(t + dt/2) = v(t - dt/2) + a(t) dt, with a from the damped force.
      const Vec3 f = alpha > 0.0 ? locally_damped(force, p.velocity[k], alpha) : force;
      const Vec3 t = alpha > 0.0 ? locally_damped(torque, p.spin[k], alpha) : torque;
      if (implicit) {
        Vec3 dv, dw;
        implicit_increment(own, 1.0 / p.inv_mass[k],
                           1.0 / p.inv_inertia[k], dt, f, t, dv, dw);
        p.velocity[k] += dv;
        p.spin[k] += dw;
      } else {
        p.velocity[k] += (p.inv_mass[k] * dt) * f;
        p.spin[k] += (p.inv_inertia[k] * dt) * t;
      }
      p.position[k] += dt * p.velocity[k];
    } else {
      // Prescribed motion (inverse mass 0): velocity and spin are what the user set.
      p.position[k] += dt * p.velocity[k];
    }
  }
}

}  // namespace soilbin
