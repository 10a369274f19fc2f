// A pass's files at its end, and summary.json read back.
#include "app/pass_summary.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "core/atomic_file.hpp"
#include "render/plot.hpp"
#include "app/force_recorder.hpp"

namespace soilbin {

namespace fs = std::filesystem;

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

// The summary's fields that a finished pass is read back by, each named once, for writing and
// for reading (`visit(key, field, optional)`; an optional field is absent from a pass without
// snapshots and reads as -1).
template <class Result, class Visit>
void each_result_field(Result& r, Visit&& visit) {
  visit("particles", r.particles, false);
  visit("dt", r.dt, false);
  visit("steps", r.steps, false);
  visit("stable_samples", r.stable_samples, false);
  visit("draft_mean", r.draft_mean, false);
  visit("draft_std", r.draft_std, false);
  visit("vertical_mean", r.vertical_mean, false);
  visit("lateral_mean", r.lateral_mean, false);
  visit("bonds_broken", r.bonds_broken, false);
  visit("disturbed_area_front_cm2", r.disturbed.front_speed, true);
  visit("disturbed_area_front_displacement_cm2", r.disturbed.front_displacement, true);
  visit("disturbed_area_side_cm2", r.disturbed.side_speed, true);
  visit("disturbed_area_side_displacement_cm2", r.disturbed.side_displacement, true);
  visit("wall_seconds", r.wall_seconds, false);
}

void draw_force_plot(const Scene& scene, const std::vector<ForceRow>& rows, double draft_mean, const std::string& file) {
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
  plot.shade_from = scene.run.stable_from;
  plot.shade_to = scene.run.stable_to;
  plot.shade_label = "stable section";
  char mean_label[64];
  std::snprintf(mean_label, sizeof mean_label, "mean %.0f N", draft_mean);
  plot.lines.push_back({mean_label, draft_mean});
  draw_plot(plot, file);
}

// The snapshots' records, read back from their files (so that a resumed run has them all),
// in the order of travel; the first one's disturbed areas are the pass's.
nlohmann::ordered_json snapshot_records(const std::string& out, DisturbedAreas* areas) {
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
  if (!snapshots.empty()) {
    const auto& first = snapshots[0]["disturbed_area_cm2"];
    areas->front_speed = first["front"]["speed"];
    areas->front_displacement = first["front"]["displacement"];
    areas->side_speed = first["side"]["speed"];
    areas->side_displacement = first["side"]["displacement"];
  }
  return snapshots;
}

// Where the pass's time went (this process's share, if resumed), and what its state's checks
// found: the keys that depend on the clock and the process.
void add_process_keys(nlohmann::ordered_json& j, const PassTally& tally) {
  const StageTimes& t = tally.stage_times;
  j["threads"] = omp_get_max_threads();
  j["seconds_by_stage"] = {{"neighbors", t.neighbors}, {"pack", t.pack},   {"pairs", t.pairs},
                           {"walls", t.walls},         {"tools", t.tools}, {"advance", t.advance},
                           {"output_on_the_way", tally.output_seconds}};
  j["seconds_in_list_builds"] = {
      {"reorder", t.reorder},
      {"candidates", t.candidates},
      {"incidence", t.incidence},
      {"laws", t.laws},
      {"wall_lists", t.wall_lists},
      {"builds", t.rebuilds},
      {"partial_builds", t.partial_rebuilds},
      {"rows_searched_share", t.rows ? static_cast<double>(t.rows_searched) / static_cast<double>(t.rows) : 0.0}};
  if (tally.checks)
    j["state_checks"] = {{"checks", tally.checks->checks()},
                         {"last_sound_step", tally.checks->last_sound_step()},
                         {"fastest_particle", tally.checks->fastest_speed()},
                         {"fastest_at_step", tally.checks->fastest_at_step()}};
}

}  // namespace

PassResult finish_pass(const Scene& scene, const std::string& out, const Data& d, std::vector<ForceRow> rows,
                       const PassTally& tally) {
  write_file_atomically((fs::path(out) / "force.csv").string(), force_csv(rows));
  const double from = scene.run.stable_from, to = scene.run.stable_to;
  const Stats draft = window_stats(rows, from, to, [](const ForceRow& r) { return -r.fx; });
  draw_force_plot(scene, rows, draft.mean, (fs::path(out) / "force.png").string());
  PassResult result;
  result.draft_mean = draft.mean;
  result.draft_std = draft.stdev;
  result.stable_samples = draft.n;
  result.vertical_mean = window_stats(rows, from, to, [](const ForceRow& r) { return r.fz; }).mean;
  result.lateral_mean = window_stats(rows, from, to, [](const ForceRow& r) { return r.fy; }).mean;
  result.particles = d.particles.size();
  result.bonds_broken = d.bonds.broken_total;
  result.dt = tally.dt;
  result.steps = tally.steps;
  result.bed_cached = tally.bed_cached;
  const nlohmann::ordered_json snapshots = snapshot_records(out, &result.disturbed);
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - tally.started).count();

  nlohmann::ordered_json j;
  j["scene"] = scene.file;
  j["tool"] = scene.tool.kind;
  j["depth"] = scene.tool.depth;
  j["speed"] = scene.tool.speed;
  j["kn"] = scene.bed.material.kn;
  j["stable_window"] = {from, to};
  each_result_field(result, [&](const char* key, const auto& field, bool optional) {
    if (!optional || !snapshots.empty()) j[key] = field;
  });
  if (!snapshots.empty()) j["disturbed_at_tip"] = snapshots[0]["tip"];
  j["snapshots"] = snapshots;
  j["list_builds"] = d.list_builds;
  double fastest = 0.0;
  for (const Vec3& v : d.particles.velocity) fastest = std::max(fastest, v.norm());
  j["fastest_particle_at_end"] = fastest;
  j["bed_cached"] = tally.bed_cached;
  add_process_keys(j, tally);
  write_file_atomically((fs::path(out) / "summary.json").string(), j.dump(2) + "\n");
  result.rows = std::move(rows);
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
    each_result_field(r, [&](const char* key, auto& field, bool optional) {
      using Field = std::decay_t<decltype(field)>;
      field = optional ? j.value(key, Field(-1)) : j.at(key).get<Field>();
    });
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
