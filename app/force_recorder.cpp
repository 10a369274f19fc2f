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

void ForceRecorder::record(const RunMoment& m) {
  const ToolState& ts = data_.tools[0];
  rows_.push_back({m.time, m.tip, ts.force.x(), ts.force.y(), ts.force.z(), ts.torque.x(), ts.torque.y(),
                   ts.torque.z()});
  char extra[64];
  std::snprintf(extra, sizeof extra, "tip %.3f m, draft %.0f N", m.tip, -ts.force.x());
  progress_.update("pass", m.step, m.total, extra, false, m.step == m.total);
}

void ForceRecorder::save() const { write_file_atomically(csv_path_, force_csv(rows_)); }

}  // namespace soilbin
