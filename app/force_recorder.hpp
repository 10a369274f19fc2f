#pragma once
// The soil's force on the tool, recorded as the pass runs: a row every `record_every` steps
// (and at the last), the progress line, and force.csv kept on disk on the way.
#include <string>
#include <vector>

#include "app/progress.hpp"
#include "app/run_driver.hpp"

namespace soilbin {

struct ForceRow {
  double time, tip, fx, fy, fz, mx, my, mz;  // the soil's force and moment on the tool
};

std::string force_csv(const std::vector<ForceRow>& rows);

class ForceRecorder {
 public:
  // `rows`: those recorded before a checkpoint the run resumes from (none for a fresh run).
  // `window_from`..`window_to`: the stable window (travel of the tip) whose mean is the draft.
  ForceRecorder(const Data& data, std::string csv_path, std::vector<ForceRow> rows, double window_from,
                double window_to, bool quiet);

  void record(const RunMoment& m);  // a row, and the progress line
  void save() const;                // force.csv as recorded so far (a whole file, written atomically)
  void done() { progress_.done(); }
  const std::vector<ForceRow>& rows() const { return rows_; }

 private:
  const Data& data_;
  std::string csv_path_;
  std::vector<ForceRow> rows_;
  double window_from_, window_to_;
  double window_sum_ = 0.0;  // the draft summed over the rows in the window, as summary.json takes it
  std::size_t window_rows_ = 0;
  Progress progress_;

  void count_in_window(const ForceRow& r);
};

}  // namespace soilbin
