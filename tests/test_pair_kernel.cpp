// The AVX2 pair kernel must give the scalar kernel's bytes: the same contact and bond
// forces, shear histories, bond states and breakages, step after step, on a bonded bed
// torn by particles driven through it (sliding contacts, stretched and broken bonds).
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

#include "sim/pair_kernel.hpp"
#include "tests/small_bed.hpp"

using namespace soilbin;
using namespace soilbin::testing;

namespace {

// The few particles nearest the top of one end, driven through the bed like a tool's point.
std::vector<std::uint64_t> driven_ids(const Data& d) {
  std::vector<std::pair<double, std::uint64_t>> order;
  for (std::size_t k = 0; k < d.particles.size(); ++k)
    order.emplace_back(-d.particles.position[k].z() + 2.0 * d.particles.position[k].x(), d.particles.id[k]);
  std::sort(order.begin(), order.end());
  return {order[0].second, order[1].second, order[2].second, order[3].second};
}

// lateral: a sideways jolt (m/s) on top of the steady drive.
void drive(Data& d, const std::vector<std::uint64_t>& ids, double lateral) {
  for (std::size_t k = 0; k < d.particles.size(); ++k)
    if (std::find(ids.begin(), ids.end(), d.particles.id[k]) != ids.end())
      d.particles.set_velocity(static_cast<Index>(k), Vec3(1.5, 0.2 + lateral, -0.3));
}

struct Coverage {
  std::size_t sliding = 0, stretched_bonds = 0;  // over all steps
  std::size_t dashpot_records_amiss = 0;  // records not all zero apart, or zero in touch
  std::size_t tilted = 0;  // shear springs the next step turns by more than the law's series covers
};

// Contacts at the Coulomb limit and bonded pairs apart, this step: the branches the
// comparison must have gone through to mean anything.
void count(const Data& d, Coverage& seen) {
  const PairList& pl = d.pairs;
  const Particles& p = d.particles;
  for (std::size_t k = 0; k < pl.size(); ++k) {
    const double fn = pl.normal_force[k];
    const double mu = std::min(p.friction[pl.i[k]], p.friction[pl.j[k]]);
    if (fn > 0.0 && pl.shear[k].norm() >= 0.999 * mu * fn) ++seen.sliding;
    // sin^2 of the stored spring's tilt out of the contact plane the next step sees, against
    // the 1e-4 past which the law rotates it with a square root instead of its series.
    const Vec3 delta = p.position[pl.j[k]] - p.position[pl.i[k]];
    const double along = delta.dot(pl.shear[k]);
    if (along * along >= 1e-4 * delta.squaredNorm() * pl.shear[k].squaredNorm() && along != 0.0) ++seen.tilted;
    const std::int32_t b = pl.bond[k];
    if (b >= 0 && d.bonds.intact[b] && fn == 0.0) ++seen.stretched_bonds;
    // The advance sums every listed pair's record without asking whether it touches.
    if (!pl.dashpot.empty() && (fn > 0.0) == pl.dashpot[k].zero()) ++seen.dashpot_records_amiss;
  }
}

bool same_pair_state(const Data& a, const Data& b) {
  const PairList& x = a.pairs;
  const PairList& y = b.pairs;
  return same_bytes(x.shear, y.shear) && same_bytes(x.normal_force, y.normal_force) &&
         same_bytes(x.result, y.result) && same_bytes(x.dashpot, y.dashpot);
}

bool same_bond_state(const BondList& a, const BondList& b) {
  return same_bytes(a.normal_force, b.normal_force) && same_bytes(a.shear_force, b.shear_force) &&
         same_bytes(a.twist_moment, b.twist_moment) && same_bytes(a.bend_moment, b.bend_moment) &&
         same_bytes(a.intact, b.intact) && a.broken_total == b.broken_total;
}

// Runs the scalar and the vector kernel side by side, comparing every step.
// expect_classes: 0 for one law per pair, otherwise the number of law classes.
void expect_same_bytes(SmallBed bed, std::uint32_t expect_classes, bool bonded = true) {
  // Weaker bonds than the paper's, so that the driven particles break many.
  bed.model.bond.normal_strength *= 0.05;
  bed.model.bond.shear_strength *= 0.05;
  SmallBed scalar = bed, vector = std::move(bed);
  scalar.model.vector_kernels = false;
  vector.model.vector_kernels = true;
  const std::vector<std::uint64_t> ids = driven_ids(scalar.data);
  const std::size_t broken_before = scalar.data.bonds.broken_total;
  Coverage seen;
  // Every 40th step a jolt turns the driven particles' contacts by about 0.03 rad in one step,
  // past the law's small-rotation series (a steady drive turns them by less than 1e-3 rad).
  const double jolt = 0.03 * 0.02 / scalar.model.dt;
  for (int s = 0; s < 400; ++s) {
    drive(scalar.data, ids, s % 40 == 39 ? jolt : 0.0);
    drive(vector.data, ids, s % 40 == 39 ? jolt : 0.0);
    step(scalar.model, scalar.data);
    step(vector.model, vector.data);
    ASSERT_TRUE(same_pair_state(scalar.data, vector.data)) << "pair forces differ at step " << s;
    ASSERT_TRUE(same_bond_state(scalar.data.bonds, vector.data.bonds)) << "bonds differ at step " << s;
    count(scalar.data, seen);
  }
  EXPECT_TRUE(same_bytes(scalar.data.particles.position, vector.data.particles.position));
  EXPECT_TRUE(same_bytes(scalar.data.particles.spin, vector.data.particles.spin));
  EXPECT_EQ(scalar.data.pairs.law_classes, expect_classes);
  std::printf("%zu particles, %zu pairs; over the run: %zu bonds broke, %zu sliding contacts, %zu bonds apart, "
              "%zu springs tilted past the series\n",
              scalar.data.particles.size(), scalar.data.pairs.size(), scalar.data.bonds.broken_total - broken_before,
              seen.sliding, seen.stretched_bonds, seen.tilted);
  if (bonded) {
    EXPECT_GT(scalar.data.bonds.broken_total - broken_before, 10u) << "no bond broke: the breakage path is untested";
    EXPECT_GT(seen.stretched_bonds, 100u) << "no bond stretched apart: the gap path is untested";
  } else {
    EXPECT_EQ(scalar.data.bonds.size(), 0u);
  }
  EXPECT_GT(seen.sliding, 100u) << "no contact slid: the Coulomb path is untested";
  EXPECT_GT(seen.tilted, 10u) << "no spring tilted past the series: the square-root rotation is untested";
  EXPECT_EQ(seen.dashpot_records_amiss, 0u) << "a dashpot record is not zero where its pair is apart, or zero in touch";
}

}  // namespace

