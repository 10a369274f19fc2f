// The study's report: tables in Markdown, figures in PNG, numbers as they came out.
#include <algorithm>
#include <functional>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/scene_tool.hpp"
#include "app/study.hpp"
#include "core/atomic_file.hpp"
#include "render/plot.hpp"
#include "render/tool_image.hpp"
#include "sim/checkpoint.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

std::string f(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

// Each point's pass on the first seed.
Plot draft_plot(const Study& s, const std::vector<PassResult>& points, double from, double to, bool window_only) {
  Plot plot;
  plot.title = window_only ? "Stable section: draft against travel" : "Draft against travel distance";
  plot.x_label = "travel of the tool's tip (m)";
  plot.y_label = "draft force (N)";
  for (std::size_t k = 0; k < points.size(); ++k) {
    PlotSeries ser;
    ser.label = s.points[k].name + " (mean " + f("%.0f", points[k].draft_mean) + " N)";
    for (const ForceRow& r : points[k].rows)
      if (!window_only || (r.tip >= from && r.tip <= to)) {
        ser.x.push_back(r.tip);
        ser.y.push_back(-r.fx);
      }
    plot.series.push_back(std::move(ser));
    if (window_only) plot.lines.push_back({s.points[k].name, points[k].draft_mean});
  }
  if (!window_only) {
    plot.shade_from = from;
    plot.shade_to = to;
    plot.shade_label = "stable section";
  }
  return plot;
}

// Whether the sweep's drafts reach the measured one from both sides (then two neighbouring
// values straddle it); if not, the choice is only the nearest end of the range.
bool measured_in_range(const std::vector<CalibrationRow>& cal, double measured) {
  bool below = false, above = false;
  for (const CalibrationRow& r : cal) {
    below = below || r.draft <= measured;
    above = above || r.draft >= measured;
  }
  return below && above;
}

nlohmann::ordered_json or_null(bool has, double v) { return has ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr); }

// A procedure check's full-scale numbers (Study::full_scale_study) in its study.json.
void add_full_scale(nlohmann::ordered_json& row, const StudyPoint& p) {
  row["full_scale_N"] = or_null(p.full_scale > 0, p.full_scale);
  row["full_scale_se_N"] = or_null(p.full_scale_seeds > 1, p.full_scale_se);
  row["full_scale_seeds"] = or_null(p.full_scale_seeds > 0, static_cast<double>(p.full_scale_seeds));
}

nlohmann::ordered_json full_scale_calibration_json(const Study& s) {
  const FullScaleCalibration& c = s.full_scale_calibration;
  return {{"study", s.full_scale_source}, {"parameter", c.parameter}, {"chosen", c.chosen},
          {"draft_N", c.draft}, {"draft_se_N", or_null(c.seeds > 1, c.se)}, {"n_seeds", c.seeds}};
}

