#include "console/app/script.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "console/app/action_lines.hpp"
#include "console/app/actions.hpp"
#include "console/app/export_actions.hpp"
#include "console/app/label_script.hpp"
#include "console/app/live_actions.hpp"
#include "console/app/overlay_actions.hpp"
#include "console/app/study_actions.hpp"
#include "console/app/video_actions.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {
namespace {

const std::map<std::string, ActionRule>& rules() {
  static const std::map<std::string, ActionRule> r{
      {"select", {{"trial"}, {}}},
      {"cursor", {{"t"}, {}}},
      {"cursor2", {{}, {"t"}, true, true}},
      {"zoom", {{"t0", "t1"}, {}}},
      {"pan", {{"dt"}, {}}},
      {"fit", {{}, {}}},
      {"layout", {{}, {}, true}},
      {"save-layout", {{}, {}, true}},
      {"panel-y", {{"panel"}, {"min", "max"}, true, true}},
      {"panel", {{"panel", "visible"}, {}}},
      {"filter", {{}, {"campaign", "kind", "cadence", "status", "rate", "seed", "source", "outcome",
                             "disagreements"}}},
      {"sort", {{"by"}, {"order"}}},
      {"screenshot", {{}, {}, true}},
      {"export-csv", {{}, {}, true}},
      {"backup", {{}, {}, true}},
      {"overlay", {{"channel", "align"}, {"by", "t0", "t1"}}},
      {"study", {{}, {"campaign", "figure"}}},
      {"video", {{}, {"frames"}, true}},
      // labelling (label_script.hpp)
      {"label-prompt", {{"trial"}, {}}},
      {"label", {{}, {"key", "outcome"}, true, true}},
      {"annotate", {{"t0", "t1", "kind"}, {"text"}}},
      {"annotate-point", {{"kind"}, {"t", "text"}}},
      {"annotate-edit", {{"id"}, {"t0", "t1", "kind", "text"}}},
      {"annotate-remove", {{"id"}, {}}},
      {"agreement", {{}, {}}},
      {"open-disagreement", {{"trial"}, {}}},
      {"overlay-zoom", {{"t0", "t1"}, {}}},
      {"overlay-pan", {{"dt"}, {}}},
      {"overlay-reset", {{}, {}}},
      {"wait", {{}, {}}},
      {"start", {{}, {"kind", "cadence", "rate", "margin", "maneuver", "speed", "seed", "set", "campaign", "cell"}}},
      {"estop", {{}, {}}},
      {"clear", {{}, {}}},
      {"stop", {{}, {}}},
      {"stall", {{"ms"}, {}}},
      {"wait-trial", {{}, {"timeout"}}},
      {"wait-agent", {{}, {"timeout"}}},
      {"wait-live", {{"t"}, {"timeout"}}},
      {"follow", {{}, {}, true}},
      {"quit", {{}, {}}},
  };
  return r;
}

double number(const std::string& where, const std::string& key, const std::string& v) {
  return action_number(where, key, v);
}

std::int64_t integer(const std::string& where, const std::string& key, const std::string& v) {
  std::int64_t i = 0;
  const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), i);
  if (ec != std::errc() || p != v.data() + v.size()) throw ConfigError(fmt::format("{}: {}: '{}' is not an integer", where, key, v));
  return i;
}

