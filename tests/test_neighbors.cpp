// The Verlet list with partial builds: after a build that searched only about the particles
// that moved, the list must still hold every pair whose reference positions are within
// reach (checked by brute force), and the motion must be the same as with full builds.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>

#include "core/parallel.hpp"
#include "tests/small_bed.hpp"

using namespace soilbin;
using namespace soilbin::testing;

namespace {

using Bed = SmallBed;

Bed settled_bed() { return quick_small_bed(1500); }

// A few particles near the top are driven through the bed like a tool's point: the rest
// stays nearly at rest, which is the case partial builds are for. Returns their ids (which
// survive reordering).
std::vector<Index> driven_particles(const Data& d) {
  std::vector<std::pair<double, Index>> by_height;
  for (std::size_t k = 0; k < d.particles.size(); ++k)
    by_height.emplace_back(-d.particles.position[k].z() - 0.1 * d.particles.position[k].x(), static_cast<Index>(k));
  std::sort(by_height.begin(), by_height.end());
  const std::vector<Index>& id = d.particles.id;
  return {id[by_height[0].second], id[by_height[1].second], id[by_height[2].second]};
}

void drive(Data& d, const std::vector<Index>& ids) {
  for (std::size_t k = 0; k < d.particles.size(); ++k)
    for (Index id : ids)
      if (d.particles.id[k] == id) d.particles.set_velocity(static_cast<Index>(k), Vec3(0.6, 0.0, -0.2));
}

bool listed(const PairList& pl, Index i, Index j) {
  for (std::size_t k = 0; k < pl.size(); ++k)
    if (pl.i[k] == i && pl.j[k] == j) return true;
  return false;
}

}  // namespace

TEST(Neighbors, PartialBuildsKeepEveryPairWithinReach) {
  Bed b = settled_bed();
  b.model.reorder_every_steps = 0;
  const std::vector<Index> ids = driven_particles(b.data);
  Data& d = b.data;
  const std::uint64_t partial_before = d.partial_list_builds;
  std::size_t checks = 0;
  for (int s = 0; s < 500; ++s) {
    drive(d, ids);
    step(b.model, d);
    if (s % 5) continue;
    update_neighbors(b.model, d);  // the lists as the next step will use them
    const Particles& p = d.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        // The invariant on references, and what physics needs: every touching pair listed.
        const double reach = d.radius_at_build[i] + d.radius_at_build[j] + b.model.neighbor_skin;
        const bool near_at_reference = (d.position_at_build[i] - d.position_at_build[j]).norm() < reach;
        const bool touching = (p.position[i] - p.position[j]).norm() < p.radius[i] + p.radius[j];
        if (near_at_reference || touching) {
          ASSERT_TRUE(listed(d.pairs, static_cast<Index>(i), static_cast<Index>(j)))
              << "pair " << i << ", " << j << " missing at step " << s;
          ++checks;
        }
      }
    for (std::size_t k = 1; k < d.pairs.size(); ++k)
      ASSERT_TRUE(d.pairs.i[k - 1] < d.pairs.i[k] || (d.pairs.i[k - 1] == d.pairs.i[k] && d.pairs.j[k - 1] < d.pairs.j[k]));
  }
  EXPECT_GT(checks, 1000u);
  EXPECT_GT(d.partial_list_builds - partial_before, 5u) << "the partial path was not exercised";
}

TEST(Neighbors, PartialBuildsAndTheSkinLeaveTheMotionTheSame) {
  // Lists from partial and full builds, or with another skin, differ only by pairs that are
  // apart, whose results are zero; the reorders come at the same steps whatever the builds.
  // So the bytes must be the same.
  const std::ptrdiff_t threshold = parallel_threshold();
  parallel_threshold() = 0;  // the parallel paths too
  Bed full = settled_bed(), partial = full, wide = full;
  full.model.reorder_every_steps = partial.model.reorder_every_steps = wide.model.reorder_every_steps = 100;
  full.model.partial_rebuilds = false;
  partial.model.partial_rebuilds = wide.model.partial_rebuilds = true;
  wide.model.neighbor_skin *= 2.5;
  wide.data.lists_stale = true;
  const std::vector<Index> ids = driven_particles(full.data);
  const std::vector<Index> order_before = full.data.particles.id;
  const std::uint64_t partial_before = partial.data.partial_list_builds, full_before = full.data.partial_list_builds;
  const std::uint64_t builds_before = partial.data.list_builds, wide_before = wide.data.list_builds;
  for (int s = 0; s < 600; ++s) {
    for (Bed* b : {&full, &partial, &wide}) {
      drive(b->data, ids);
      step(b->model, b->data);
    }
  }
  parallel_threshold() = threshold;
  EXPECT_EQ(full.data.partial_list_builds, full_before);
  EXPECT_GT(partial.data.partial_list_builds - partial_before, 5u);
  EXPECT_LT(wide.data.list_builds - wide_before, partial.data.list_builds - builds_before)
      << "the wider skin should need fewer builds";
  EXPECT_FALSE(same_bytes(order_before, full.data.particles.id)) << "no reorder moved a particle";
  for (const Bed* b : {&partial, &wide}) {
    EXPECT_TRUE(same_bytes(full.data.particles.id, b->data.particles.id)) << "reordered differently";
    EXPECT_TRUE(same_bytes(full.data.particles.position, b->data.particles.position));
    EXPECT_TRUE(same_bytes(full.data.particles.spin, b->data.particles.spin));
    EXPECT_EQ(full.data.bonds.broken_total, b->data.bonds.broken_total);
  }
}
