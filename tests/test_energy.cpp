// Without damping or friction, elastic collisions conserve energy: particles in a
// walled box, total (kinetic + spring) energy drifts by less than 0.1 %.
#include <gtest/gtest.h>

#include <random>

#include "tests/helpers.hpp"

using namespace soilbin;
using namespace soilbin::testing;

TEST(Energy, ConservedWithoutDamping) {
  Model m = bare_model();
  const double L = 0.2;
  for (int axis = 0; axis < 3; ++axis) {
    m.walls.push_back(plane(Vec3::Unit(axis), 0.0, 1e5, 0.0));
    m.walls.push_back(plane(-Vec3::Unit(axis), -L, 1e5, 0.0));
  }
  Data d;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int x = 0; x < 6; ++x)
    for (int y = 0; y < 6; ++y)
      for (int z = 0; z < 6; ++z) {
        const Index k = d.particles.add(Vec3(0.02 + 0.03 * x, 0.02 + 0.03 * y, 0.02 + 0.03 * z), 0.01, 2760,
                                        1.1e4, 1.1e4, 0.0);
        d.particles.set_velocity(k, Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5));
      }
  choose_time_step(m, d, 0.05, 0.0);
  // Half-step velocities: start the leapfrog from rest forces (no contacts at t = 0).
  const double e0 = kinetic_energy(d) + elastic_energy(m, d);
  std::size_t touched = 0;
  for (int s = 0; s < 20000; ++s) {
    step(m, d);
    touched += touching_pairs(d);
  }
  const double e1 = kinetic_energy(d) + elastic_energy(m, d);
  EXPECT_GT(touched, 1000u) << "the test needs collisions to mean anything";
  EXPECT_NEAR(e1, e0, 1e-3 * e0);
}
