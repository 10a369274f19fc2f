// The dashpots taken on each particle's own new velocity (damping.implicit): the block it
// solves with is the dashpots' true response to the particle's own motion, the scheme keeps
// the analytic restitution at a small step, and it stays stable where the lagged dashpot
// does not, up to its own analytic limit.
#include <gtest/gtest.h>

#include <cstring>
#include <utility>

#include "sim/dashpot_block.hpp"
#include "sim/gather.hpp"
#include "tests/helpers.hpp"

using namespace soilbin;
using namespace soilbin::testing;

namespace {

// Particle 0 of `d` under every force stage: its generalised force (force, torque).
Vector6 own_force(const Model& m, Data d) {
  update_neighbors(m, d);
  pack_kinematics(d);
  compute_pair_forces(m, d);
  compute_wall_forces(m, d);
  compute_tool_forces(m, d);
  Vec3 f, t;
  gathered_force(d, m.gravity, 0, f, t);
  Vector6 out;
  out << f, t;
  return out;
}

// A sphere pressed into the floor and into two neighbours, every body moving and spinning.
Data pressed_sphere(double friction) {
  Data d;
  const double r = 0.01;
  d.particles.add(Vec3(0, 0, 0.0098), r, 2760, 1.1e4, 1.1e4, friction);
  d.particles.add(Vec3(0.0195, 0.002, 0.0101), r, 2760, 1.1e4, 1.1e4, friction);
  d.particles.add(Vec3(-0.004, 0.019, 0.008), r, 2760, 1.1e4, 1.1e4, friction);
  d.particles.velocity = {Vec3(0.03, -0.02, 0.01), Vec3(-0.01, 0.02, 0.005), Vec3(0.0, 0.01, -0.02)};
  d.particles.spin = {Vec3(1.0, -2.0, 0.5), Vec3(-0.5, 0.3, 2.0), Vec3(0.7, 0.2, -1.0)};
  return d;
}

}  // namespace

// The block is the Jacobian of the contact forces with respect to the particle's own velocity
// and spin, taken here by finite differences of the force stages (the step so short that the
// shear springs' own increment, ks dt v, is a millionth of the dashpots').
TEST(ImplicitDashpots, TheBlockIsTheDashpotsResponseToTheParticlesOwnMotion) {
  for (const double friction : {0.5, 0.0}) {  // sticking contacts, then sliding ones (no shear dashpot)
    Model m = bare_model();
    m.damping.viscous = 0.5;
    m.damping.implicit_dashpots = true;  // the kernels then leave the pairs' dashpots for the block
    m.walls.push_back(plane(Vec3::UnitZ(), 0.0, 1e9, friction));
    m.dt = 1e-9;
    const Data base = pressed_sphere(friction);
    const Vector6 f0 = own_force(m, base);
    Data at = base;  // the stages once more, in place: the block reads their state
    update_neighbors(m, at);
    pack_kinematics(at);
    compute_pair_forces(m, at);
    compute_wall_forces(m, at);
    compute_tool_forces(m, at);
    const Matrix6 block = own_dashpots(m, at, 0).matrix();
    {  // the scalar kernel leaves the pairs' dashpots as the vector one does
      Model scalar = m;
      scalar.vector_kernels = false;
      Data again = base;
      update_neighbors(scalar, again);
      pack_kinematics(again);
      compute_pair_forces(scalar, again);
      compute_wall_forces(scalar, again);
      compute_tool_forces(scalar, again);
      EXPECT_EQ(own_dashpots(scalar, again, 0).matrix(), block);
    }
    // Spin moves the contact points by its arm (0.01 m): 1 rad/s against 0.01 m/s.
    for (int c = 0; c < 6; ++c) {
      Data moved = base;
      const double eps = c < 3 ? 1e-2 : 1.0;
      if (c < 3)
        moved.particles.velocity[0][c] += eps;
      else
        moved.particles.spin[0][c - 3] += eps;
      const Vector6 column = (own_force(m, moved) - f0) / eps;
      // (A symmetric positive block bounds each entry by its two diagonal ones.)
      for (int r = 0; r < 6; ++r)
        EXPECT_NEAR(-column[r], block(r, c), 1e-4 * std::sqrt(block(r, r) * block(c, c)) + 1e-9)
            << "friction " << friction << " (" << r << ", " << c << ")";
    }
    // The block is symmetric and the shear dashpot's part vanishes while sliding.
    EXPECT_LT((block - block.transpose()).norm(), 1e-12 * block.norm());
    const double turning = block.bottomRightCorner<3, 3>().norm();
    if (friction == 0.0)
      EXPECT_LT(turning, 1e-12 * block.norm());
    else
      EXPECT_GT(turning, 1e-5 * block.norm());
  }
}

