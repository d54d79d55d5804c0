#include "agent/loop/trial_options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "shared/core/error.hpp"

namespace s2d::loop {

const std::vector<std::string>& trial_kinds() {
  static const std::vector<std::string> k{"e2e", "line", "corridor", "stair"};
  return k;
}

nav::NavParams resolve_params(const TrialOptions& o) {
  const auto& kinds = trial_kinds();
  if (std::find(kinds.begin(), kinds.end(), o.kind) == kinds.end())
    throw ConfigError(fmt::format("trial kind '{}' is not one of: e2e, line, corridor, stair", o.kind));
  std::vector<std::string> settings;
  if (o.cadence) settings.push_back("stair.cadence=\"" + *o.cadence + "\"");
  if (o.rate_hz) settings.push_back(fmt::format("loop.rate_hz={}", *o.rate_hz));
  if (o.speed_mps) settings.push_back(fmt::format("stair.climb_speed_mps={}", *o.speed_mps));
  if (o.margin_deg) settings.push_back(fmt::format("stair.recovery_margin_deg={}", *o.margin_deg));
  if (o.maneuver) settings.push_back("corridor.maneuver=\"" + *o.maneuver + "\"");
  settings.insert(settings.end(), o.settings.begin(), o.settings.end());
  return nav::load_nav_params(o.base_params_file, o.param_files, settings);
}

std::string options_json(const TrialOptions& o) {
  nlohmann::json j;
  j["kind"] = o.kind;
  j["seed"] = o.seed;
  if (o.cadence) j["cadence"] = *o.cadence;
  if (o.rate_hz) j["rate_hz"] = *o.rate_hz;
  if (o.speed_mps) j["speed_mps"] = *o.speed_mps;
  if (o.margin_deg) j["margin_deg"] = *o.margin_deg;
  if (o.maneuver) j["maneuver"] = *o.maneuver;
  j["param_files"] = o.param_files;
  j["settings"] = o.settings;
  j["base_params_file"] = o.base_params_file;
  j["course_file"] = o.course_file;
  j["robot_file"] = o.robot_file;
  return j.dump();
}

double default_max_duration_s(const std::string& kind) {
  if (kind == "e2e") return 240.0;
  if (kind == "stair") return 90.0;
  return 120.0;
}

bool kind_uses_camera(const std::string& kind) { return kind != "stair"; }

}  // namespace s2d::loop
