// The same seed gives the same bytes whatever the thread count: pair results are
// written to their own slots and summed per particle in a fixed order.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "core/parallel.hpp"
#include "tests/small_bed.hpp"

using namespace soilbin;
using namespace soilbin::testing;

namespace {

Data build_and_run(int threads) {
  omp_set_num_threads(threads);
  BedSpec spec = small_bed_spec();
  spec.expand_steps = 800;
  spec.max_settle_steps = 1500;
  Model model = bed_model(spec);
  Data d;
  build_bed(spec, model, d);
  // Shake it: give the bed a push so that contacts slide and bonds load.
  for (std::size_t k = 0; k < d.particles.size(); ++k)
    if (d.particles.position[k].x() < 0.05) d.particles.set_velocity(static_cast<Index>(k), Vec3(0.3, 0, 0.1));
  run_steps(model, d, 600);
  return d;
}

}  // namespace

TEST(Determinism, OneAndTwoThreadsGiveIdenticalBytes) {
  const int before = omp_get_max_threads();
  // Small as it is, this bed must run through the parallel loops.
  const std::ptrdiff_t threshold = parallel_threshold();
  parallel_threshold() = 0;
  const Data one = build_and_run(1);
  const Data two = build_and_run(2);
  omp_set_num_threads(before);
  parallel_threshold() = threshold;
  EXPECT_GT(one.bonds.size(), 0u);
  EXPECT_EQ(differing_arrays(one, two), std::vector<std::string>{}) << "every array of the state, by its list";
  EXPECT_EQ(one.bonds.broken_total, two.bonds.broken_total);
}
