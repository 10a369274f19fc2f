// A run stops with the step, the particle and the likely cause when its state goes bad.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "app/pass.hpp"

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