// A sphere resting on the floor on its spring K and dashpot C = 2 beta sqrt(m K), as in
// test_timestep.cpp. With the dashpot on the new velocity the recursion is
// (m + dt C) z^2 - (2 m + dt C - dt^2 K) z + m = 0: stable while w dt < 2 (beta + sqrt(1 + beta^2)),
// beyond the springs' own limit 2, where the lagged dashpot fails at 2 (sqrt(1 + beta^2) - beta).
TEST(ImplicitDashpots, StableBeyondTheLaggedLimitUpToTheirOwn) {
  const double r = 0.01, kn = 1.1e4, beta = 0.9;
  const double mass = sphere_mass(r, 2760);
  const double k = kn * 1e9 / (kn + 1e9);
  const double w = std::sqrt(k / mass);
  auto amplitude_growth = [&](double dt, bool implicit) { return resting_sphere_growth(kn, beta, dt, implicit, 1e-5); };
  const double lagged = 2.0 * (std::sqrt(1.0 + beta * beta) - beta) / w;
  const double own = 2.0 * (beta + std::sqrt(1.0 + beta * beta)) / w;
  EXPECT_GT(amplitude_growth(1.5 * lagged, false), 1.0);
  EXPECT_LT(amplitude_growth(1.5 * lagged, true), 1.0);
  EXPECT_LT(amplitude_growth(2.2 / w, true), 1.0);  // past the undamped spring's limit
  EXPECT_LT(amplitude_growth(0.95 * own, true), 1.0);
  EXPECT_GT(amplitude_growth(1.05 * own, true), 1.0);
}

// The centred dashpots (weight 1/2) on the same sphere: the recursion
// (m + dt C/2) z^2 - (2 m - dt^2 K) z + (m - dt C/2) = 0 is stable while w dt < 2, the undamped
// spring's own limit, whatever the damping (past the lagged limit, short of the backward one's).
// In general (weight theta) while w dt < 2 ((2 theta - 1) beta + sqrt(1 + (2 theta - 1)^2 beta^2)).
TEST(ImplicitDashpots, CentredOnesStableUpToTheUndampedSpringsLimit) {
  const double r = 0.01, kn = 1.1e4;
  const double mass = sphere_mass(r, 2760);
  const double w = std::sqrt(kn * 1e9 / (kn + 1e9) / mass);
  for (const double beta : {0.3, 0.9}) {
    auto growth = [&](double dt, double weight) { return resting_sphere_growth(kn, beta, dt, true, 1e-5, weight); };
    EXPECT_GT(resting_sphere_growth(kn, beta, 0.95 * 2.0 / w, false, 1e-5), 1.0) << "beta " << beta;  // lagged
    EXPECT_LT(growth(0.95 * 2.0 / w, 0.5), 1.0) << "beta " << beta;
    EXPECT_GT(growth(1.05 * 2.0 / w, 0.5), 1.0) << "beta " << beta;
    const double b = 0.5 * beta;  // theta = 3/4
    const double three_quarters = 2.0 * (b + std::sqrt(1.0 + b * b)) / w;
    EXPECT_LT(growth(0.95 * three_quarters, 0.75), 1.0) << "beta " << beta;
    EXPECT_GT(growth(1.05 * three_quarters, 0.75), 1.0) << "beta " << beta;
  }
}

