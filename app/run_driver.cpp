// The pass's loop as three stages per step: the engine's step, the state's check, the events.
#include "app/run_driver.hpp"

#include <omp.h>

namespace soilbin {

RunDriver::RunDriver(const Model& model, Data& data, RunStateCheck& check, std::uint64_t first_step, std::uint64_t last_step)
    : model_(model), data_(data), check_(check), first_(first_step), last_(last_step) {}

void RunDriver::every_steps(std::uint64_t n, Handler handler) {
  subscriptions_.push_back({Trigger::steps, n, false, 0.0, 0.0, {}, std::move(handler)});
}

void RunDriver::every_steps_and_last(std::uint64_t n, Handler handler) {
  subscriptions_.push_back({Trigger::steps, n, true, 0.0, 0.0, {}, std::move(handler)});
}

RunDriver::Clock RunDriver::every_seconds(double seconds, Handler handler) {
  subscriptions_.push_back({Trigger::seconds, 0, false, seconds, omp_get_wtime(), {}, std::move(handler)});
  return subscriptions_.size() - 1;
}

void RunDriver::restart(Clock clock) { subscriptions_.at(clock).last_raised = omp_get_wtime(); }

void RunDriver::at_travel(std::function<double()> next_tip, Handler handler) {
  subscriptions_.push_back({Trigger::travel, 0, false, 0.0, 0.0, std::move(next_tip), std::move(handler)});
}

void RunDriver::when_an_event_fails(std::function<void(const RunMoment&, const std::exception&)> handler) {
  failed_ = std::move(handler);
}

RunMoment RunDriver::moment(std::uint64_t step, bool resumed) const {
  const ToolModel& tool = model_.tools.at(0);
  RunMoment m;
  m.step = step;
  m.total = last_;
  m.time = data_.time;
  m.tip = tool.origin_at(data_.time).x();
  m.tip_before = tool.origin_at(data_.time - model_.dt).x();
  m.resumed = resumed;
  return m;
}

void RunDriver::raise(const RunMoment& m, bool travel_only) {
  const double now = omp_get_wtime();
  for (std::size_t n = 0; n < subscriptions_.size(); ++n) {  // (by index: a handler may restart a clock)
    Subscription& sub = subscriptions_[n];
    bool due = false;
    switch (sub.trigger) {
      case Trigger::steps:
        due = !travel_only && sub.every > 0 && (m.step % sub.every == 0 || (sub.and_last && m.step == m.total));
        break;
      case Trigger::seconds:
        due = !travel_only && sub.seconds > 0 && now - sub.last_raised > sub.seconds;
        if (due) sub.last_raised = now;
        break;
      case Trigger::travel:
        due = m.tip >= sub.next_tip();
        break;
    }
    if (!due) continue;
    try {
      sub.handler(m);
    } catch (const std::exception& e) {
      if (failed_) failed_(m, e);
      throw;
    }
  }
}

void RunDriver::go(StageTimes* times) {
  if (first_ > 0) {  // (a resumed run: what its checkpoint's step had still to write, if anything)
    const double from = omp_get_wtime();
    raise(moment(first_, true), true);
    event_seconds_ += omp_get_wtime() - from;
  }
  for (std::uint64_t s = first_ + 1; s <= last_; ++s) {
    step(model_, data_, times);
    const double from = omp_get_wtime();
    check_.at_step(model_, data_, s);
    raise(moment(s, false), false);
    event_seconds_ += omp_get_wtime() - from;
  }
}

}  // namespace soilbin
