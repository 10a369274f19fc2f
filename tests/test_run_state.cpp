// A run stops with the step, the particle and the likely cause when its state goes bad.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "app/pass.hpp"
#include "sim/timestep.hpp"
#include "tests/helpers.hpp"

using namespace soilbin;

namespace {

std::string failure(const Scene& scene, const Data& d, std::uint64_t step) {
  try {
    check_run_state(scene, d, step);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

Data three_particles() {
  Data d;
  for (int k = 0; k < 3; ++k) d.particles.add(Vec3(0.2 + 0.1 * k, 0.0, 0.1), 0.01, 2760.0, 1e4, 1e4, 0.5);
  d.particles.id = {10, 11, 12};
  return d;
}

}  // namespace

TEST(RunState, AGoodStatePasses) {
  Scene scene;  // the paper's bin: 1.5 x 1.2 m
  EXPECT_EQ(failure(scene, three_particles(), 5), "");
}

TEST(RunState, NonFiniteStateNamesStepParticleAndCause) {
  Scene scene;
  Data d = three_particles();
  d.particles.velocity[1].y() = std::numeric_limits<double>::quiet_NaN();
  const std::string m = failure(scene, d, 4200);
  EXPECT_NE(m.find("step 4200"), std::string::npos) << m;
  EXPECT_NE(m.find("particle 11"), std::string::npos) << m;
  EXPECT_NE(m.find("non-finite"), std::string::npos) << m;
  EXPECT_NE(m.find("dt_factor"), std::string::npos) << m;
}

TEST(RunState, AParticleThroughTheFloorOrAWallStopsTheRun) {
  Scene scene;
  Data d = three_particles();
  d.particles.position[2].z() = -0.05;
  std::string m = failure(scene, d, 77);
  EXPECT_NE(m.find("particle 12 left the bin"), std::string::npos) << m;
  EXPECT_NE(m.find("step 77"), std::string::npos) << m;
  d = three_particles();
  d.particles.position[0].y() = 0.7;  // beyond the side wall at 0.6
  m = failure(scene, d, 78);
  EXPECT_NE(m.find("particle 10 left the bin"), std::string::npos) << m;
  // Above the bed is not leaving the bin (the bin has no lid).
  d = three_particles();
  d.particles.position[0].z() = 2.0;
  EXPECT_EQ(failure(scene, d, 79), "");
}

// The check also watches the time step's stability limit of the bed as it stands, which a
// tool can lower by pressing contacts together after the step was chosen on the settled bed:
// a sphere pressed into a floor 1e5 times stiffer than itself lowers its limit, and a step
// chosen for it alone is then reported above the limit.
TEST(RunState, TheStepLimitIsWatchedAsTheBedStands) {
  Scene scene;
  Model m = soilbin::testing::bare_model();
  m.damping.viscous = 0.5;
  m.walls.push_back(soilbin::testing::plane(Vec3::UnitZ(), 0.0, 1e9, 0.5));
  Data d;
  d.particles.add(Vec3(0.3, 0.0, 0.05), 0.01, 2760.0, 1e4, 1e4, 0.5);
  Data fresh = d;
  const double alone = time_step_limits(m, fresh).stable;
  update_neighbors(m, d);
  m.dt = 0.99 * alone;
  RunStateCheck check(scene, 1, 2);
  check.at_step(m, d, 1);  // (not due: every second step)
  EXPECT_EQ(check.limit_checks(), 0u);
  check.at_step(m, d, 2);
  EXPECT_EQ(check.limit_checks(), 1u);
  EXPECT_EQ(check.lowest_limit(), alone);
  EXPECT_FALSE(check.step_above_limit());
  d.particles.position[0].z() = 0.0099;  // pressed into the floor
  update_neighbors(m, d);
  fresh = d;
  const double pressed = time_step_limits(m, fresh).stable;
  ASSERT_LT(pressed, m.dt);
  check.at_step(m, d, 4);
  EXPECT_EQ(check.lowest_limit(), pressed);
  EXPECT_EQ(check.lowest_limit_at_step(), 4u);
  EXPECT_TRUE(check.step_above_limit());
  d.particles.position[0].z() = 0.05;  // lifted again: the lowest limit stays
  update_neighbors(m, d);
  check.at_step(m, d, 6);
  EXPECT_EQ(check.lowest_limit(), pressed);
  EXPECT_EQ(check.limit_checks(), 3u);
}