// Tables 3 and 4 as numbers, for programs: what report.md prints, unrounded. Each draft is the
// mean over the study's seeds, with its seed-to-seed standard error (null for one seed).
nlohmann::ordered_json study_json(const Study& s, const std::vector<CalibrationRow>& cal, double chosen,
                                  const ReplicatedPass& at_chosen, const std::vector<ReplicatedPass>& points) {
  nlohmann::ordered_json j;
  j["study"] = s.file;
  j["name"] = s.name;
  j["parameter"] = s.parameter;
  j["parameter_keys"] = s.parameter_keys;
  j["unit"] = s.unit;
  j["set"] = s.set;
  j["seeds"] = s.seeds;
  j["procedure_check"] = s.procedure_check;
  if (s.procedure_check) j["full_scale_source"] = s.full_scale_source;
  auto replicates = [&](nlohmann::ordered_json& row, const ReplicatedPass& r) {
    row["draft_N"] = r.draft.mean;
    row["signal_sd_N"] = r.passes.empty() ? 0.0 : r.passes[0].draft_std;
    row["n_seeds"] = r.draft.n;
    row["seeds"] = r.seeds;
    nlohmann::ordered_json each = nlohmann::ordered_json::array();
    for (const PassResult& p : r.passes) each.push_back(p.draft_mean);
    row["drafts_N"] = each;
    row["seed_sd_N"] = or_null(r.draft.n > 1, r.draft.sd);
    row["draft_se_N"] = or_null(r.draft.n > 1, r.draft.se);
  };
  nlohmann::ordered_json t3;
  t3["scene"] = s.calibration_scene;
  t3["measured_N"] = s.measured;
  t3["rows"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < cal.size(); ++i) {
    const CalibrationRow& r = cal[i];
    nlohmann::ordered_json row;
    row["value"] = r.value;
    row["refined"] = r.refined;
    row["draft_N"] = r.draft;
    row["signal_sd_N"] = r.draft_std;
    row["n_seeds"] = 1;
    row["draft_se_N"] = nullptr;
    // A scaled scene is not scored against full-scale measurements.
    row["relative_error"] = or_null(!s.procedure_check, r.relative_error);
    if (s.procedure_check)
      row["full_scale_N"] = or_null(i < s.full_scale_values.size(), i < s.full_scale_values.size() ? s.full_scale_values[i] : 0.0);
    row["paper_N"] = r.paper > 0 ? nlohmann::ordered_json(r.paper) : nlohmann::ordered_json(nullptr);
    row["paper_relative_error"] =
        r.paper > 0 ? nlohmann::ordered_json(relative_error(r.paper, s.measured)) : nlohmann::ordered_json(nullptr);
    t3["rows"].push_back(row);
  }
  t3["chosen"] = chosen;
  t3["measured_in_range"] = measured_in_range(cal, s.measured);  // false: the choice is only the nearest end
  nlohmann::ordered_json at;
  replicates(at, at_chosen);
  at["relative_error"] = or_null(!s.procedure_check, relative_error(at_chosen.draft.mean, s.measured));
  t3["at_chosen"] = at;
  if (!s.full_scale_study.empty()) t3["full_scale"] = full_scale_calibration_json(s);
  j["table3"] = t3;
  nlohmann::ordered_json t4 = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < s.points.size() && k < points.size(); ++k) {
    const StudyPoint& p = s.points[k];
    const ReplicatedPass& r = points[k];
    nlohmann::ordered_json row;
    row["point"] = p.name;
    row["scene"] = p.scene;
    replicates(row, r);
    row["measured_N"] = p.measured;
    row["relative_error"] = or_null(!s.procedure_check, relative_error(r.draft.mean, p.measured));
    if (s.procedure_check) add_full_scale(row, p);
    row["paper_N"] = p.paper > 0 ? nlohmann::ordered_json(p.paper) : nlohmann::ordered_json(nullptr);
    row["paper_relative_error"] =
        p.paper > 0 ? nlohmann::ordered_json(relative_error(p.paper, p.measured)) : nlohmann::ordered_json(nullptr);
    row["vertical_N"] = r.vertical.mean;
    row["lateral_N"] = r.lateral.mean;
    row["bonds_broken"] = r.bonds_broken.mean;
    const DisturbedAreas& d = r.passes[0].disturbed;
    row["disturbed_area_cm2"] = {{"front_speed", d.front_speed},
                                 {"front_displacement", d.front_displacement},
                                 {"side_speed", d.side_speed},
                                 {"side_displacement", d.side_displacement}};
    t4.push_back(row);
  }
  j["table4"] = t4;
  return j;
}

std::string se_text(const Replicates& r) { return r.n > 1 ? f("%.0f", r.se) : std::string("-"); }

