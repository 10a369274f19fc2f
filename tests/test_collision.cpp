// Head-on collision of two spheres with the linear spring and full dashpot:
// restitution e = exp(-pi b / sqrt(1 - b^2)), contact time pi / (w0 sqrt(1 - b^2)), w0 = sqrt(k / m_c).
#include <gtest/gtest.h>

#include "tests/helpers.hpp"

using namespace soilbin;
using namespace soilbin::testing;

namespace {

struct Impact { double restitution; double contact_time; };

Impact collide(double beta, double kn, double r, double density, double speed, double dt_factor) {
  Model m = bare_model();
  m.damping.viscous = beta;
  Data d;
  d.particles.add(Vec3(-r - 1e-4, 0, 0), r, density, kn, kn, 0.5);
  d.particles.add(Vec3(r + 1e-4, 0, 0), r, density, kn, kn, 0.5);
  d.particles.set_velocity(0, Vec3(speed, 0, 0));
  d.particles.set_velocity(1, Vec3(-speed, 0, 0));
  choose_time_step(m, d, dt_factor, 0.0);
  double t_in = -1, t_out = -1;
  for (int s = 0; s < 1000000 && t_out < 0; ++s) {
    step(m, d);
    const double gap = d.particles.position[1].x() - d.particles.position[0].x() - 2 * r;
    // Positions are at t, the step just computed forces at t - dt: interpolate the crossing.
    if (t_in < 0 && gap < 0) t_in = d.time - m.dt * (gap / (-speed * 2 * m.dt));
    if (t_in >= 0 && gap > 0) {
      const double v_rel = d.particles.velocity[1].x() - d.particles.velocity[0].x();
      t_out = d.time - gap / v_rel;
    }
  }
  run_steps(m, d, 10);  // in free flight again
  const double v_after = d.particles.velocity[1].x() - d.particles.velocity[0].x();
  return {v_after / (2 * speed), t_out - t_in};
}

}  // namespace

TEST(Collision, RestitutionAndDurationMatchTheLinearDashpot) {
  const double r = 0.01, density = 2760, kn = 1.1e4;
  const double m = sphere_mass(r, density), mc = 0.5 * m, k = 0.5 * kn;  // springs in series
  for (double beta : {0.0, 0.1, 0.3, 0.5}) {
    const Impact hit = collide(beta, kn, r, density, 0.5, 0.01);
    const double e = std::exp(-kPi * beta / std::sqrt(1 - beta * beta));
    const double t = kPi / (std::sqrt(k / mc) * std::sqrt(1 - beta * beta));
    EXPECT_NEAR(hit.restitution, e, 0.01 * e) << "beta " << beta;
    EXPECT_NEAR(hit.contact_time, t, 0.01 * t) << "beta " << beta;
  }
}
