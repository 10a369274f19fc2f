#pragma once
// TOML documents laid over one another: what scene overlays (sweeps) are made of.
#include <string>
#include <toml.hpp>

namespace soilbin {

// Overlay tables extend base tables; every other overlay value replaces the base's.
inline void merge_over(toml::value& base, const toml::value& overlay) {
  for (const auto& kv : overlay.as_table()) {
    auto& table = base.as_table();
    const auto it = table.find(kv.first);
    if (it != table.end() && it->second.is_table() && kv.second.is_table())
      merge_over(it->second, kv.second);
    else
      table[kv.first] = kv.second;
  }
}

// Sets `dotted` ("tool.shape.w") in `doc`, making the tables on the way.
inline void set_dotted(toml::value& doc, const std::string& dotted, const toml::value& value) {
  toml::value* at = &doc;
  std::size_t from = 0;
  for (;;) {
    const std::size_t dot = dotted.find('.', from);
    const std::string part = dotted.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    auto& table = at->as_table();
    if (dot == std::string::npos) {
      table[part] = value;
      return;
    }
    auto it = table.find(part);
    if (it == table.end() || !it->second.is_table()) it = table.insert_or_assign(part, toml::table{}).first;
    at = &it->second;
    from = dot + 1;
  }
}

// The value at `dotted` in `doc`, or nullptr.
inline const toml::value* find_dotted(const toml::value& doc, const std::string& dotted) {
  const toml::value* at = &doc;
  std::size_t from = 0;
  for (;;) {
    if (!at->is_table()) return nullptr;
    const std::size_t dot = dotted.find('.', from);
    const std::string part = dotted.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    const auto& table = at->as_table();
    const auto it = table.find(part);
    if (it == table.end()) return nullptr;
    if (dot == std::string::npos) return &it->second;
    at = &it->second;
    from = dot + 1;
  }
}

}  // namespace soilbin
