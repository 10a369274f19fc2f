// `soilbin calibrate` and `soilbin study`: the paper's procedure as numbered cases, each one
// pass in its own case folder (app/case_folder.hpp), so that a study may be split over
// sessions or a cluster (--case K), resumed, and collected (--collect).
//
// The cases, in order: the sweep of the parameter on the calibration tool (first seed), the
// refinement's steps (each needs the ones before it), the calibration tool at the chosen
// value on the other seeds, then every point on every seed.
#include "app/study.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "app/case_folder.hpp"
#include "app/output_folder.hpp"
#include "app/resources.hpp"
#include "render/plot.hpp"
#include "sim/checkpoint.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

std::string out_dir(const Study& study, const StudyOptions& o) {
  // output/<folder>-<file>, as for the other commands: quick and paper studies do not collide.
  return o.out.empty() ? (fs::path("output") / fs::path(study.file).parent_path().filename()).string() + "-" +
                             fs::path(study.file).stem().string()
                       : o.out;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string seed_suffix(std::int64_t seed) { return "-seed-" + std::to_string(seed); }

// The study's cases and their passes, read when finished and run when asked for.
class StudyRun {
 public:
  StudyRun(const Study& s, const StudyOptions& o) : s_(s), o_(o), root_(out_dir(s, o)), listing_(o.list || o.dry_run) {
    seeds_ = s.seeds.empty() ? std::vector<std::int64_t>{-1} : s.seeds;
    n_sweep_ = static_cast<int>(s.values.size());
    n_refine_ = s.refine;
    n_chosen_ = static_cast<int>(seeds_.size()) - 1;
    n_points_ = static_cast<int>(s.points.size() * seeds_.size());
  }

  const std::string& root() const { return root_; }
  int calibration_cases() const { return n_sweep_ + n_refine_; }
  int cases() const { return n_sweep_ + n_refine_ + n_chosen_ + n_points_; }
  std::int64_t first_seed() const { return seeds_.front(); }

  std::string ranges() const {
    std::ostringstream r;
    r << "sweep 0.." << n_sweep_ - 1;
    if (n_refine_ > 0) r << ", refinement " << n_sweep_ << ".." << n_sweep_ + n_refine_ - 1;
    if (n_chosen_ > 0) r << ", the chosen value on the other seeds " << calibration_cases() << ".."
                         << calibration_cases() + n_chosen_ - 1;
    if (n_points_ > 0) r << ", points " << calibration_cases() + n_chosen_ << ".." << cases() - 1;
    return r.str();
  }

  std::string calibration_dir(double value, std::int64_t seed = -1) const {
    char name[96];
    std::snprintf(name, sizeof name, "%s-%.6g", s_.parameter.c_str(), value);
    return (fs::path(root_) / "calibration" / (name + (seed >= 0 ? seed_suffix(seed) : std::string()))).string();
  }
  std::string point_dir(const StudyPoint& p, int seed_index) const {
    return (fs::path(root_) / "points" / (p.name + (seed_index > 0 ? seed_suffix(seeds_[seed_index]) : std::string())))
        .string();
  }

  // The calibration: the sweep, then the refinement; complete when no case it needs is missing.
  struct Calibration {
    std::vector<CalibrationRow> rows;
    std::map<double, PassResult> passes;  // by value, on the first seed
    bool complete = true;
    int first_missing = -1;
  };

  Calibration calibrate() {
    Calibration c;
    const std::int64_t seed = first_seed();
    for (int k = 0; k < n_sweep_; ++k) {
      const double v = s_.values[k];
      const auto r = pass(k, study_scene(s_, s_.calibration_scene, v, seed), calibration_dir(v),
                          "calibration case " + std::to_string(k) + ": " + s_.parameter + " = " + fmt("%g", v), "sweep");
      if (!r) {
        note_missing(c, k);
        continue;
      }
      c.passes[v] = *r;
      c.rows.push_back({v, r->draft_mean, r->draft_std, relative_error(r->draft_mean, s_.measured),
                        static_cast<std::size_t>(k) < s_.paper_values.size() ? s_.paper_values[k] : 0.0, false});
    }
    if (c.complete) refine(c);
    return c;
  }

  // The calibration tool at the chosen value and every point, over the seeds.
  ReplicatedPass at_chosen(const Calibration& c, double chosen) {
    std::vector<PassResult> passes{c.passes.at(chosen)};
    std::vector<std::int64_t> seeds{seeds_[0]};
    for (int j = 1; j < static_cast<int>(seeds_.size()); ++j) {
      const int n = calibration_cases() + j - 1;
      const auto r = pass(n, study_scene(s_, s_.calibration_scene, chosen, seeds_[j]), calibration_dir(chosen, seeds_[j]),
                          "case " + std::to_string(n) + ": the calibration tool at " + s_.parameter + " = " +
                              fmt("%g", chosen) + ", seed " + std::to_string(seeds_[j]), "chosen");
      if (r) {
        passes.push_back(*r);
        seeds.push_back(seeds_[j]);
      } else {
        missing_.push_back(n);
      }
    }
    return replicated(seeds, passes);
  }

  std::vector<ReplicatedPass> points(double chosen) {
    std::vector<ReplicatedPass> out;
    for (std::size_t k = 0; k < s_.points.size(); ++k) {
      std::vector<PassResult> passes;
      std::vector<std::int64_t> seeds;
      for (int j = 0; j < static_cast<int>(seeds_.size()); ++j) {
        const int n = calibration_cases() + n_chosen_ + static_cast<int>(k * seeds_.size()) + j;
        const auto r = pass(n, study_scene(s_, s_.points[k].scene, chosen, seeds_[j]), point_dir(s_.points[k], j),
                            "case " + std::to_string(n) + ": point " + s_.points[k].name + " with " + s_.parameter +
                                " = " + fmt("%g", chosen) + (seeds_[j] >= 0 ? ", seed " + std::to_string(seeds_[j]) : ""),
                            "point " + s_.points[k].name);
        if (r) {
          passes.push_back(*r);
          seeds.push_back(seeds_[j]);
        } else {
          missing_.push_back(n);
        }
      }
      out.push_back(replicated(seeds, passes));
    }
    return out;
  }

  bool ran_target() const { return ran_target_; }
  const std::vector<int>& missing() const { return missing_; }

  // --list: every case and its state (the later ones wait for the calibration's choice).
  void list(const Calibration& c) {
    std::printf("study %s: %d cases (%s)\n", s_.file.c_str(), cases(), ranges().c_str());
    const std::int64_t seed = first_seed();
    for (int k = 0; k < n_sweep_; ++k) {
      const std::string dir = calibration_dir(s_.values[k]);
      std::printf("%4d  %-44s %s  [%s]\n", k, (s_.parameter + " = " + fmt("%g", s_.values[k])).c_str(), dir.c_str(),
                  case_state_name(case_state(dir, study_scene(s_, s_.calibration_scene, s_.values[k], seed))));
    }
    for (int j = 0; j < n_refine_; ++j) {
      const bool done = j < static_cast<int>(c.rows.size()) - n_sweep_;
      std::printf("%4d  refinement step %-28d %s\n", n_sweep_ + j, j + 1,
                  done ? ("[finished: " + s_.parameter + " = " + fmt("%g", c.rows[n_sweep_ + j].value) + "]").c_str()
                       : "[after the steps before it, unless the search has converged]");
    }
    const bool known = c.complete && !c.rows.empty();
    const double chosen = known ? chosen_value(c.rows) : 0.0;
    for (int j = 1; j < static_cast<int>(seeds_.size()); ++j) {
      const int n = calibration_cases() + j - 1;
      const std::string what = "calibration tool, seed " + std::to_string(seeds_[j]);
      if (!known) {
        std::printf("%4d  %-44s [waits for the calibration]\n", n, what.c_str());
        continue;
      }
      const std::string dir = calibration_dir(chosen, seeds_[j]);
      std::printf("%4d  %-44s %s  [%s]\n", n, what.c_str(), dir.c_str(),
                  case_state_name(case_state(dir, study_scene(s_, s_.calibration_scene, chosen, seeds_[j]))));
    }
    for (std::size_t k = 0; k < s_.points.size(); ++k)
      for (int j = 0; j < static_cast<int>(seeds_.size()); ++j) {
        const int n = calibration_cases() + n_chosen_ + static_cast<int>(k * seeds_.size()) + j;
        const std::string what = s_.points[k].name + (seeds_[j] >= 0 ? ", seed " + std::to_string(seeds_[j]) : "");
        if (!known) {
          std::printf("%4d  %-44s [waits for the calibration]\n", n, what.c_str());
          continue;
        }
        const std::string dir = point_dir(s_.points[k], j);
        std::printf("%4d  %-44s %s  [%s]\n", n, what.c_str(), dir.c_str(),
                    case_state_name(case_state(dir, study_scene(s_, s_.points[k].scene, chosen, seeds_[j]))));
      }
    if (known) std::printf("chosen %s = %g\n", s_.parameter.c_str(), chosen);
  }

  // --dry-run: every case and its scene; where the calibration's choice is not known yet, the
  // sweep's middle value stands in for it (and each refinement step is counted).
  std::vector<PlannedCase> plan(const Calibration& c) const {
    std::vector<PlannedCase> out;
    const bool known = c.complete && !c.rows.empty();
    const double stand_in = known ? chosen_value(c.rows) : s_.values[s_.values.size() / 2];
    auto add = [&](int n, const std::string& what, double value, const std::string& scene, std::int64_t seed,
                   const std::string& dir) {
      const Scene sc = study_scene(s_, scene, value, seed);
      out.push_back({n, what, sc, dir, case_state(dir, sc) == CaseState::finished});
    };
    for (int k = 0; k < n_sweep_; ++k)
      add(k, s_.parameter + " = " + fmt("%g", s_.values[k]), s_.values[k], s_.calibration_scene, first_seed(),
          calibration_dir(s_.values[k]));
    for (int j = 0; j < n_refine_; ++j) {
      const bool done = j < static_cast<int>(c.rows.size()) - n_sweep_;
      const double v = done ? c.rows[n_sweep_ + j].value : stand_in;
      add(n_sweep_ + j, "refinement step " + std::to_string(j + 1), v, s_.calibration_scene, first_seed(),
          done ? calibration_dir(v) : root_ + "/calibration/(refinement step)");
    }
    for (int j = 1; j < static_cast<int>(seeds_.size()); ++j)
      add(calibration_cases() + j - 1, "calibration tool, seed " + std::to_string(seeds_[j]), stand_in,
          s_.calibration_scene, seeds_[j], calibration_dir(stand_in, seeds_[j]));
    for (std::size_t k = 0; k < s_.points.size(); ++k)
      for (int j = 0; j < static_cast<int>(seeds_.size()); ++j)
        add(calibration_cases() + n_chosen_ + static_cast<int>(k * seeds_.size()) + j,
            s_.points[k].name + (seeds_[j] >= 0 ? ", seed " + std::to_string(seeds_[j]) : ""), stand_in,
            s_.points[k].scene, seeds_[j], point_dir(s_.points[k], j));
    return out;
  }

 private:
  void note_missing(Calibration& c, int n) {
    c.complete = false;
    if (c.first_missing < 0) c.first_missing = n;
    missing_.push_back(n);
  }

  // Case n's pass: read when finished (for this very scene), run when it is asked for (every
  // case, or this one), else nothing.
  std::optional<PassResult> pass(int n, const Scene& scene, const std::string& dir, const std::string& label,
                                 const std::string& role) {
    const CaseState state = case_state(dir, scene);
    const bool asked = !o_.collect && !listing_ && (o_.case_index < 0 || o_.case_index == n);
    if (state == CaseState::finished && !(asked && o_.overwrite)) {
      if (o_.case_index == n && !o_.quiet) std::fprintf(stderr, "== %s: finished before, read from %s\n", label.c_str(), dir.c_str());
      if (o_.case_index == n) ran_target_ = true;
      return read_pass(dir);
    }
    if (!asked) return std::nullopt;
    if ((state == CaseState::stale || state == CaseState::failed) && !o_.overwrite)
      throw std::runtime_error("study case " + std::to_string(n) + ": " + dir + " is " + case_state_name(state) +
                               "; nothing was changed. Pass --overwrite to run it again, or --out to write elsewhere");
    if (!o_.quiet) std::fprintf(stderr, "== %s\n", label.c_str());
    nlohmann::ordered_json record;
    record["study"] = s_.file;
    record["case"] = n;
    record["role"] = role;
    record["scene"] = scene.file;
    record["set"] = s_.set;
    if (o_.case_index == n) ran_target_ = true;
    return run_case(scene, dir, record, o_.quiet, o_.overwrite);
  }

  // After the sweep: a bracketing root search on draft(value) - measured between the two
  // neighbouring sweep values that straddle the measurement (Illinois regula falsi, which
  // keeps the bracket and does not stall on one side). Each step is one more case. Draft is
  // noisy, so the search stops at the tolerance or the step budget, whichever comes first;
  // without a bracket it does nothing.
  void refine(Calibration& c) {
    if (n_refine_ <= 0 || c.rows.size() < 2) return;
    std::vector<CalibrationRow> sorted = c.rows;
    std::sort(sorted.begin(), sorted.end(), [](const CalibrationRow& a, const CalibrationRow& b) { return a.value < b.value; });
    int bracket = -1;
    for (std::size_t k = 0; k + 1 < sorted.size(); ++k)
      if ((sorted[k].draft - s_.measured) * (sorted[k + 1].draft - s_.measured) <= 0) {
        bracket = static_cast<int>(k);
        break;
      }
    if (bracket < 0) {
      if (!o_.quiet && !listing_)
        std::fprintf(stderr, "== refinement: no two neighbouring sweep values straddle the measured draft\n");
      return;
    }
    const double a = sorted[bracket].value, fa = sorted[bracket].draft - s_.measured;
    const double b = sorted[bracket + 1].value, fb = sorted[bracket + 1].draft - s_.measured;
    int step = 0;
    struct NotRun {};
    auto residual = [&](double v) {
      const int n = n_sweep_ + step++;
      const auto r = pass(n, study_scene(s_, s_.calibration_scene, v, first_seed()), calibration_dir(v),
                          "refinement " + std::to_string(step) + " (case " + std::to_string(n) + "): " + s_.parameter +
                              " = " + fmt("%g", v), "refinement");
      if (!r) {
        note_missing(c, n);
        throw NotRun{};
      }
      c.passes[v] = *r;
      c.rows.push_back({v, r->draft_mean, r->draft_std, relative_error(r->draft_mean, s_.measured), 0.0, true});
      return r->draft_mean - s_.measured;
    };
    try {
      illinois_search(residual, a, fa, b, fb, n_refine_, s_.refine_tolerance * s_.measured);
    } catch (const NotRun&) {
    }
  }

  const Study& s_;
  const StudyOptions& o_;
  std::string root_;
  std::vector<std::int64_t> seeds_;
  int n_sweep_ = 0, n_refine_ = 0, n_chosen_ = 0, n_points_ = 0;
  bool listing_ = false;  // --list: read what is finished, run nothing
  bool ran_target_ = false;
  std::vector<int> missing_;
};

std::string case_list(const std::vector<int>& cases) {
  std::string out;
  for (int n : cases) out += (out.empty() ? "" : ", ") + std::to_string(n);
  return out;
}

Study load_for(const StudyOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  return load_study(o.file);
}

}  // namespace

