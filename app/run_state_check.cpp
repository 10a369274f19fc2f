#include "app/run_state_check.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "sim/timestep.hpp"

namespace soilbin {

double check_run_state(const Scene& scene, const Data& d, std::uint64_t step) {
  const Particles& p = d.particles;
  double fastest2 = 0.0;
  const double half = 0.5 * scene.bed.bin.width, length = scene.bed.bin.length;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Vec3& x = p.position[k];
    if (!x.allFinite() || !p.velocity[k].allFinite()) {
      std::ostringstream msg;
      msg << "step " << step << ": particle " << p.id[k]
          << " has a non-finite position or velocity; the time step is probably too large for the stiffness "
             "(lower [run] dt_factor) or a tool is too stiff for it";
      throw UnstableRun(msg.str());
    }
    const double r = p.radius[k];
    if (x.z() < -r || x.x() < -r || x.x() > length + r || std::abs(x.y()) > half + r) {
      std::ostringstream msg;
      msg << "step " << step << ": particle " << p.id[k] << " left the bin at (" << x.x() << ", " << x.y() << ", "
          << x.z() << ") m through a wall or the floor; the step is probably unstable (lower [run] dt_factor)";
      throw UnstableRun(msg.str());
    }
    fastest2 = std::max(fastest2, p.velocity[k].squaredNorm());
  }
  return std::sqrt(fastest2);
}

void RunStateCheck::at_step(const Data& data, std::uint64_t step) {
  if (every_ == 0 || step % every_ != 0) return;
  ++checks_;
  const double fastest = check_run_state(scene_, data, step);
  if (fastest > fastest_) {
    fastest_ = fastest;
    fastest_step_ = step;
  }
  last_sound_ = step;
}

void RunStateCheck::at_step(const Model& model, const Data& data, std::uint64_t step) {
  at_step(data, step);
  if (limit_every_ == 0 || step % limit_every_ != 0) return;
  ++limit_checks_;
  if (limit_checks_ == 1) dt_at_start_ = model.dt;
  const double limit = time_step_limits_now(model, data).stable;
  wanted_dt_ = margin_ > 0.0 && model.dt > margin_ * limit ? margin_ * limit : 0.0;
  if (limit_checks_ == 1 || limit < lowest_limit_) {
    lowest_limit_ = limit;
    lowest_limit_step_ = step;
  }
  if (model.dt > limit && !above_) {
    above_ = true;
    std::cerr << "soilbin: warning: step " << step << ": the bed's time step limit as it stands now, " << limit
              << " s, is below the pass's step " << model.dt
              << " s (the tool has pressed contacts together); the pass goes on, but it may carry a bounded "
                 "instability: lower [run] dt_factor (state_checks in summary.json keep the lowest limit)\n";
  }
}

void RunStateCheck::step_lowered(double dt_before, std::uint64_t step) {
  if (lowered_ == 0)
    std::cerr << "soilbin: step " << step << ": the pass's step is lowered from " << dt_before << " s to " << wanted_dt_
              << " s, " << margin_ << " of the bed's stability limit as it stands now ([run] dt_margin; the tool has "
                 "pressed contacts together); state_checks in summary.json count the lowerings\n";
  ++lowered_;
  lowered_at_step_ = step;
  wanted_dt_ = 0.0;
}

RunStateRecord RunStateCheck::record() const {
  return {checks_,  last_sound_, fastest_step_, limit_checks_, lowest_limit_step_, fastest_,  lowest_limit_,
          above_ ? 1u : 0u, lowered_, lowered_at_step_, dt_at_start_, wanted_dt_};
}

void RunStateCheck::restore(const RunStateRecord& r) {
  checks_ = r.checks;
  last_sound_ = r.last_sound;
  fastest_step_ = r.fastest_step;
  limit_checks_ = r.limit_checks;
  lowest_limit_step_ = r.lowest_limit_step;
  fastest_ = r.fastest;
  lowest_limit_ = r.lowest_limit;
  above_ = r.above != 0;
  lowered_ = r.lowered;
  lowered_at_step_ = r.lowered_at_step;
  dt_at_start_ = r.dt_at_start;
  wanted_dt_ = r.wanted_dt;
}

}  // namespace soilbin
