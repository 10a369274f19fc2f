#pragma once
// Reading checked TOML: a table view that reports unknown keys, wrong types and values out of
// range with the file and line, and the file reader (UTF-8 checked first). Shared by the scene
// and study readers.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <toml.hpp>
#include <utility>
#include <vector>

#include "app/scene.hpp"

namespace soilbin::toml_checked {

// One key's description beside its reader: its unit, one line of meaning, and the default in
// words where it is not a constant ("kn", "bin length / 2"). The reader's own default, type
// and range make up the rest; docs/scenes.md is written from these (`soilbin keys`).
struct Doc {
  Doc() = default;
  Doc(std::string unit_, std::string meaning_, std::optional<std::string> default_text_ = std::nullopt,
      bool default_is_literal_ = false)
      : unit(std::move(unit_)), meaning(std::move(meaning_)), default_text(std::move(default_text_)),
        default_is_literal(default_is_literal_) {}
  std::string unit, meaning;
  std::optional<std::string> default_text;
  bool default_is_literal = false;  // default_text is the TOML of a constant (an array), not words
};

// What a reader read, key by key, in order: filled when a Table is given one.
struct SchemaEntry {
  std::string path, type, default_value, range, unit, meaning;
  bool constant_default = true;  // false: the default in words (it depends on other keys)
};
struct Schema {
  std::vector<SchemaEntry> entries;
  void add(SchemaEntry e) {
    for (const SchemaEntry& x : entries)
      if (x.path == e.path) return;
    entries.push_back(std::move(e));
  }
};

// A number as a reader writes it: 1e9, 0.05, 136612.
inline std::string short_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  std::string out = b;
  const std::size_t e = out.find("e+");
  if (e != std::string::npos) out.erase(e + 1, out[e + 2] == '0' ? 2 : 1);
  const std::size_t m = out.find("e-0");
  if (m != std::string::npos) out.erase(m + 2, 1);
  return out;
}

inline std::string range_text(double lo, double hi) {
  if (hi >= std::numeric_limits<double>::max() || hi >= static_cast<double>(std::numeric_limits<long long>::max()))
    return lo > 0 && lo <= 1e-6 ? "> 0" : ">= " + short_number(lo);
  return short_number(lo) + ".." + short_number(hi);
}


// A view of one TOML table that remembers which keys were read, so that anything left
// over can be reported as unknown.
class Table {
 public:
  Table(const toml::value* v, std::string name, Schema* schema = nullptr) : v_(v), name_(std::move(name)), schema_(schema) {
    if (v_ && !v_->is_table()) fail(*v_, "[" + name_ + "] must be a table", "expected a table here");
  }

  bool has(const std::string& key) const { return v_ && v_->as_table().count(key) != 0; }

  double number(const std::string& key, double fallback, double lo, double hi, Doc doc = {}) {
    describe(key, "number", doc, short_number(fallback), range_text(lo, hi));
    const toml::value* x = take(key);
    if (!x) return fallback;
    double value;
    if (x->is_floating()) value = x->as_floating();
    else if (x->is_integer()) value = static_cast<double>(x->as_integer());
    else fail(*x, "key '" + where(key) + "' must be a number", "found " + type_name(*x));
    if (!std::isfinite(value) || value < lo || value > hi) {
      std::ostringstream msg;
      msg << "key '" << where(key) << "' = " << value;
      if (hi >= std::numeric_limits<double>::max()) msg << " must be at least " << lo;
      else msg << " is out of range [" << lo << ", " << hi << "]";
      fail(*x, msg.str(), "out of range");
    }
    return value;
  }

  long long integer(const std::string& key, long long fallback, long long lo, long long hi, Doc doc = {}) {
    describe(key, "integer", doc, std::to_string(fallback),
             hi == std::numeric_limits<long long>::max() ? ">= " + std::to_string(lo)
                                                          : std::to_string(lo) + ".." + std::to_string(hi));
    const toml::value* x = take(key);
    if (!x) return fallback;
    if (!x->is_integer()) fail(*x, "key '" + where(key) + "' must be an integer", "found " + type_name(*x));
    const long long value = x->as_integer();
    if (value < lo || value > hi)
      fail(*x, "key '" + where(key) + "' = " + std::to_string(value) + " is out of range [" + std::to_string(lo) +
                   ", " + std::to_string(hi) + "]", "out of range");
    return value;
  }

  bool boolean(const std::string& key, bool fallback, Doc doc = {}) {
    describe(key, "boolean", doc, fallback ? "true" : "false", "");
    const toml::value* x = take(key);
    if (!x) return fallback;
    if (!x->is_boolean()) fail(*x, "key '" + where(key) + "' must be true or false", "found " + type_name(*x));
    return x->as_boolean();
  }

  // `choices` (e.g. "T1, T2, arc") is what the docs list as the range; the caller checks them.
  std::string text(const std::string& key, const std::string& fallback, Doc doc = {}, const char* choices = "") {
    describe(key, "string", doc, fallback.empty() ? "" : "\"" + fallback + "\"", choices);
    const toml::value* x = take(key);
    if (!x) return fallback;
    if (!x->is_string()) fail(*x, "key '" + where(key) + "' must be a string", "found " + type_name(*x));
    return x->as_string().str;
  }

  Table table(const std::string& key) {
    const toml::value* x = take(key);
    return Table(x, name_.empty() ? key : name_ + "." + key, schema_);
  }

  std::vector<double> numbers(const std::string& key, Doc doc = {}) {
    describe(key, "array of numbers", doc, "", "");
    std::vector<double> out;
    const toml::value* x = take(key);
    if (!x) return out;
    if (!x->is_array()) fail(*x, "key '" + where(key) + "' must be an array of numbers", "found " + type_name(*x));
    for (const toml::value& e : x->as_array()) {
      if (e.is_floating()) out.push_back(e.as_floating());
      else if (e.is_integer()) out.push_back(static_cast<double>(e.as_integer()));
      else fail(e, "key '" + where(key) + "' must hold numbers only", "found " + type_name(e));
    }
    return out;
  }

