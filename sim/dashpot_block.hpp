#pragma once
// The viscous dashpots taken on the new velocity (Model::Damping::implicit_dashpots;
// docs/physics.md, "Implicit dashpots"). Central differences put a dashpot on the lagged
// velocity, which limits the step well below the springs' limit. Here each particle takes
// the dashpots' hold on its own velocity and spin at the new half step and its partners'
// at the old one (block Jacobi): (M + dt D) dx = dt F, with F the forces as computed (the
// dashpots on the lagged velocities) and D the diagonal 6x6 block of the damping matrix.
// The damping alone is then stable at any step: D holds two of the four blocks of every
// contact, so the damping matrix is at most 2 D (docs/physics.md).
#include <Eigen/Core>

#include "sim/world.hpp"

namespace soilbin {

using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// The hold of particle k's touching contacts (pairs, walls, tools) on its own velocity
// (rows 0-2) and spin (rows 3-5) this step, after the forces were computed: each contact's
// normal and shear dashpot (the shear one as the contact's slip leaves it) through its arm.
Matrix6 own_dashpots(const Model& model, const Data& d, std::size_t k);

// The velocity and spin increments that solve (M + dt D) dx = dt (force, torque).
void implicit_increment(const Matrix6& own, double mass, double inertia, double dt, const Vec3& force,
                        const Vec3& torque, Vec3& dv, Vec3& dw);

}  // namespace soilbin
