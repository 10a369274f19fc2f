// A pass's files: force.csv, force.png and summary.json (its draft over the stable window,
// the disturbed areas of its snapshots, where its time went), written and read back.
#include "app/pass_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "render/plot.hpp"
#include "sim/checkpoint.hpp"

namespace soilbin {

namespace fs = std::filesystem;

std::string force_csv(const std::vector<ForceRow>& rows) {
  std::ostringstream o;
  o.precision(9);
  o << "time_s,travel_m,Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm\n";
  for (const ForceRow& r : rows)
    o << r.time << ',' << r.tip << ',' << r.fx << ',' << r.fy << ',' << r.fz << ',' << r.mx << ',' << r.my << ','
      << r.mz << '\n';
  return o.str();
}

namespace {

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

PassResult finish_pass(const Scene& scene, const std::string& out, const Data& d, std::vector<ForceRow> rows,
                       const PassTally& tally) {
  write_file_atomically((fs::path(out) / "force.csv").string(), force_csv(rows));
  const double from = scene.run.stable_from, to = scene.run.stable_to;
  const Stats draft = window_stats(rows, from, to, [](const ForceRow& r) { return -r.fx; });
  const Stats vertical = window_stats(rows, from, to, [](const ForceRow& r) { return r.fz; });
  const Stats lateral = window_stats(rows, from, to, [](const ForceRow& r) { return r.fy; });
  Plot plot;
  plot.title = scene.tool.kind + " at " + std::to_string(static_cast<int>(std::lround(1000 * scene.tool.depth))) +
               " mm, " + std::to_string(scene.tool.speed).substr(0, 4) + " m/s: draft against travel";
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
  const double wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - tally.started).count();

  nlohmann::ordered_json j;
  j["scene"] = scene.file;
  j["tool"] = scene.tool.kind;
  j["depth"] = scene.tool.depth;
  j["speed"] = scene.tool.speed;
  j["kn"] = scene.bed.material.kn;
  j["particles"] = d.particles.size();
  j["dt"] = tally.dt;
  j["steps"] = tally.steps;
  j["stable_window"] = {from, to};
  j["stable_samples"] = draft.n;
  j["draft_mean"] = draft.mean;
  j["draft_std"] = draft.stdev;
  j["vertical_mean"] = vertical.mean;
  j["lateral_mean"] = lateral.mean;
  // The snapshots' records, read back from their files (so that a resumed run has them all).
  nlohmann::ordered_json snapshots = nlohmann::ordered_json::array();
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("snapshot_tip", 0) == 0 && e.path().extension() == ".json") {
      std::ifstream in(e.path());
      snapshots.push_back(nlohmann::ordered_json::parse(in));
    }
  }
  std::sort(snapshots.begin(), snapshots.end(),
            [](const nlohmann::ordered_json& a, const nlohmann::ordered_json& b) { return a["tip"] < b["tip"]; });
  DisturbedAreas areas;
  if (!snapshots.empty()) {
    const auto& first = snapshots[0]["disturbed_area_cm2"];
    areas.front_speed = first["front"]["speed"];
    areas.front_displacement = first["front"]["displacement"];
    areas.side_speed = first["side"]["speed"];
    areas.side_displacement = first["side"]["displacement"];
    j["disturbed_area_front_cm2"] = areas.front_speed;
    j["disturbed_area_front_displacement_cm2"] = areas.front_displacement;
    j["disturbed_area_side_cm2"] = areas.side_speed;
    j["disturbed_area_side_displacement_cm2"] = areas.side_displacement;
    j["disturbed_at_tip"] = snapshots[0]["tip"];
  }
  j["snapshots"] = snapshots;
  j["bonds_broken"] = d.bonds.broken_total;
  j["list_builds"] = d.list_builds;
  double fastest = 0.0;
  for (const Vec3& v : d.particles.velocity) fastest = std::max(fastest, v.norm());
  j["fastest_particle_at_end"] = fastest;
  j["bed_cached"] = tally.bed_cached;
  j["threads"] = omp_get_max_threads();
  j["wall_seconds"] = wall_seconds;
  j["seconds_by_stage"] = {{"neighbors", tally.stage_times.neighbors}, {"pack", tally.stage_times.pack},
                           {"pairs", tally.stage_times.pairs},         {"walls", tally.stage_times.walls},
                           {"tools", tally.stage_times.tools},         {"advance", tally.stage_times.advance},
                           {"output_on_the_way", tally.output_seconds}};
  j["seconds_in_list_builds"] = {{"reorder", tally.stage_times.reorder},       {"candidates", tally.stage_times.candidates},
                                 {"incidence", tally.stage_times.incidence},   {"laws", tally.stage_times.laws},
                                 {"wall_lists", tally.stage_times.wall_lists}, {"builds", tally.stage_times.rebuilds},
                                 {"partial_builds", tally.stage_times.partial_rebuilds},
                                 {"rows_searched_share", tally.stage_times.rows ? static_cast<double>(tally.stage_times.rows_searched) /
                                                                                static_cast<double>(tally.stage_times.rows)
                                                                          : 0.0}};
  write_file_atomically((fs::path(out) / "summary.json").string(), j.dump(2) + "\n");
  PassResult result;
  result.rows = std::move(rows);
  result.draft_mean = draft.mean;
  result.draft_std = draft.stdev;
  result.vertical_mean = vertical.mean;
  result.lateral_mean = lateral.mean;
  result.stable_samples = draft.n;
  result.particles = d.particles.size();
  result.bonds_broken = d.bonds.broken_total;
  result.dt = tally.dt;
  result.wall_seconds = wall_seconds;
  result.steps = tally.steps;
  result.bed_cached = tally.bed_cached;
  result.disturbed = areas;
  return result;
}

PassResult read_pass(const std::string& out) {
  const std::string summary_path = (fs::path(out) / "summary.json").string();
  const std::string csv_path = (fs::path(out) / "force.csv").string();
  std::ifstream js(summary_path);
  if (!js) throw std::runtime_error(summary_path + ": missing (has this case been run?)");
  PassResult r;
  try {
    const nlohmann::json j = nlohmann::json::parse(js);
    r.draft_mean = j.at("draft_mean");
    r.draft_std = j.at("draft_std");
    r.vertical_mean = j.at("vertical_mean");
    r.lateral_mean = j.at("lateral_mean");
    r.stable_samples = j.at("stable_samples");
    r.particles = j.at("particles");
    r.bonds_broken = j.at("bonds_broken");
    r.dt = j.at("dt");
    r.steps = j.at("steps");
    r.wall_seconds = j.at("wall_seconds");
    r.disturbed.front_speed = j.value("disturbed_area_front_cm2", -1.0);
    r.disturbed.front_displacement = j.value("disturbed_area_front_displacement_cm2", -1.0);
    r.disturbed.side_speed = j.value("disturbed_area_side_cm2", -1.0);
    r.disturbed.side_displacement = j.value("disturbed_area_side_displacement_cm2", -1.0);
  } catch (const std::exception& e) {
    throw std::runtime_error(summary_path + ": damaged (" + e.what() + ")");
  }
  std::ifstream csv(csv_path);
  if (!csv) throw std::runtime_error(csv_path + ": missing");
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    ForceRow row{};
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &row.time, &row.tip, &row.fx, &row.fy, &row.fz,
                    &row.mx, &row.my, &row.mz) != 8)
      throw std::runtime_error(csv_path + ": damaged line '" + line + "'");
    r.rows.push_back(row);
  }
  return r;
}

}  // namespace soilbin
