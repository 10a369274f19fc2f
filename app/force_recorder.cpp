#include "app/force_recorder.hpp"

#include <cstdio>
#include <sstream>

#include "core/atomic_file.hpp"

namespace soilbin {

std::string force_csv(const std::vector<ForceRow>& rows) {
  std::ostringstream o;
  o.precision(9);
  o << "time_s,travel_m,Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm\n";
  for (const ForceRow& r : rows)
    o << r.time << ',' << r.tip << ',' << r.fx << ',' << r.fy << ',' << r.fz << ',' << r.mx << ',' << r.my << ','
      << r.mz << '\n';
  return o.str();
}

ForceRecorder::ForceRecorder(const Data& data, std::string csv_path, std::vector<ForceRow> rows, double window_from,
                             double window_to, bool quiet)
    : data_(data), csv_path_(std::move(csv_path)), rows_(std::move(rows)), window_from_(window_from),
      window_to_(window_to), progress_(quiet) {
  for (const ForceRow& r : rows_) count_in_window(r);
}

void ForceRecorder::count_in_window(const ForceRow& r) {
  if (r.tip < window_from_ || r.tip > window_to_) return;
  window_sum_ -= r.fx;
  ++window_rows_;
}

// The progress line names the draft as the tables do: the mean over the stable window once
// the tip is in it; the sample of the moment is labelled as such.
void ForceRecorder::record(const RunMoment& m) {
  const ToolState& ts = data_.tools[0];
  rows_.push_back({m.time, m.tip, ts.force.x(), ts.force.y(), ts.force.z(), ts.torque.x(), ts.torque.y(),
                   ts.torque.z()});
  count_in_window(rows_.back());
  char extra[128];
  if (window_rows_ == 0)
    std::snprintf(extra, sizeof extra, "tip %.3f m, force now %.0f N (the draft is the mean over %.2f..%.2f m)", m.tip,
                  -ts.force.x(), window_from_, window_to_);
  else if (m.tip < window_to_)
    std::snprintf(extra, sizeof extra, "tip %.3f m, draft %.0f N (mean over %.2f..%.3f m so far), now %.0f N", m.tip,
                  window_sum_ / static_cast<double>(window_rows_), window_from_, m.tip, -ts.force.x());
  else
    std::snprintf(extra, sizeof extra, "tip %.3f m, draft %.0f N (mean over %.2f..%.2f m), last sample %.0f N", m.tip,
                  window_sum_ / static_cast<double>(window_rows_), window_from_, window_to_, -ts.force.x());
  progress_.update("pass", m.step, m.total, extra, false, m.step == m.total);
}

void ForceRecorder::save() const { write_file_atomically(csv_path_, force_csv(rows_)); }

}  // namespace soilbin
