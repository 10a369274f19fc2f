#include "app/study.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "app/output_folder.hpp"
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

std::string case_dir(const std::string& root, const Study& s, double value) {
  char name[64];
  std::snprintf(name, sizeof name, "%s-%.6g", s.parameter.c_str(), value);
  return (fs::path(root) / "calibration" / name).string();
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// The study's folder: claimed whole for a whole study (an earlier one is refused unless
// --overwrite); shared by the cases of an array job, each of which claims its own folder.
void claim_study_folder(const std::string& root, const StudyOptions& o) {
  if (o.collect) return;
  if (o.case_index >= 0)
    claim_output_folder(root, FolderPolicy::resume);
  else
    claim_output_folder(root, o.overwrite ? FolderPolicy::overwrite : FolderPolicy::refuse);
}

PassResult run_or_read(const Scene& scene, const std::string& dir, const StudyOptions& o, const std::string& label) {
  if (o.collect) return read_pass(dir);
  if (!o.quiet) std::fprintf(stderr, "== %s\n", label.c_str());
  const bool replace_case = o.case_index >= 0 && o.overwrite;
  return run_pass(scene, dir, o.quiet, replace_case ? FolderPolicy::overwrite : FolderPolicy::refuse);
}

}  // namespace

// After the sweep: a bracketing root search on draft(value) - measured between the two
// neighbouring sweep values that straddle the measurement (Illinois regula falsi, which
// keeps the bracket and does not stall on one side). Each step is one more pass, appended
// to `rows` (marked refined). Draft is noisy, so the search stops at the tolerance or the
// step budget, whichever comes first; without a bracket it does nothing.
void refine_calibration(const Study& s, const StudyOptions& o, const Scene& base, const std::string& root,
                        std::vector<CalibrationRow>& rows) {
  if (s.refine <= 0 || rows.size() < 2) return;
  std::vector<CalibrationRow> sorted = rows;
  std::sort(sorted.begin(), sorted.end(), [](const CalibrationRow& a, const CalibrationRow& b) { return a.value < b.value; });
  int bracket = -1;
  for (std::size_t k = 0; k + 1 < sorted.size(); ++k)
    if ((sorted[k].draft - s.measured) * (sorted[k + 1].draft - s.measured) <= 0) {
      bracket = static_cast<int>(k);
      break;
    }
  if (bracket < 0) {
    if (!o.quiet) std::fprintf(stderr, "== refinement: no two neighbouring sweep values straddle the measured draft\n");
    return;
  }
  const double a = sorted[bracket].value, fa = sorted[bracket].draft - s.measured;
  const double b = sorted[bracket + 1].value, fb = sorted[bracket + 1].draft - s.measured;
  int step = 0;
  auto residual = [&](double v) {
    // Array jobs run the sweep only; collecting reads the refinement steps a whole run made.
    if (o.collect && !fs::exists(fs::path(case_dir(root, s, v)) / "summary.json"))
      throw std::out_of_range("not run");
    const PassResult r = run_or_read(with_parameter(base, s.parameter, v), case_dir(root, s, v), o,
                                     "refinement " + std::to_string(++step) + ": " + s.parameter + " = " + fmt("%g", v));
    rows.push_back({v, r.draft_mean, r.draft_std, relative_error(r.draft_mean, s.measured), 0.0, true});
    return r.draft_mean - s.measured;
  };
  try {
    illinois_search(residual, a, fa, b, fb, s.refine, s.refine_tolerance * s.measured);
  } catch (const std::out_of_range&) {
  }
}

std::vector<std::array<double, 2>> illinois_search(const std::function<double(double)>& f, double a, double fa,
                                                   double b, double fb, int steps, double tolerance) {
  std::vector<std::array<double, 2>> evaluated;
  if (std::min(std::abs(fa), std::abs(fb)) <= tolerance) return evaluated;
  for (int k = 0; k < steps; ++k) {
    const double v = fa == fb ? 0.5 * (a + b) : (a * fb - b * fa) / (fb - fa);
    const double fv = f(v);
    evaluated.push_back({v, fv});
    if (fv * fb < 0) {
      a = b;
      fa = fb;
    } else {
      fa *= 0.5;  // Illinois: the end kept twice has its weight halved, so it cannot stall
    }
    b = v;
    fb = fv;
    if (std::abs(fv) <= tolerance) break;
  }
  return evaluated;
}

double relative_error(double simulated, double measured) { return std::abs(simulated - measured) / measured; }

double chosen_value(const std::vector<CalibrationRow>& rows) {
  const auto best = std::min_element(rows.begin(), rows.end(), [](const CalibrationRow& a, const CalibrationRow& b) {
    return a.relative_error < b.relative_error;
  });
  if (best == rows.end()) throw std::runtime_error("calibration has no rows");
  return best->value;
}

