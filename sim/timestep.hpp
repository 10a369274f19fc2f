#pragma once
// The time step (docs/physics.md): dt = f * min_p sqrt(m_p / k_p), k_p the particle's
// springs in total (contacts, walls, bonds), counting at least six contacts so that a loose
// start does not give a huge step. A step is refused above the stability limit, which also
// counts rotation: a sphere's rotational mode (I = 2/5 m r^2) is stiffer than its translation,
// and the viscous dashpots, which on a stiff rotational mode limit the step well before the
// springs do (the shear dashpot on the reduced mass most of all).
#include "sim/world.hpp"

namespace soilbin {

struct TimeStepLimits {
  double estimate;  // min_p sqrt(m_p / k_p): what dt_factor multiplies
  double stable;    // the smallest of that, min_p sqrt(I_p / sum ks r^2) and `dashpots`: the refusal limit
  double dashpots;  // where the viscous dashpots make the step unstable (1e300: none)
};

TimeStepLimits time_step_limits(const Model& model, Data& data);
// The same on the neighbour lists as they stand, refreshing nothing (a run's check reads it
// between steps without changing the state: a list build here would change the bytes).
TimeStepLimits time_step_limits_now(const Model& model, const Data& data);

// The refusal limit (TimeStepLimits::stable).
double stable_time_step_limit(const Model& model, Data& data);

// Sets model.dt: factor * estimate when `requested` is 0, else `requested`; either must not
// exceed the stability limit (throws std::invalid_argument naming the numbers).
double choose_time_step(Model& model, Data& data, double factor, double requested);

}  // namespace soilbin
