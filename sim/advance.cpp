// The particles' advance over one step, in one pass over them: each particle's forces summed
// (sim/gather.hpp), local (non-viscous) damping, and central-difference integration. One pass
// instead of two keeps a particle's state in cache between the sum and the update.
#include <algorithm>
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

// The implicit dashpots' advance (docs/physics.md, "Implicit dashpots"): the particles in
// groups of four, whose systems (M + theta dt D) dx = dt F are solved together (IncrementGroup).
// The groups are fixed by the particles' order, so the bytes do not depend on the threads.
void advance_with_implicit_dashpots(const Model& model, Data& d) {
  Particles& p = d.particles;
  const double dt = model.dt, alpha = model.damping.local, hold = model.damping.implicit_weight * dt;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size()), groups = (n + 3) / 4;
#pragma omp parallel for schedule(static) if (n > parallel_threshold())
  for (std::ptrdiff_t group = 0; group < groups; ++group) {
    IncrementGroup lanes;
    const std::ptrdiff_t first = 4 * group;
    const int count = static_cast<int>(std::min<std::ptrdiff_t>(4, n - first));
    for (int l = 0; l < 4; ++l) {
      if (l >= count) {  // past the last particle: a free unit mass, unloaded
        lanes.set(l, DashpotBlock{}, 1.0, 1.0, Vec3::Zero(), Vec3::Zero());
        continue;
      }
      const std::size_t k = static_cast<std::size_t>(first + l);
      if (first + l + kGatherAhead < n) prefetch_pairs_as_j(d, k + kGatherAhead);
      Vec3 force, torque;
      gathered_force(d, model.gravity, k, force, torque);
      DashpotBlock own = pair_dashpots(d.pair_incidence, d.pairs.dashpot.data(), k);  // their hold on its own motion
      add_boundary_dashpots(model, d, k, own);
      p.force[k] = force;  // (kept: measurements and figures read them after the step)
      p.torque[k] = torque;
      const bool free = p.inv_mass[k] > 0.0;  // (prescribed motion otherwise: a unit mass, ignored)
      const Vec3 f = alpha > 0.0 ? locally_damped(force, p.velocity[k], alpha) : force;
      const Vec3 t = alpha > 0.0 ? locally_damped(torque, p.spin[k], alpha) : torque;
      lanes.set(l, own, free ? 1.0 / p.inv_mass[k] : 1.0, free ? 1.0 / p.inv_inertia[k] : 1.0, f, t);
    }
    implicit_increments(lanes, dt, hold, model.vector_kernels);
    for (int l = 0; l < count; ++l) {
      const std::size_t k = static_cast<std::size_t>(first + l);
      if (p.inv_mass[k] > 0.0) {
        p.velocity[k] += lanes.velocity_increment(l);
        p.spin[k] += lanes.spin_increment(l);
      }
      p.position[k] += dt * p.velocity[k];
    }
  }
}

}  // namespace

void advance_particles(const Model& model, Data& d) {
  if (model.damping.dashpots_implicit()) return advance_with_implicit_dashpots(model, d);
  Particles& p = d.particles;
  const double dt = model.dt;
  const double alpha = model.damping.local;
  const Vec3 g = model.gravity;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) if (n > parallel_threshold())
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    // The results of the pairs in which a particle a few ahead is j lie scattered over the
    // list: ask for them early, as the pair kernel does for its partners.
    if (k + kGatherAhead < n) prefetch_pairs_as_j(d, static_cast<std::size_t>(k + kGatherAhead));
    Vec3 force, torque;
    gathered_force(d, g, static_cast<std::size_t>(k), force, torque);
    p.force[k] = force;  // (kept: measurements and figures read them after the step)
    p.torque[k] = torque;
    if (p.inv_mass[k] > 0.0) {
      // v(t + dt/2) = v(t - dt/2) + a(t) dt, with a from the damped force.
      const Vec3 f = alpha > 0.0 ? locally_damped(force, p.velocity[k], alpha) : force;
      const Vec3 t = alpha > 0.0 ? locally_damped(torque, p.spin[k], alpha) : torque;
      p.velocity[k] += (p.inv_mass[k] * dt) * f;
      p.spin[k] += (p.inv_inertia[k] * dt) * t;
    }
    // (Prescribed motion, inverse mass 0: velocity and spin are what the user set.)
    p.position[k] += dt * p.velocity[k];
  }
}

}  // namespace soilbin
