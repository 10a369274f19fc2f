#include "sim/timestep.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace soilbin {

double stable_time_step_limit(const Model& model, Data& d) {
  update_neighbors(model, d);
  const Particles& p = d.particles;
  const std::size_t n = p.size();
  std::vector<double> k_sum(n, 0.0);
  std::vector<int> touching(n, 0);
  for (std::size_t k = 0; k < d.pairs.size(); ++k) {
    const Index i = d.pairs.i[k], j = d.pairs.j[k];
    const double reach = p.radius[i] + p.radius[j];
    if ((p.position[j] - p.position[i]).squaredNorm() >= reach * reach) continue;
    const double kc = std::max(in_series(p.kn[i], p.kn[j]), in_series(p.ks[i], p.ks[j]));
    k_sum[i] += kc; k_sum[j] += kc;
    ++touching[i]; ++touching[j];
  }
  for (std::size_t k = 0; k < d.wall_contacts.size(); ++k) {
    const Index i = d.wall_contacts.particle[k];
    const Wall& w = model.walls[d.wall_contacts.wall[k]];
    if (w.distance(p.position[i]) >= p.radius[i]) continue;
    k_sum[i] += std::max(in_series(p.kn[i], w.kn), in_series(p.ks[i], w.ks));
    ++touching[i];
  }
  constexpr double kPi = 3.14159265358979323846;
  for (std::size_t b = 0; b < d.bonds.size(); ++b) {
    if (!d.bonds.intact[b]) continue;
    const Index i = d.bonds.i[b], j = d.bonds.j[b];
    const double r = model.bond.radius_multiplier * std::min(p.radius[i], p.radius[j]);
    const double kb = std::max(model.bond.kn, model.bond.ks) * kPi * r * r;
    k_sum[i] += kb; k_sum[j] += kb;
  }
  double limit = 1e300;
  for (std::size_t i = 0; i < n; ++i) {
    if (p.inv_mass[i] <= 0.0) continue;
    const int missing = std::max(0, 6 - touching[i]);
    const double k = k_sum[i] + missing * std::max(in_series(p.kn[i], p.kn[i]), in_series(p.ks[i], p.ks[i]));
    if (k > 0.0) limit = std::min(limit, std::sqrt(1.0 / (p.inv_mass[i] * k)));
  }
  return limit;
}

double choose_time_step(Model& model, Data& d, double factor, double requested) {
  const double limit = stable_time_step_limit(model, d);
  if (requested > 0.0) {
    if (requested > limit) {
      std::ostringstream msg;
      msg << "time step " << requested << " s is above the stability limit " << limit
          << " s (min sqrt(m/k) over the particles); use at most " << limit
          << " or leave dt unset to get " << factor << " x limit";
      throw std::invalid_argument(msg.str());
    }
    model.dt = requested;
  } else {
    if (!(factor > 0.0 && factor <= 1.0))
      throw std::invalid_argument("time step factor must be in (0, 1], got " + std::to_string(factor));
    model.dt = factor * limit;
  }
  return model.dt;
}

}  // namespace soilbin
