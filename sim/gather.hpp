#pragma once
// The sum of every interaction's result into one particle, each particle reading its own
// rows of the incidence in a fixed order: the same bytes for any thread count.
#include "sim/world.hpp"

namespace soilbin {

namespace gather_detail {

inline void add_rows(const Incidence& inc, const std::vector<PairResult>& results, std::size_t p, Vec3& force,
                     Vec3& torque) {
  for (Index e = inc.offset[p]; e < inc.offset[p + 1]; ++e) {
    const PairResult& r = results[inc.entry[e]];
    force += r.force_on_i.cast<double>();
    torque += r.torque_on_i.cast<double>();
  }
}

// A particle's pairs in list order: those in which it is j, then its own row.
inline void add_pairs(const PairIncidence& inc, const std::vector<PairResult>& results, std::size_t p, Vec3& force,
                      Vec3& torque) {
  for (Index e = inc.as_j_start[p]; e < inc.as_j_start[p + 1]; ++e) {
    const PairResult& r = results[inc.as_j[e]];
    force -= r.force_on_i.cast<double>();
    torque += r.torque_on_j.cast<double>();
  }
  for (Index k = inc.row_start[p]; k < inc.row_start[p + 1]; ++k) {
    const PairResult& r = results[k];
    force += r.force_on_i.cast<double>();
    torque += r.torque_on_i.cast<double>();
  }
}

}  // namespace gather_detail

// How many particles ahead the advance asks for the scattered results of the pairs in which
// a particle is j. (2 to 16 gave the same with lagged dashpots; with implicit ones, whose
// records are read too, 8 and 16 were 3-5 % faster than 4: docs/performance.md.)
constexpr std::ptrdiff_t kGatherAhead = 8;

inline void prefetch_pairs_as_j(const Data& d, std::size_t p) {
  const PairIncidence& inc = d.pair_incidence;
  const bool dashpots = !d.pairs.dashpot.empty();
  for (Index e = inc.as_j_start[p]; e < inc.as_j_start[p + 1]; ++e) {
    __builtin_prefetch(&d.pairs.result[inc.as_j[e]]);
    if (dashpots) __builtin_prefetch(&d.pairs.dashpot[inc.as_j[e]]);
  }
}

// Particle k's force and torque this step: its pairs, walls and tools, and its weight.
inline void gathered_force(const Data& d, const Vec3& gravity, std::size_t k, Vec3& force, Vec3& torque) {
  force.setZero();
  torque.setZero();
  gather_detail::add_pairs(d.pair_incidence, d.pairs.result, k, force, torque);
  gather_detail::add_rows(d.wall_incidence, d.wall_contacts.result, k, force, torque);
  for (const ToolState& tool : d.tools)
    if (!tool.incidence.offset.empty()) gather_detail::add_rows(tool.incidence, tool.result, k, force, torque);
  if (d.particles.inv_mass[k] > 0.0) force += gravity / d.particles.inv_mass[k];
}

}  // namespace soilbin
