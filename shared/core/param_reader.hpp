// The strict JSON reader and the writer of a parameter group, expanded from its X-macro table
// (param_table.hpp). Every declared key is required, a key the table does not declare is refused
// (keys starting with '_' are comments), a wrong type or a value outside the declared range is refused;
// each error names the file, the key path and the reason. Rules that relate two fields are explicit
// code in the group's loader, run after the table's reads. Include only in loaders' .cpp files.
#pragma once
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>

#include "shared/core/json_reader.hpp"
#include "shared/core/param_table.hpp"

namespace s2d {

inline void read_param(const JsonObject& o, const char* key, double& v, double lo, double hi) {
  v = o.number(key, lo, hi);
}
inline void read_param(const JsonObject& o, const char* key, int& v, double lo, double hi) {
  v = o.integer(key, static_cast<int>(lo), static_cast<int>(hi));
}
inline void read_param(const JsonObject& o, const char* key, bool& v, double, double) { v = o.boolean(key); }
void read_param(const JsonObject& o, const char* key, std::array<double, 3>& v, double lo, double hi);

template <class E>
  requires std::is_enum_v<E>
void read_param(const JsonObject& o, const char* key, E& v, double, double) {
  const auto& j = o.raw(key);
  if (!j.is_string()) o.fail(key, fmt::format("expected a string, found {}", j.type_name()));
  const std::string word = j.template get<std::string>();
  std::string list;
  for (const auto& c : param_choices(E{})) {
    if (word == c.name) {
      v = c.value;
      return;
    }
    list += (list.empty() ? "" : ", ") + std::string(c.name);
  }
  o.fail(key, fmt::format("'{}' is not one of: {}", word, list));
}

inline void write_param(nlohmann::json& j, const char* key, double v) { j[key] = v; }
inline void write_param(nlohmann::json& j, const char* key, int v) { j[key] = v; }
inline void write_param(nlohmann::json& j, const char* key, bool v) { j[key] = v; }
inline void write_param(nlohmann::json& j, const char* key, const std::array<double, 3>& v) {
  j[key] = nlohmann::json::array({v[0], v[1], v[2]});
}
template <class E>
  requires std::is_enum_v<E>
void write_param(nlohmann::json& j, const char* key, E v) {
  for (const auto& c : param_choices(E{}))
    if (c.value == v) j[key] = c.name;
}

#define S2D_PARAM_KEY(type, name, def, lo, hi, unit, meaning) #name,
#define S2D_PARAM_READ(type, name, def, lo, hi, unit, meaning) ::s2d::read_param(o, #name, p.name, lo, hi);
#define S2D_PARAM_WRITE(type, name, def, lo, hi, unit, meaning) ::s2d::write_param(j, #name, p.name);

// Reads every row of TABLE from the JsonObject `o` into the struct `p`, after refusing undeclared keys.
#define S2D_PARAM_READ_ALL(TABLE)      \
  do {                                 \
    o.only_keys({TABLE(S2D_PARAM_KEY)}); \
    TABLE(S2D_PARAM_READ)              \
  } while (false)
// Writes every row of TABLE from the struct `p` into the JSON object `j`.
#define S2D_PARAM_WRITE_ALL(TABLE) \
  do {                             \
    TABLE(S2D_PARAM_WRITE)         \
  } while (false)

}  // namespace s2d
