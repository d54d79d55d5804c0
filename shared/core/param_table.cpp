#include "shared/core/param_table.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "shared/core/param_reader.hpp"

namespace s2d {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::real: return "number";
    case ParamType::integer: return "integer";
    case ParamType::boolean: return "boolean";
    case ParamType::choice: return "choice";
    case ParamType::vec3: return "vec3";
  }
  return "?";
}

// Shortest text that reads back as the same double (fmt's default), as JSON writes it.
std::string param_text(double v) { return fmt::format("{}", v); }
std::string param_text(int v) { return fmt::format("{}", v); }
std::string param_text(bool v) { return v ? "true" : "false"; }
std::string param_text(const std::array<double, 3>& v) { return fmt::format("[{}, {}, {}]", v[0], v[1], v[2]); }

void read_param(const JsonObject& o, const char* key, std::array<double, 3>& v, double lo, double hi) {
  const auto& j = o.raw(key);
  if (!j.is_array() || j.size() != 3) o.fail(key, "expected [x, y, z], three numbers");
  for (std::size_t i = 0; i < 3; ++i) {
    if (!j[i].is_number()) o.fail(key, "expected [x, y, z], three numbers");
    v[i] = j[i].get<double>();
    if (!std::isfinite(v[i]) || v[i] < lo || v[i] > hi)
      o.fail(key, fmt::format("value {} is outside the allowed range [{}, {}]", v[i], lo, hi));
  }
}

}  // namespace s2d
