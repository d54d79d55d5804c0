#include "console/app/blind_script.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "console/app/blind_actions.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

struct Rule {
  std::set<std::string> required, optional;
  bool word = false;
};

const std::map<std::string, Rule>& rules() {
  static const std::map<std::string, Rule> r{
      {"play", {}},           {"pause", {}},         {"step", {{}, {"n"}}},
      {"seek", {{"t"}, {}}},  {"code", {{"outcome"}, {}}}, {"next", {}},
      {"previous", {}},       {"screenshot", {{}, {}, true}}, {"quit", {}},
  };
  return r;
}

double number(const std::string& where, const std::string& key, const std::string& v) {
  double d = 0;
  const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
  if (ec != std::errc() || p != v.data() + v.size() || !std::isfinite(d))
    throw ConfigError(fmt::format("{}: {}: '{}' is not a number", where, key, v));
  return d;
}

int frames(const std::string& where, const std::string& v) {
  int n = 0;
  const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
  if (ec != std::errc() || p != v.data() + v.size() || n == 0 || std::abs(n) > 1000000)
    throw ConfigError(fmt::format("{}: n: '{}' is not a non-zero whole number of frames", where, v));
  return n;
}

}  // namespace

std::vector<BlindStep> parse_blind_script(const std::string& text, const std::string& file) {
  std::vector<BlindStep> out;
  std::istringstream in(text);
  std::string line;
  double last_at = 0;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream ws(line);
    std::vector<std::string> tok;
    for (std::string t; ws >> t;) tok.push_back(t);
    if (tok.empty()) continue;
    BlindStep s;
    s.where = fmt::format("{}:{}", file, n);
    if (tok[0] != "at" || tok.size() < 3)
      throw ConfigError(fmt::format("{}: expected 'at T_S ACTION [key=value ...]', found '{}'", s.where, line));
    s.at_s = number(s.where, "at", tok[1]);
    if (s.at_s < last_at)
      throw ConfigError(fmt::format("{}: at: {} s is before the previous line's {} s (lines run in time order)",
                                    s.where, s.at_s, last_at));
    last_at = s.at_s;
    s.verb = tok[2];
    const auto rule = rules().find(s.verb);
    if (rule == rules().end()) {
      std::string verbs;
      for (const auto& [v, r] : rules()) verbs += (verbs.empty() ? "" : ", ") + v;
      throw ConfigError(fmt::format("{}: unknown blind-coding action '{}' (known: {})", s.where, s.verb, verbs));
    }
    for (std::size_t i = 3; i < tok.size(); ++i) {
      const auto eq = tok[i].find('=');
      if (eq == std::string::npos) {
        if (!rule->second.word || !s.word.empty())
          throw ConfigError(fmt::format("{}: {}: unexpected argument '{}'", s.where, s.verb, tok[i]));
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
    if (s.args.count("t")) number(s.where, "t", s.args.at("t"));
    if (s.args.count("n")) frames(s.where, s.args.at("n"));
    if (s.verb == "screenshot" && !s.word.ends_with(".png"))
      throw ConfigError(fmt::format("{}: screenshot: the file '{}' must end in .png", s.where, s.word));
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<BlindStep> load_blind_script(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(fmt::format("{}: cannot read the actions file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_blind_script(ss.str(), path);
}

void BlindScriptRunner::run_due(BlindSession& s, double now_s, const Screenshot& shot) {
  while (next_ < steps_.size() && steps_[next_].at_s <= now_s) {
    const BlindStep& st = steps_[next_++];
    try {
      if (st.verb == "play") play_blind(s);
      else if (st.verb == "pause") pause_blind(s);
      else if (st.verb == "step") step_blind(s, st.args.count("n") ? frames(st.where, st.args.at("n")) : 1);
      else if (st.verb == "seek") seek_blind(s, number(st.where, "t", st.args.at("t")));
      else if (st.verb == "code") code_blind(s, st.args.at("outcome"));
      else if (st.verb == "next") next_blind(s);
      else if (st.verb == "previous") previous_blind(s);
      else if (st.verb == "screenshot") shot(st.word);
      else if (st.verb == "quit") quit_blind(s);
    } catch (const ConfigError& e) {
      throw ConfigError(fmt::format("{}: {}", st.where, e.what()));
    }
    if (s.view.quit) return;
  }
}

}  // namespace s2d::console