void check_values(const ScriptStep& s) {
  const auto& w = s.where;
  for (const auto& [k, v] : s.args) {
    if (k == "t" || k == "t0" || k == "t1" || k == "dt" || k == "min" || k == "max" || k == "rate" || k == "margin" ||
        k == "speed" || k == "timeout")
      number(w, k, v);
    if (k == "ms" && (integer(w, k, v) < 0 || integer(w, k, v) > 60000))
      throw ConfigError(fmt::format("{}: ms: {} is outside [0, 60000]", w, v));
    if (k == "trial" || k == "seed") {
      if (integer(w, k, v) < 0) throw ConfigError(fmt::format("{}: {}: must be >= 0, found {}", w, k, v));
    }
    if (k == "frames") integer(w, k, v);
    if ((k == "visible" || k == "disagreements") && v != "true" && v != "false")
      throw ConfigError(fmt::format("{}: {}: expected true or false, found '{}'", w, k, v));
    if (k == "order" && v != "asc" && v != "desc")
      throw ConfigError(fmt::format("{}: order: expected asc or desc, found '{}'", w, v));
    const auto one_of = [&](std::initializer_list<const char*> allowed) {
      std::string list;
      for (const char* a : allowed) {
        if (v == a) return;
        list += (list.empty() ? "" : " | ") + std::string(a);
      }
      throw ConfigError(fmt::format("{}: {}: '{}' is not one of {}", w, k, v, list));
    };
    if (s.verb == "filter" && k == "kind") one_of({"stair", "corridor", "line", "e2e"});
    if (s.verb == "filter" && k == "cadence") one_of({"settle", "continuous"});
    if (s.verb == "filter" && k == "status") one_of({"running", "finished", "aborted", "interrupted"});
    if (s.verb == "start" && k == "kind") one_of({"stair", "corridor", "line", "e2e"});
    if (s.verb == "start" && k == "cadence") one_of({"settle", "continuous"});
    if (s.verb == "start" && k == "maneuver") one_of({"split", "inplace"});
    if (s.verb == "filter" && k == "source")
      one_of({"trace_criterion", "trace_pitch_only", "operator", "blind_coder", "ground_truth"});
    if (k == "by" && !parse_sort_key(v)) {
      std::string keys;
      for (const auto& n : sort_key_names()) keys += (keys.empty() ? "" : " | ") + n;
      throw ConfigError(fmt::format("{}: by: unknown sort key '{}' ({})", w, v, keys));
    }
  }
  if (s.verb == "overlay" && s.args.count("t0") && s.args.count("t1") &&
      !(number(w, "t1", s.args.at("t1")) > number(w, "t0", s.args.at("t0"))))
    throw ConfigError(fmt::format("{}: t1: must be greater than t0", w));
  if (s.verb == "zoom" && !(number(w, "t1", s.args.at("t1")) > number(w, "t0", s.args.at("t0"))))
    throw ConfigError(fmt::format("{}: t1: must be greater than t0", w));
  if (s.verb == "cursor2" && s.word.empty() == !s.args.count("t"))
    throw ConfigError(fmt::format("{}: cursor2: give either t=T or off", w));
  if (s.verb == "cursor2" && !s.word.empty() && s.word != "off")
    throw ConfigError(fmt::format("{}: cursor2: unknown argument '{}' (t=T or off)", w, s.word));
  if (s.verb == "panel-y") {
    const bool range = s.args.count("min") && s.args.count("max");
    if (s.word == "auto" ? (s.args.count("min") || s.args.count("max")) : (!range || !s.word.empty()))
      throw ConfigError(fmt::format("{}: panel-y: give min=LO max=HI, or auto", w));
  }
  if (s.verb == "video" && s.word != "play" && s.word != "pause" && s.word != "step")
    throw ConfigError(fmt::format("{}: video: '{}' is not one of play | pause | step", w, s.word));
  if (s.verb == "video" && s.args.count("frames") && s.word != "step")
    throw ConfigError(fmt::format("{}: video: frames= goes with step only", w));
  if (s.verb == "follow" && s.word != "on" && s.word != "off")
    throw ConfigError(fmt::format("{}: follow: expected on or off, found '{}'", w, s.word));
  if (s.verb == "export-csv" && !s.word.ends_with(".csv"))
    throw ConfigError(fmt::format("{}: export-csv: the file '{}' must end in .csv", w, s.word));
  if (s.verb == "backup" && s.word.empty())
    throw ConfigError(fmt::format("{}: backup: give the copy's file name", w));
  if (s.verb == "screenshot" && !s.word.ends_with(".png"))
    throw ConfigError(fmt::format("{}: screenshot: the file '{}' must end in .png", w, s.word));
}

}  // namespace

std::vector<ScriptStep> parse_script(const std::string& text, const std::string& file) {
  std::vector<ScriptStep> out = parse_action_lines(text, file, rules(), "action");
  for (const auto& s : out) {
    check_values(s);
    check_label_step(s);
  }
  return out;
}

std::vector<ScriptStep> load_script(const std::string& path) { return parse_script(read_action_file(path), path); }

