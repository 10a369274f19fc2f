// A sphere on an inclined wall: rolls without slip at 5/7 g sin(theta) while
// tan(theta) < 7/2 mu, slides at g (sin(theta) - mu cos(theta)) above.
#include <gtest/gtest.h>

#include "tests/helpers.hpp"

using namespace soilbin;
using namespace soilbin::testing;

namespace {

// Returns the measured acceleration along the slope and the final slip ratio.
struct Motion { double acceleration; double slip; };

Motion slide_down(double theta_deg, double mu) {
  const double theta = theta_deg * kPi / 180.0;
  Model m = bare_model();
  m.gravity = Vec3(0, 0, -9.81);
  m.damping.viscous = 0.3;  // settles the normal bounce; the shear dashpot is off when slipping
  // Gravity is tilted instead of the wall: floor z = 0, gravity has a component along +x.
  m.gravity = 9.81 * Vec3(std::sin(theta), 0, -std::cos(theta));
  m.walls.push_back(plane(Vec3::UnitZ(), 0.0, 1e9, mu));
  Data d;
  const double r = 0.01;
  d.particles.add(Vec3(0, 0, r), r, 2760, 1e6, 1e6, mu);
  choose_time_step(m, d, 0.05, 0.0);
  // Let the normal contact settle with the particle held still along the slope.
  const double t_settle = 0.05, t_run = 0.1;
  const auto settle_steps = static_cast<std::uint64_t>(t_settle / m.dt);
  Model hold = m;
  hold.gravity = Vec3(0, 0, m.gravity.z());
  run_steps(hold, d, settle_steps);
  d.particles.set_velocity(0, Vec3(0, 0, d.particles.velocity[0].z()));
  d.particles.set_spin(0, Vec3::Zero());
  const double x0 = d.particles.position[0].x();
  const auto run = static_cast<std::uint64_t>(t_run / m.dt);
  run_steps(m, d, run);
  const double t = run * m.dt;
  const double dx = d.particles.position[0].x() - x0;
  const double v = d.particles.velocity[0].x();
  const double w = d.particles.spin[0].y();
  return {2.0 * dx / (t * t), std::abs(v - w * r) / std::abs(v)};
}

}  // namespace

TEST(Incline, RollsAtFiveSeventhsGSinTheta) {
  const double theta = 20.0, mu = 0.5;  // tan 20 = 0.36 < 3.5 * 0.5
  const Motion mo = slide_down(theta, mu);
  const double expected = 5.0 / 7.0 * 9.81 * std::sin(theta * kPi / 180.0);
  EXPECT_NEAR(mo.acceleration, expected, 0.01 * expected);
  EXPECT_LT(mo.slip, 0.01);
}

TEST(Incline, SlidesAtCoulombLimitAboveSlipAngle) {
  const double theta = 40.0, mu = 0.1;  // tan 40 = 0.84 > 3.5 * 0.1
  const Motion mo = slide_down(theta, mu);
  const double th = theta * kPi / 180.0;
  const double expected = 9.81 * (std::sin(th) - mu * std::cos(th));
  EXPECT_NEAR(mo.acceleration, expected, 0.01 * expected);
  EXPECT_GT(mo.slip, 0.1);
}
