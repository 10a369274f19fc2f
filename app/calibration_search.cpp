// The calibration's arithmetic: the root search between two sweep values, the choice of the
// value, and the statistics of a tool's passes over the replicate seeds.
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "app/study.hpp"

namespace soilbin {

ReplicatedPass replicated(const std::vector<std::int64_t>& seeds, const std::vector<PassResult>& passes) {
  ReplicatedPass r;
  r.seeds = seeds;
  r.passes = passes;
  std::vector<double> draft, vertical, lateral, bonds;
  for (const PassResult& p : passes) {
    draft.push_back(p.draft_mean);
    vertical.push_back(p.vertical_mean);
    lateral.push_back(p.lateral_mean);
    bonds.push_back(static_cast<double>(p.bonds_broken));
  }
  r.draft = replicate_stats(draft);
  r.vertical = replicate_stats(vertical);
  r.lateral = replicate_stats(lateral);
  r.bonds_broken = replicate_stats(bonds);
  return r;
}

std::vector<std::array<double, 2>> illinois_search(const std::function<double(double)>& f, double a, double fa,
                                                   double b, double fb, int steps, double tolerance) {
  std::vector<std::array<double, 2>> evaluated;
  if (std::min(std::abs(fa), std::abs(fb)) <= tolerance) return evaluated;
  for (int k = 0; k < steps; ++k) {
    const double v = fa == fb ? 0.5 * (a + b) : (a * fb - b * fa) / (fb - fa);
    const double fv = f(v);
    evaluated.push_back({v, fv});
    if (fv * fb < 0) {
      a = b;
      fa = fb;
    } else {
      fa *= 0.5;  // Illinois: the end kept twice has its weight halved, so it cannot stall
    }
    b = v;
    fb = fv;
    if (std::abs(fv) <= tolerance) break;
  }
  return evaluated;
}

double relative_error(double simulated, double measured) { return std::abs(simulated - measured) / measured; }

double chosen_value(const std::vector<CalibrationRow>& rows) {
  const auto best = std::min_element(rows.begin(), rows.end(), [](const CalibrationRow& a, const CalibrationRow& b) {
    return a.relative_error < b.relative_error;
  });
  if (best == rows.end()) throw std::runtime_error("calibration has no rows");
  return best->value;
}

}  // namespace soilbin
