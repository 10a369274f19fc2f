#pragma once
// The run's health, checked as a stage of its own: a state that is no longer finite, or a
// particle gone through the bin's floor or walls, which only an unstable step produces.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "app/scene.hpp"
#include "sim/world.hpp"

namespace soilbin {

// A run stopped by what the check found (its message names the step, the particle and the
// likely cause).
struct UnstableRun : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throws UnstableRun when the state of `data` at `step` is bad, in a bin of the scene's size;
// else returns the fastest particle's speed.
double check_run_state(const Scene& scene, const Data& data, std::uint64_t step);

// What the check has found so far, as a checkpoint carries it (a resumed pass reports what the
// whole pass saw, not only its own part).
struct RunStateRecord {
  std::uint64_t checks = 0, last_sound = 0, fastest_step = 0, limit_checks = 0, lowest_limit_step = 0;
  double fastest = 0.0, lowest_limit = 0.0;
  std::uint64_t above = 0;  // (0 or 1: a plain layout, copied as bytes)
  std::uint64_t lowered = 0, lowered_at_step = 0;  // the step's lowerings by the margin, the last one's step
  double dt_at_start = 0.0, wanted_dt = 0.0;
};

// The check as the pass runs it, every `every` steps, keeping what it found: how often it
// looked, the last step found sound, and the fastest particle it saw (the first sign of a
// step too large for the stiffness, long before a particle leaves the bin).
//
// Every `limit_every` steps it also takes the time step's stability limit of the bed as it
// stands (time_step_limits_now): the pass's step was checked against the settled bed only,
// and a tool presses contacts together. The lowest limit seen is kept, and the first time the
// step lies above it a warning says so on stderr (the run goes on: the limit is a bound for
// the worst mode, and the draft is the user's to judge).
//
// With a margin ([run] dt_margin > 0) the watch also enforces it: where the step lies above
// margin x the limit as the bed stands, it asks for that as the pass's step (wanted_step()),
// which the pass takes from then on (the step only ever goes down).
class RunStateCheck {
 public:
  RunStateCheck(const Scene& scene, std::uint64_t every = 100, std::uint64_t limit_every = 1000)
      : scene_(scene), every_(every), limit_every_(limit_every), margin_(scene.run.dt_margin) {}
  void at_step(const Data& data, std::uint64_t step);
  void at_step(const Model& model, const Data& data, std::uint64_t step);  // and the limit, when due

  std::uint64_t checks() const { return checks_; }
  std::uint64_t last_sound_step() const { return last_sound_; }
  double fastest_speed() const { return fastest_; }
  std::uint64_t fastest_at_step() const { return fastest_step_; }
  std::uint64_t limit_checks() const { return limit_checks_; }
  double lowest_limit() const { return lowest_limit_; }  // s; 0 before the first look
  std::uint64_t lowest_limit_at_step() const { return lowest_limit_step_; }
  bool step_above_limit() const { return above_; }  // at some look, dt > the limit then

  std::uint64_t limit_every() const { return limit_every_; }
  double margin() const { return margin_; }
  // The step the margin asks for since the last look (0: none), and the pass's answer to it.
  double wanted_step() const { return wanted_dt_; }
  void step_lowered(double dt_before, std::uint64_t step);
  std::uint64_t lowered() const { return lowered_; }
  std::uint64_t lowered_at_step() const { return lowered_at_step_; }
  double dt_at_start() const { return dt_at_start_; }

  RunStateRecord record() const;
  void restore(const RunStateRecord& r);

 private:
  const Scene& scene_;
  std::uint64_t every_, limit_every_;
  double margin_;
  std::uint64_t checks_ = 0, last_sound_ = 0, fastest_step_ = 0, limit_checks_ = 0, lowest_limit_step_ = 0;
  double fastest_ = 0.0, lowest_limit_ = 0.0;
  bool above_ = false;
  std::uint64_t lowered_ = 0, lowered_at_step_ = 0;
  double dt_at_start_ = 0.0, wanted_dt_ = 0.0;
};

}  // namespace soilbin