// Table 3 as the paper has it (relative errors against the measured draft), or in a procedure
// check the scaled drafts beside the full-scale ones, without relative errors.
void write_table3(std::ostringstream& md, const Study& s, const std::vector<CalibrationRow>& cal, double chosen,
                  const ReplicatedPass& at_chosen) {
  const std::string unit = s.unit.empty() ? "" : " (" + s.unit + ")";
  const std::string unit_after = s.unit.empty() ? "" : " " + s.unit;
  md << "## Calibration (Table 3)\n\n"
     << "Calibration tool: `" << s.calibration_scene << "`, measured draft " << f("%.0f", s.measured)
     << " N" << (s.procedure_check ? " (full scale)" : "") << ".\n\n";
  if (s.procedure_check) {
    md << "| " << s.parameter << unit << " | soilbin draft, this scaled scene (N) | sd (N) | soilbin at full scale (N) | paper draft (N) |\n"
       << "|---|---|---|---|---|\n";
    for (std::size_t i = 0; i < cal.size(); ++i) {
      const CalibrationRow& r = cal[i];
      md << "| " << f("%.4g", r.value) << (r.refined ? " (refined)" : "") << " | " << f("%.0f", r.draft) << " | "
         << f("%.0f", r.draft_std) << " | "
         << (i < s.full_scale_values.size() ? f("%.0f", s.full_scale_values[i]) : std::string("-")) << " | "
         << (r.paper > 0 ? f("%.0f", r.paper) : "-") << " |\n";
    }
    if (!s.full_scale_study.empty()) {
      const FullScaleCalibration& c = s.full_scale_calibration;
      md << "\nAt full scale the study beside this one calibrates " << c.parameter << " instead: it chose "
         << f("%.4g", c.chosen) << ", where the calibration tool draws **" << f("%.0f", c.draft) << " N"
         << (c.seeds > 1 ? " +- " + f("%.0f", c.se) + " N (standard error over " + std::to_string(c.seeds) + " bed seeds)" : std::string())
         << "** against the measured " << f("%.0f", s.measured) << " N (the full-scale study named under Table 4).\n";
    }
    md << "\nThe procedure's choice: **" << s.parameter << " = " << f("%.3g", chosen)
       << unit_after << "** (the draft nearest the measured one; on a scaled bed this only exercises the procedure).\n\n"
       << "![calibration](calibration.png)\n\n";
    return;
  }
  md << "| " << s.parameter << unit << " | soilbin draft (N) | sd (N) | RE (%) | paper draft (N) | paper RE (%) |\n"
     << "|---|---|---|---|---|---|\n";
  for (const CalibrationRow& r : cal)
    md << "| " << f("%.4g", r.value) << (r.refined ? " (refined)" : "") << " | " << f("%.0f", r.draft) << " | " << f("%.0f", r.draft_std) << " | "
       << f("%.2f", 100 * r.relative_error) << " | " << (r.paper > 0 ? f("%.0f", r.paper) : "-") << " | "
       << (r.paper > 0 ? f("%.2f", 100 * relative_error(r.paper, s.measured)) : "-") << " |\n";
  md << "\nThe sweep runs on one bed" << (s.seeds.empty() ? std::string() : " (seed " + std::to_string(s.seeds[0]) + ")")
     << "; sd is the draft's fluctuation over the stable section. Chosen: **" << s.parameter << " = "
     << f("%.3g", chosen) << unit_after << "** (smallest relative error)"
     << (s.parameter == "kn" ? "; the paper chose 1.1e4 N/m" : "") << ".\n\n";
  if (!cal.empty() && !measured_in_range(cal, s.measured)) {
    const bool all_above = cal.front().draft > s.measured;
    const auto nearest = std::min_element(cal.begin(), cal.end(), [](const CalibrationRow& a, const CalibrationRow& b) {
      return a.relative_error < b.relative_error;
    });
    md << "**The calibration does not meet the measurement:** every draft of the sweep is "
       << (all_above ? "above" : "below") << " the measured " << f("%.0f", s.measured) << " N, the nearest ("
       << f("%.0f", nearest->draft) << " N at " << s.parameter << " = " << f("%.3g", nearest->value) << unit_after << ") by "
       << f("%.1f", 100 * nearest->relative_error) << " %; the choice is that end of the range, not a match.\n\n";
  }
  if (at_chosen.draft.n > 1) {
    md << "At the chosen value over " << at_chosen.draft.n << " bed seeds: **" << f("%.0f", at_chosen.draft.mean)
       << " N, standard error " << f("%.0f", at_chosen.draft.se) << " N** (seed-to-seed sd " << f("%.0f", at_chosen.draft.sd)
       << " N; RE " << f("%.2f", 100 * relative_error(at_chosen.draft.mean, s.measured)) << " %).\n\n";
  }
  md << "![calibration](calibration.png)\n\n";
}