int run_calibrate_command(const StudyOptions& o) {
  const Study s = load_for(o);
  StudyRun run(s, o);
  if (o.case_index >= run.calibration_cases())
    throw std::invalid_argument("--case " + std::to_string(o.case_index) + ": the calibration has " +
                                std::to_string(run.calibration_cases()) + " cases (0.." +
                                std::to_string(run.calibration_cases() - 1) + ")");
  if (!o.collect && !o.list && !o.dry_run) claim_output_folder(run.root(), FolderPolicy::resume);  // cases share it
  const auto c = run.calibrate();
  if (o.dry_run) {
    std::vector<PlannedCase> plan = run.plan(c);
    plan.resize(static_cast<std::size_t>(run.calibration_cases()));
    std::printf("%s", describe_plan("the calibration of " + s.file, plan, o.threads, o.json).c_str());
    return 0;
  }
  if (o.list) {
    run.list(c);
    return 0;
  }
  if (o.case_index >= 0) return 0;
  if (!c.complete)
    throw std::runtime_error("calibration of " + s.file + ": cases " + case_list(run.missing()) + " are not finished");
  write_calibration_files(s, run.root(), c.rows);
  const std::string unit = s.unit.empty() ? "" : " " + s.unit;
  std::printf("%-14s %12s %10s %12s\n", s.parameter.c_str(), "draft (N)", "RE (%)", "paper (N)");
  for (const CalibrationRow& r : c.rows)
    std::printf("%-14g %12.0f %10.2f %12.0f\n", r.value, r.draft, 100 * r.relative_error, r.paper);
  std::printf("chosen %s = %g%s (measured %.0f N); %s/calibration.csv, calibration.png\n", s.parameter.c_str(),
              chosen_value(c.rows), unit.c_str(), s.measured, run.root().c_str());
  return 0;
}

