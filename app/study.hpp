#pragma once
// The paper's procedure: sweep a soil parameter on the calibration tool against its measured
// draft, choose the value with the smallest relative error, then predict the other tools.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "app/pass.hpp"
#include "app/scene.hpp"

namespace soilbin {

struct StudyOptions {
  std::string file;
  std::string out;        // default output/<study name>
  int threads = 0;
  int case_index = -1;    // run this case alone (a cluster array task); -1: all
  bool collect = false;   // do not run: read finished cases and write the tables
  bool quiet = false;
  bool overwrite = false; // replace an earlier study's folder (or the case's, with --case)
};

struct CalibrationRow {
  double value, draft, draft_std, relative_error, paper;
  bool refined = false;  // a step of the root search after the sweep
};

// Relative error |simulated - measured| / measured.
double relative_error(double simulated, double measured);

// Runs (or collects) the calibration; returns its rows (empty when a single case ran).
std::vector<CalibrationRow> calibrate(const Study& study, const StudyOptions& options);

// Illinois regula falsi for a root of f in [a, b], f(a) = fa and f(b) = fb of opposite signs:
// at most `steps` evaluations, stopping once |f| <= tolerance. Returns the points evaluated
// (value, f) in order. The calibration's refinement (f: draft - measured, one pass each).
std::vector<std::array<double, 2>> illinois_search(const std::function<double(double)>& f, double a, double fa,
                                                   double b, double fb, int steps, double tolerance);

// The sweep value with the smallest relative error.
double chosen_value(const std::vector<CalibrationRow>& rows);

// report.md with the paper's Table 3 and Table 4 side by side with ours, and the figures
// (draft against travel for every point, their stable section, the calibration) (report.cpp).
void write_study_report(const Study& study, const std::string& root, const std::vector<CalibrationRow>& calibration,
                        double chosen, const std::vector<PassResult>& points);

int run_calibrate_command(const StudyOptions& options);
int run_study_command(const StudyOptions& options);

}  // namespace soilbin
