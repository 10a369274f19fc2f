// Parallel bond between two kinematically driven spheres: axial stiffness kn_bar A,
// bending stiffness kn_bar I, twisting ks_bar J; breakage at sigma_c in tension and bending.
#include <gtest/gtest.h>

#include "tests/helpers.hpp"

using namespace soilbin;
using namespace soilbin::testing;

namespace {

constexpr double kR = 0.01;

struct Pair {
  Model model;
  Data data;
};

// Two touching spheres along x, bonded, both with prescribed motion (inverse mass 0).
Pair bonded_pair() {
  Pair p;
  p.model = bare_model();
  p.model.bond = BondParams{4e5, 4e5, 2e4, 2e4, 1.0};
  p.model.dt = 1e-4;
  p.data.particles.add(Vec3(0, 0, 0), kR, 2760, 1.1e4, 1.1e4, 0.5);
  p.data.particles.add(Vec3(2 * kR, 0, 0), kR, 2760, 1.1e4, 1.1e4, 0.5);
  for (int k = 0; k < 2; ++k) p.data.particles.inv_mass[k] = 0.0;
  update_neighbors(p.model, p.data);
  EXPECT_EQ(install_bonds(p.model, p.data, 0.0), 1u);
  return p;
}

// The result slot of the pair that carries bond 0.
const PairResult& bond_result(const Data& d) {
  for (std::size_t k = 0; k < d.pairs.size(); ++k)
    if (d.pairs.bond[k] == 0) return d.pairs.result[k];
  ADD_FAILURE() << "no pair carries the bond";
  static const PairResult none{};
  return none;
}

const double kArea = kPi * kR * kR;
const double kInertia = 0.25 * kPi * kR * kR * kR * kR;

}  // namespace

TEST(ParallelBond, AxialStiffnessIsKnBarTimesArea) {
  Pair p = bonded_pair();
  const double speed = 1e-3;  // m/s, pulling j away along +x
  p.data.particles.set_velocity(1, Vec3(speed, 0, 0));
  run_steps(p.model, p.data, 200);
  // Increments come from the relative velocity: 200 steps of stretch.
  const double stretch = speed * 200 * p.model.dt;
  // The particles' velocities reach the kernels in single precision: 1e-6 relative.
  const Vec3 f_on_i = bond_result(p.data).force_on_i.cast<double>();
  EXPECT_NEAR(f_on_i.x(), 4e5 * kArea * stretch, 1e-6 * 4e5 * kArea * stretch);
  EXPECT_NEAR(p.data.bonds.normal_force[0], -4e5 * kArea * stretch, 1e-6 * 4e5 * kArea * stretch);
  EXPECT_NEAR(f_on_i.y(), 0.0, 1e-15);
  // Compression works the same way (bond forces act in tension and compression); now the
  // spheres overlap too, and the pair's force is the bond's plus the contact spring's.
  p.data.particles.set_velocity(1, Vec3(-speed, 0, 0));
  run_steps(p.model, p.data, 400);
  const double squeeze = speed * 200 * p.model.dt;          // bond: net approach over 600 steps
  const double overlap = speed * 199 * p.model.dt;          // contact: positions before the last step
  EXPECT_NEAR(p.data.bonds.normal_force[0], 4e5 * kArea * squeeze, 1e-6 * 4e5 * kArea * squeeze);
  const double expected = -(4e5 * kArea * squeeze + 0.5 * 1.1e4 * overlap);
  EXPECT_NEAR(bond_result(p.data).force_on_i.x(), expected, 1e-5 * std::abs(expected));
}

TEST(ParallelBond, BendingStiffnessIsKnBarTimesInertia) {
  Pair p = bonded_pair();
  const double w = 0.5;  // rad/s relative rotation about y, split so the bond centre does not shear
  p.data.particles.set_spin(0, Vec3(0, -0.5 * w, 0));
  p.data.particles.set_spin(1, Vec3(0, 0.5 * w, 0));
  run_steps(p.model, p.data, 100);
  const double theta = w * 100 * p.model.dt;
  EXPECT_NEAR(p.data.bonds.bend_moment[0].y(), 4e5 * kInertia * theta, 1e-6 * 4e5 * kInertia * theta);
  EXPECT_NEAR(p.data.bonds.shear_force[0].norm(), 0.0, 1e-15);
  // The moment on j is the opposite of that on i (no lever-arm part without shear).
  EXPECT_NEAR(bond_result(p.data).torque_on_j.y(), -4e5 * kInertia * theta, 1e-6 * 4e5 * kInertia * theta);
}

