// Study files (TOML): the calibration and the points, every key checked.
#include <string>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <cstdint>
#include <limits>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/scene.hpp"
#include "app/toml_overlay.hpp"
#include "app/toml_table.hpp"

namespace soilbin {

using namespace toml_checked;

namespace {

std::string beside(const std::string& file, const std::string& relative) {
  if (relative.empty() || relative[0] == '/') return relative;
  const std::string dir = file.find('/') == std::string::npos ? "." : file.substr(0, file.rfind('/'));
  return dir + "/" + relative;
}

// A table as `dotted.key = value` lines, in key order: a TOML document that reads back to the
// same table, and one a reader takes in at a glance.
void flatten(const toml::value& table, const std::string& prefix, std::string& out) {
  std::vector<std::string> keys;
  for (const auto& kv : table.as_table()) keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end());
  for (const std::string& k : keys) {
    const toml::value& v = table.as_table().at(k);
    if (v.is_table())
      flatten(v, prefix + k + ".", out);
    else
      out += prefix + k + " = " + (v.is_floating() ? toml_number(v.as_floating()) : toml::format(v)) + "\n";
  }
}

// A procedure check's full-scale column from a study.json soilbin wrote (`full_scale_study`,
// relative to the study): each point's draft with its standard error over the seeds, and the
// calibration at its chosen value. A point it lacks, or a file that is not such a study.json,
// is an error naming the key.
void read_full_scale_study(Table& top, const std::string& path, Study& s) {
  const toml::value& key = *top.raw("full_scale_study");
  s.full_scale_study = beside(path, top.text("full_scale_study", ""));
  if (!s.procedure_check) Table::fail(key, "full_scale_study is for a procedure check", "set procedure_check = true, or remove it");
  std::ifstream in(s.full_scale_study);
  if (!in) Table::fail(key, "full_scale_study: cannot open " + s.full_scale_study, "a study.json written by `soilbin study`");
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    const nlohmann::json& at = j.at("table3").at("at_chosen");
    s.full_scale_calibration = {j.at("parameter").get<std::string>(), j.at("table3").at("chosen").get<double>(),
                                at.at("draft_N").get<double>(), at.at("draft_se_N").is_null() ? 0.0 : at.at("draft_se_N").get<double>(),
                                at.at("n_seeds").get<std::size_t>()};
    for (StudyPoint& p : s.points) {
      if (p.full_scale > 0)
        Table::fail(key, "[points." + p.name + "] full_scale and full_scale_study both give its full-scale draft", "keep one");
      const auto row = std::find_if(j.at("table4").begin(), j.at("table4").end(),
                                    [&](const nlohmann::json& r) { return r.at("point").get<std::string>() == p.name; });
      if (row == j.at("table4").end())
        Table::fail(key, "full_scale_study " + s.full_scale_study + " has no point " + p.name, "a study of the same points");
      p.full_scale = row->at("draft_N").get<double>();
      p.full_scale_se = row->at("draft_se_N").is_null() ? 0.0 : row->at("draft_se_N").get<double>();
      p.full_scale_seeds = row->at("n_seeds").get<std::size_t>();
    }
  } catch (const nlohmann::json::exception& e) {
    Table::fail(key, "full_scale_study " + s.full_scale_study + " is not a study.json soilbin wrote: " + e.what(), "");
  }
}

}  // namespace

