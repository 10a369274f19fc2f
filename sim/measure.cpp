#include "sim/measure.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/parallel.hpp"
#include "sim/springs.hpp"

namespace soilbin {

namespace {
}

double kinetic_energy(const Data& d) {
  const Particles& p = d.particles;
  return deterministic_sum(p.size(), [&](std::size_t k) {
    if (p.inv_mass[k] <= 0.0) return 0.0;
    return 0.5 * p.velocity[k].squaredNorm() / p.inv_mass[k] + 0.5 * p.spin[k].squaredNorm() / p.inv_inertia[k];
  });
}

double gravity_energy(const Model& model, const Data& d) {
  const Particles& p = d.particles;
  return deterministic_sum(p.size(), [&](std::size_t k) {
    if (p.inv_mass[k] <= 0.0) return 0.0;
    return -model.gravity.dot(p.position[k]) / p.inv_mass[k];
  });
}

double elastic_energy(const Model& model, const Data& d) {
  const Particles& p = d.particles;
  const double pairs = deterministic_sum(d.pairs.size(), [&](std::size_t k) {
    const Index i = d.pairs.i[k], j = d.pairs.j[k];
    const double overlap = p.radius[i] + p.radius[j] - (p.position[j] - p.position[i]).norm();
    return overlap > 0.0 ? 0.5 * in_series(p.kn[i], p.kn[j]) * overlap * overlap : 0.0;
  });
  const double walls = deterministic_sum(d.wall_contacts.size(), [&](std::size_t k) {
    const Index i = d.wall_contacts.particle[k];
    const Wall& w = model.walls[d.wall_contacts.wall[k]];
    const double overlap = p.radius[i] - w.distance(p.position[i]);
    return w.enabled && overlap > 0.0 ? 0.5 * in_series(p.kn[i], w.kn) * overlap * overlap : 0.0;
  });
  return pairs + walls;
}

double solve_ratio(const Data& d) {
  const Particles& p = d.particles;
  std::size_t free_count = 0;
  for (std::size_t k = 0; k < p.size(); ++k) free_count += p.inv_mass[k] > 0.0;
  const double unbalanced = deterministic_sum(p.size(), [&](std::size_t k) {
    return p.inv_mass[k] > 0.0 ? p.force[k].norm() : 0.0;
  });
  // Contact force magnitude: the normal spring and the shear spring (bonds not included).
  const double pair_force = deterministic_sum(d.pairs.size(), [&](std::size_t k) {
    const double fn = d.pairs.normal_force[k];
    return fn > 0.0 ? std::sqrt(fn * fn + d.pairs.shear[k].squaredNorm()) : 0.0;
  });
  const double wall_force = deterministic_sum(d.wall_contacts.size(), [&](std::size_t k) {
    const double fn = d.wall_contacts.normal_force[k];
    return fn > 0.0 ? std::sqrt(fn * fn + d.wall_contacts.shear[k].squaredNorm()) : 0.0;
  });
  const std::size_t contacts = touching_pairs(d) + touching_wall_contacts(d);
  if (contacts == 0 || free_count == 0) return 1.0;
  const double mean_contact = (pair_force + wall_force) / static_cast<double>(contacts);
  return mean_contact > 0.0 ? (unbalanced / static_cast<double>(free_count)) / mean_contact : 1.0;
}

std::size_t touching_pairs(const Data& d) {
  return static_cast<std::size_t>(std::count_if(d.pairs.normal_force.begin(), d.pairs.normal_force.end(),
                                                [](double f) { return f > 0.0; }));
}

std::size_t touching_wall_contacts(const Data& d) {
  return static_cast<std::size_t>(std::count_if(d.wall_contacts.normal_force.begin(),
                                                d.wall_contacts.normal_force.end(), [](double f) { return f > 0.0; }));
}

double coordination_number(const Model& model, const Data& d) {
  const Particles& p = d.particles;
  if (p.size() == 0) return 0.0;
  // From the geometry, so that it is right even just after the lists were rebuilt.
  const double pairs = deterministic_sum(d.pairs.size(), [&](std::size_t k) {
    const Index i = d.pairs.i[k], j = d.pairs.j[k];
    const double reach = p.radius[i] + p.radius[j];
    return (p.position[j] - p.position[i]).squaredNorm() < reach * reach ? 2.0 : 0.0;
  });
  const double walls = deterministic_sum(d.wall_contacts.size(), [&](std::size_t k) {
    const Index i = d.wall_contacts.particle[k];
    const Wall& w = model.walls[d.wall_contacts.wall[k]];
    return w.enabled && w.distance(p.position[i]) < p.radius[i] ? 1.0 : 0.0;
  });
  return (pairs + walls) / static_cast<double>(p.size());
}

std::size_t intact_bonds(const Data& d) {
  return static_cast<std::size_t>(std::count(d.bonds.intact.begin(), d.bonds.intact.end(), 1));
}

double total_mass(const Data& d) {
  const Particles& p = d.particles;
  return deterministic_sum(p.size(), [&](std::size_t k) { return p.inv_mass[k] > 0.0 ? 1.0 / p.inv_mass[k] : 0.0; });
}

double solid_volume(const Data& d) {
  const Particles& p = d.particles;
  return deterministic_sum(p.size(), [&](std::size_t k) {
    const double r = p.radius[k];
    return sphere_volume(r);
  });
}

double top_of_bed(const Data& d) {
  double top = -1e300;
  for (std::size_t k = 0; k < d.particles.size(); ++k)
    top = std::max(top, d.particles.position[k].z() + d.particles.radius[k]);
  return top;
}

}  // namespace soilbin