namespace {

// The tables of a study not finished, over the seeds finished: the points with no finished pass
// are left out, and the report says which cases are missing.
int write_partial_report(const Study& s, const StudyRun& run, const std::vector<CalibrationRow>& rows, double chosen,
                         const ReplicatedPass& at_chosen, const std::vector<ReplicatedPass>& points) {
  Study finished = s;
  finished.points.clear();
  std::vector<ReplicatedPass> finished_points;
  PartialReport partial;
  partial.missing_cases = run.missing();
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    if (points[k].passes.empty()) {
      partial.points_left_out.push_back(s.points[k].name);
      continue;
    }
    finished.points.push_back(s.points[k]);
    finished_points.push_back(points[k]);
  }
  write_study_report(finished, run.root(), rows, chosen, at_chosen, finished_points, &partial);
  std::printf("study %s: partial, cases %s not finished; report in %s/report-partial.md\n", s.name.c_str(),
              case_list(run.missing()).c_str(), run.root().c_str());
  return 0;
}

}  // namespace

int run_study_command(const StudyOptions& o) {
  const Study s = load_for(o);
  StudyRun run(s, o);
  if (o.case_index >= run.cases())
    throw std::invalid_argument("--case " + std::to_string(o.case_index) + ": the study has " +
                                std::to_string(run.cases()) + " cases (" + run.ranges() + ")");
  if (!o.collect && !o.list && !o.dry_run) {
    claim_output_folder(run.root(), FolderPolicy::resume);  // cases share it
    if (!o.quiet && o.case_index < 0) warn_if_disk_is_short(run.plan(StudyRun::Calibration{}), o.threads);
  }
  const auto c = run.calibrate();
  if (o.dry_run) {
    std::printf("%s", describe_plan("study " + s.file, run.plan(c), o.threads, o.json).c_str());
    return 0;
  }
  if (o.list) {
    run.list(c);
    return 0;
  }
  if (o.case_index >= 0 && o.case_index < run.calibration_cases()) {
    if (!run.ran_target() && o.case_index >= static_cast<int>(s.values.size()) && c.complete)
      std::fprintf(stderr, "== case %d: the refinement converged (or found no bracket) before this step; nothing to run\n",
                   o.case_index);
    else if (!run.ran_target())
      throw std::runtime_error("study case " + std::to_string(o.case_index) + " needs case " +
                               std::to_string(c.first_missing) + " finished first (soilbin study " + s.file + " --list)");
    return 0;
  }
  if (!c.complete)
    throw std::runtime_error("study " + s.file + ": the calibration is not finished (cases " + case_list(run.missing()) +
                             "); the later cases need its choice (soilbin study " + s.file + " --list)");
  if (o.case_index < 0) write_calibration_files(s, run.root(), c.rows);
  const double chosen = chosen_value(c.rows);
  const ReplicatedPass at_chosen = run.at_chosen(c, chosen);
  const std::vector<ReplicatedPass> points = run.points(chosen);
  if (o.case_index >= 0) return 0;
  if (!run.missing().empty()) {
    if (o.partial && o.collect) return write_partial_report(s, run, c.rows, chosen, at_chosen, points);
    throw std::runtime_error("study " + s.file + ": cases " + case_list(run.missing()) +
                             " are not finished; nothing written (soilbin study " + s.file +
                             " --list; --collect --partial writes the tables of the finished ones)");
  }
  write_study_report(s, run.root(), c.rows, chosen, at_chosen, points);
  std::printf("study %s: chosen %s = %g; report in %s/report.md\n", s.name.c_str(), s.parameter.c_str(), chosen,
              run.root().c_str());
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const StudyPoint& p = s.points[k];
    const Replicates& d = points[k].draft;
    std::string spread = d.n > 1 ? " (se " + fmt("%.0f", d.se) + " N over " + std::to_string(d.n) + " seeds)" : "";
    const std::string full_se = p.full_scale_seeds > 1 ? " (se " + fmt("%.0f", p.full_scale_se) + " N)" : "";
    // A procedure check is not scored against the full-scale measurements (its report says why).
    std::string against = s.procedure_check
                              ? (p.full_scale > 0 ? "; soilbin at full scale " + fmt("%.0f", p.full_scale) + " N" + full_se : "")
                              : ", measured " + fmt("%.0f", p.measured) + " N, RE " +
                                    fmt("%.2f", 100 * relative_error(d.mean, p.measured)) + " %";
    std::printf("  %-4s draft %7.0f N%s%s\n", p.name.c_str(), d.mean, spread.c_str(), against.c_str());
  }
  return 0;
}

}  // namespace soilbin
