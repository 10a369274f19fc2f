#pragma once
// The pass's driver: steps the engine and raises events for the pass's observers (the force
// recorder, the snapshots, the VTK frames, the checkpointer). The driver knows nothing of
// files; an observer knows nothing of the loop.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/run_state_check.hpp"
#include "sim/world.hpp"

namespace soilbin {

// Where the run is when an event is raised.
struct RunMoment {
  std::uint64_t step = 0, total = 0;  // the step just taken, and the run's last
  double time = 0.0;
  double tip = 0.0, tip_before = 0.0;  // the tool's travel (its origin's x) now and a step before
  bool resumed = false;                // the step a resumed run starts from, not one it took
};

class RunDriver {
 public:
  using Handler = std::function<void(const RunMoment&)>;

  // A run of `data` from `first_step` (0, or the step a checkpoint was taken at) to `last_step`,
  // its state checked by `check`. The tool whose travel the events follow is the model's first.
  RunDriver(const Model& model, Data& data, RunStateCheck& check, std::uint64_t first_step, std::uint64_t last_step);

  // Events, raised after each step once its state is checked, in the order they were asked for
  // (n = 0 or seconds <= 0: never).
  void every_steps(std::uint64_t n, Handler handler);           // the steps that are multiples of n
  void every_steps_and_last(std::uint64_t n, Handler handler);  // those and the run's last step
  // When `seconds` of wall time have passed since the clock was last raised or restarted.
  using Clock = std::size_t;
  Clock every_seconds(double seconds, Handler handler);
  void restart(Clock clock);
  // When the tool's travel reaches `next_tip()` (asked before each step's events). A resumed
  // run raises these first, unchecked, at the step it resumes from (the state is the
  // checkpoint's): they are what an interrupted write left.
  void at_travel(std::function<double()> next_tip, Handler handler);
  // When an event's handler throws: `handler` may throw what the run should stop with instead.
  void when_an_event_fails(std::function<void(const RunMoment&, const std::exception&)> handler);

  void go(StageTimes* times);
  // The run's last step, which a lowered time step moves on (set from an event's handler).
  std::uint64_t last_step() const { return last_; }
  void set_last_step(std::uint64_t last) { last_ = last; }
  double seconds_in_events() const { return event_seconds_; }

 private:
  enum class Trigger { steps, seconds, travel };
  struct Subscription {
    Trigger trigger;
    std::uint64_t every = 0;
    bool and_last = false;
    double seconds = 0.0, last_raised = 0.0;
    std::function<double()> next_tip;
    Handler handler;
  };
  RunMoment moment(std::uint64_t step, bool resumed) const;
  void raise(const RunMoment& m, bool travel_only);

  const Model& model_;
  Data& data_;
  RunStateCheck& check_;
  std::uint64_t first_, last_;
  std::vector<Subscription> subscriptions_;
  std::function<void(const RunMoment&, const std::exception&)> failed_;
  double event_seconds_ = 0.0;
};

}  // namespace soilbin
