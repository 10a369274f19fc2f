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

// A particle's block, summed over its contacts in the few sums it is made of. For one contact
// (n from the particle to the other body, `arm` from the particle's centre to the contact
// point) the contact's velocity relative to the particle is u = -(v + w x arm n) + (the other
// body's part), and its dashpot force on the particle C u, C = cn n n^T + cs (I - n n^T). With
// A = [I, -arm [n]x] (u = -A x + ...) the generalised force (force, torque) is A^T C u, and the
// block A^T C A is [[cs I + (cn - cs) n n^T, -[arm cs n]x], [[arm cs n]x, arm^2 cs (I - n n^T)]].
struct DashpotBlock {
  double move = 0.0, turn = 0.0;            // sum cs, sum arm^2 cs
  double move_nn[6] = {}, turn_nn[6] = {};  // sum (cn - cs) n n^T, sum arm^2 cs n n^T (xx, yy, zz, xy, xz, yz)
  Vec3 coupling = Vec3::Zero();             // sum arm cs n

  void add(const Vec3& n, double arm, double cn, double cs) {
    const double nn[6] = {n.x() * n.x(), n.y() * n.y(), n.z() * n.z(), n.x() * n.y(), n.x() * n.z(), n.y() * n.z()};
    const double a = cn - cs, b = arm * arm * cs;
    for (int c = 0; c < 6; ++c) {
      move_nn[c] += a * nn[c];
      turn_nn[c] += b * nn[c];
    }
    move += cs;
    turn += b;
    coupling += (arm * cs) * n;
  }
  Matrix6 matrix() const;  // rows and columns: velocity 0-2, spin 3-5
};

// The pairs' part of particle k's block, from the records the kernels left (all zero where a
// pair does not touch): the sums of DashpotBlock::add in the same order, two at a time in SSE2
// pairs of doubles held in registers.
inline DashpotBlock pair_dashpots(const PairIncidence& inc, const PairDashpot* records, std::size_t k) {
  using Two = double __attribute__((vector_size(16)));
  Two mn0 = {}, mn1 = {}, mn2 = {}, tn0 = {}, tn1 = {}, tn2 = {}, move_turn = {}, cxy = {}, cz = {};
  const auto add = [&](const PairDashpot& p, bool as_i) {
    const double sign = as_i ? 1.0 : -1.0;
    const double x = sign * p.nx, y = sign * p.ny, z = sign * p.nz;
    const double arm = as_i ? p.arm_i : p.arm_j, cn = p.normal, cs = p.shear;
    const double a = cn - cs, b = arm * arm * cs, arm_cs = arm * cs;
    const Two xy = {x, y}, nn0 = xy * xy, nn1 = Two{z, x} * Two{z, y}, nn2 = xy * Two{z, z};
    const Two aa = {a, a}, bb = {b, b};
    mn0 += aa * nn0;
    mn1 += aa * nn1;
    mn2 += aa * nn2;
    tn0 += bb * nn0;
    tn1 += bb * nn1;
    tn2 += bb * nn2;
    move_turn += Two{cs, b};
    cxy += Two{arm_cs, arm_cs} * xy;
    cz += Two{arm_cs * z, 0.0};
  };
  for (Index e = inc.as_j_start[k]; e < inc.as_j_start[k + 1]; ++e) add(records[inc.as_j[e]], false);
  for (Index q = inc.row_start[k]; q < inc.row_start[k + 1]; ++q) add(records[q], true);
  DashpotBlock D;
  const Two mn[3] = {mn0, mn1, mn2}, tn[3] = {tn0, tn1, tn2};
  for (int c = 0; c < 6; ++c) {
    D.move_nn[c] = mn[c / 2][c % 2];
    D.turn_nn[c] = tn[c / 2][c % 2];
  }
  D.move = move_turn[0];
  D.turn = move_turn[1];
  D.coupling = Vec3(cxy[0], cxy[1], cz[0]);
  return D;
}

// The walls' and tools' part of particle k's block.
void add_boundary_dashpots(const Model& model, const Data& d, std::size_t k, DashpotBlock& D);

// The hold of particle k's touching contacts (pairs, walls, tools) on its own velocity and
// spin this step, after the force stages ran with implicit dashpots: each contact's normal and
// shear dashpot (the shear one as the contact's slip leaves it) through its arm: pair_dashpots,
// then add_boundary_dashpots, as the advance sums them.
DashpotBlock own_dashpots(const Model& model, const Data& d, std::size_t k);

// The velocity and spin increments that solve (M + hold D) dx = dt (force, torque); hold is
// theta dt (Model::Damping::implicit_weight).
void implicit_increment(const DashpotBlock& own, double mass, double inertia, double dt, double hold,
                        const Vec3& force, const Vec3& torque, Vec3& dv, Vec3& dw);

// The same for four particles at once, lane l of every array particle l: the advance solves
// them so, with AVX2 where the CPU has it (sim/dashpot_solve_avx2.cpp), one by one otherwise;
// the same bytes either way, and the same as implicit_increment's.
struct IncrementGroup {
  alignas(32) double move[4], turn[4], move_nn[6][4], turn_nn[6][4], coupling[3][4];
  alignas(32) double mass[4], inertia[4], force[3][4], torque[3][4];
  alignas(32) double dv[3][4], dw[3][4];

  void set(int lane, const DashpotBlock& own, double lane_mass, double lane_inertia, const Vec3& f, const Vec3& t) {
    move[lane] = own.move;
    turn[lane] = own.turn;
    for (int c = 0; c < 6; ++c) {
      move_nn[c][lane] = own.move_nn[c];
      turn_nn[c][lane] = own.turn_nn[c];
    }
    for (int c = 0; c < 3; ++c) {
      coupling[c][lane] = own.coupling[c];
      force[c][lane] = f[c];
      torque[c][lane] = t[c];
    }
    mass[lane] = lane_mass;
    inertia[lane] = lane_inertia;
  }
  DashpotBlock block(int lane) const {
    DashpotBlock own;
    own.move = move[lane];
    own.turn = turn[lane];
    for (int c = 0; c < 6; ++c) {
      own.move_nn[c] = move_nn[c][lane];
      own.turn_nn[c] = turn_nn[c][lane];
    }
    own.coupling = Vec3(coupling[0][lane], coupling[1][lane], coupling[2][lane]);
    return own;
  }
  Vec3 velocity_increment(int lane) const { return {dv[0][lane], dv[1][lane], dv[2][lane]}; }
  Vec3 spin_increment(int lane) const { return {dw[0][lane], dw[1][lane], dw[2][lane]}; }
};
void implicit_increments(IncrementGroup& group, double dt, double hold, bool vector);  // vector: AVX2 if the CPU has it
bool implicit_increments_avx2_available();
void implicit_increments_avx2(IncrementGroup& group, double dt, double hold);

}  // namespace soilbin
