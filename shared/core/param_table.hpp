// Parameters declared once. Each parameter group is an X-macro table (MuJoCo's mjxmacro.h is the
// model) whose rows are
//   X(type, name, default, lo, hi, unit, meaning)
// and every use of the group is an expansion of that one table: the struct's members with their
// defaults (S2D_PARAM_MEMBER), the strict JSON reader (param_reader.hpp), the writer and the list
// `s2d params --list` prints (ParamInfo). Types: double, int, bool, Vec3Param (each
// element in [lo, hi]) and enums that declare their names with param_choices(E) (lo and hi unused).
// This header is light (no JSON) because the parameter structs' headers include it.
#pragma once
#include <array>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace s2d {

// A parameter of three numbers (a position), each in the row's range.
using Vec3Param = std::array<double, 3>;

// The struct member of one table row, initialised to the declared default.
#define S2D_PARAM_MEMBER(type, name, def, lo, hi, unit, meaning) type name = def;

// One JSON spelling of an enum value. Each enum that is a parameter declares
//   std::span<const ParamChoice<E>> param_choices(E);
// beside it (found by argument-dependent lookup).
template <class E>
struct ParamChoice {
  const char* name;
  E value;
};

enum class ParamType { real, integer, boolean, choice, vec3 };
const char* to_string(ParamType t);

// Everything declared about one parameter: what a UI or `s2d params --list` shows.
struct ParamInfo {
  std::string key;           // "stair.settle_delay_s": the JSON path and the --set spelling
  ParamType type = ParamType::real;
  std::string unit;          // "s", "m/s", "deg"; "1" for a dimensionless number
  std::string default_text;  // the declared default as it is written in JSON
  double lo = 0.0;           // valid range, inclusive (real, integer and each vec3 element)
  double hi = 0.0;
  std::vector<std::string> choices;  // the allowed words (choice)
  std::string meaning;               // one line
};

// The declared default as JSON text.
std::string param_text(double v);
std::string param_text(int v);
std::string param_text(bool v);
std::string param_text(const std::array<double, 3>& v);

template <class T>
ParamInfo param_info(std::string key, const T& def, double lo, double hi, const char* unit, const char* meaning) {
  ParamInfo p;
  p.key = std::move(key);
  p.unit = unit;
  p.meaning = meaning;
  p.lo = lo;
  p.hi = hi;
  if constexpr (std::is_enum_v<T>) {
    p.type = ParamType::choice;
    p.lo = p.hi = 0.0;
    for (const auto& c : param_choices(T{})) {
      p.choices.emplace_back(c.name);
      if (c.value == def) p.default_text = c.name;
    }
  } else {
    if constexpr (std::is_same_v<T, double>) p.type = ParamType::real;
    else if constexpr (std::is_same_v<T, int>) p.type = ParamType::integer;
    else if constexpr (std::is_same_v<T, bool>) p.type = ParamType::boolean;
    else p.type = ParamType::vec3;
    if (p.type == ParamType::boolean) p.lo = p.hi = 0.0;
    p.default_text = param_text(def);
  }
  return p;
}

// Appends one group's declarations to `out`, keys prefixed by `section`. The defaults are read from a
// default-constructed struct, i.e. from the table's initialisers.
#define S2D_PARAM_INFO_ROW(type, name, def, lo, hi, unit, meaning) \
  out.push_back(::s2d::param_info(prefix + #name, defaults.name, lo, hi, unit, meaning));
#define S2D_PARAM_INFO(Struct, TABLE, section_name, out_vector)  \
  do {                                                           \
    const Struct defaults{};                                     \
    const std::string prefix = std::string(section_name) + "."; \
    auto& out = (out_vector);                                    \
    TABLE(S2D_PARAM_INFO_ROW)                                    \
  } while (false)

}  // namespace s2d
