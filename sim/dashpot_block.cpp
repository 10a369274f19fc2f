// The viscous dashpots' hold on a particle's own velocity and spin (sim/dashpot_block.hpp).
#include "sim/dashpot_block.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/boundary_contact.hpp"

namespace soilbin {

namespace {

// The shear dashpot a wall or tool contact has this step: none while it slides (its stored
// spring sits on the Coulomb limit) unless the model keeps it then. (The pair kernels say so
// for pairs: PairDashpot.)
double shear_dashpot_now(const LinearContact& law, const Vec3& shear, double normal_spring) {
  const double limit = law.friction * normal_spring;
  // (Without friction every contact that moves sideways slides, its stored spring zero.)
  const bool sliding = limit <= 0.0 || shear.squaredNorm() >= limit * limit * (1.0 - 1e-12);
  return sliding ? law.sliding_damping : law.shear_damping;
}

}  // namespace

Matrix6 DashpotBlock::matrix() const {
  Matrix6 D;
  auto symmetric = [](double iso, const double* m, double sign) {
    Eigen::Matrix3d out;
    out << iso + sign * m[0], sign * m[3], sign * m[4], sign * m[3], iso + sign * m[1], sign * m[5], sign * m[4],
        sign * m[5], iso + sign * m[2];
    return out;
  };
  const Vec3& s = coupling;
  Eigen::Matrix3d cross_s;
  cross_s << 0.0, -s.z(), s.y(), s.z(), 0.0, -s.x(), -s.y(), s.x(), 0.0;
  D.topLeftCorner<3, 3>() = symmetric(move, move_nn, 1.0);
  D.topRightCorner<3, 3>() = -cross_s;
  D.bottomLeftCorner<3, 3>() = cross_s;
  D.bottomRightCorner<3, 3>() = symmetric(turn, turn_nn, -1.0);
  return D;
}

void add_boundary_dashpots(const Model& model, const Data& d, std::size_t k, DashpotBlock& D) {
  const Particles& p = d.particles;
  const double r = p.radius[k];
  const WallContactList& wc = d.wall_contacts;
  for (Index e = d.wall_incidence.offset[k]; e < d.wall_incidence.offset[k + 1]; ++e) {
    const Wall& wall = model.walls[wc.wall[e]];
    const double overlap = r - wall.distance(p.position[k]);
    if (!wall.enabled || overlap <= 0.0) continue;
    const LinearContact law = boundary_contact(model.damping, p, k, wall.kn, wall.ks, wall.friction);
    D.add(-wall.normal, r - 0.5 * overlap, law.normal_damping, shear_dashpot_now(law, wc.shear[e], wc.normal_force[e]));
  }
  for (std::size_t t = 0; t < d.tools.size() && t < model.tools.size(); ++t) {
    const ToolState& tool = d.tools[t];
    if (tool.incidence.offset.empty()) continue;
    for (Index e = tool.incidence.offset[k]; e < tool.incidence.offset[k + 1]; ++e) {
      const Vec3 to_point = tool.point[e] - p.position[k];
      const double distance = to_point.norm();
      if (!(distance > 0.0)) continue;
      const ToolModel& tm = model.tools[t];
      const LinearContact law = boundary_contact(model.damping, p, k, tm.kn, tm.ks, tm.friction);
      D.add(to_point / distance, r - 0.5 * (r - distance), law.normal_damping,
            shear_dashpot_now(law, tool.shear[e], tool.normal_force[e]));
    }
  }
}

DashpotBlock own_dashpots(const Model& model, const Data& d, std::size_t k) {
  if (d.pairs.dashpot.size() != d.pairs.size())
    throw std::logic_error("own_dashpots: the pair forces ran without implicit dashpots");
  DashpotBlock D = pair_dashpots(d.pair_incidence, d.pairs.dashpot.data(), k);
  add_boundary_dashpots(model, d, k, D);
  return D;
}

#define SOILBIN_SOLVE_NAMESPACE scalar_solve
#include "sim/dashpot_solve.inc"
#undef SOILBIN_SOLVE_NAMESPACE

namespace {

scalar_solve::BlockLanes<double> block_lanes(const DashpotBlock& own) {
  scalar_solve::BlockLanes<double> b;
  b.move = own.move;
  b.turn = own.turn;
  for (int c = 0; c < 6; ++c) {
    b.move_nn[c] = own.move_nn[c];
    b.turn_nn[c] = own.turn_nn[c];
  }
  for (int c = 0; c < 3; ++c) b.coupling[c] = own.coupling[c];
  return b;
}

}  // namespace

void implicit_increment(const DashpotBlock& own, double mass, double inertia, double dt, double hold,
                        const Vec3& force, const Vec3& torque, Vec3& dv, Vec3& dw) {
  scalar_solve::Vec3Lanes<double> v, w;
  scalar_solve::implicit_increment(block_lanes(own), mass, inertia, dt, hold, {force.x(), force.y(), force.z()},
                                   {torque.x(), torque.y(), torque.z()}, 0.0, 1.0, v, w);
  dv = Vec3(v.x, v.y, v.z);
  dw = Vec3(w.x, w.y, w.z);
}

void implicit_increments(IncrementGroup& g, double dt, double hold, bool vector) {
  if (vector && implicit_increments_avx2_available()) return implicit_increments_avx2(g, dt, hold);
  for (int l = 0; l < 4; ++l) {
    Vec3 dv, dw;
    implicit_increment(g.block(l), g.mass[l], g.inertia[l], dt, hold, Vec3(g.force[0][l], g.force[1][l], g.force[2][l]),
                       Vec3(g.torque[0][l], g.torque[1][l], g.torque[2][l]), dv, dw);
    for (int c = 0; c < 3; ++c) {
      g.dv[c][l] = dv[c];
      g.dw[c][l] = dw[c];
    }
  }
}

}  // namespace soilbin