void run_step(AppState& s, const ScriptStep& st, const ScriptRunner::Screenshot& shot) {
  const auto num = [&](const char* k) { return number(st.where, k, st.args.at(k)); };
  try {
    if (st.verb == "select") select_trial(s, integer(st.where, "trial", st.args.at("trial")));
    else if (st.verb == "cursor") set_cursor(s, num("t"));
    else if (st.verb == "cursor2") set_cursor2(s, st.word == "off" ? std::nullopt : std::optional<double>(num("t")));
    else if (st.verb == "zoom") zoom(s, num("t0"), num("t1"));
    else if (st.verb == "pan") pan(s, num("dt"));
    else if (st.verb == "fit") { wait_loaded(s); fit(s); }
    else if (st.verb == "layout") set_layout(s, st.word);
    else if (st.verb == "save-layout") save_layout(s, st.word);
    else if (st.verb == "panel-y") {
      if (st.word == "auto") set_panel_auto(s, st.args.at("panel"));
      else set_panel_y(s, st.args.at("panel"), num("min"), num("max"));
    } else if (st.verb == "panel") set_panel_visible(s, st.args.at("panel"), st.args.at("visible") == "true");
    else if (st.verb == "filter") {
      TrialFilter f;
      const auto get = [&](const char* k) { return st.args.count(k) ? st.args.at(k) : std::string(); };
      f.campaign = get("campaign"), f.kind = get("kind"), f.cadence = get("cadence"), f.status = get("status");
      f.label_source = get("source"), f.label_outcome = get("outcome");
      if (st.args.count("rate")) f.rate_hz = num("rate");
      f.disagreements_only = st.args.count("disagreements") && st.args.at("disagreements") == "true";
      if (st.args.count("seed")) f.seed = integer(st.where, "seed", st.args.at("seed"));
      set_filter(s, f);
    } else if (st.verb == "sort") {
      set_sort(s, *parse_sort_key(st.args.at("by")), !st.args.count("order") || st.args.at("order") == "asc");
    } else if (st.verb == "screenshot") {
      wait_loaded(s);
      shot(st.word);
    } else if (st.verb == "export-csv") {
      wait_loaded(s);
      export_visible_csv(s, st.word);
    } else if (st.verb == "backup") backup_store_copy(s, st.word);
    else if (st.verb == "overlay") {
      const auto opt = [&](const char* k) { return st.args.count(k) ? std::optional<double>(num(k)) : std::nullopt; };
      show_overlay(s, st.args.at("channel"), st.args.at("align"), st.args.count("by") ? st.args.at("by") : "cadence",
                   opt("t0"), opt("t1"));
    }
    else if (st.verb == "study") {
      std::optional<std::string> campaign;
      if (st.args.count("campaign") && st.args.at("campaign") != "all") campaign = st.args.at("campaign");
      if (!s.study || st.args.count("campaign")) set_study_campaign(s, campaign);
      if (st.args.count("figure")) set_study_figure(s, st.args.at("figure"));
      wait_study(s);
    }
    else if (st.verb == "video") {
      open_video(s);
      if (st.word == "step") step_video(s, st.args.count("frames") ? static_cast<int>(integer(st.where, "frames", st.args.at("frames"))) : 1);
      else play_video(s, st.word == "play");
    }
    else if (run_label_step(s, st)) {
    }
    else if (st.verb == "overlay-zoom") overlay_zoom(s, num("t0"), num("t1"));
    else if (st.verb == "overlay-pan") overlay_pan(s, num("dt"));
    else if (st.verb == "overlay-reset") overlay_reset_view(s);
    else if (st.verb == "wait") wait_loaded(s);
    else if (st.verb == "start") {
      LaunchForm f = s.live.launch;
      const auto get = [&](const char* k, std::string& out) { if (st.args.count(k)) out = st.args.at(k); };
      get("kind", f.kind), get("cadence", f.cadence), get("maneuver", f.maneuver), get("campaign", f.campaign);
      get("cell", f.cell);
      if (st.args.count("rate")) f.rate_hz = num("rate");
      if (st.args.count("margin")) f.margin_deg = num("margin");
      if (st.args.count("speed")) f.speed_mps = num("speed");
      if (st.args.count("seed")) f.seed = integer(st.where, "seed", st.args.at("seed"));
      if (st.args.count("set")) {
        f.settings.clear();
        std::stringstream ss(st.args.at("set"));
        for (std::string one; std::getline(ss, one, ',');) f.settings.push_back(one);
      }
      set_launch(s, f);
      start_trial(s);
    } else if (st.verb == "estop") estop(s);
    else if (st.verb == "clear") {  // a script line is the deliberate second step itself
      request_clear(s);
      confirm_clear(s);
    } else if (st.verb == "stop") stop_trial(s);
    else if (st.verb == "stall") stall(s, static_cast<int>(integer(st.where, "ms", st.args.at("ms"))));
    else if (st.verb == "wait-trial") wait_trial(s, st.args.count("timeout") ? num("timeout") : 300.0);
    else if (st.verb == "wait-live") wait_live(s, num("t"), st.args.count("timeout") ? num("timeout") : 60.0);
    else if (st.verb == "wait-agent") wait_agent(s, st.args.count("timeout") ? num("timeout") : 30.0);
    else if (st.verb == "follow") set_follow(s, st.word == "on");
    else if (st.verb == "quit") quit(s);
  } catch (const ConfigError& e) {
    throw ConfigError(fmt::format("{}: {}", st.where, e.what()));
  }
}

void ScriptRunner::run_due(AppState& s, double now_s, const Screenshot& shot) {
  while (next_ < steps_.size() && steps_[next_].at_s <= now_s) {
    const ScriptStep& st = steps_[next_++];
    run_step(s, st, shot);
    if (s.quit) return;
  }
}

}  // namespace s2d::console
