#pragma once
// A pass's files: force.csv, force.png and summary.json, written at its end (and force.csv
// on the way) and read back by the calibration, the study and the sweep.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "app/pass.hpp"
#include "sim/world.hpp"

namespace soilbin {

// What the pass loop knows that its files report.
struct PassTally {
  double dt = 0;
  std::uint64_t steps = 0;
  bool bed_cached = false;
  StageTimes stage_times;
  double output_seconds = 0;  // spent writing files on the way
  std::chrono::steady_clock::time_point started;
};

std::string force_csv(const std::vector<ForceRow>& rows);

// Writes force.csv, force.png and summary.json into `out`; the result they hold.
PassResult finish_pass(const Scene& scene, const std::string& out, const Data& d, std::vector<ForceRow> rows,
                       const PassTally& tally);

}  // namespace soilbin