std::vector<CalibrationRow> calibrate(const Study& s, const StudyOptions& o) {
  const std::string root = out_dir(s, o);
  const Scene base = load_scene(s.calibration_scene);
  std::vector<CalibrationRow> rows;
  for (std::size_t k = 0; k < s.values.size(); ++k) {
    if (o.case_index >= 0 && static_cast<std::size_t>(o.case_index) != k) continue;
    const double v = s.values[k];
    const PassResult r = run_or_read(with_parameter(base, s.parameter, v), case_dir(root, s, v), o,
                                     "calibration case " + std::to_string(k) + ": " + s.parameter + " = " + fmt("%g", v));
    rows.push_back({v, r.draft_mean, r.draft_std, relative_error(r.draft_mean, s.measured),
                    k < s.paper_values.size() ? s.paper_values[k] : 0.0, false});
  }
  if (o.case_index >= 0) return {};
  refine_calibration(s, o, base, root, rows);
  // calibration.csv and its plot.
  std::ostringstream csv;
  csv << s.parameter << ",draft_N,draft_std_N,relative_error,paper_draft_N,refined\n";
  for (const CalibrationRow& r : rows)
    csv << r.value << ',' << r.draft << ',' << r.draft_std << ',' << r.relative_error << ',' << r.paper << ','
        << (r.refined ? 1 : 0) << '\n';
  fs::create_directories(root);
  write_file_atomically((fs::path(root) / "calibration.csv").string(), csv.str());
  Plot plot;
  plot.title = "Calibration: simulated draft against particle stiffness";
  plot.x_label = "particle stiffness Kn = Ks (N/m)";
  plot.y_label = "draft force (N)";
  PlotSeries ours{"soilbin", {}, {}, true, {}}, paper{"paper (PFC3D)", {}, {}, true, {}};
  for (const CalibrationRow& r : rows) {
    ours.x.push_back(r.value);
    ours.y.push_back(r.draft);
    if (r.paper > 0) {
      paper.x.push_back(r.value);
      paper.y.push_back(r.paper);
    }
  }
  plot.series.push_back(ours);
  if (!paper.x.empty()) plot.series.push_back(paper);
  plot.lines.push_back({"measured " + fmt("%.0f", s.measured) + " N", s.measured});
  draw_plot(plot, (fs::path(root) / "calibration.png").string());
  return rows;
}

int run_calibrate_command(const StudyOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const Study s = load_study(o.file);
  if (o.case_index >= static_cast<int>(s.values.size()))
    throw std::invalid_argument("--case " + std::to_string(o.case_index) + ": the calibration has " +
                                std::to_string(s.values.size()) + " cases (0.." + std::to_string(s.values.size() - 1) + ")");
  claim_study_folder(out_dir(s, o), o);
  const auto rows = calibrate(s, o);
  if (rows.empty()) return 0;
  std::printf("%-10s %12s %10s %12s\n", s.parameter.c_str(), "draft (N)", "RE (%)", "paper (N)");
  for (const CalibrationRow& r : rows)
    std::printf("%-10g %12.0f %10.2f %12.0f\n", r.value, r.draft, 100 * r.relative_error, r.paper);
  std::printf("chosen %s = %g (measured %.0f N); %s/calibration.csv, calibration.png\n", s.parameter.c_str(),
              chosen_value(rows), s.measured, out_dir(s, o).c_str());
  return 0;
}

int run_study_command(const StudyOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const Study s = load_study(o.file);
  const std::string root = out_dir(s, o);
  const int n_cal = static_cast<int>(s.values.size());
  const int n_cases = n_cal + static_cast<int>(s.points.size());
  if (o.case_index >= n_cases)
    throw std::invalid_argument("--case " + std::to_string(o.case_index) + ": the study has " + std::to_string(n_cases) +
                                " cases (calibration 0.." + std::to_string(n_cal - 1) + ", points " +
                                std::to_string(n_cal) + ".." + std::to_string(n_cases - 1) + ")");
  claim_study_folder(root, o);
  if (o.case_index >= 0 && o.case_index < n_cal) {
    calibrate(s, o);
    return 0;
  }
  // The points need the chosen value: from the finished calibration when running one case.
  StudyOptions cal = o;
  if (o.case_index >= 0) {
    cal.case_index = -1;
    cal.collect = true;
  }
  const std::vector<CalibrationRow> rows = calibrate(s, cal);
  const double chosen = chosen_value(rows);
  std::vector<PassResult> results;
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const StudyPoint& p = s.points[k];
    const std::string dir = (fs::path(root) / "points" / p.name).string();
    if (o.case_index >= 0 && static_cast<std::size_t>(o.case_index - n_cal) != k) continue;
    results.push_back(run_or_read(with_parameter(load_scene(p.scene), s.parameter, chosen), dir, o,
                                  "point " + p.name + " with " + s.parameter + " = " + fmt("%g", chosen)));
  }
  if (o.case_index >= 0) return 0;
  write_study_report(s, root, rows, chosen, results);
  std::printf("study %s: chosen %s = %g; report in %s/report.md\n", s.name.c_str(), s.parameter.c_str(), chosen,
              root.c_str());
  for (std::size_t k = 0; k < s.points.size(); ++k)
    std::printf("  %-4s draft %7.0f N, measured %7.0f N, RE %5.2f %%\n", s.points[k].name.c_str(), results[k].draft_mean,
                s.points[k].measured, 100 * relative_error(results[k].draft_mean, s.points[k].measured));
  return 0;
}

}  // namespace soilbin
