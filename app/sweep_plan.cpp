// A sweep's plan: the file read and checked, its settings and cases, each case's overlay.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "app/scene.hpp"
#include "app/sweep.hpp"
#include "app/toml_table.hpp"
#include "app/toml_overlay.hpp"

namespace soilbin {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail_at(const toml::value& at, const std::string& what, const std::string& hint) {
  throw SceneError(toml::format_error("[error] " + what, at, hint));
}

std::string beside(const std::string& file, const std::string& relative) {
  if (relative.empty() || relative[0] == '/') return relative;
  return (fs::path(file).parent_path() / relative).lexically_normal().string();
}

// The TOML literal of a value, as it will be written into a case's overlay.
std::string literal_of(const toml::value& v) {
  if (v.is_floating()) return toml_number(v.as_floating());
  if (v.is_integer()) return std::to_string(v.as_integer());
  if (v.is_boolean()) return v.as_boolean() ? "true" : "false";
  if (v.is_string()) return toml::format(v);
  if (v.is_array()) return toml::format(v);
  fail_at(v, "sweep values must be numbers, strings, booleans or arrays", "e.g. values = [0.0, 0.3]");
}

toml::value parse_literal(const std::string& literal) {
  std::istringstream in("x = " + literal);
  return toml::find(toml::parse(in, "sweep value"), "x");
}

double number_of(const std::string& literal) {
  const toml::value v = parse_literal(literal);
  if (v.is_floating()) return v.as_floating();
  if (v.is_integer()) return static_cast<double>(v.as_integer());
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<std::string> strings_of(const toml::value& table, const std::string& key) {
  std::vector<std::string> out;
  const toml::value& v = table.as_table().at(key);
  if (v.is_string()) return {v.as_string().str};
  if (!v.is_array()) fail_at(v, "'" + key + "' must be a string or an array of strings", "");
  for (const toml::value& e : v.as_array()) {
    if (!e.is_string()) fail_at(e, "'" + key + "' must hold strings", "");
    out.push_back(e.as_string().str);
  }
  return out;
}

void only_keys(const toml::value& table, const std::set<std::string>& known, const std::string& where) {
  for (const auto& kv : table.as_table())
    if (!known.count(kv.first)) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      fail_at(kv.second, "unknown key '" + kv.first + "' in " + where, "known keys: " + list);
    }
}

}  // namespace

// A short name for a base scene in tables and folders: its file's stem (with its folder's
// name where two scenes share a stem).
std::vector<std::string> sweep_scene_labels(const std::vector<std::string>& scenes) {
  std::vector<std::string> out;
  for (const std::string& s : scenes) out.push_back(fs::path(s).stem().string());
  for (std::size_t a = 0; a < out.size(); ++a)
    for (std::size_t b = a + 1; b < out.size(); ++b)
      if (fs::path(scenes[a]).stem() == fs::path(scenes[b]).stem()) {
        out[a] = fs::path(scenes[a]).parent_path().filename().string() + "-" + fs::path(scenes[a]).stem().string();
        out[b] = fs::path(scenes[b]).parent_path().filename().string() + "-" + fs::path(scenes[b]).stem().string();
      }
  return out;
}

std::string sweep_folder_name(const std::string& label) {
  std::string out;
  for (char c : label) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '=' || c == '-' || c == ',' || c == '+') ? c : '_';
  return out;
}

namespace {

std::vector<std::int64_t> seeds_of(const toml::value& v) {
  if (!v.is_array() || v.as_array().empty()) fail_at(v, "'seeds' must be an array of integers", "e.g. seeds = [1, 2, 3]");
  std::vector<std::int64_t> out;
  std::set<std::int64_t> seen;
  for (const toml::value& e : v.as_array()) {
    if (!e.is_integer() || e.as_integer() < 0) fail_at(e, "'seeds' must hold non-negative integers", "bed seeds");
    if (!seen.insert(e.as_integer()).second) fail_at(e, "seed " + std::to_string(e.as_integer()) + " is listed twice", "");
    out.push_back(e.as_integer());
  }
  return out;
}

// The base scene file with the sweep's [set] laid over it (to read its own values).
toml::value base_document(const SweepSpec& spec, const std::string& scene) {
  toml::value doc = toml::parse(scene);
  if (!spec.set.empty()) {
    std::istringstream in(spec.set);
    merge_over(doc, toml::parse(in, spec.file + " [set]"));
  }
  return doc;
}

bool base_has(const toml::value& doc, const std::vector<std::string>& keys, const std::vector<std::string>& literals) {
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const toml::value* v = find_dotted(doc, keys[k]);
    if (!v) return false;
    const double a = number_of(literals[k]);
    if (v->is_floating() || v->is_integer()) {
      const double b = v->is_floating() ? v->as_floating() : static_cast<double>(v->as_integer());
      if (!(a == b)) return false;
    } else if (toml::format(*v) != toml::format(parse_literal(literals[k]))) {
      return false;
    }
  }
  return true;
}

