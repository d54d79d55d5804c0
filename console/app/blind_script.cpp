#include "console/app/blind_script.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "console/app/action_lines.hpp"
#include "console/app/blind_actions.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

const std::map<std::string, ActionRule>& rules() {
  static const std::map<std::string, ActionRule> r{
      {"play", {}},           {"pause", {}},         {"step", {{}, {"n"}}},
      {"seek", {{"t"}, {}}},  {"code", {{"outcome"}, {}}}, {"next", {}},
      {"previous", {}},       {"screenshot", {{}, {}, true}}, {"quit", {}},
  };
  return r;
}

double number(const std::string& where, const std::string& key, const std::string& v) {
  return action_number(where, key, v);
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
  std::vector<BlindStep> out = parse_action_lines(text, file, rules(), "blind-coding action");
  for (const auto& s : out) {
    if (s.args.count("t")) number(s.where, "t", s.args.at("t"));
    if (s.args.count("n")) frames(s.where, s.args.at("n"));
    if (s.verb == "screenshot" && !s.word.ends_with(".png"))
      throw ConfigError(fmt::format("{}: screenshot: the file '{}' must end in .png", s.where, s.word));
  }
  return out;
}

std::vector<BlindStep> load_blind_script(const std::string& path) {
  return parse_blind_script(read_action_file(path), path);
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