// A head-on impact of two spheres keeps the analytic restitution exp(-pi b / sqrt(1 - b^2))
// at a small step: the implicit dashpot is a first-order change that vanishes with dt.
TEST(ImplicitDashpots, KeepTheAnalyticRestitutionAtASmallStep) {
  const double r = 0.01, kn = 1.1e4, speed = 0.5;
  for (const auto& [beta, weight] : {std::pair{0.1, 1.0}, {0.5, 1.0}, {0.1, 0.5}, {0.5, 0.5}}) {
    Model m = bare_model();
    m.damping.viscous = beta;
    m.damping.implicit_dashpots = true;
    m.damping.implicit_weight = weight;
    Data d;
    d.particles.add(Vec3(-r - 1e-4, 0, 0), r, 2760, kn, kn, 0.5);
    d.particles.add(Vec3(r + 1e-4, 0, 0), r, 2760, kn, kn, 0.5);
    d.particles.set_velocity(0, Vec3(speed, 0, 0));
    d.particles.set_velocity(1, Vec3(-speed, 0, 0));
    choose_time_step(m, d, 0.01, 0.0);
    bool touched = false;
    for (int s = 0; s < 1000000; ++s) {
      step(m, d);
      const double gap = d.particles.position[1].x() - d.particles.position[0].x() - 2 * r;
      touched = touched || gap < 0.0;
      if (touched && gap > 1e-4) break;  // in free flight again
    }
    const double e = std::exp(-kPi * beta / std::sqrt(1 - beta * beta));
    const double v_after = d.particles.velocity[1].x() - d.particles.velocity[0].x();
    EXPECT_NEAR(v_after / (2 * speed), e, 0.01 * e) << "beta " << beta << ", weight " << weight;
  }
}

// The time step: with implicit dashpots the dashpots no longer limit it.
TEST(ImplicitDashpots, LiftTheDashpotsLimitOnTheTimeStep) {
  Model m = bare_model();
  m.damping.viscous = 0.5;
  Data d;
  d.particles.add(Vec3::Zero(), 0.01, 2760, 1.1e4, 1.1e4, 0.5);
  EXPECT_THROW(choose_time_step(m, d, 0.4, 0.0), std::invalid_argument);
  m.damping.implicit_dashpots = true;
  const TimeStepLimits limits = time_step_limits(m, d);
  EXPECT_GT(limits.dashpots, 1e299);
  EXPECT_NEAR(limits.stable / limits.estimate, std::sqrt(0.4), 1e-12);  // the rotational spring's
  EXPECT_NO_THROW(choose_time_step(m, d, 0.4, 0.0));
  // Centred, half of each particle's own dashpots stays on the lagged velocity. The closed form
  // (docs/physics.md): a lone sphere is given six contacts with its own kind, each a spring
  // kn/2 (two in series) and a dashpot 2 beta sqrt(kn/2 m/2) (the reduced mass m/2); its
  // rotation, of inertia 0.4 m r^2, carries them at the arm r. Each mode steps stably while
  // K/M dt^2 + 2 (1 - theta) C/M dt < 2 (the Gershgorin bound on the coupled modes), and the
  // rotation is the tighter: dt = (sqrt(c^2 + 2 k) - c) / k with k = K/I, c = (1 - theta) C/I.
  m.damping.shear_mass_with_rotation = false;  // (the shear dashpot on the reduced mass too)
  const double r = 0.01, mass = 2760 * 4.0 / 3.0 * M_PI * r * r * r, inertia = 0.4 * mass * r * r;
  const double k_turn = 6 * (1.1e4 / 2) * r * r / inertia, c_turn = 6 * 2 * 0.5 * std::sqrt(1.1e4 / 2 * mass / 2) * r * r / inertia;
  auto closed_form = [&](double lagged_share) {
    const double c = lagged_share * c_turn;
    return (std::sqrt(c * c + 2 * k_turn) - c) / k_turn;
  };
  for (const double weight : {0.5, 0.75}) {
    m.damping.implicit_weight = weight;
    EXPECT_NEAR(time_step_limits(m, d).dashpots, closed_form(1 - weight), 1e-12 * closed_form(1 - weight)) << weight;
  }
  m.damping.implicit_dashpots = false;
  EXPECT_NEAR(time_step_limits(m, d).dashpots, closed_form(1.0), 1e-12 * closed_form(1.0)) << "lagged";
}

