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

// What summary.json says beside the pass's result: the scene's, the snapshots' and the
// process's (written, not read back).
struct SummaryNotes {
  std::string scene, tool;
  double depth = 0, speed = 0, kn = 0;
  nlohmann::ordered_json stable_window, disturbed_at_tip, snapshots, seconds_by_stage, seconds_in_list_builds,
      state_checks;
  std::uint64_t list_builds = 0;
  double fastest_particle_at_end = 0;
  int threads = 0;
};

// How a key is written and read: read back (a missing one makes the summary damaged), read
// back if present (written only for a pass with snapshots; -1 when absent), or written only.
enum class Key { read, read_if_snapshots, written, written_if_snapshots };

// Every key of summary.json, in the file's order, each named once for writing and for reading.
template <class Result, class Notes, class Visit>
void each_summary_key(Result& r, Notes& n, Visit&& visit) {
  visit("scene", n.scene, Key::written);
  visit("tool", n.tool, Key::written);
  visit("depth", n.depth, Key::written);
  visit("speed", n.speed, Key::written);
  visit("kn", n.kn, Key::written);
  visit("particles", r.particles, Key::read);
  visit("dt", r.dt, Key::read);
  visit("steps", r.steps, Key::read);
  visit("stable_window", n.stable_window, Key::written);
  visit("stable_samples", r.stable_samples, Key::read);
  visit("draft_mean", r.draft_mean, Key::read);
  visit("draft_std", r.draft_std, Key::read);
  visit("vertical_mean", r.vertical_mean, Key::read);
  visit("lateral_mean", r.lateral_mean, Key::read);
  visit("disturbed_area_front_cm2", r.disturbed.front_speed, Key::read_if_snapshots);
  visit("disturbed_area_front_displacement_cm2", r.disturbed.front_displacement, Key::read_if_snapshots);
  visit("disturbed_area_side_cm2", r.disturbed.side_speed, Key::read_if_snapshots);
  visit("disturbed_area_side_displacement_cm2", r.disturbed.side_displacement, Key::read_if_snapshots);
  visit("disturbed_at_tip", n.disturbed_at_tip, Key::written_if_snapshots);
  visit("snapshots", n.snapshots, Key::written);
  visit("bonds_broken", r.bonds_broken, Key::read);
  visit("list_builds", n.list_builds, Key::written);
  visit("fastest_particle_at_end", n.fastest_particle_at_end, Key::written);
  visit("bed_cached", r.bed_cached, Key::written);
  visit("threads", n.threads, Key::written);
  visit("wall_seconds", r.wall_seconds, Key::read);
  // Where the pass's time went and what its state's checks found: this process's share, if
  // resumed (the events' time, `output_on_the_way`, includes the checks).
  visit("seconds_by_stage", n.seconds_by_stage, Key::written);
  visit("seconds_in_list_builds", n.seconds_in_list_builds, Key::written);
  visit("state_checks", n.state_checks, Key::written);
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

// The keys that depend on the clock and the process.
void note_process(SummaryNotes& n, const PassTally& tally) {
  const StageTimes& t = tally.stage_times;
  n.threads = omp_get_max_threads();
  n.seconds_by_stage = {{"neighbors", t.neighbors}, {"pack", t.pack},   {"pairs", t.pairs},
                        {"walls", t.walls},         {"tools", t.tools}, {"advance", t.advance},
                        {"output_on_the_way", tally.output_seconds}};
  n.seconds_in_list_builds = {
      {"reorder", t.reorder},
      {"candidates", t.candidates},
      {"incidence", t.incidence},
      {"laws", t.laws},
      {"wall_lists", t.wall_lists},
      {"builds", t.rebuilds},
      {"partial_builds", t.partial_rebuilds},
      {"rows_searched_share", t.rows ? static_cast<double>(t.rows_searched) / static_cast<double>(t.rows) : 0.0}};
  if (const RunStateCheck* c = tally.state_check)
    n.state_checks = {{"checks", c->checks()},
                      {"last_sound_step", c->last_sound_step()},
                      {"fastest_particle", c->fastest_speed()},
                      {"fastest_at_step", c->fastest_at_step()},
                      {"limit_checks", c->limit_checks()},
                      {"lowest_stability_limit_s", c->lowest_limit()},
                      {"lowest_limit_at_step", c->lowest_limit_at_step()},
                      {"dt_above_limit", c->step_above_limit()},
                      {"dt_margin", c->margin()},
                      {"dt_at_start_s", c->dt_at_start()},
                      {"dt_lowered", c->lowered()},
                      {"dt_lowered_at_step", c->lowered_at_step()}};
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

  SummaryNotes notes;
  notes.scene = scene.file;
  notes.tool = scene.tool.kind;
  notes.depth = scene.tool.depth;
  notes.speed = scene.tool.speed;
  notes.kn = scene.bed.material.kn;
  notes.stable_window = {from, to};
  notes.snapshots = snapshots;
  if (!snapshots.empty()) notes.disturbed_at_tip = snapshots[0]["tip"];
  notes.list_builds = d.list_builds;
  for (const Vec3& v : d.particles.velocity) notes.fastest_particle_at_end = std::max(notes.fastest_particle_at_end, v.norm());
  note_process(notes, tally);
  nlohmann::ordered_json j;
  each_summary_key(result, notes, [&](const char* key, const auto& field, Key how) {
    const bool with_snapshots = how == Key::read_if_snapshots || how == Key::written_if_snapshots;
    if (with_snapshots && snapshots.empty()) return;
    j[key] = field;
  });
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
    SummaryNotes unread;
    each_summary_key(r, unread, [&](const char* key, auto& field, Key how) {
      using Field = std::decay_t<decltype(field)>;
      if constexpr (std::is_arithmetic_v<Field>) {
        if (how == Key::read) field = j.at(key).get<Field>();
        if (how == Key::read_if_snapshots) field = j.value(key, Field(-1));
      }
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
