#include "console/app/action_lines.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

// The line's words, a key="several words" value as one word with its quotes dropped.
std::vector<std::string> words(const std::string& line, const std::string& file, int n) {
  std::istringstream ws(line);
  std::vector<std::string> tok;
  for (std::string t; ws >> t;) {
    const auto q = t.find("=\"");
    if (q != std::string::npos) {
      while (!(t.size() >= q + 3 && t.back() == '"')) {
        std::string more;
        if (!(ws >> more)) throw ConfigError(fmt::format("{}:{}: a quoted value is not closed: {}", file, n, t));
        t += " " + more;
      }
      t = t.substr(0, q + 1) + t.substr(q + 2, t.size() - q - 3);
    }
    tok.push_back(t);
  }
  return tok;
}

}  // namespace

double action_number(const std::string& where, const std::string& key, const std::string& v) {
  double d = 0;
  const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
  if (ec != std::errc() || p != v.data() + v.size() || !std::isfinite(d))
    throw ConfigError(fmt::format("{}: {}: '{}' is not a number", where, key, v));
  return d;
}

std::vector<ActionLine> parse_action_lines(const std::string& text, const std::string& file,
                                           const std::map<std::string, ActionRule>& rules, std::string_view what) {
  std::vector<ActionLine> out;
  std::istringstream in(text);
  std::string line;
  double last_at = 0;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    const std::vector<std::string> tok = words(line, file, n);
    if (tok.empty()) continue;
    ActionLine s;
    s.where = fmt::format("{}:{}", file, n);
    if (tok[0] != "at" || tok.size() < 3)
      throw ConfigError(fmt::format("{}: expected 'at T_S ACTION [key=value ...]', found '{}'", s.where, line));
    s.at_s = action_number(s.where, "at", tok[1]);
    if (s.at_s < 0) throw ConfigError(fmt::format("{}: at: time {} is negative", s.where, tok[1]));
    if (s.at_s < last_at)
      throw ConfigError(fmt::format("{}: at: {} s is before the previous line's {} s (lines run in time order)",
                                    s.where, s.at_s, last_at));
    last_at = s.at_s;
    s.verb = tok[2];
    const auto rule = rules.find(s.verb);
    if (rule == rules.end()) {
      std::string verbs;
      for (const auto& [v, r] : rules) verbs += (verbs.empty() ? "" : ", ") + v;
      throw ConfigError(fmt::format("{}: unknown {} '{}' (known: {})", s.where, what, s.verb, verbs));
    }
    for (std::size_t i = 3; i < tok.size(); ++i) {
      const auto eq = tok[i].find('=');
      if (eq == std::string::npos) {
        if (!rule->second.word || !s.word.empty())
          throw ConfigError(fmt::format("{}: {}: unexpected argument '{}' (expected key=value)", s.where, s.verb, tok[i]));
        s.word = tok[i];
        continue;
      }
      const std::string k = tok[i].substr(0, eq), v = tok[i].substr(eq + 1);
      if (!rule->second.required.count(k) && !rule->second.optional.count(k))
        throw ConfigError(fmt::format("{}: {}: unknown field '{}'", s.where, s.verb, k));
      if (v.empty()) throw ConfigError(fmt::format("{}: {}: empty value", s.where, k));
      if (!s.args.emplace(k, v).second) throw ConfigError(fmt::format("{}: {}: given twice", s.where, k));
    }
    for (const auto& k : rule->second.required)
      if (!s.args.count(k)) throw ConfigError(fmt::format("{}: {}: missing field '{}'", s.where, s.verb, k));
    if (rule->second.word && !rule->second.word_optional && s.word.empty())
      throw ConfigError(fmt::format("{}: {}: missing its argument", s.where, s.verb));
    out.push_back(std::move(s));
  }
  return out;
}

std::string read_action_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(fmt::format("{}: cannot read the actions file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace s2d::console
