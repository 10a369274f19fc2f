#pragma once
// The paper's procedure: sweep a soil parameter on the calibration tool against its measured
// draft, choose the value with the smallest relative error, then predict the other tools,
// each draft replicated over the study's bed seeds.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "app/pass.hpp"
#include "app/scene.hpp"
#include "app/sweep.hpp"

namespace soilbin {

struct StudyOptions {
  std::string file;
  std::string out;        // default output/<study name>
  int threads = 0;
  int case_index = -1;    // run this case alone (a cluster array task, a session); -1: all not finished
  bool collect = false;   // do not run: read finished cases and write the tables
  bool partial = false;   // with collect: the tables of what is finished, while cases are missing
  bool list = false;      // print the cases and their state, run nothing
  bool dry_run = false;   // print what the cases not finished would need, run nothing
  bool json = false;      // the dry run as JSON
  bool quiet = false;
  bool overwrite = false; // run finished cases again
};

struct CalibrationRow {
  double value, draft, draft_std, relative_error, paper;
  bool refined = false;  // a step of the root search after the sweep
};

// One tool at one setting over the study's seeds: passes[0] on the first seed (its figures
// are the report's), the draft's mean and seed-to-seed standard error over all.
struct ReplicatedPass {
  std::vector<std::int64_t> seeds;
  std::vector<PassResult> passes;
  Replicates draft, vertical, lateral, bonds_broken;
};
ReplicatedPass replicated(const std::vector<std::int64_t>& seeds, const std::vector<PassResult>& passes);

// Relative error |simulated - measured| / measured.
double relative_error(double simulated, double measured);

// Illinois regula falsi for a root of f in [a, b], f(a) = fa and f(b) = fb of opposite signs:
// at most `steps` evaluations, stopping once |f| <= tolerance. Returns the points evaluated
// (value, f) in order. The calibration's refinement (f: draft - measured, one pass each).
std::vector<std::array<double, 2>> illinois_search(const std::function<double(double)>& f, double a, double fa,
                                                   double b, double fb, int steps, double tolerance);

// The sweep value with the smallest relative error.
double chosen_value(const std::vector<CalibrationRow>& rows);

// calibration.csv and calibration.png: the sweep's drafts against the parameter (report.cpp).
void write_calibration_files(const Study& study, const std::string& root, const std::vector<CalibrationRow>& rows);

// report.md and study.json with the paper's Table 3 and Table 4 side by side with ours, and the
// figures (draft against travel for every point, their stable section, the calibration)
// (report.cpp). `at_chosen` is the calibration tool at the chosen value over the seeds.
// A report of a study not finished: the cases still missing and the points left out for want of
// any finished pass. Its files are report-partial.md and study-partial.json.
struct PartialReport {
  std::vector<int> missing_cases;
  std::vector<std::string> points_left_out;
};
void write_study_report(const Study& study, const std::string& root, const std::vector<CalibrationRow>& calibration,
                        double chosen, const ReplicatedPass& at_chosen, const std::vector<ReplicatedPass>& points,
                        const PartialReport* partial = nullptr);

int run_calibrate_command(const StudyOptions& options);
int run_study_command(const StudyOptions& options);

}  // namespace soilbin