std::string case_overlay(const SweepSpec& spec, const SweepSetting& setting, std::int64_t seed) {
  toml::value doc = toml::table{};
  if (!spec.set.empty()) {
    std::istringstream in(spec.set);
    doc = toml::parse(in, spec.file + " [set]");
  }
  for (std::size_t k = 0; k < setting.keys.size(); ++k) set_dotted(doc, setting.keys[k], parse_literal(setting.literals[k]));
  if (seed >= 0) set_dotted(doc, "bed.seed", toml::value(static_cast<toml::integer>(seed)));
  return toml::format(doc);
}

// (the scene's reader: its UTF-8 check first, without which toml11 3.7 reads past its buffer on
// some invalid sequences, found again here by fuzz_plan)
toml::value parse_sweep_file(const std::string& path) { return toml_checked::parse_file(path, "sweep"); }

// The sweep's own keys: its name, base scenes, seeds, mode and [set].
void read_sweep_top(const toml::value& root, SweepSpec& spec) {
  const std::string& path = spec.file;
  only_keys(root, {"name", "scene", "scenes", "seeds", "mode", "set", "vary"}, "the sweep");
  const auto& top = root.as_table();
  spec.name = top.count("name") ? toml::get<std::string>(top.at("name")) : path;
  if (top.count("scene") && top.count("scenes"))
    fail_at(top.at("scenes"), "give 'scene' or 'scenes', not both", "scenes = [\"a.toml\", \"b.toml\"]");
  const char* scenes_key = top.count("scene") ? "scene" : "scenes";
  if (!top.count(scenes_key)) throw SceneError("[error] sweep " + path + ": needs scenes = [\"...\"] (the base scenes)");
  for (const std::string& s : strings_of(root, scenes_key)) {
    spec.scenes.push_back(beside(path, s));
    if (!fs::exists(spec.scenes.back()))
      fail_at(top.at(scenes_key), "base scene '" + spec.scenes.back() + "' does not exist", "paths are relative to the sweep file");
  }
  if (spec.scenes.empty()) fail_at(top.at(scenes_key), "a sweep needs at least one base scene", "");
  if (top.count("seeds")) spec.seeds = seeds_of(top.at("seeds"));
  if (top.count("mode")) {
    const std::string mode = toml::get<std::string>(top.at("mode"));
    if (mode != "grid" && mode != "one-at-a-time")
      fail_at(top.at("mode"), "mode = \"" + mode + "\" is not a sweep mode", "\"one-at-a-time\" (default) or \"grid\"");
    spec.grid = mode == "grid";
  }
  if (top.count("set")) {
    if (!top.at("set").is_table()) fail_at(top.at("set"), "[set] must be a table", "scene keys applied to every case");
    spec.set = toml::format(top.at("set"));
  }
}

// A varied key that clashes with the sweep's seeds, with [set], or with another factor's key.
void check_factor_key(const toml::value& root, const toml::value& f, const std::string& k, const SweepSpec& spec) {
  if (k == "bed.seed" && !spec.seeds.empty()) fail_at(f, "bed.seed is varied and also given by 'seeds'", "use one of them");
  // A value in [set] is the base this factor moves away from (its cases set the factor's
  // value instead); a table of keys there, or a value where a table above the key belongs,
  // would be replaced wholesale.
  const toml::value* in_set = find_dotted(root, "set." + k);
  if (in_set && in_set->is_table()) fail_at(f, "'" + k + "' is a table in [set] and varied as a value", "vary the keys inside it");
  for (std::size_t dot = k.rfind('.'); dot != std::string::npos && dot > 0; dot = k.rfind('.', dot - 1)) {
    const toml::value* above = find_dotted(root, "set." + k.substr(0, dot));
    if (above && !above->is_table())
      fail_at(f, "'" + k + "' is varied under '" + k.substr(0, dot) + "', a value in [set]", "remove one of them");
  }
  for (const SweepFactor& other : spec.factors)
    for (const std::string& ok : other.keys)
      if (ok == k || ok.rfind(k + ".", 0) == 0 || k.rfind(ok + ".", 0) == 0)
        fail_at(f, "'" + k + "' is varied by two factors ('" + other.label + "' sets '" + ok + "')",
                "give each key to one factor (several keys may share one)");
}

