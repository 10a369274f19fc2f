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

// The stability of a dashpot under central differences, against the analytic limit: a sphere
// resting on the floor (gravity keeps the contact closed) oscillates about its rest overlap as
// a spring K = kn in series with the wall's, a dashpot C = 2 beta sqrt(m K), mass m. The
// scheme (dashpot on the lagged velocity) is stable while w^2 dt^2 + 2 (C/m) dt < 4, i.e.
// w dt < 2 (sqrt(1 + beta^2) - beta): a perturbation dies just below that step and grows just above.
TEST(TimeStep, ADashpotStepsStablyBelowItsAnalyticLimitOnly) {
  const double r = 0.01, kn = 1.1e4, beta = 0.9;
  const double mass = sphere_mass(r, 2760);
  const double k = kn * 1e9 / (kn + 1e9);
  const double w = std::sqrt(k / mass);
  const double critical = 2.0 * (std::sqrt(1.0 + beta * beta) - beta) / w;
  // 1e-4 m/s: far below what would lift it off
  auto amplitude_growth = [&](double dt) { return resting_sphere_growth(kn, beta, dt, false, 1e-4); };
  EXPECT_LT(amplitude_growth(0.95 * critical), 1.0);
  EXPECT_GT(amplitude_growth(1.05 * critical), 1.0);
  // The limit the time step is held to lies below it (it allows for coupled neighbours).
  Model m = bare_model();
  m.damping.viscous = beta;
  m.walls.push_back(plane(Vec3::UnitZ(), 0.0, 1e9, 0.0));
  Data d;
  d.particles.add(Vec3(0, 0, 0.0099), r, 2760, kn, kn, 0.0);
  EXPECT_LT(time_step_limits(m, d).dashpots, critical);
}

// A lone sphere with the six-contact floor under the paper's damping (beta 0.5): the shear
// dashpots on its rotation set the limit. Per contact ks = kn / 2 in series, c_s = 2 beta
// sqrt(ks m_s): m_s = m / 7 with rotation (1/m_s = 2/m + 2 r^2 / I), m / 2 on the reduced mass.
// Rotation: I = 0.4 m r^2, K = 6 ks r^2, C = 6 c_s r^2, limit the root of K/I dt^2 + 2 C/I dt = 2.
TEST(TimeStep, ShearDashpotsLimitTheStepOfARotatingSphere) {
  const double r = 0.01, kn = 1.1e4, beta = 0.5;
  const double mass = sphere_mass(r, 2760), inertia = 0.4 * mass * r * r;
  const double estimate = std::sqrt(mass / (6 * 0.5 * kn));
  for (const bool with_rotation : {true, false}) {
    Model m = bare_model();
    m.damping.viscous = beta;
    m.damping.shear_mass_with_rotation = with_rotation;
    Data d;
    d.particles.add(Vec3::Zero(), r, 2760, kn, kn, 0.5);
    const double ks = 0.5 * kn;
    const double m_s = with_rotation ? mass / 7.0 : mass / 2.0;
    const double K = 6 * ks * r * r / inertia, C = 6 * 2 * beta * std::sqrt(ks * m_s) * r * r / inertia;
    const double expected = (std::sqrt(C * C + 2 * K) - C) / K;
    const TimeStepLimits limits = time_step_limits(m, d);
    EXPECT_NEAR(limits.dashpots, expected, 1e-9 * expected) << with_rotation;
    EXPECT_DOUBLE_EQ(limits.stable, limits.dashpots) << with_rotation;
    // About 0.36 of the estimate with rotation in the dashpot's mass, 0.22 on the reduced mass:
    // the passes' old 0.4 is refused either way, the default 0.2 allowed.
    EXPECT_NEAR(limits.dashpots / estimate, with_rotation ? 0.361 : 0.217, 0.002) << with_rotation;
    EXPECT_THROW(choose_time_step(m, d, 0.4, 0.0), std::invalid_argument);
    EXPECT_NO_THROW(choose_time_step(m, d, 0.2, 0.0));
  }
}
