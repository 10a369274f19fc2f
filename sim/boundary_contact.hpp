#pragma once
// A particle's contact law against a rigid boundary (a wall, a tool): shared by the force
// stages and the implicit dashpots (sim/dashpot_block.cpp), so that both read the same law.
#include <algorithm>

#include "sim/contact_model.hpp"
#include "sim/model.hpp"
#include "sim/particles.hpp"
#include "sim/springs.hpp"

namespace soilbin {

// Particle k against a boundary of stiffness kn, ks and friction mu.
inline LinearContact boundary_contact(const Damping& damping, const Particles& p, std::size_t k, double kn, double ks,
                                      double mu) {
  const double r = p.radius[k];
  return make_linear_contact(
      in_series(p.kn[k], kn), in_series(p.ks[k], ks), std::min(p.friction[k], mu), p.inv_mass[k],
      shear_dashpot_inverse_mass(damping.shear_mass_with_rotation, p.inv_mass[k], r * r * p.inv_inertia[k]),
      damping.viscous, damping.shear_dashpot_while_sliding);
}

}  // namespace soilbin