// A factor's own seeds and base scenes, each one of the sweep's.
void read_factor_subsets(const toml::value& f, const SweepSpec& spec, SweepFactor& factor) {
  const auto& t = f.as_table();
  if (t.count("seeds")) {
    if (spec.seeds.empty()) fail_at(t.at("seeds"), "[[vary]] seeds need the sweep's own 'seeds'", "seeds = [1, 2, 3] at the top");
    factor.seeds = seeds_of(t.at("seeds"));
    for (std::int64_t seed : factor.seeds)
      if (std::find(spec.seeds.begin(), spec.seeds.end(), seed) == spec.seeds.end())
        fail_at(t.at("seeds"), "seed " + std::to_string(seed) + " is not one of the sweep's seeds",
                "a factor's effect is paired with the base on the same seed");
  }
  if (t.count("scenes")) {
    const std::vector<std::string> labels = sweep_scene_labels(spec.scenes);
    for (const std::string& name : strings_of(f, "scenes")) {
      const auto it = std::find(labels.begin(), labels.end(), name);
      if (it == labels.end()) {
        std::string known;
        for (const std::string& l : labels) known += (known.empty() ? "" : ", ") + l;
        fail_at(t.at("scenes"), "[[vary]] scenes: '" + name + "' is not one of the sweep's scenes", "known: " + known);
      }
      factor.scenes.push_back(static_cast<int>(it - labels.begin()));
    }
  }
}

// A factor's values: one literal per key (a single value is given to every key, e.g. kn = ks).
void read_factor_values(const toml::value& f, SweepFactor& factor) {
  const auto& t = f.as_table();
  if (!t.count("values") || !t.at("values").is_array() || t.at("values").as_array().empty())
    fail_at(f, "[[vary]] needs values = [ ... ]", "e.g. values = [0.0, 0.3]");
  for (const toml::value& v : t.at("values").as_array()) {
    std::vector<std::string> per_key;
    if (factor.keys.size() > 1 && v.is_array()) {
      if (v.as_array().size() != factor.keys.size())
        fail_at(v, "a value of several keys needs one entry per key", std::to_string(factor.keys.size()) + " keys");
      for (const toml::value& e : v.as_array()) per_key.push_back(literal_of(e));
    } else {
      per_key.assign(factor.keys.size(), literal_of(v));
    }
    factor.numbers.push_back(number_of(per_key[0]));
    factor.values.push_back(per_key);
  }
}

SweepFactor read_factor(const toml::value& root, const toml::value& f, const SweepSpec& spec) {
  if (!f.is_table()) fail_at(f, "[[vary]] must be a table", "");
  only_keys(f, {"key", "keys", "values", "label", "seeds", "scenes"}, "[[vary]]");
  SweepFactor factor;
  const auto& t = f.as_table();
  if (t.count("key") == t.count("keys")) fail_at(f, "[[vary]] needs 'key' or 'keys' (one of them)", "key = \"tool.friction\"");
  factor.keys = strings_of(f, t.count("key") ? "key" : "keys");
  if (factor.keys.empty()) fail_at(f, "[[vary]] keys must not be empty", "");
  for (const std::string& k : factor.keys) check_factor_key(root, f, k, spec);
  factor.label = t.count("label") ? toml::get<std::string>(t.at("label")) : factor.keys[0];
  read_factor_subsets(f, spec, factor);
  read_factor_values(f, factor);
  return factor;
}

// Each base scene's value of each factor's first key (NaN where it has none, or not a number).
std::vector<std::vector<double>> base_values_of(const SweepSpec& spec) {
  std::vector<std::vector<double>> out;
  for (const std::string& scene : spec.scenes) {
    const toml::value doc = base_document(spec, scene);
    std::vector<double> values;
    for (const SweepFactor& f : spec.factors) {
      const toml::value* v = find_dotted(doc, f.keys[0]);
      values.push_back(!v ? std::numeric_limits<double>::quiet_NaN()
                       : v->is_floating() ? v->as_floating()
                       : v->is_integer() ? static_cast<double>(v->as_integer())
                                         : std::numeric_limits<double>::quiet_NaN());
    }
    out.push_back(values);
  }
  return out;
}

}  // namespace

SweepSpec load_sweep(const std::string& path) {
  SweepSpec spec;
  spec.file = path;
  const toml::value root = parse_sweep_file(path);
  read_sweep_top(root, spec);
  const auto& top = root.as_table();
  if (top.count("vary")) {
    const toml::value& vary = top.at("vary");
    if (!vary.is_array()) fail_at(vary, "[[vary]] must be an array of tables", "[[vary]]\\nkey = \"tool.friction\"");
    for (const toml::value& f : vary.as_array()) spec.factors.push_back(read_factor(root, f, spec));
  }
  if (spec.set.find("seed") != std::string::npos && !spec.seeds.empty() && find_dotted(root, "set.bed.seed"))
    fail_at(top.at("set"), "bed.seed is in [set] and also given by 'seeds'", "use one of them");
  if (spec.grid)
    for (const SweepFactor& f : spec.factors)
      if (!f.seeds.empty() || !f.scenes.empty())
        throw SceneError("[error] sweep " + path + ": a grid takes no [[vary]] seeds or scenes (factor " + f.label + ")");
  spec.base_values = base_values_of(spec);
  return spec;
}