TEST(ParallelBond, TwistStiffnessIsKsBarTimesPolarInertia) {
  Pair p = bonded_pair();
  p.data.particles.set_spin(1, Vec3(0.2, 0, 0));
  run_steps(p.model, p.data, 100);
  const double theta = 0.2 * 100 * p.model.dt;
  EXPECT_NEAR(p.data.bonds.twist_moment[0], 4e5 * 2 * kInertia * theta, 1e-6 * 4e5 * 2 * kInertia * theta);
}

TEST(ParallelBond, BreaksInTensionAtNormalStrength) {
  Pair p = bonded_pair();
  const double speed = 0.1;  // 1e-5 m per step
  p.data.particles.set_velocity(1, Vec3(speed, 0, 0));
  const double stretch_at_break = 2e4 / 4e5;  // sigma_c / kn_bar = 0.05 m
  std::uint64_t steps = 0;
  while (intact_bonds(p.data) == 1 && steps < 100000) {
    step(p.model, p.data);
    ++steps;
  }
  ASSERT_EQ(intact_bonds(p.data), 0u);
  const double stretch = speed * steps * p.model.dt;  // what the breaking step saw
  EXPECT_NEAR(stretch, stretch_at_break, speed * p.model.dt * 1.01);
  EXPECT_EQ(p.data.bonds.broken_total, 1u);
  // Gone for good: no bond force even when the particles come back together.
  p.data.particles.set_velocity(1, Vec3(-speed, 0, 0));
  run_steps(p.model, p.data, 100);
  EXPECT_EQ(intact_bonds(p.data), 0u);
  for (std::size_t k = 0; k < p.data.pairs.size(); ++k) EXPECT_EQ(p.data.pairs.result[k].force_on_i.norm(), 0.0f);
}

TEST(ParallelBond, BreaksInBendingAtNormalStrength) {
  Pair p = bonded_pair();
  const double w = 20.0;  // rad/s, 2e-3 rad per step
  p.data.particles.set_spin(0, Vec3(0, -0.5 * w, 0));
  p.data.particles.set_spin(1, Vec3(0, 0.5 * w, 0));
  std::uint64_t steps = 0;
  while (intact_bonds(p.data) == 1 && steps < 100000) {
    step(p.model, p.data);
    ++steps;
  }
  ASSERT_EQ(intact_bonds(p.data), 0u);
  // sigma = |Ms| R / I = kn_bar theta R >= sigma_c  ->  theta = sigma_c / (kn_bar R) = 5 rad
  const double theta = w * steps * p.model.dt;
  EXPECT_NEAR(theta, 2e4 / (4e5 * kR), w * p.model.dt * 1.01);
}

TEST(ParallelBond, HoldsBelowStrength) {
  Pair p = bonded_pair();
  p.data.particles.set_velocity(1, Vec3(0.1, 0, 0));
  run_steps(p.model, p.data, 4000);  // 0.04 m of stretch < 0.05 m
  EXPECT_EQ(intact_bonds(p.data), 1u);
}

TEST(ParallelBond, GapToleranceBeyondTheSkinStillBonds) {
  Model m = bare_model();
  m.neighbor_skin = 0.002;
  Data d;
  d.particles.add(Vec3(0, 0, 0), kR, 2760, 1.1e4, 1.1e4, 0.5);
  d.particles.add(Vec3(2 * kR + 0.005, 0, 0), kR, 2760, 1.1e4, 1.1e4, 0.5);  // 5 mm apart
  d.particles.add(Vec3(0, 2 * kR + 0.008, 0), kR, 2760, 1.1e4, 1.1e4, 0.5);  // 8 mm apart
  update_neighbors(m, d);
  EXPECT_EQ(install_bonds(m, d, 0.006), 1u);
  // The bond survives list rebuilds though it is farther apart than the list reaches.
  m.dt = 1e-4;
  run_steps(m, d, 10);
  EXPECT_EQ(intact_bonds(d), 1u);
  bool listed = false;
  for (std::size_t k = 0; k < d.pairs.size(); ++k) listed = listed || d.pairs.bond[k] == 0;
  EXPECT_TRUE(listed);
}
