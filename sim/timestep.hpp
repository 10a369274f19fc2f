#pragma once
// The time step from the stability limit (DESIGN.md section 2):
// dt = f * min_p sqrt(m_p / k_p), k_p the particle's springs in total (contacts, walls,
// bonds), counting at least six contacts so that a loose start does not give a huge step.
#include "sim/world.hpp"

namespace soilbin {

// min_p sqrt(m_p / k_p): the step above which the integration is refused as unstable.
double stable_time_step_limit(const Model& model, Data& data);

// Sets model.dt: factor * limit when `requested` is 0, else `requested` after checking it
// against the limit (throws std::invalid_argument naming both numbers).
double choose_time_step(Model& model, Data& data, double factor, double requested);

}  // namespace soilbin
