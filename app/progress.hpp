#pragma once
// Progress of a long phase on stderr: a bar with steps/s and ETA on a terminal,
// plain lines every few seconds otherwise (logs, CI).
#include <chrono>
#include <cstdint>
#include <string>

namespace soilbin {

class Progress {
 public:
  explicit Progress(bool quiet = false);
  // `budget` is the phase's step budget; `bounded` says the phase may end earlier;
  // `finished` forces a last line for the phase.
  void update(const std::string& phase, std::uint64_t step, std::uint64_t budget, const std::string& extra,
              bool bounded, bool finished = false);
  void done();

 private:
  bool quiet_, tty_;
  std::string phase_;
  std::chrono::steady_clock::time_point phase_start_, last_print_;
  std::uint64_t phase_first_step_ = 0;
  bool line_open_ = false;
};

}  // namespace soilbin
