#pragma once
// A pass's files at its end: force.csv, force.png and summary.json (its draft over the stable
// window, the disturbed areas of its snapshots, where its time went), and the summary read
// back by the calibration, the study and the sweep.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "app/pass.hpp"
#include "app/run_state_check.hpp"
#include "sim/world.hpp"

namespace soilbin {

// What the pass's loop knows that its files report.
struct PassTally {
  double dt = 0;
  std::uint64_t steps = 0;
  bool bed_cached = false;
  StageTimes stage_times;
  double output_seconds = 0;  // spent on the events on the way (files, the state's checks)
  const RunStateCheck* state_check = nullptr;
  std::chrono::steady_clock::time_point started;
};

// Writes force.csv, force.png and summary.json into `out`; the result they hold.
PassResult finish_pass(const Scene& scene, const std::string& out, const Data& d, std::vector<ForceRow> rows,
                       const PassTally& tally);

}  // namespace soilbin