void write_table4(std::ostringstream& md, const Study& s, const std::vector<ReplicatedPass>& points) {
  md << "## Prediction for the four points (Table 4)\n\n";
  if (s.procedure_check) {
    md << "| point | soilbin draft, this scaled scene (N) | sd (N) | soilbin at full scale (N) | measured (N) | paper draft (N) |\n"
       << "|---|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < s.points.size(); ++k) {
      const StudyPoint& p = s.points[k];
      const std::string full = p.full_scale <= 0 ? "-"
                               : p.full_scale_seeds > 1
                                   ? f("%.0f", p.full_scale) + " +- " + f("%.0f", p.full_scale_se) + " (" + std::to_string(p.full_scale_seeds) + " seeds)"
                                   : f("%.0f", p.full_scale);
      md << "| " << p.name << " | " << f("%.0f", points[k].draft.mean) << " | " << f("%.0f", points[k].passes[0].draft_std)
         << " | " << full << " | " << f("%.0f", p.measured) << " | " << (p.paper > 0 ? f("%.0f", p.paper) : "-") << " |\n";
    }
    md << "\nFull scale: " << (s.full_scale_source.empty() ? std::string("not given") : s.full_scale_source) << ".\n";
    return;
  }
  md << "| point | soilbin draft (N) | se (N) | seeds | measured (N) | RE (%) | paper draft (N) | paper RE (%) | signal sd (N) |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const StudyPoint& p = s.points[k];
    const ReplicatedPass& r = points[k];
    md << "| " << p.name << " | " << f("%.0f", r.draft.mean) << " | " << se_text(r.draft) << " | " << r.draft.n << " | "
       << f("%.0f", p.measured) << " | " << f("%.2f", 100 * relative_error(r.draft.mean, p.measured)) << " | "
       << (p.paper > 0 ? f("%.0f", p.paper) : "-") << " | "
       << (p.paper > 0 ? f("%.2f", 100 * relative_error(p.paper, p.measured)) : "-") << " | "
       << f("%.0f", r.passes[0].draft_std) << " |\n";
  }
  md << "\nsoilbin draft: the mean over the bed seeds; se: its seed-to-seed standard error (- for one seed); "
     << "signal sd: the draft's fluctuation over the stable section of the first seed's pass.\n";
}

}  // namespace

void write_calibration_files(const Study& s, const std::string& root, const std::vector<CalibrationRow>& rows) {
  std::ostringstream csv;
  csv << s.parameter << ",draft_N,draft_std_N,relative_error,paper_draft_N,refined\n";
  for (const CalibrationRow& r : rows)
    csv << r.value << ',' << r.draft << ',' << r.draft_std << ',' << r.relative_error << ',' << r.paper << ','
        << (r.refined ? 1 : 0) << '\n';
  fs::create_directories(root);
  write_file_atomically((fs::path(root) / "calibration.csv").string(), csv.str());
  Plot plot;
  const std::string unit = s.unit.empty() ? "" : " (" + s.unit + ")";
  plot.title = "Calibration: simulated draft against " + s.parameter;
  plot.x_label = (s.parameter == "kn" ? std::string("particle stiffness Kn = Ks") : s.parameter) + unit;
  plot.y_label = "draft force (N)";
  PlotSeries ours{"soilbin", {}, {}, true, {}}, paper{"paper (PFC3D)", {}, {}, true, {}};
  std::vector<CalibrationRow> sorted = rows;
  std::sort(sorted.begin(), sorted.end(), [](const CalibrationRow& a, const CalibrationRow& b) { return a.value < b.value; });
  for (const CalibrationRow& r : sorted) {
    ours.x.push_back(r.value);
    ours.y.push_back(r.draft);
    if (r.paper > 0) {
      paper.x.push_back(r.value);
      paper.y.push_back(r.paper);
    }
  }
  plot.series.push_back(ours);
  if (!paper.x.empty()) plot.series.push_back(paper);
  plot.lines.push_back({"measured " + f("%.0f", s.measured) + " N", s.measured});
  draw_plot(plot, (fs::path(root) / "calibration.png").string());
}

