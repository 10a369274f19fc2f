// The time step follows the stability estimate, and a step above the limit is refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/helpers.hpp"

using namespace soilbin;
using namespace soilbin::testing;

TEST(TimeStep, LoneParticleCountsSixContacts) {
  Model m = bare_model();
  Data d;
  d.particles.add(Vec3::Zero(), 0.01, 2760, 1.1e4, 1.1e4, 0.5);
  const double mass = sphere_mass(0.01, 2760);
  const double estimate = std::sqrt(mass / (6 * 0.5 * 1.1e4));
  EXPECT_NEAR(time_step_limits(m, d).estimate, estimate, 1e-12 * estimate);
  // Rotation: I = 2/5 m r^2 against six shear springs with arm r: sqrt(0.4) of the estimate.
  EXPECT_NEAR(stable_time_step_limit(m, d), std::sqrt(0.4) * estimate, 1e-12 * estimate);
  // The paper's bed: about 1.2e-4 s with the default factor 0.2.
  EXPECT_NEAR(choose_time_step(m, d, 0.2, 0.0), 1.18e-4, 0.01e-4);
  // A factor that would step past the rotational limit is refused.
  EXPECT_THROW(choose_time_step(m, d, 0.9, 0.0), std::invalid_argument);
}

TEST(TimeStep, ContactsAndWallsShortenTheStep) {
  Model m = bare_model();
  m.walls.push_back(plane(Vec3::UnitZ(), 0.0));
  Data d;
  d.particles.add(Vec3(0, 0, 0.0099), 0.01, 2760, 1.1e4, 1.1e4, 0.5);  // touching the floor
  const double mass = sphere_mass(0.01, 2760);
  const double wall_k = 1.1e4 * 1e9 / (1.1e4 + 1e9);
  const double estimate = std::sqrt(mass / (wall_k + 5 * 0.5 * 1.1e4));
  EXPECT_NEAR(time_step_limits(m, d).estimate, estimate, 1e-12 * estimate);
}

TEST(TimeStep, RequestAboveTheLimitIsRefused) {
  Model m = bare_model();
  Data d;
  d.particles.add(Vec3::Zero(), 0.01, 2760, 1.1e4, 1.1e4, 0.5);
  const double limit = stable_time_step_limit(m, d);
  EXPECT_THROW(choose_time_step(m, d, 0.2, 1.5 * limit), std::invalid_argument);
  EXPECT_DOUBLE_EQ(choose_time_step(m, d, 0.2, 0.5 * limit), 0.5 * limit);
  try {
    choose_time_step(m, d, 0.2, 2 * limit);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos);
  }
}
