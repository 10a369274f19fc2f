#pragma once
// The linear contact law (PFC "linear" with full dashpots), shared by particle pairs,
// walls and tools so that each kind of contact obeys exactly the same physics.
#include <cmath>

#include "sim/vec.hpp"

namespace soilbin {

struct LinearContact {
  double kn, ks;    // contact stiffnesses (already in series)
  double friction;  // Coulomb coefficient
  double mass;        // reduced mass of the pair (a wall: the particle's mass): normal dashpot
  double shear_mass;  // effective mass of the tangential mode, rotation included: shear dashpot
  double beta;      // critical damping ratio of both dashpots
};

// n points from i to the other body, overlap > 0, v_rel is the other body's velocity
// relative to i at the contact point. Updates the shear history `shear` (force on i)
// and returns the total force on i. `normal_spring` receives kn * overlap.
inline Vec3 linear_contact_force(const LinearContact& c, const Vec3& n, double overlap,
                                 const Vec3& v_rel, double dt, Vec3& shear, double& normal_spring) {
  const double vn = v_rel.dot(n);
  const Vec3 vt = v_rel - vn * n;
  Vec3 fs = rotate_into_plane(shear, n) + (c.ks * dt) * vt;
  const double fn = c.kn * overlap;
  const double fs_max = c.friction * fn;
  const double fs2 = fs.squaredNorm();
  Vec3 shear_dashpot = Vec3::Zero();
  if (fs2 > fs_max * fs_max) {
    // Sliding: the spring sits on the Coulomb limit and the shear dashpot is inactive.
    fs *= fs_max / std::sqrt(fs2);
  } else if (c.beta > 0.0) {
    shear_dashpot = (2.0 * c.beta * std::sqrt(c.shear_mass * c.ks)) * vt;
  }
  shear = fs;
  normal_spring = fn;
  // Full normal dashpot: the total normal force may turn tensile at the end of an impact,
  // which is what gives the analytic restitution exp(-pi b / sqrt(1 - b^2)).
  const double normal_dashpot = c.beta > 0.0 ? 2.0 * c.beta * std::sqrt(c.mass * c.kn) * vn : 0.0;
  return (normal_dashpot - fn) * n + fs + shear_dashpot;
}

}  // namespace soilbin