namespace {

// Figure 1: the calibration subsoiler and the points, each on its shank, with Table 1's dimensions.
void draw_tools_figure(const Study& s, const std::string& root) {
  std::vector<ToolPanel> panels;
  {
    const Scene cal = load_scene(s.calibration_scene);
    panels.push_back({"calibration (" + cal.tool.kind + ")", prepare_tool(cal).mesh, dimension_lines(cal.tool)});
  }
  for (const StudyPoint& p : s.points) {
    const Scene scene = load_scene(p.scene);
    panels.push_back({p.name, prepare_tool(scene).mesh, dimension_lines(scene.tool)});
  }
  draw_tool_figure(panels, "The tools of the study (reconstructed from Table 1; docs/geometry.md)",
                   (fs::path(root) / "fig1_tools.png").string());
}

// Point b's draft less point a's, paired over the seeds both were run on.
Replicates draft_difference(const ReplicatedPass& a, const ReplicatedPass& b) {
  auto drafts = [](const ReplicatedPass& r) {
    std::vector<double> out;
    for (const PassResult& p : r.passes) out.push_back(p.draft_mean);
    return out;
  };
  return paired_difference(a.seeds, drafts(a), b.seeds, drafts(b));
}

// The points ranked by draft: ours, the measurements', the paper's. Where two of ours that
// follow each other differ by less than twice the standard error of their paired difference,
// the report says that the seeds do not tell them apart.
void write_rankings(std::ostringstream& md, const Study& s, const std::vector<ReplicatedPass>& replicated_points) {
  auto order_by = [&](auto value) {
    std::vector<std::size_t> order(s.points.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return value(a) < value(b); });
    return order;
  };
  auto ranking = [&](auto value) {
    std::string out;
    for (std::size_t k : order_by(value)) out += (out.empty() ? "" : " < ") + s.points[k].name;
    return out;
  };
  auto ours = [&](std::size_t k) { return replicated_points[k].draft.mean; };
  md << "\nRanking by draft: soilbin " << ranking(ours)
     << "; measured " << ranking([&](std::size_t k) { return s.points[k].measured; });
  if (std::all_of(s.points.begin(), s.points.end(), [](const StudyPoint& p) { return p.paper > 0; }))
    md << "; paper " << ranking([&](std::size_t k) { return s.points[k].paper; });
  md << ".\n";
  const std::vector<std::size_t> order = order_by(ours);
  for (std::size_t r = 1; r < order.size(); ++r) {
    const Replicates d = draft_difference(replicated_points[order[r - 1]], replicated_points[order[r]]);
    if (d.n >= 2 && d.mean < 2.0 * d.se)
      md << "\nThe seeds do not tell " << s.points[order[r - 1]].name << " and " << s.points[order[r]].name
         << " apart: " << s.points[order[r]].name << " - " << s.points[order[r - 1]].name << " = " << f("%.1f", d.mean)
         << " N, standard error " << f("%.1f", d.se) << " N over " << d.n << " paired seeds.\n";
  }
  md << "\n";
}

// Disturbed areas, forces and sizes of each point's pass.
void write_points_table(std::ostringstream& md, const Study& s, const std::vector<PassResult>& points,
                        const std::vector<ReplicatedPass>& replicated_points) {
  md << "| point | disturbed area, front slice (cm2) | front, by displacement (cm2) | side slice (cm2) | side, by displacement (cm2) | vertical force (N) | lateral force (N) | bonds broken | particles | steps |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  auto area = [&](double a) { return a >= 0 ? f("%.0f", a) : std::string("-"); };
  for (std::size_t k = 0; k < s.points.size(); ++k)
    md << "| " << s.points[k].name << " | " << area(points[k].disturbed.front_speed) << " | "
       << area(points[k].disturbed.front_displacement) << " | " << area(points[k].disturbed.side_speed) << " | "
       << area(points[k].disturbed.side_displacement) << " | "
       << f("%.0f", replicated_points[k].vertical.mean) << " | "
       << f("%.0f", replicated_points[k].lateral.mean) << " | " << f("%.0f", replicated_points[k].bonds_broken.mean) << " | " << points[k].particles << " | "
       << points[k].steps << " |\n";  // (no wall time: a study split into cases gives the same bytes)
  if (std::any_of(replicated_points.begin(), replicated_points.end(), [](const ReplicatedPass& r) { return r.draft.n > 1; }))
    md << "\nThe disturbed areas and the particle counts are those of the first seed's pass (its snapshots); the "
          "forces and the bonds broken are means over the seeds.\n";
}

// One section of field figures (Figures 9 and 10): each point's images of `field` at its
// snapshots, as its pass wrote them; nothing when no point has any.
void write_field_figures(std::ostringstream& md, const Study& s, const std::string& root, const std::string& heading,
                         const std::string& field, const std::string& caption) {
  std::ostringstream part;
  bool any = false;
  part << "## " << heading << "\n\n";
  for (const StudyPoint& p : s.points) {
    const fs::path dir = fs::path(root) / "points" / p.name;
    std::vector<std::string> images;
    if (fs::exists(dir))
      for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (name.rfind(field + "_", 0) == 0 && e.path().extension() == ".png") images.push_back(name);
      }
    // side, front, then 3d; the earliest snapshot first.
    auto rank = [](const std::string& n) { return n.find("_side_") != std::string::npos ? 0 : n.find("_front_") != std::string::npos ? 1 : 2; };
    std::sort(images.begin(), images.end(), [&](const std::string& a, const std::string& b) {
      return rank(a) != rank(b) ? rank(a) < rank(b) : a < b;
    });
    for (const std::string& name : images)
      part << "![" << p.name << " " << name << "](points/" << p.name << "/" << name << ")\n";
    part << "\n";
    any = any || !images.empty();
  }
  part << caption << "\n\n";
  if (any) md << part.str();
}

}  // namespace

