#pragma once
// Reductions whose result does not depend on the number of threads: fixed blocks,
// each summed in index order, then the block sums added in block order.
#include <cstddef>
#include <vector>

namespace soilbin {

// Below this many items a loop runs on one thread: starting a team costs more than it saves,
// and tiny systems (the analytic tests) would suffer most from a busy machine. Tests of
// determinism set it to 0 so that even a small system runs in parallel.
inline std::ptrdiff_t& parallel_threshold() {
  static std::ptrdiff_t items = 4096;
  return items;
}

template <class Term>
double deterministic_sum(std::size_t n, Term term) {
  constexpr std::size_t kBlock = 2048;
  const std::ptrdiff_t blocks = static_cast<std::ptrdiff_t>((n + kBlock - 1) / kBlock);
  std::vector<double> partial(static_cast<std::size_t>(blocks), 0.0);
#pragma omp parallel for schedule(static) if (static_cast<std::ptrdiff_t>(n) > parallel_threshold())
  for (std::ptrdiff_t b = 0; b < blocks; ++b) {
    const std::size_t lo = static_cast<std::size_t>(b) * kBlock;
    const std::size_t hi = lo + kBlock < n ? lo + kBlock : n;
    double s = 0.0;
    for (std::size_t k = lo; k < hi; ++k) s += term(k);
    partial[static_cast<std::size_t>(b)] = s;
  }
  double total = 0.0;
  for (double p : partial) total += p;
  return total;
}

}  // namespace soilbin
