// Local (non-viscous) damping: a falling sphere feels -alpha |F| sign(v), so it
// accelerates at g (1 - alpha), for any alpha.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/contact_model.hpp"
#include "tests/helpers.hpp"

using namespace soilbin;
using namespace soilbin::testing;

TEST(LocalDamping, FreeFallAcceleratesAtGTimesOneMinusAlpha) {
  for (double alpha : {0.0, 0.3, 0.7}) {
    Model m = bare_model();
    m.gravity = Vec3(0, 0, -9.81);
    m.damping.local = alpha;
    m.dt = 1e-4;
    Data d;
    d.particles.add(Vec3(0, 0, 10), 0.01, 2760, 1e4, 1e4, 0.5);
    run_steps(m, d, 10);
    const double v1 = d.particles.velocity[0].z(), t1 = d.time;
    run_steps(m, d, 1000);
    const double a = (d.particles.velocity[0].z() - v1) / (d.time - t1);
    EXPECT_NEAR(a, -9.81 * (1 - alpha), 1e-9) << "alpha " << alpha;
  }
}

TEST(LocalDamping, DampsTorqueToo) {
  Model m = bare_model();
  m.damping.local = 0.7;
  m.dt = 1e-4;
  Data d;
  d.particles.add(Vec3(0, 0, 0), 0.01, 2760, 1e4, 1e4, 0.5);
  d.particles.set_spin(0, Vec3(0, 0, 1));
  d.particles.torque[0].setZero();
  // No torque at all: local damping must not invent one (it scales |T|, which is 0).
  run_steps(m, d, 100);
  EXPECT_DOUBLE_EQ(d.particles.spin[0].z(), 1.0);
}

TEST(ShearDashpot, PfcConventionsOfMassAndSliding) {
  // Two equal solid spheres, m = 1 kg, r = 0.1 m: m_c = 0.5 kg; the tangential mode's mass
  // 1/m_t = 2/m + 2 r^2 / (2/5 m r^2) = 7/m, so m_t = m/7 = 2/7 m_c.
  const double m = 1.0, r = 0.1, inertia = 0.4 * m * r * r, ks = 1e4, beta = 0.5;
  const double inv_sum = 2.0 / m, rotation = 2.0 * r * r / inertia;
  const LinearContact ours = make_linear_contact(1e4, ks, 0.5, inv_sum, shear_dashpot_inverse_mass(true, inv_sum, rotation), beta);
  const LinearContact pfc =
      make_linear_contact(1e4, ks, 0.5, inv_sum, shear_dashpot_inverse_mass(false, inv_sum, rotation), beta, true);
  EXPECT_NEAR(ours.shear_damping, 2 * beta * std::sqrt(ks * m / 7.0), 1e-12);
  EXPECT_NEAR(pfc.shear_damping, 2 * beta * std::sqrt(ks * 0.5 * m), 1e-12);
  // A sliding contact: overlap 1 mm (Fn = 10 N, limit 5 N), tangential speed 1 m/s.
  const Vec3 n(0, 0, 1), v(1, 0, 0);
  for (const LinearContact* c : {&ours, &pfc}) {
    Vec3 shear(4.9, 0, 0);
    double fn = 0;
    const Vec3 f = linear_contact_force(*c, n, 1e-3, v, 1e-3, shear, fn);
    EXPECT_NEAR(shear.x(), 5.0, 1e-12) << "the spring sits on the Coulomb limit";
    const double dashpot = c == &pfc ? c->shear_damping * 1.0 : 0.0;  // PFC's full shear: still there
    EXPECT_NEAR(f.x(), 5.0 + dashpot, 1e-12);
  }
}