TEST(PairKernel, VectorGivesTheScalarBytesWithPerPairLaws) {
  if (!pair_forces_avx2_available()) GTEST_SKIP() << "this CPU has no AVX2";
  SmallBed bed = quick_small_bed(1500);  // a spread of sizes: one law per pair
  expect_same_bytes(std::move(bed), 0);
}

TEST(PairKernel, VectorGivesTheScalarBytesOnABedWithoutBonds) {
  // The vector kernel screens the pairs of a bed without bonds in a way of its own.
  if (!pair_forces_avx2_available()) GTEST_SKIP() << "this CPU has no AVX2";
  SmallBed bed = quick_small_bed(1500);
  bed.data.bonds = BondList{};
  bed.data.lists_stale = true;
  expect_same_bytes(std::move(bed), 0, false);
}

TEST(PairKernel, VectorGivesTheScalarBytesWithTwoLawClasses) {
  if (!pair_forces_avx2_available()) GTEST_SKIP() << "this CPU has no AVX2";
  BedSpec spec = small_bed_spec();
  spec.diameter_spread = 0.0;  // one size ...
  spec.expand_steps = 800;
  spec.max_settle_steps = 1500;
  SmallBed bed;
  bed.model = bed_model(spec);
  build_bed(spec, bed.model, bed.data);
  // ... and two frictions, alternating: a table of two law classes, lanes of mixed classes.
  for (std::size_t k = 1; k < bed.data.particles.size(); k += 2) bed.data.particles.friction[k] = 0.3;
  bed.data.lists_stale = true;
  expect_same_bytes(std::move(bed), 2);
}

TEST(PairKernel, VectorGivesTheScalarBytesWithPfcShearDashpots) {
  // PFC's conventions: the shear dashpot on the reduced mass and still acting while sliding.
  if (!pair_forces_avx2_available()) GTEST_SKIP() << "this CPU has no AVX2";
  SmallBed bed = quick_small_bed(1500);
  bed.model.damping.shear_mass_with_rotation = false;
  bed.model.damping.shear_dashpot_while_sliding = true;
  expect_same_bytes(std::move(bed), 0);
}

TEST(PairKernel, VectorGivesTheScalarBytesWithImplicitDashpots) {
  // The kernels then also leave each touching pair's normal, arms and dashpots for the advance.
  if (!pair_forces_avx2_available()) GTEST_SKIP() << "this CPU has no AVX2";
  SmallBed bed = quick_small_bed(1500);
  bed.model.damping.implicit_dashpots = true;
  expect_same_bytes(std::move(bed), 0);
}
