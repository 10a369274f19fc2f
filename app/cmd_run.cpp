// `soilbin run SCENE`: one pass of the scene's tool through its bed; the force on the tool
// against travel (force.csv) and the draft over the stable window (summary.json).
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "app/bed_cache.hpp"
#include "app/commands.hpp"
#include "app/progress.hpp"
#include "app/scene_tool.hpp"
#include "render/plot.hpp"
#include "sim/checkpoint.hpp"
#include "sim/measure.hpp"
#include "sim/timestep.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

struct ForceRow {
  double time, tip, fx, fy, fz, mx, my, mz;
};

std::string csv_of(const std::vector<ForceRow>& rows) {
  std::ostringstream o;
  o.precision(9);
  o << "time_s,travel_m,Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm\n";
  for (const ForceRow& r : rows)
    o << r.time << ',' << r.tip << ',' << r.fx << ',' << r.fy << ',' << r.fz << ',' << r.mx << ',' << r.my << ','
      << r.mz << '\n';
  return o.str();
}

// Stops the run with the step and the particle when the state is no longer finite.
void check_finite(const Data& d, std::uint64_t step) {
  const Particles& p = d.particles;
  for (std::size_t k = 0; k < p.size(); ++k)
    if (!p.position[k].allFinite() || !p.velocity[k].allFinite()) {
      std::ostringstream msg;
      msg << "step " << step << ": particle " << p.id[k]
          << " has a non-finite position or velocity; the time step is probably too large for the stiffness "
             "(lower [solver] dt_factor) or a tool is too stiff for it";
      throw std::runtime_error(msg.str());
    }
}

struct Stats {
  double mean = 0, stdev = 0;
  std::size_t n = 0;
};

template <class Get>
Stats window_stats(const std::vector<ForceRow>& rows, double from, double to, Get get) {
  Stats s;
  double sum = 0, sum2 = 0;
  for (const ForceRow& r : rows)
    if (r.tip >= from && r.tip <= to) {
      const double v = get(r);
      sum += v;
      sum2 += v * v;
      ++s.n;
    }
  if (s.n > 0) {
    s.mean = sum / s.n;
    s.stdev = std::sqrt(std::max(0.0, sum2 / s.n - s.mean * s.mean));
  }
  return s;
}

}  // namespace

int run_run_command(const RunOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const Scene scene = load_scene(o.scene);
  const int threads = o.threads > 0 ? o.threads : scene.threads;
  if (threads > 0) omp_set_num_threads(threads);
  check_requested_time_step(scene);
  const PreparedTool tool = prepare_tool(scene);

  Model model = scene.model;
  ObtainedBed bed = obtain_bed(scene, model, false, o.quiet);
  Data& d = bed.data;
  model.tools.push_back(tool.model);
  choose_time_step(model, d, scene.bed.dt_factor, scene.dt_requested);
  d.time = 0.0;
  d.step = 0;
  d.particles.start = d.particles.position;

  const std::string out = o.out.empty() ? (fs::path("output") / fs::path(o.scene).parent_path().filename()).string() +
                                              "-" + fs::path(o.scene).stem().string()
                                        : o.out;
  fs::create_directories(out);
  const std::string csv_path = (fs::path(out) / "force.csv").string();

  const double speed = scene.tool.speed;
  const double tip0 = tool.model.start.x();
  const double end_at = scene.run.end_at;
  const auto total_steps = static_cast<std::uint64_t>(std::ceil((end_at - tip0) / speed / model.dt));
  std::vector<ForceRow> rows;
  Progress progress(o.quiet);
  auto last_save = std::chrono::steady_clock::now();
  for (std::uint64_t s = 1; s <= total_steps; ++s) {
    step(model, d);
    if (s % static_cast<std::uint64_t>(scene.run.record_every) == 0 || s == total_steps) {
      const ToolState& ts = d.tools[0];
      const double tip = tool.model.origin_at(d.time).x();
      rows.push_back({d.time, tip, ts.force.x(), ts.force.y(), ts.force.z(), ts.torque.x(), ts.torque.y(),
                      ts.torque.z()});
      char extra[64];
      std::snprintf(extra, sizeof extra, "tip %.3f m, draft %.0f N", tip, -ts.force.x());
      progress.update("pass", s, total_steps, extra, false, s == total_steps);
    }
    if (s % 100 == 0) check_finite(d, d.step);
    // Keep what has been measured on disk as the run goes (a consistent file, written atomically).
    if (std::chrono::steady_clock::now() - last_save > std::chrono::seconds(30)) {
      write_file_atomically(csv_path, csv_of(rows));
      last_save = std::chrono::steady_clock::now();
    }
  }
  progress.done();
  write_file_atomically(csv_path, csv_of(rows));

  const double from = scene.run.stable_from, to = scene.run.stable_to;
  const Stats draft = window_stats(rows, from, to, [](const ForceRow& r) { return -r.fx; });
  const Stats vertical = window_stats(rows, from, to, [](const ForceRow& r) { return r.fz; });
  const Stats lateral = window_stats(rows, from, to, [](const ForceRow& r) { return r.fy; });
  Plot plot;
  plot.title = scene.tool.kind + " at " + std::to_string(static_cast<int>(std::lround(1000 * scene.tool.depth))) +
               " mm, " + std::to_string(speed).substr(0, 4) + " m/s: draft against travel";
  plot.x_label = "travel of the tool's tip (m)";
  plot.y_label = "draft force (N)";
  PlotSeries series;
  series.label = scene.tool.kind;
  for (const ForceRow& r : rows) {
    series.x.push_back(r.tip);
    series.y.push_back(-r.fx);
  }
  plot.series.push_back(std::move(series));
  plot.shade_from = from;
  plot.shade_to = to;
  plot.shade_label = "stable section";
  char mean_label[64];
  std::snprintf(mean_label, sizeof mean_label, "mean %.0f N", draft.mean);
  plot.lines.push_back({mean_label, draft.mean});
  draw_plot(plot, (fs::path(out) / "force.png").string());
  const double wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::ordered_json j;
  j["scene"] = scene.file;
  j["tool"] = scene.tool.kind;
  j["depth"] = scene.tool.depth;
  j["speed"] = speed;
  j["kn"] = scene.bed.material.kn;
  j["particles"] = d.particles.size();
  j["dt"] = model.dt;
  j["steps"] = total_steps;
  j["stable_window"] = {from, to};
  j["stable_samples"] = draft.n;
  j["draft_mean"] = draft.mean;
  j["draft_std"] = draft.stdev;
  j["vertical_mean"] = vertical.mean;
  j["lateral_mean"] = lateral.mean;
  j["bonds_broken"] = d.bonds.broken_total;
  j["bed_cached"] = bed.cached;
  j["threads"] = omp_get_max_threads();
  j["wall_seconds"] = wall_seconds;
  write_file_atomically((fs::path(out) / "summary.json").string(), j.dump(2) + "\n");
  if (o.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s at %.3f m, %.2f m/s: draft %.1f N (sd %.1f N over %zu samples, travel %.2f..%.2f m); "
                "vertical %.1f N, lateral %.1f N\n",
                scene.tool.kind.c_str(), scene.tool.depth, speed, draft.mean, draft.stdev, draft.n, from, to,
                vertical.mean, lateral.mean);
    std::printf("%zu particles, dt %.3g s, %llu steps, %.1f s wall; %s/force.csv, %s/summary.json\n", d.particles.size(),
                model.dt, static_cast<unsigned long long>(total_steps), wall_seconds, out.c_str(), out.c_str());
  }
  return 0;
}

}  // namespace soilbin