void write_study_report(const Study& s, const std::string& root, const std::vector<CalibrationRow>& cal, double chosen,
                        const ReplicatedPass& at_chosen, const std::vector<ReplicatedPass>& replicated_points,
                        const PartialReport* partial) {
  std::vector<PassResult> points;  // each point's pass on the first seed: the figures and force plots
  for (const ReplicatedPass& r : replicated_points) points.push_back(r.passes.at(0));
  const Scene first = load_scene(s.points.empty() ? s.calibration_scene : s.points[0].scene);
  const double from = first.run.stable_from, to = first.run.stable_to;
  draw_plot(draft_plot(s, points, from, to, false), (fs::path(root) / "fig7_draft_vs_travel.png").string());
  draw_plot(draft_plot(s, points, from, to, true), (fs::path(root) / "fig8_stable_section.png").string());
  draw_tools_figure(s, root);

  std::ostringstream md;
  md << "# " << s.name << "\n\n"
     << "Produced by `soilbin study " << s.file << "`. Every number below is what this run computed; the paper's "
     << "values (PFC3D) stand beside ours for comparison, not as targets.\n\n";
  if (s.procedure_check)
    md << "**A procedure check, not a reproduction.** This scene is scaled down (a small bin, shallower tools), "
       << "so its drafts are not comparable with the full-scale measurements and no relative error is "
       << "computed. The procedure (calibrate, predict, report, figures) is what it shows; the full-scale "
       << "results stand beside it (" << (s.full_scale_source.empty() ? std::string("source not given") : s.full_scale_source)
       << ").\n\n";
  if (partial) {
    std::string missing, left_out;
    for (int c : partial->missing_cases) missing += (missing.empty() ? "" : ", ") + std::to_string(c);
    for (const std::string& p : partial->points_left_out) left_out += (left_out.empty() ? "" : ", ") + p;
    md << "**Partial: the study is not finished.** Cases " << missing << " are still to run (`soilbin study "
       << s.file << " --list`); every draft below is over the seeds finished (its n says how many)"
       << (left_out.empty() ? std::string(".") : "; left out for want of any finished pass: " + left_out + ".")
       << " `soilbin study " << s.file << " --collect` writes report.md once every case is done.\n\n";
  }
  md << "![the tools](fig1_tools.png)\n\n";
  if (!s.set.empty()) md << "Scene keys set for every pass of the study (`[set]`):\n\n```toml\n" << s.set << "```\n\n";
  write_table3(md, s, cal, chosen, at_chosen);
  write_table4(md, s, replicated_points);
  write_rankings(md, s, replicated_points);
  write_points_table(md, s, points, replicated_points);
  md << "\n![draft against travel](fig7_draft_vs_travel.png)\n\n![stable section](fig8_stable_section.png)\n\n";
  write_field_figures(md, s, root, "Velocity fields (Figure 9)", "speed",
                      "The disturbed region (red outline on the slices): particles of the slab faster than 5 % of the "
                      "tool's speed, the alpha shape of their centres widened by their radius (docs/scenes.md, [figures]).");
  write_field_figures(md, s, root, "Contact-force fields", "force",
                      "Segments join the centres of touching or bonded particles, their width and colour by the force "
                      "they carry; the tool's contacts are drawn from the particle to the contact point.");
  write_field_figures(md, s, root, "Displacement fields", "displacement",
                      "Displacement of each particle since the start of the pass.");
  nlohmann::ordered_json j = study_json(s, cal, chosen, at_chosen, replicated_points);
  if (partial) j["partial"] = {{"missing_cases", partial->missing_cases}, {"points_left_out", partial->points_left_out}};
  write_file_atomically((fs::path(root) / (partial ? "report-partial.md" : "report.md")).string(), md.str());
  write_file_atomically((fs::path(root) / (partial ? "study-partial.json" : "study.json")).string(), j.dump(2) + "\n");
}

}  // namespace soilbin