// The increment solves (M + theta dt D) dx = dt (force, torque) for a block with every coupling:
// contacts all round but unbalanced, some sliding (no shear dashpot).
TEST(ImplicitDashpots, TheIncrementSolvesTheImplicitSystem) {
  DashpotBlock own;
  for (int c = 0; c < 7; ++c) {
    const Vec3 n = Vec3(std::sin(1.0 + 3.0 * c), std::cos(2.0 + 5.0 * c), 0.3 + std::sin(7.0 * c)).normalized();
    own.add(n, 0.0099 - 1e-4 * c, 8.0 + c, c % 3 == 0 ? 0.0 : 4.0 + 0.5 * c);
  }
  const double mass = 0.0116, inertia = 4.6e-7;
  const Vec3 force(0.3, -1.2, 0.7), torque(2e-3, 1e-3, -4e-3);
  for (const auto& [dt, weight] : {std::pair{1e-6, 1.0}, {1e-4, 1.0}, {1e-2, 1.0}, {1e-4, 0.5}, {1e-2, 0.5}}) {
    // (from the mass dominating to the dashpots dominating)
    Vec3 dv, dw;
    implicit_increment(own, mass, inertia, dt, weight * dt, force, torque, dv, dw);
    Matrix6 system = (weight * dt) * own.matrix();
    system.diagonal() += (Vector6() << mass, mass, mass, inertia, inertia, inertia).finished();
    Vector6 x, b;
    x << dv, dw;
    b << dt * force, dt * torque;
    EXPECT_LT((system * x - b).norm(), 1e-10 * b.norm()) << "dt " << dt << ", weight " << weight;
    EXPECT_GT(own.coupling.norm(), 1e-3);  // the coupling is there to be solved for
  }
}

// The advance solves four particles at once (IncrementGroup): each lane gives the one-particle
// solve's bytes, with AVX2 and without, whatever the lane.
TEST(ImplicitDashpots, FourAtOnceGiveEachParticlesOwnSolve) {
  IncrementGroup group;
  Vec3 dv[4], dw[4];
  const double dt = 2e-5, hold = 0.5 * dt;  // (centred: the hold apart from the step)
  for (int l = 0; l < 4; ++l) {
    DashpotBlock own;
    for (int c = 0; c < 3 + 2 * l; ++c) {
      const Vec3 n = Vec3(std::sin(1.0 + 3.0 * c + l), std::cos(2.0 + 5.0 * c), 0.3 + std::sin(7.0 * c - l)).normalized();
      own.add(n, 0.0099 - 1e-4 * c, 8.0 + c + l, c % 3 == l % 2 ? 0.0 : 4.0 + 0.5 * c);
    }
    const double mass = 0.0116 * (1.0 + 0.1 * l), inertia = 4.6e-7 * (1.0 - 0.05 * l);
    const Vec3 force(0.3 + l, -1.2, 0.7 * l), torque(2e-3, 1e-3 * l, -4e-3);
    group.set(l, own, mass, inertia, force, torque);
    implicit_increment(own, mass, inertia, dt, hold, force, torque, dv[l], dw[l]);
  }
  for (const bool vector : {false, true}) {
    if (vector && !implicit_increments_avx2_available()) continue;
    IncrementGroup solved = group;
    implicit_increments(solved, dt, hold, vector);
    for (int l = 0; l < 4; ++l) {
      const Vec3 v = solved.velocity_increment(l), w = solved.spin_increment(l);
      EXPECT_EQ(std::memcmp(v.data(), dv[l].data(), sizeof(Vec3)), 0) << "lane " << l << (vector ? ", AVX2" : "");
      EXPECT_EQ(std::memcmp(w.data(), dw[l].data(), sizeof(Vec3)), 0) << "lane " << l << (vector ? ", AVX2" : "");
      EXPECT_GT(dv[l].norm(), 0.0);
    }
  }
}
