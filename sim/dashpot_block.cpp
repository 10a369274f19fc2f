// The viscous dashpots' hold on a particle's own velocity and spin (sim/dashpot_block.hpp).
#include "sim/dashpot_block.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

#include "sim/boundary_contact.hpp"
#include "sim/gather.hpp"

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
  DashpotBlock D;
  Vec3 force, torque;
  gathered_force(d, model.gravity, k, force, torque,
                 [&](Index q, bool as_i) { add_pair_dashpot(D, d.pairs.dashpot[q], as_i); });
  add_boundary_dashpots(model, d, k, D);
  return D;
}

namespace {

// A symmetric 3x3 matrix as (xx, yy, zz, xy, xz, yz), and its inverse by cofactors.
using Sym3 = std::array<double, 6>;

inline Sym3 inverse(const Sym3& a) {
  const double c00 = a[1] * a[2] - a[5] * a[5], c01 = a[4] * a[5] - a[3] * a[2], c02 = a[3] * a[5] - a[4] * a[1];
  const double inv_det = 1.0 / (a[0] * c00 + a[3] * c01 + a[4] * c02);
  return {c00 * inv_det, (a[0] * a[2] - a[4] * a[4]) * inv_det, (a[0] * a[1] - a[3] * a[3]) * inv_det,
          c01 * inv_det, c02 * inv_det, (a[3] * a[4] - a[0] * a[5]) * inv_det};
}

inline Vec3 times(const Sym3& a, const Vec3& v) {
  return {a[0] * v.x() + a[3] * v.y() + a[4] * v.z(), a[3] * v.x() + a[1] * v.y() + a[5] * v.z(),
          a[4] * v.x() + a[5] * v.y() + a[2] * v.z()};
}

}  // namespace

void implicit_increment(const DashpotBlock& own, double mass, double inertia, double dt, const Vec3& force,
                        const Vec3& torque, Vec3& dv, Vec3& dw) {
  // (M + dt D) by the Schur complement of its translation block, with the block's structure:
  // both diagonal blocks symmetric, the coupling dt [s]x skew (s = the sums' coupling), so
  // that [[T, -dt [s]x], [dt [s]x, R]] (dv, dw) = dt (force, torque).
  Sym3 t, r;
  for (int c = 0; c < 6; ++c) {
    t[c] = dt * own.move_nn[c];
    r[c] = -dt * own.turn_nn[c];
  }
  for (int c = 0; c < 3; ++c) {
    t[c] += mass + dt * own.move;
    r[c] += inertia + dt * own.turn;
  }
  const Sym3 t_inverse = inverse(t);
  const Vec3 s = dt * own.coupling;
  // The top-right block is X = -[s]x; Y = T^-1 X column by column (X e_k = e_k x s).
  const Vec3 y0 = times(t_inverse, Vec3(0.0, -s.z(), s.y()));
  const Vec3 y1 = times(t_inverse, Vec3(s.z(), 0.0, -s.x()));
  const Vec3 y2 = times(t_inverse, Vec3(-s.y(), s.x(), 0.0));
  // The Schur complement R - X^T Y, symmetric.
  const Vec3 z0 = s.cross(y0), z1 = s.cross(y1), z2 = s.cross(y2);  // the columns of X^T Y = [s]x Y
  const Sym3 schur = {r[0] - z0.x(), r[1] - z1.y(), r[2] - z2.z(), r[3] - z1.x(), r[4] - z2.x(), r[5] - z2.y()};
  const Vec3 bt = dt * force, br = dt * torque;
  const Vec3 rhs(br.x() - y0.dot(bt), br.y() - y1.dot(bt), br.z() - y2.dot(bt));  // br - Y^T bt
  dw = times(inverse(schur), rhs);
  dv = times(t_inverse, bt) - (dw.x() * y0 + dw.y() * y1 + dw.z() * y2);
}

}  // namespace soilbin
