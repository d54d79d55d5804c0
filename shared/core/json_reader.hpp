// Strict, path-aware reading of JSON configuration files.
// Malformed JSON is reported as file:line:column; a bad value names its full path
// ("course.json: platform.levels[1].size_m: ..."). Unknown keys are errors, so typos never
// fall back to a silent default.
#pragma once
#include <nlohmann/json_fwd.hpp>

#include <array>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace s2d {

// Parses a whole file; throws ConfigError("file:line:col: message") on malformed JSON.
nlohmann::json load_json_file(const std::string& path);
// Parses text that came from `origin` (a file name or "--set"); same error format.
nlohmann::json parse_json_text(const std::string& text, const std::string& origin);

// A view of one JSON object with its location, for validated field access.
class JsonObject {
 public:
  JsonObject(const nlohmann::json& j, std::string file, std::string path);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  bool has(std::string_view key) const;

  // Numbers must lie in [lo, hi]; the message names the field, the value and the range.
  double number(std::string_view key, double lo, double hi) const;
  double number_or(std::string_view key, double lo, double hi, double fallback) const;
  int integer(std::string_view key, int lo, int hi) const;
  bool boolean(std::string_view key) const;
  bool boolean_or(std::string_view key, bool fallback) const;
  std::string string(std::string_view key) const;
  std::string one_of(std::string_view key, const std::vector<std::string>& allowed) const;
  JsonObject object(std::string_view key) const;
  std::vector<JsonObject> objects(std::string_view key) const;  // an array of objects
  std::array<double, 2> vec2(std::string_view key, double lo, double hi) const;
  std::vector<std::array<double, 2>> points(std::string_view key, double lo, double hi) const;
  std::vector<std::string> strings(std::string_view key) const;
  const nlohmann::json& raw(std::string_view key) const;

  // Throws if the object has a key outside `known` (catches misspelt fields).
  void only_keys(const std::set<std::string>& known) const;

  // "file: path.key: what"
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  std::string where(std::string_view key) const;

 private:
  const nlohmann::json* j_;
  std::string file_;
  std::string path_;
};

}  // namespace s2d
