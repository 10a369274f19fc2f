// `soilbin sweep`: scene keys varied over base scenes, replicated over bed seeds. Each case
// is one pass in its own folder (with case.json saying what it is); the tables are built
// from the finished cases, so a sweep may be split over processes, sessions or a cluster.
#include "app/sweep.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "app/case_folder.hpp"
#include "app/output_folder.hpp"
#include "app/pass.hpp"
#include "app/resources.hpp"
#include "app/scene.hpp"
#include "core/atomic_file.hpp"
#include "render/plot.hpp"
#include "sim/checkpoint.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

std::string out_dir(const SweepSpec& spec, const SweepOptions& o) {
  return o.out.empty() ? (fs::path("output") / (fs::path(spec.file).parent_path().filename().string() + "-" +
                                                fs::path(spec.file).stem().string()))
                             .string()
                       : o.out;
}

struct CaseResult {
  bool done = false;
  PassResult pass;
};

struct Group {
  int scene = 0, setting = 0;
  std::vector<int> cases;  // finished ones
  Replicates draft, vertical, lateral, signal_sd, bonds;
  Replicates effect;       // paired over seeds against the scene's base (one-at-a-time)
  bool has_effect = false;
};

// A CSV field, quoted, its quotes doubled (labels hold commas and string values their quotes).
std::string csv_field(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string num(double v, const char* format = "%.6g") {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

// Every (scene, setting) that has cases, in case order, with its statistics over the
// finished ones and, one at a time, its effect against the base paired by seed.
std::vector<Group> group_cases(const SweepSpec& spec, const std::vector<SweepSetting>& settings,
                               const std::vector<SweepCase>& cases, const std::vector<CaseResult>& results) {
  std::vector<Group> groups;
  std::map<std::pair<int, int>, std::size_t> where;
  for (const SweepCase& c : cases) {
    const auto key = std::make_pair(c.scene, c.setting);
    if (!where.count(key)) {
      where[key] = groups.size();
      groups.push_back({c.scene, c.setting, {}, {}, {}, {}, {}, {}, {}, false});
    }
    if (results[c.index].done) groups[where[key]].cases.push_back(c.index);
  }
  auto stats = [&](const Group& g, auto get) {
    std::vector<double> v;
    for (int k : g.cases) v.push_back(get(results[k].pass));
    return replicate_stats(v);
  };
  for (Group& g : groups) {
    g.draft = stats(g, [](const PassResult& p) { return p.draft_mean; });
    g.vertical = stats(g, [](const PassResult& p) { return p.vertical_mean; });
    g.lateral = stats(g, [](const PassResult& p) { return p.lateral_mean; });
    g.signal_sd = stats(g, [](const PassResult& p) { return p.draft_std; });
    g.bonds = stats(g, [](const PassResult& p) { return static_cast<double>(p.bonds_broken); });
  }
  // Effects against the base, paired by seed (the beds are shared, so their noise partly cancels).
  if (!spec.grid)
    for (Group& g : groups) {
      if (settings[g.setting].factor < 0 || !where.count({g.scene, 0})) continue;
      const Group& base = groups[where.at({g.scene, 0})];
      auto seeds_and_drafts = [&](const Group& of, std::vector<std::int64_t>& seeds, std::vector<double>& drafts) {
        for (int k : of.cases) {
          seeds.push_back(cases[k].seed);
          drafts.push_back(results[k].pass.draft_mean);
        }
      };
      std::vector<std::int64_t> base_seeds, seeds;
      std::vector<double> base_drafts, drafts;
      seeds_and_drafts(base, base_seeds, base_drafts);
      seeds_and_drafts(g, seeds, drafts);
      g.effect = paired_difference(base_seeds, base_drafts, seeds, drafts);
      g.has_effect = g.effect.n > 0;
    }

  return groups;
}

void write_cases_csv(const std::vector<SweepSetting>& settings, const std::vector<SweepCase>& cases,
                     const std::vector<CaseResult>& results, const std::vector<std::string>& labels,
                     const std::string& root) {
  // cases.csv: one row per case.
  std::ostringstream cc;
  cc << "case,scene,setting,seed,finished,draft_N,draft_signal_sd_N,vertical_N,lateral_N,bonds_broken,wall_s,folder\n";
  for (const SweepCase& c : cases) {
    const CaseResult& r = results[c.index];
    cc << c.index << ',' << csv_field(labels[c.scene]) << ',' << csv_field(settings[c.setting].label) << ',' << c.seed << ','
       << (r.done ? 1 : 0);
    if (r.done)
      cc << ',' << num(r.pass.draft_mean, "%.10g") << ',' << num(r.pass.draft_std, "%.10g") << ','
         << num(r.pass.vertical_mean, "%.10g") << ',' << num(r.pass.lateral_mean, "%.10g") << ',' << r.pass.bonds_broken
         << ',' << num(r.pass.wall_seconds, "%.1f");
    else
      cc << ",,,,,,";
    cc << ',' << csv_field(c.dir) << '\n';
  }
  write_file_atomically((fs::path(root) / "cases.csv").string(), cc.str());

}

void write_setting_tables(const SweepSpec& spec, const std::vector<SweepSetting>& settings,
                          const std::vector<SweepCase>& cases, const std::vector<CaseResult>& results,
                          const std::vector<Group>& groups, const std::vector<std::string>& labels,
                          const std::string& root) {
  // sweep.csv: one row per setting and scene, over its seeds.
  std::ostringstream sc;
  sc << "scene,setting,n_seeds,draft_mean_N,draft_se_N,draft_sd_over_seeds_N,signal_sd_mean_N,vertical_mean_N,"
        "vertical_se_N,lateral_mean_N,bonds_broken_mean,effect_vs_base_N,effect_se_N\n";
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  std::ostringstream md;
  md << "| scene | setting | seeds | draft (N) | se (N) | sd over seeds (N) | effect vs base (N) | vertical (N) | bonds broken |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const Group& g : groups) {
    const std::string setting = settings[g.setting].label;
    if (g.draft.n == 0) {  // nothing finished yet: the row says so, with no numbers
      sc << csv_field(labels[g.scene]) << ',' << csv_field(setting) << ",0,,,,,,,,,,\n";
      md << "| " << labels[g.scene] << " | " << setting << " | 0 | not run yet | | | | | |\n";
      continue;
    }
    sc << csv_field(labels[g.scene]) << ',' << csv_field(setting) << ',' << g.draft.n << ',' << num(g.draft.mean, "%.10g") << ','
       << num(g.draft.se, "%.10g") << ',' << num(g.draft.sd, "%.10g") << ',' << num(g.signal_sd.mean, "%.10g") << ','
       << num(g.vertical.mean, "%.10g") << ',' << num(g.vertical.se, "%.10g") << ',' << num(g.lateral.mean, "%.10g")
       << ',' << num(g.bonds.mean, "%.10g") << ',';
    if (g.has_effect) sc << num(g.effect.mean, "%.10g") << ',' << num(g.effect.se, "%.10g");
    else sc << ',';
    sc << '\n';
    md << "| " << labels[g.scene] << " | " << setting << " | " << g.draft.n << " | " << num(g.draft.mean, "%.0f")
       << " | " << (g.draft.n > 1 ? num(g.draft.se, "%.0f") : "-") << " | "
       << (g.draft.n > 1 ? num(g.draft.sd, "%.0f") : "-") << " | "
       << (g.has_effect ? num(g.effect.mean, "%+.0f") + (g.effect.n > 1 ? " +- " + num(g.effect.se, "%.0f") : "") : "")
       << " | " << num(g.vertical.mean, "%.0f") << " | " << num(g.bonds.mean, "%.0f") << " |\n";
    nlohmann::ordered_json j;
    j["scene"] = labels[g.scene];
    j["scene_file"] = spec.scenes[g.scene];
    j["setting"] = setting;
    nlohmann::ordered_json keys = nlohmann::ordered_json::object();
    for (std::size_t k = 0; k < settings[g.setting].keys.size(); ++k)
      keys[settings[g.setting].keys[k]] = settings[g.setting].literals[k];
    j["keys"] = keys;
    j["seeds"] = nlohmann::ordered_json::array();
    for (int k : g.cases) j["seeds"].push_back(cases[k].seed);
    j["draft_mean_N"] = g.draft.mean;
    j["draft_se_N"] = g.draft.se;
    j["draft_sd_over_seeds_N"] = g.draft.sd;
    j["signal_sd_mean_N"] = g.signal_sd.mean;
    j["vertical_mean_N"] = g.vertical.mean;
    j["vertical_se_N"] = g.vertical.se;
    j["lateral_mean_N"] = g.lateral.mean;
    j["bonds_broken_mean"] = g.bonds.mean;
    if (g.has_effect) {
      j["effect_vs_base_N"] = g.effect.mean;
      j["effect_se_N"] = g.effect.se;
    }
    rows.push_back(j);
  }
  write_file_atomically((fs::path(root) / "sweep.csv").string(), sc.str());
  write_file_atomically((fs::path(root) / "sweep.md").string(),
                        "# " + spec.name + "\n\nMeans over bed seeds; se = sd / sqrt(n). Effects are paired by seed "
                                           "against the same scene's base.\n\n" + md.str());
  nlohmann::ordered_json doc;
  doc["sweep"] = spec.file;
  doc["name"] = spec.name;
  doc["rows"] = rows;
  std::size_t finished = 0;
  for (const CaseResult& r : results) finished += r.done ? 1 : 0;
  doc["cases"] = cases.size();
  doc["cases_finished"] = finished;
  write_file_atomically((fs::path(root) / "sweep.json").string(), doc.dump(2) + "\n");

}

void draw_sweep_plots(const SweepSpec& spec, const std::vector<SweepSetting>& settings,
                      const std::vector<Group>& groups, const std::vector<std::string>& labels,
                      const std::string& root) {
  // Plots: draft against each numeric factor (the base at its own value), error bars one se.
  auto plot_factor = [&](const std::string& title, const std::string& x_label, const std::string& file,
                         auto x_of) {
    Plot plot;
    plot.title = title;
    plot.x_label = x_label;
    plot.y_label = "draft force (N), mean over seeds +- 1 se";
    for (std::size_t sc_i = 0; sc_i < spec.scenes.size(); ++sc_i) {
      PlotSeries ser{labels[sc_i], {}, {}, true, {}};
      std::vector<std::array<double, 3>> pts;
      for (const Group& g : groups) {
        if (g.scene != static_cast<int>(sc_i) || g.draft.n == 0) continue;
        const double x = x_of(g);
        if (std::isfinite(x)) pts.push_back({x, g.draft.mean, g.draft.se});
      }
      std::sort(pts.begin(), pts.end());
      for (const auto& p : pts) {
        ser.x.push_back(p[0]);
        ser.y.push_back(p[1]);
        ser.y_error.push_back(p[2]);
      }
      if (!ser.x.empty()) plot.series.push_back(ser);
    }
    if (!plot.series.empty()) draw_plot(plot, (fs::path(root) / file).string());
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (spec.factors.empty()) {
    plot_factor(spec.name + ": draft of each base scene", "base scene", "sweep.png",
                [&](const Group& g) { return static_cast<double>(g.scene); });
  }
  for (std::size_t f = 0; f < spec.factors.size(); ++f) {
    if (!std::isfinite(spec.factors[f].numbers[0])) continue;
    if (spec.grid && f > 0) continue;  // a grid is plotted against its first factor
    plot_factor(spec.name + ": draft against " + spec.factors[f].label, spec.factors[f].label,
                "sweep_" + sweep_folder_name(spec.factors[f].label) + ".png", [&](const Group& g) {
                  const SweepSetting& s = settings[g.setting];
                  if (spec.grid) return s.number;
                  if (s.factor == static_cast<int>(f)) return s.number;
                  if (s.factor >= 0) return nan;
                  return spec.base_values[g.scene][f];  // the base, at its own value
                });
  }
}

void write_tables(const SweepSpec& spec, const std::vector<SweepSetting>& settings, const std::vector<SweepCase>& cases,
                  const std::vector<CaseResult>& results, const std::string& root) {
  const std::vector<std::string> labels = sweep_scene_labels(spec.scenes);
  const std::vector<Group> groups = group_cases(spec, settings, cases, results);
  write_cases_csv(settings, cases, results, labels, root);
  write_setting_tables(spec, settings, cases, results, groups, labels, root);
  draw_sweep_plots(spec, settings, groups, labels, root);
}

// A sweep as planned for the command: its cases and each case's scene, loaded first so that
// a mistake in any of them stops the sweep before any work.
struct PlannedSweep {
  SweepSpec spec;
  std::string root;
  std::vector<SweepSetting> settings;
  std::vector<SweepCase> cases;
  std::vector<std::string> labels;
  std::vector<Scene> scenes;
  std::string describe(const SweepCase& c) const {
    return labels[c.scene] + " " + settings[c.setting].label + (c.seed >= 0 ? " seed " + std::to_string(c.seed) : "");
  }
};

PlannedSweep plan_sweep(const SweepOptions& o) {
  PlannedSweep p;
  p.spec = load_sweep(o.file);
  p.root = out_dir(p.spec, o);
  p.settings = sweep_settings(p.spec);
  p.cases = sweep_cases(p.spec, p.settings, p.root);
  p.labels = sweep_scene_labels(p.spec.scenes);
  if (o.case_index >= static_cast<int>(p.cases.size()))
    throw std::invalid_argument("--case " + std::to_string(o.case_index) + ": the sweep has " +
                                std::to_string(p.cases.size()) + " cases (0.." + std::to_string(p.cases.size() - 1) + ")");
  for (const SweepCase& c : p.cases)
    p.scenes.push_back(load_scene(p.spec.scenes[c.scene], c.overlay,
                                  o.file + " (case " + std::to_string(c.index) + ", " + p.settings[c.setting].label + ")"));
  return p;
}

// The cases this command runs: those asked for, not finished or failed before (unless told to
// overwrite); a case whose folder holds another scene's results is refused.
std::vector<int> cases_to_run(const PlannedSweep& p, const SweepOptions& o) {
  std::vector<int> to_run;
  for (const SweepCase& c : p.cases) {
    if (o.case_index >= 0 && c.index != o.case_index) continue;
    const CaseState state = case_state(c.dir, p.scenes[c.index]);
    if (o.case_index >= 0 && state == CaseState::failed && !o.overwrite)
      throw std::runtime_error("sweep case " + std::to_string(c.index) + " (" + p.describe(c) + ") failed before (" +
                               c.dir + "/failed.txt); pass --overwrite to run it again");
    if (o.collect || ((state == CaseState::finished || state == CaseState::failed) && !o.overwrite)) continue;
    if (state == CaseState::stale && !o.overwrite)
      throw std::runtime_error("sweep case " + std::to_string(c.index) + " (" + p.describe(c) + "): " + c.dir +
                               " holds the results of another scene (the sweep or its base scene changed since); "
                               "nothing was changed. Pass --overwrite to run it again, or --out to write elsewhere");
    to_run.push_back(c.index);
  }
  return to_run;
}

// Runs the cases, with the sweep's ETA; a case that fails (an unstable setting, say) is
// recorded and the sweep goes on: the other cases do not depend on it. Returns the failures.
int run_sweep_cases(const PlannedSweep& p, const SweepOptions& o, const std::vector<int>& to_run,
                    std::vector<CaseResult>& results) {
  const auto t0 = std::chrono::steady_clock::now();
  int failures = 0;
  for (std::size_t n = 0; n < to_run.size(); ++n) {
    const SweepCase& c = p.cases[to_run[n]];
    if (!o.quiet) {
      std::string eta;
      if (n > 0) {
        const double spent = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double left = spent / static_cast<double>(n) * static_cast<double>(to_run.size() - n);
        eta = ", the sweep's ETA " + std::to_string(static_cast<int>(std::lround(left / 60.0))) + " min";
      }
      std::fprintf(stderr, "== sweep case %d (%zu of %zu to run%s): %s\n", c.index, n + 1, to_run.size(), eta.c_str(),
                   p.describe(c).c_str());
    }
    nlohmann::ordered_json j;
    j["sweep"] = o.file;
    j["case"] = c.index;
    j["scene"] = p.spec.scenes[c.scene];
    j["setting"] = p.settings[c.setting].label;
    j["seed"] = c.seed;
    j["overlay"] = c.overlay;
    try {
      results[c.index] = {true, run_case(p.scenes[c.index], c.dir, j, o.quiet, o.overwrite)};
    } catch (const std::exception& e) {
      std::fprintf(stderr, "== sweep case %d failed: %s\n", c.index, e.what());
      ++failures;
    }
  }
  return failures;
}

// The tables, from every finished case on disk; the number of cases not finished.
std::size_t collect_sweep(const PlannedSweep& p, std::vector<CaseResult>& results) {
  std::size_t missing = 0;
  for (const SweepCase& c : p.cases) {
    if (results[c.index].done) continue;
    if (case_state(c.dir, p.scenes[c.index]) == CaseState::finished)
      results[c.index] = {true, read_pass(c.dir)};
    else
      ++missing;
  }
  fs::create_directories(p.root);
  write_tables(p.spec, p.settings, p.cases, results, p.root);
  return missing;
}

}  // namespace

int run_sweep_command(const SweepOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const PlannedSweep p = plan_sweep(o);
  std::vector<PlannedCase> plan;
  for (const SweepCase& c : p.cases)
    if (o.case_index < 0 || c.index == o.case_index)
      plan.push_back({c.index, p.describe(c), p.scenes[c.index], c.dir,
                      case_state(c.dir, p.scenes[c.index]) == CaseState::finished});
  if (o.dry_run) {
    std::printf("%s", describe_plan("sweep " + o.file, plan, o.threads, o.json).c_str());
    return 0;
  }
  if (!o.list && !o.collect && !o.quiet) warn_if_disk_is_short(plan, o.threads);
  if (o.list) {
    for (const SweepCase& c : p.cases)
      std::printf("%4d  %-40s %s  [%s]\n", c.index, p.describe(c).c_str(), c.dir.c_str(),
                  case_state_name(case_state(c.dir, p.scenes[c.index])));
    return 0;
  }
  if (!o.collect) claim_output_folder(p.root, FolderPolicy::resume);  // cases share it; each claims its own folder
  std::vector<CaseResult> results(p.cases.size());
  const int failures = run_sweep_cases(p, o, cases_to_run(p, o), results);
  if (o.case_index >= 0) return failures > 0 ? 1 : 0;
  const std::size_t missing = collect_sweep(p, results);
  std::printf("sweep %s: %zu cases, %zu finished; %s/sweep.csv, sweep.md, cases.csv\n", p.spec.name.c_str(),
              p.cases.size(), p.cases.size() - missing, p.root.c_str());
  if (missing > 0)
    std::printf("  %zu cases not finished (soilbin sweep %s --list); the tables hold the finished ones\n", missing,
                o.file.c_str());
  return failures > 0 ? 1 : 0;
}

}  // namespace soilbin