  std::vector<long long> integers(const std::string& key, long long lo, long long hi) {
    std::vector<long long> out;
    const toml::value* x = take(key);
    if (!x) return out;
    if (!x->is_array()) fail(*x, "key '" + where(key) + "' must be an array of integers", "found " + type_name(*x));
    for (const toml::value& e : x->as_array()) {
      if (!e.is_integer()) fail(e, "key '" + where(key) + "' must hold integers only", "found " + type_name(e));
      if (e.as_integer() < lo || e.as_integer() > hi)
        fail(e, "key '" + where(key) + "' = " + std::to_string(e.as_integer()) + " is out of range [" +
                    std::to_string(lo) + ", " + std::to_string(hi) + "]", "out of range");
      out.push_back(e.as_integer());
    }
    return out;
  }

  std::vector<std::string> texts(const std::string& key, Doc doc = {}) {
    describe(key, "array of strings", doc, "", "");
    std::vector<std::string> out;
    const toml::value* x = take(key);
    if (!x) return out;
    if (!x->is_array()) fail(*x, "key '" + where(key) + "' must be an array of strings", "found " + type_name(*x));
    for (const toml::value& e : x->as_array()) {
      if (!e.is_string()) fail(e, "key '" + where(key) + "' must hold strings only", "found " + type_name(e));
      out.push_back(e.as_string().str);
    }
    return out;
  }

  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    if (v_)
      for (const auto& kv : v_->as_table()) out.push_back(kv.first);
    std::sort(out.begin(), out.end());
    return out;
  }

  // Every key not read is an error.
  void finish() const {
    if (!v_) return;
    for (const auto& kv : v_->as_table())
      if (!used_.count(kv.first)) {
        std::string known;
        for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
        fail(kv.second, "unknown key '" + where(kv.first) + "'",
             known.empty() ? "not a soilbin key" : "known keys here: " + known);
      }
  }

  const toml::value* value() const { return v_; }
  const toml::value* raw(const std::string& key) const {
    return has(key) ? &v_->as_table().at(key) : nullptr;
  }

  // Fails at the key when it is in the file, else at its table, else naming the file only
  // (a default that does not fit the rest of the scene).
  [[noreturn]] void fail_at(const std::string& key, const std::string& what, const std::string& hint,
                            const std::string& file) const {
    if (const toml::value* x = raw(key)) fail(*x, what, hint);
    if (v_) fail(*v_, what + " (key '" + where(key) + "' not given: its default)", hint);
    throw SceneError("[error] " + file + ": " + what + " (key '" + where(key) + "' not given: its default); " + hint);
  }

  [[noreturn]] static void fail(const toml::value& at, const std::string& what, const std::string& hint) {
    throw SceneError(toml::format_error("[error] " + what, at, hint));
  }

 private:
  void describe(const std::string& key, const char* type, const Doc& doc, const std::string& fallback,
                const std::string& range) {
    if (!schema_) return;
    schema_->add({where(key), type, doc.default_text ? *doc.default_text : fallback, range, doc.unit, doc.meaning,
                  !doc.default_text || doc.default_is_literal});
  }

  const toml::value* take(const std::string& key) {
    used_.insert(key);
    if (!v_) return nullptr;
    const auto& t = v_->as_table();
    const auto it = t.find(key);
    return it == t.end() ? nullptr : &it->second;
  }
  std::string where(const std::string& key) const { return name_.empty() ? key : name_ + "." + key; }
  static std::string type_name(const toml::value& x) {
    std::ostringstream o;
    o << x.type();
    return o.str();
  }

  const toml::value* v_;
  std::string name_;
  Schema* schema_ = nullptr;
  std::set<std::string> used_;
};

inline constexpr double kBig = std::numeric_limits<double>::max();

// The offset of the first byte that breaks UTF-8 (RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF), or npos.
inline std::size_t first_invalid_utf8(const std::string& s) {
  const auto* b = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t k = 0; k < n;) {
    const unsigned char c = b[k];
    std::size_t len;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c < 0x80) len = 1;
    else if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c >= 0xE0 && c <= 0xEF) {
      len = 3;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      len = 4;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      return k;
    }
    if (k + len > n) return k;
    for (std::size_t m = 1; m < len; ++m) {
      const unsigned char x = b[k + m];
      if (m == 1 ? (x < lo || x > hi) : (x < 0x80 || x > 0xBF)) return k;
    }
    k += len;
  }
  return std::string::npos;
}

// Parses a TOML file; `what` ("scene", "study") names it in the errors.
inline toml::value parse_file(const std::string& path, const char* what) {
  {
    std::ifstream probe(path);
    if (!probe) throw SceneError(std::string("[error] ") + what + " " + path + ": cannot open the file");
  }
  // TOML files are UTF-8. toml11 3.7 reads past its buffer on some invalid sequences
  // (found by fuzz_scene), so the bytes are checked here first.
  {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t bad = first_invalid_utf8(bytes);
    if (bad != std::string::npos) {
      const auto line = 1 + std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(bad), '\n');
      throw SceneError(std::string("[error] ") + what + " " + path + ": line " + std::to_string(line) +
                       " is not valid UTF-8 (byte " + std::to_string(bad) + "); TOML files must be UTF-8");
    }
  }
  try {
    return toml::parse(path);
  } catch (const toml::exception& e) {
    throw SceneError(std::string(what) + " " + path + " is not valid TOML:\n" + e.what());
  }
}


}  // namespace soilbin::toml_checked
