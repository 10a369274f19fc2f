// The pair incidence against a brute-force reading of the list: every particle's pairs, in
// the order the gather sums them (increasing pair index), whatever the thread count.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/parallel.hpp"
#include "sim/contact_list.hpp"

using namespace soilbin;

namespace {

// A list sorted by (i, j), i < j, with some particles in no pair at all (first, last, middle).
void random_sorted_pairs(std::size_t particles, std::size_t per_particle, unsigned seed, std::vector<Index>& i,
                         std::vector<Index>& j) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> reach(1, 40);
  i.clear();
  j.clear();
  for (std::size_t a = 1; a + 1 < particles; ++a) {
    if (a % 97 == 0) continue;  // a particle with no row of its own
    std::vector<Index> partners;
    for (std::size_t t = 0; t < per_particle; ++t) {
      const std::size_t b = a + reach(rng);
      if (b < particles - 1) partners.push_back(static_cast<Index>(b));
    }
    std::sort(partners.begin(), partners.end());
    partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
    for (Index b : partners) {
      i.push_back(static_cast<Index>(a));
      j.push_back(b);
    }
  }
}

// What the gather visits for particle p: as_j entries, then its row.
std::vector<Index> visited(const PairIncidence& inc, std::size_t p) {
  std::vector<Index> out;
  for (Index e = inc.as_j_start[p]; e < inc.as_j_start[p + 1]; ++e) out.push_back(inc.as_j[e]);
  for (Index k = inc.row_start[p]; k < inc.row_start[p + 1]; ++k) out.push_back(k);
  return out;
}

}  // namespace

TEST(PairIncidence, EveryParticleSeesItsPairsInListOrder) {
  const std::size_t n = 3000;
  std::vector<Index> i, j;
  random_sorted_pairs(n, 5, 7, i, j);
  ASSERT_GT(i.size(), 8000u);
  const std::ptrdiff_t threshold = parallel_threshold();
  parallel_threshold() = 0;  // run the parallel code even on this small list
  const int threads = omp_get_max_threads();
  PairIncidence one, two;
  omp_set_num_threads(1);
  one.build(n, i, j);
  omp_set_num_threads(2);
  two.build(n, i, j);
  omp_set_num_threads(threads);
  parallel_threshold() = threshold;

  std::vector<std::vector<Index>> expected(n);
  for (std::size_t k = 0; k < i.size(); ++k) {
    expected[i[k]].push_back(static_cast<Index>(k));
    expected[j[k]].push_back(static_cast<Index>(k));
  }
  for (auto& row : expected) std::sort(row.begin(), row.end());
  for (std::size_t p = 0; p < n; ++p) {
    ASSERT_EQ(visited(one, p), expected[p]) << "particle " << p << ", one thread";
    ASSERT_EQ(visited(two, p), expected[p]) << "particle " << p << ", two threads";
    for (Index k = one.row_start[p]; k < one.row_start[p + 1]; ++k) ASSERT_EQ(i[k], p);
    for (Index e = one.as_j_start[p]; e < one.as_j_start[p + 1]; ++e) ASSERT_EQ(j[one.as_j[e]], p);
  }
  EXPECT_EQ(one.row_start, two.row_start);
  EXPECT_EQ(one.as_j, two.as_j);
}

TEST(PairIncidence, EmptyListAndUnsortedList) {
  PairIncidence inc;
  inc.build(5, {}, {});
  EXPECT_EQ(inc.row_start, std::vector<Index>(6, 0));
  EXPECT_EQ(inc.as_j_start, std::vector<Index>(6, 0));
  std::vector<Index> starts;
  EXPECT_THROW(row_starts({0, 2, 1}, 4, starts), std::logic_error);  // not sorted by i
  EXPECT_THROW(row_starts({0, 1, 4}, 4, starts), std::logic_error);  // names particle 4 of 4
  row_starts({1, 1, 3}, 5, starts);
  EXPECT_EQ(starts, (std::vector<Index>{0, 0, 2, 2, 3, 3}));
}
