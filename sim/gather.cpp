// Sum every interaction's result into its particles, each particle reading its own
// rows of the incidence in a fixed order: the same bytes for any thread count.
#include "sim/parallel.hpp"
#include "sim/world.hpp"

namespace soilbin {

namespace {

inline void add_rows(const Incidence& inc, const std::vector<PairResult>& results, std::size_t p,
                     Vec3& force, Vec3& torque) {
  for (Index e = inc.offset[p]; e < inc.offset[p + 1]; ++e) {
    const PairResult& r = results[inc.entry[e]];
    force += r.force_on_i.cast<double>();
    torque += r.torque_on_i.cast<double>();
  }
}

// A particle's pairs in list order: those in which it is j, then its own row.
inline void add_pairs(const PairIncidence& inc, const std::vector<PairResult>& results, std::size_t p,
                      Vec3& force, Vec3& torque) {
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

}  // namespace

void gather_forces(const Model& model, Data& d) {
  Particles& p = d.particles;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(p.size());
  const Vec3 g = model.gravity;
#pragma omp parallel for schedule(static) if (n > parallel_threshold())
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    add_pairs(d.pair_incidence, d.pairs.result, k, f, t);
    add_rows(d.wall_incidence, d.wall_contacts.result, k, f, t);
    for (const ToolState& tool : d.tools)
      if (!tool.incidence.offset.empty()) add_rows(tool.incidence, tool.result, k, f, t);
    if (p.inv_mass[k] > 0.0) f += g / p.inv_mass[k];
    p.force[k] = f;
    p.torque[k] = t;
  }
}

}  // namespace soilbin
