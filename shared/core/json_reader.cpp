#include "shared/core/json_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "shared/core/error.hpp"

namespace s2d {
namespace {

// nlohmann reports a byte offset; users need line and column.
std::string line_col(const std::string& text, std::size_t byte) {
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return fmt::format("{}:{}", line, col);
}

std::string kind_of(const nlohmann::json& v) { return v.type_name(); }

// Levenshtein distance, for naming the field a misspelt key was probably meant to be.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& origin) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is 1-based and points one past the offending character.
    std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    std::string msg = e.what();
    auto pos = msg.find("parse error");
    if (pos != std::string::npos) msg = msg.substr(pos);
    throw ConfigError(fmt::format("{}:{}: malformed JSON: {}", origin, line_col(text, at), msg));
  }
}

nlohmann::json load_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(fmt::format("{}: cannot open file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_json_text(ss.str(), path);
}

JsonObject::JsonObject(const nlohmann::json& j, std::string file, std::string path)
    : j_(&j), file_(std::move(file)), path_(std::move(path)) {
  if (!j.is_object()) {
    throw ConfigError(fmt::format("{}: {}: expected an object, found {}", file_,
                                  path_.empty() ? "(top level)" : path_, kind_of(j)));
  }
}

std::string JsonObject::where(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  if (key.empty()) return path_;
  return fmt::format("{}.{}", path_, key);
}

void JsonObject::fail(std::string_view key, const std::string& what) const {
  throw ConfigError(fmt::format("{}: {}: {}", file_, where(key), what));
}

bool JsonObject::has(std::string_view key) const { return j_->contains(std::string(key)); }

const nlohmann::json& JsonObject::raw(std::string_view key) const {
  auto it = j_->find(std::string(key));
  if (it == j_->end()) fail(key, "missing required field");
  return *it;
}

double JsonObject::number(std::string_view key, double lo, double hi) const {
  const auto& v = raw(key);
  if (!v.is_number()) fail(key, fmt::format("expected a number, found {}", kind_of(v)));
  double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || x > hi) {
    fail(key, fmt::format("value {} is outside the allowed range [{}, {}]", x, lo, hi));
  }
  return x;
}

double JsonObject::number_or(std::string_view key, double lo, double hi, double fallback) const {
  return has(key) ? number(key, lo, hi) : fallback;
}

int JsonObject::integer(std::string_view key, int lo, int hi) const {
  const auto& v = raw(key);
  if (!v.is_number_integer()) fail(key, fmt::format("expected an integer, found {}", kind_of(v)));
  auto x = v.get<long long>();
  if (x < lo || x > hi) fail(key, fmt::format("value {} is outside the allowed range [{}, {}]", x, lo, hi));
  return static_cast<int>(x);
}

bool JsonObject::boolean(std::string_view key) const {
  const auto& v = raw(key);
  if (!v.is_boolean()) fail(key, fmt::format("expected true or false, found {}", kind_of(v)));
  return v.get<bool>();
}

bool JsonObject::boolean_or(std::string_view key, bool fallback) const {
  return has(key) ? boolean(key) : fallback;
}

std::string JsonObject::string(std::string_view key) const {
  const auto& v = raw(key);
  if (!v.is_string()) fail(key, fmt::format("expected a string, found {}", kind_of(v)));
  return v.get<std::string>();
}

std::string JsonObject::one_of(std::string_view key, const std::vector<std::string>& allowed) const {
  std::string s = string(key);
  for (const auto& a : allowed)
    if (a == s) return s;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, fmt::format("'{}' is not one of: {}", s, list));
}

JsonObject JsonObject::object(std::string_view key) const {
  const auto& v = raw(key);
  if (!v.is_object()) fail(key, fmt::format("expected an object, found {}", kind_of(v)));
  return JsonObject(v, file_, where(key));
}

std::vector<JsonObject> JsonObject::objects(std::string_view key) const {
  const auto& v = raw(key);
  if (!v.is_array()) fail(key, fmt::format("expected an array, found {}", kind_of(v)));
  std::vector<JsonObject> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    std::string p = fmt::format("{}[{}]", where(key), i);
    if (!v[i].is_object()) throw ConfigError(fmt::format("{}: {}: expected an object", file_, p));
    out.emplace_back(v[i], file_, p);
  }
  return out;
}

std::array<double, 2> JsonObject::vec2(std::string_view key, double lo, double hi) const {
  const auto& v = raw(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    fail(key, "expected [x, y], two numbers");
  std::array<double, 2> out{v[0].get<double>(), v[1].get<double>()};
  for (double x : out)
    if (!std::isfinite(x) || x < lo || x > hi)
      fail(key, fmt::format("value {} is outside the allowed range [{}, {}]", x, lo, hi));
  return out;
}

std::vector<std::array<double, 2>> JsonObject::points(std::string_view key, double lo, double hi) const {
  const auto& v = raw(key);
  if (!v.is_array()) fail(key, "expected an array of [x, y] points");
  std::vector<std::array<double, 2>> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto& p = v[i];
    std::string at = fmt::format("{}[{}]", key, i);
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      fail(at, "expected [x, y], two numbers");
    std::array<double, 2> q{p[0].get<double>(), p[1].get<double>()};
    for (double x : q)
      if (!std::isfinite(x) || x < lo || x > hi)
        fail(at, fmt::format("value {} is outside the allowed range [{}, {}]", x, lo, hi));
    out.push_back(q);
  }
  return out;
}

std::vector<std::string> JsonObject::strings(std::string_view key) const {
  const auto& v = raw(key);
  if (!v.is_array()) fail(key, "expected an array of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!v[i].is_string()) fail(fmt::format("{}[{}]", key, i), "expected a string");
    out.push_back(v[i].get<std::string>());
  }
  return out;
}

void JsonObject::only_keys(const std::set<std::string>& known) const {
  for (auto it = j_->begin(); it != j_->end(); ++it) {
    if (it.key().rfind("_", 0) == 0) continue;  // "_why", "_fit" etc. are documentation
    if (known.count(it.key())) continue;
    std::string nearest;
    std::size_t best = it.key().size() / 3 + 2;  // this far or farther is not a misspelling
    for (const auto& k : known) {
      const std::size_t d = edit_distance(it.key(), k);
      if (d < best) {
        best = d;
        nearest = k;
      }
    }
    fail(it.key(), nearest.empty() ? "unknown field (misspelt?)"
                                   : fmt::format("unknown field (misspelt? the nearest known field is '{}')", nearest));
  }
}

}  // namespace s2d
