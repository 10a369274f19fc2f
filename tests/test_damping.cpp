// Local (non-viscous) damping: a falling sphere feels -alpha |F| sign(v), so it
// accelerates at g (1 - alpha), for any alpha.
#include <gtest/gtest.h>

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
