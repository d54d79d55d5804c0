#include "console/app/label_script.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "console/app/agreement_actions.hpp"
#include "console/app/label_actions.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

std::int64_t whole(const ScriptStep& st, const char* k) {
  const std::string& v = st.args.at(k);
  std::int64_t i = 0;
  const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), i);
  if (ec != std::errc() || p != v.data() + v.size())
    throw ConfigError(fmt::format("{}: {}: '{}' is not an integer", st.where, k, v));
  return i;
}

double real(const ScriptStep& st, const char* k) {
  const std::string& v = st.args.at(k);
  double d = 0;
  const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
  if (ec != std::errc() || p != v.data() + v.size() || !std::isfinite(d))
    throw ConfigError(fmt::format("{}: {}: '{}' is not a number", st.where, k, v));
  return d;
}

std::optional<std::string> text(const ScriptStep& st, const char* k) {
  const auto it = st.args.find(k);
  return it == st.args.end() ? std::nullopt : std::optional<std::string>(it->second);
}
std::optional<double> time(const ScriptStep& st, const char* k) {
  return st.args.count(k) ? std::optional<double>(real(st, k)) : std::nullopt;
}

}  // namespace

void check_label_step(const ScriptStep& st) {
  const auto& w = st.where;
  if (st.verb == "label") {
    const int given = static_cast<int>(st.args.count("key")) + static_cast<int>(st.args.count("outcome")) +
                      (st.word.empty() ? 0 : 1);
    if (given != 1 || (!st.word.empty() && st.word != "skip"))
      throw ConfigError(fmt::format("{}: label: give one of key=1..9, outcome=NAME or skip", w));
    if (st.args.count("key")) {
      const auto k = whole(st, "key");
      if (k < 1 || k > 9) throw ConfigError(fmt::format("{}: key: {} is not a key 1..9", w, k));
    }
  }
  if (st.args.count("id") && whole(st, "id") < 1)
    throw ConfigError(fmt::format("{}: id: {} is not an annotation id (ids start at 1)", w, st.args.at("id")));
  if (st.args.count("kind") && st.verb.rfind("annotate", 0) == 0 &&
      st.args.at("kind").find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
    throw ConfigError(fmt::format("{}: kind: '{}' must be lower-case letters, digits and '_' (e.g. wall_contact)", w,
                                  st.args.at("kind")));
  if (st.verb == "annotate" && !(real(st, "t1") >= real(st, "t0")))
    throw ConfigError(fmt::format("{}: t1: must not be before t0", w));
}

bool run_label_step(AppState& s, const ScriptStep& st) {
  if (st.verb == "label-prompt") ask_outcome(s, whole(st, "trial"));
  else if (st.verb == "label") {
    if (st.word == "skip") skip_outcome(s);
    else if (st.args.count("key")) choose_outcome_key(s, static_cast<int>(whole(st, "key")));
    else choose_outcome(s, st.args.at("outcome"));
  } else if (st.verb == "annotate") annotate(s, real(st, "t0"), real(st, "t1"), st.args.at("kind"), text(st, "text").value_or(""));
  else if (st.verb == "annotate-point") {
    const auto t = time(st, "t");
    if (!t && !s.cursor_t) throw ConfigError("annotate-point: give t=T or set cursor A first");
    annotate(s, t.value_or(s.cursor_t.value_or(0)), t.value_or(s.cursor_t.value_or(0)), st.args.at("kind"),
             text(st, "text").value_or(""));
  } else if (st.verb == "annotate-edit")
    edit_annotation(s, whole(st, "id"), time(st, "t0"), time(st, "t1"), text(st, "kind"), text(st, "text"));
  else if (st.verb == "annotate-remove") remove_annotation(s, whole(st, "id"));
  else if (st.verb == "agreement") refresh_agreement(s);
  else if (st.verb == "open-disagreement") open_disagreement(s, whole(st, "trial"));
  else return false;
  return true;
}

}  // namespace s2d::console