Study load_study(const std::string& path) {
  const toml::value root = parse_file(path, "study");
  Study s;
  s.file = path;
  Table top(&root, "");
  s.name = top.text("name", path);
  s.procedure_check = top.boolean("procedure_check", false);
  s.full_scale_source = top.text("full_scale_source", "");
  Table cal = top.table("calibration");
  if (!cal.value()) throw SceneError("[error] study " + path + ": needs a [calibration] table");
  s.calibration_scene = beside(path, cal.text("scene", ""));
  if (s.calibration_scene.empty()) Table::fail(*cal.value(), "[calibration] needs scene = \"...\"", "the calibration tool's scene");
  // The parameter: "kn" (the paper's, particles.kn = particles.ks) or any scene key.
  s.parameter = cal.text("parameter", "kn");
  if (s.parameter != "kn") {
    if (s.parameter.empty() || s.parameter.front() == '.' || s.parameter.back() == '.' ||
        s.parameter.find("..") != std::string::npos || s.parameter == "bed.seed")
      Table::fail(*cal.raw("parameter"), "[calibration] parameter '" + s.parameter + "' is not a scene key to calibrate",
                  "\"kn\" (particles.kn = particles.ks) or a dotted scene key, e.g. \"tool.friction\"");
    s.parameter_keys = {s.parameter};
  }
  s.unit = cal.text("unit", s.parameter == "kn" ? "N/m" : "");
  s.values = cal.numbers("values");
  if (s.values.empty() && s.parameter == "kn") s.values = {9.0e3, 1.0e4, 1.1e4, 1.2e4, 1.3e4};
  if (s.values.empty()) Table::fail(*cal.value(), "[calibration] needs values = [ ... ]", "the sweep of " + s.parameter);
  if (s.parameter == "kn")
    for (double v : s.values)
      if (!(v > 0)) Table::fail(*cal.raw("values"), "[calibration] values must be positive", "stiffness in N/m");
  for (std::size_t a = 0; a < s.values.size(); ++a)
    for (std::size_t b = a + 1; b < s.values.size(); ++b)
      if (s.values[a] == s.values[b]) Table::fail(*cal.raw("values"), "[calibration] values lists a value twice", "");
  s.measured = cal.number("measured", 2021.0, 1e-9, 1e12);
  s.paper_values = cal.numbers("paper");
  if (!s.paper_values.empty() && s.paper_values.size() != s.values.size())
    Table::fail(*cal.raw("paper"), "[calibration] paper must have one value per sweep value", "or none");
  s.full_scale_values = cal.numbers("full_scale");
  if (!s.full_scale_values.empty() && s.full_scale_values.size() != s.values.size())
    Table::fail(*cal.raw("full_scale"), "[calibration] full_scale must have one value per sweep value", "or none");
  s.refine = static_cast<int>(cal.integer("refine", 0, 0, 20));
  s.refine_tolerance = cal.number("refine_tolerance", 0.01, 1e-6, 1.0);
  cal.finish();
  Table points = top.table("points");
  for (const std::string& name : points.keys()) {
    Table p = points.table(name);
    StudyPoint sp;
    sp.name = name;
    sp.scene = beside(path, p.text("scene", ""));
    if (sp.scene.empty()) Table::fail(*p.value(), "[points." + name + "] needs scene = \"...\"", "the point's scene");
    if (!p.has("measured")) Table::fail(*p.value(), "[points." + name + "] needs measured = <N>", "the measured draft");
    sp.measured = p.number("measured", 0.0, 1e-9, 1e12);
    sp.paper = p.number("paper", 0.0, 0.0, 1e12);
    sp.full_scale = p.number("full_scale", 0.0, 0.0, 1e12);
    p.finish();
    s.points.push_back(sp);
  }
  points.finish();
  if (top.has("full_scale_study")) read_full_scale_study(top, path, s);
  if (const toml::value* set = top.raw("set")) {
    top.table("set");  // read: its keys are checked as scene keys below
    if (!set->is_table()) Table::fail(*set, "[set] must be a table", "scene keys laid over every scene of the study");
    for (const std::string& k : s.parameter_keys)
      if (find_dotted(*set, k)) Table::fail(*set, "[set] sets '" + k + "', the calibrated parameter", "remove one of them");
    if (find_dotted(*set, "bed.seed") && top.has("seeds"))
      Table::fail(*set, "[set] sets bed.seed and the study has seeds", "use one of them");
    flatten(*set, "", s.set);
  }
  for (long long seed : top.integers("seeds", 0, std::numeric_limits<std::int32_t>::max())) {
    for (std::int64_t before : s.seeds)
      if (before == seed) Table::fail(*top.raw("seeds"), "seed " + std::to_string(seed) + " is listed twice", "");
    s.seeds.push_back(seed);
  }
  // Every value of the sweep is checked as a scene of the calibration tool before any work.
  for (double v : s.values) study_scene(s, s.calibration_scene, v, s.seeds.empty() ? -1 : s.seeds.front());
  for (const StudyPoint& p : s.points) study_scene(s, p.scene, std::numeric_limits<double>::quiet_NaN(), -1);
  top.finish();
  return s;
}

std::string study_overlay(const Study& study, double value, std::int64_t seed) {
  toml::value doc = toml::table{};
  if (!study.set.empty()) {
    std::istringstream in(study.set);
    doc = toml::parse(in, study.file + " [set]");
  }
  if (!std::isnan(value)) {
    std::istringstream in("x = " + toml_number(value));
    const toml::value literal = toml::find(toml::parse(in, "value"), "x");
    for (const std::string& k : study.parameter_keys) set_dotted(doc, k, literal);
  }
  if (seed >= 0) set_dotted(doc, "bed.seed", toml::value(static_cast<toml::integer>(seed)));
  return toml::format(doc);
}

Scene study_scene(const Study& study, const std::string& path, double value, std::int64_t seed) {
  return load_scene(path, study_overlay(study, value, seed), study.file + " ([set], " + study.parameter + ", seed)");
}

}  // namespace soilbin
