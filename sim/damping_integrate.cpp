// Local (non-viscous) damping and central-difference integration.
#include <cmath>

#include "sim/parallel.hpp"
#include "sim/world.hpp"

namespace soilbin {

namespace {

// PFC local damping per degree of freedom: Fd = -alpha |F| sign(v).
inline Vec3 locally_damped(const Vec3& f, const Vec3& v, double alpha) {
  Vec3 out = f;
  for (int c = 0; c < 3; ++c) {
    const double s = v[c] > 0.0 ? 1.0 : (v[c] < 0.0 ? -1.0 : 0.0);
    out[c] -= alpha * std::abs(f[c]) * s;
  }
  return out;
}

}  // namespace

void damp_and_integrate(const Model& model, Data& d) {
  Particles& p = d.particles;
  const double dt = model.dt;
  const double alpha = model.damping.local;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static) if (n > parallel_threshold())
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    if (p.inv_mass[k] > 0.0) {
      // v(t + dt/2) = v(t - dt/2) + a(t) dt, with a from the damped force.
      const Vec3 f = alpha > 0.0 ? locally_damped(p.force[k], p.velocity[k], alpha) : p.force[k];
      const Vec3 t = alpha > 0.0 ? locally_damped(p.torque[k], p.spin[k], alpha) : p.torque[k];
      p.velocity[k] += (p.inv_mass[k] * dt) * f;
      p.spin[k] += (p.inv_inertia[k] * dt) * t;
      p.position[k] += dt * p.velocity[k];
    } else {
      // Prescribed motion (inverse mass 0): velocity and spin are what the user set.
      p.position[k] += dt * p.velocity[k];
    }
  }
}

}  // namespace soilbin
