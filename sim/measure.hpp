#pragma once
// Measurements of a state: energies, equilibrium, packing.
#include "sim/world.hpp"

namespace soilbin {

double kinetic_energy(const Data& data);                  // translational + rotational, J
double gravity_energy(const Model& model, const Data& data);  // -m g . x summed, J
double elastic_energy(const Model& model, const Data& data);  // normal springs of contacts and walls, J
// PFC's "average ratio": mean |unbalanced force| over free particles divided by the mean
// contact force over touching contacts (pairs and walls). Uses the last step's forces.
double solve_ratio(const Data& data);
std::size_t touching_pairs(const Data& data);
std::size_t touching_wall_contacts(const Data& data);
// Mean number of contacts per particle, counting particle-particle and wall contacts.
double coordination_number(const Model& model, const Data& data);
std::size_t intact_bonds(const Data& data);
double total_mass(const Data& data);
double solid_volume(const Data& data);
double top_of_bed(const Data& data);  // highest z + r

}  // namespace soilbin
