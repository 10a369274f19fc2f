// The viscous dashpots' hold on a particle's own velocity and spin (sim/dashpot_block.hpp).
#include "sim/dashpot_block.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

#include "sim/boundary_contact.hpp"

namespace soilbin {

namespace {

// The block summed over contacts, in the few sums it is made of. For one contact (n from the
// particle to the other body, `arm` from the particle's centre to the contact point) the
// contact's velocity relative to the particle is u = -(v + w x arm n) + (the other body's
// part), and its dashpot force on the particle C u, C = cn n n^T + cs (I - n n^T). With
// A = [I, -arm [n]x] (u = -A x + ...) the generalised force (force, torque) is A^T C u, and
// the block A^T C A is [[cs I + (cn - cs) n n^T, -[arm cs n]x], [[arm cs n]x, arm^2 cs (I - n n^T)]].
struct DashpotSums {
  double move = 0.0, turn = 0.0;  // sum cs, sum arm^2 cs
  double move_nn[6] = {}, turn_nn[6] = {};  // sum (cn - cs) n n^T, sum arm^2 cs n n^T (xx, yy, zz, xy, xz, yz)
  Vec3 coupling = Vec3::Zero();   // sum arm cs n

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

  Matrix6 block() const {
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
};

// The shear dashpot a wall or tool contact has this step: none while it slides (its stored
// spring sits on the Coulomb limit) unless the model keeps it then. (The pair kernels say so
// for pairs: PairDashpot.)
double shear_dashpot_now(const LinearContact& law, const Vec3& shear, double normal_spring) {
  const double limit = law.friction * normal_spring;
  // (Without friction every contact that moves sideways slides, its stored spring zero.)
  const bool sliding = limit <= 0.0 || shear.squaredNorm() >= limit * limit * (1.0 - 1e-12);
  return sliding ? law.sliding_damping : law.shear_damping;
}

// A pair q in which particle k takes part (`as_i`: k is its i), as the kernel left it.
inline void add_pair(DashpotSums& D, const PairList& pairs, Index q, bool as_i) {
  if (!(pairs.normal_force[q] > 0.0)) return;  // apart, or bonded only: no dashpot
  const PairDashpot& p = pairs.dashpot[q];
  const double sign = as_i ? 1.0 : -1.0;
  D.add(Vec3(sign * p.nx, sign * p.ny, sign * p.nz), as_i ? p.arm_i : p.arm_j, p.normal, p.shear);
}

}  // namespace

Matrix6 own_dashpots(const Model& model, const Data& d, std::size_t k) {
  DashpotSums D;
  const PairIncidence& inc = d.pair_incidence;
  if (d.pairs.dashpot.size() != d.pairs.size())
    throw std::logic_error("own_dashpots: the pair forces ran without implicit dashpots");
  for (Index e = inc.as_j_start[k]; e < inc.as_j_start[k + 1]; ++e) add_pair(D, d.pairs, inc.as_j[e], false);
  for (Index q = inc.row_start[k]; q < inc.row_start[k + 1]; ++q) add_pair(D, d.pairs, q, true);

  const Particles& p = d.particles;
  const double r = p.radius[k];
  const WallContactList& wc = d.wall_contacts;
  for (Index e = d.wall_incidence.offset[k]; e < d.wall_incidence.offset[k + 1]; ++e) {
    const Wall& wall = model.walls[wc.wall[e]];
    const double overlap = r - wall.distance(p.position[k]);
    if (!wall.enabled || overlap <= 0.0) continue;
    const LinearContact law = boundary_contact(model.damping, p, k, wall.kn, wall.ks, wall.friction);
    D.add(-wall.normal, r - 0.5 * overlap, law.normal_damping,
                shear_dashpot_now(law, wc.shear[e], wc.normal_force[e]));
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
  return D.block();
}

void implicit_increment(const Matrix6& own, double mass, double inertia, double dt, const Vec3& force,
                        const Vec3& torque, Vec3& dv, Vec3& dw) {
  // By the Schur complement of the translation block: two 3x3 inverses by cofactors, whose
  // work overlaps, where a 6x6 Cholesky chains six square roots and divisions (it took a
  // quarter of the step).
  const Eigen::Matrix3d move = dt * own.topLeftCorner<3, 3>() + mass * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d turn = dt * own.bottomRightCorner<3, 3>() + inertia * Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d coupling = dt * own.topRightCorner<3, 3>();
  const Eigen::Matrix3d move_inverse = move.inverse();
  const Eigen::Matrix3d carried = move_inverse * coupling;  // move^-1 coupling
  const Eigen::Matrix3d schur = turn - coupling.transpose() * carried;
  const Vec3 bt = dt * force, br = dt * torque;
  dw = schur.inverse() * (br - carried.transpose() * bt);
  dv = move_inverse * bt - carried * dw;
}

}  // namespace soilbin
