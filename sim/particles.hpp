#pragma once
// Per-particle state, laid out as arrays (one array per quantity) for the hot loops.
#include <vector>

#include "core/constants.hpp"
#include "core/vec.hpp"
#include "sim/state_arrays.hpp"

namespace soilbin {

struct Particles {
  // state
  std::vector<Vec3> position;      // m, at time t
  // Central difference (PFC's convention): velocities live at half steps and the force
  // laws (dashpots, local damping) read them there. A predictor to t was tried and
  // dropped: it doubles the damping felt by the period-two mode and makes the paper's
  // damping (local 0.7 with viscous 0.5) unstable at the default step.
  std::vector<Vec3> velocity;      // m/s, at t - dt/2; prescribed for kinematic particles
  std::vector<Vec3> spin;          // rad/s, at t - dt/2
  std::vector<Vec3> start;         // position at the start of the run (displacement field)
  // per-step results
  std::vector<Vec3> force;         // N, unbalanced force (before local damping)
  std::vector<Vec3> torque;        // N m
  // properties (fixed during a run but per particle, so they move with reordering)
  std::vector<double> radius;
  std::vector<double> inv_mass;    // 0 for a particle with prescribed motion
  std::vector<double> inv_inertia;
  std::vector<double> kn, ks, friction;
  std::vector<Index> id;           // original identity, stable across reordering

  std::size_t size() const { return position.size(); }

  // Every per-particle array, once (sim/state_arrays.hpp); the order is the checkpoint's.
  template <class Self, class Visit>
  static void each_array(Self& p, Visit&& visit) {
    const Vec3 zero = Vec3::Zero();
    visit("position", p.position, zero, Role::kState);
    visit("velocity", p.velocity, zero, Role::kState);
    visit("spin", p.spin, zero, Role::kState);
    visit("start", p.start, zero, Role::kState);
    visit("force", p.force, zero, Role::kState);
    visit("torque", p.torque, zero, Role::kState);
    visit("radius", p.radius, 0.0, Role::kState);
    visit("inv_mass", p.inv_mass, 0.0, Role::kState);
    visit("inv_inertia", p.inv_inertia, 0.0, Role::kState);
    visit("kn", p.kn, 0.0, Role::kState);
    visit("ks", p.ks, 0.0, Role::kState);
    visit("friction", p.friction, 0.0, Role::kState);
    visit("id", p.id, Index{0}, Role::kState);
  }
  void resize(std::size_t n) { resize_arrays(*this, n); }

  // Appends a solid sphere of the given material; returns its index.
  Index add(const Vec3& x, double r, double density, double kn_, double ks_, double mu) {
    const Index i = static_cast<Index>(size());
    resize(i + 1);
    position[i] = x;
    start[i] = x;
    radius[i] = r;
    const double mass = density * 4.0 / 3.0 * kPi * r * r * r;
    inv_mass[i] = 1.0 / mass;
    inv_inertia[i] = 1.0 / (0.4 * mass * r * r);
    kn[i] = kn_;
    ks[i] = ks_;
    friction[i] = mu;
    id[i] = i;
    return i;
  }

  void set_velocity(Index i, const Vec3& v) { velocity[i] = v; }
  void set_spin(Index i, const Vec3& w) { spin[i] = w; }

  double mass(Index i) const { return inv_mass[i] > 0.0 ? 1.0 / inv_mass[i] : 0.0; }
};

}  // namespace soilbin