std::vector<SweepSetting> sweep_settings(const SweepSpec& spec) {
  std::vector<SweepSetting> out;
  auto label_of = [&](const SweepFactor& f, const std::vector<std::string>& v) { return f.label + "=" + v[0]; };
  if (!spec.grid) {
    out.push_back({"base", {}, {}, -1, 0.0});
    for (std::size_t f = 0; f < spec.factors.size(); ++f)
      for (std::size_t v = 0; v < spec.factors[f].values.size(); ++v)
        out.push_back({label_of(spec.factors[f], spec.factors[f].values[v]), spec.factors[f].keys,
                       spec.factors[f].values[v], static_cast<int>(f), spec.factors[f].numbers[v]});
    return out;
  }
  out.push_back({"", {}, {}, -1, 0.0});
  for (const SweepFactor& f : spec.factors) {
    std::vector<SweepSetting> next;
    for (const SweepSetting& s : out)
      for (std::size_t v = 0; v < f.values.size(); ++v) {
        SweepSetting t = s;
        t.label += (t.label.empty() ? "" : ",") + label_of(f, f.values[v]);
        t.keys.insert(t.keys.end(), f.keys.begin(), f.keys.end());
        t.literals.insert(t.literals.end(), f.values[v].begin(), f.values[v].end());
        if (&f == &spec.factors.front()) t.number = f.numbers[v];
        next.push_back(t);
      }
    out = next;
  }
  if (out.size() == 1) out[0].label = "base";
  return out;
}

std::vector<SweepCase> sweep_cases(const SweepSpec& spec, const std::vector<SweepSetting>& settings,
                                   const std::string& root) {
  const std::vector<std::string> labels = sweep_scene_labels(spec.scenes);
  std::vector<toml::value> bases;
  for (const std::string& s : spec.scenes) bases.push_back(base_document(spec, s));
  std::vector<std::int64_t> seeds = spec.seeds;
  if (seeds.empty()) seeds.push_back(-1);
  std::vector<SweepCase> out;
  for (std::size_t g = 0; g < settings.size(); ++g)
    for (std::size_t sc = 0; sc < spec.scenes.size(); ++sc) {
      // One factor at a time: a value the base scene already has is the base itself.
      const SweepFactor* factor = settings[g].factor >= 0 ? &spec.factors[settings[g].factor] : nullptr;
      if (factor && base_has(bases[sc], settings[g].keys, settings[g].literals)) continue;
      if (factor && !factor->scenes.empty() &&
          std::find(factor->scenes.begin(), factor->scenes.end(), static_cast<int>(sc)) == factor->scenes.end())
        continue;
      for (std::int64_t seed : factor && !factor->seeds.empty() ? factor->seeds : seeds) {
        SweepCase c;
        c.index = static_cast<int>(out.size());
        c.scene = static_cast<int>(sc);
        c.setting = static_cast<int>(g);
        c.seed = seed;
        c.dir = (fs::path(root) / labels[sc] / sweep_folder_name(settings[g].label) /
                 (seed >= 0 ? "seed-" + std::to_string(seed) : std::string("own-seed")))
                    .string();
        c.overlay = case_overlay(spec, settings[g], seed);
        for (const SweepCase& before : out)  // two settings of one label would share a folder
          if (before.dir == c.dir)
            throw SceneError("[error] sweep " + spec.file + ": cases " + std::to_string(before.index) + " and " +
                             std::to_string(c.index) + " would share " + c.dir + " (a value listed twice, or two " +
                             "factors of one label)");
        out.push_back(c);
      }
    }
  return out;
}

Replicates replicate_stats(const std::vector<double>& values) {
  Replicates r;
  r.n = values.size();
  if (r.n == 0) return r;
  double sum = 0;
  for (double v : values) sum += v;
  r.mean = sum / static_cast<double>(r.n);
  if (r.n < 2) return r;
  double ss = 0;
  for (double v : values) ss += (v - r.mean) * (v - r.mean);
  r.sd = std::sqrt(ss / static_cast<double>(r.n - 1));
  r.se = r.sd / std::sqrt(static_cast<double>(r.n));
  return r;
}

Replicates paired_difference(const std::vector<std::int64_t>& seeds_a, const std::vector<double>& a,
                             const std::vector<std::int64_t>& seeds_b, const std::vector<double>& b) {
  std::vector<double> differences;
  for (std::size_t j = 0; j < seeds_b.size(); ++j)  // in b's order
    for (std::size_t i = 0; i < seeds_a.size(); ++i)
      if (seeds_a[i] == seeds_b[j]) differences.push_back(b[j] - a[i]);
  return replicate_stats(differences);
}

}  // namespace soilbin
