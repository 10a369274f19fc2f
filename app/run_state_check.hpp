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

// The check as the pass runs it, every `every` steps, keeping what it found: how often it
// looked, the last step found sound, and the fastest particle it saw (the first sign of a
// step too large for the stiffness, long before a particle leaves the bin).
class RunStateCheck {
 public:
  RunStateCheck(const Scene& scene, std::uint64_t every = 100) : scene_(scene), every_(every) {}
  void at_step(const Data& data, std::uint64_t step);

  std::uint64_t checks() const { return checks_; }
  std::uint64_t last_sound_step() const { return last_sound_; }
  double fastest_speed() const { return fastest_; }
  std::uint64_t fastest_at_step() const { return fastest_step_; }

 private:
  const Scene& scene_;
  std::uint64_t every_;
  std::uint64_t checks_ = 0, last_sound_ = 0, fastest_step_ = 0;
  double fastest_ = 0.0;
};

}  // namespace soilbin
