#include "agent/trial/trial_options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "shared/core/error.hpp"

namespace s2d::trial {

const std::vector<std::string>& trial_kinds() {
  static const std::vector<std::string> k(kTrialKindNames.names().begin(), kTrialKindNames.names().end());
  return k;
}

TrialKind trial_kind(const std::string& name) {
  if (const auto k = parse_trial_kind(name)) return *k;
  throw ConfigError(fmt::format("trial kind '{}' is not one of: {}", name, fmt::join(trial_kinds(), ", ")));
}

nav::NavParams resolve_params(const TrialOptions& o) {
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
  j["kind"] = to_string(o.kind);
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

double default_max_duration_s(TrialKind kind) {
  switch (kind) {
    case TrialKind::e2e: return 240.0;
    case TrialKind::stair: return 90.0;
    case TrialKind::line:
    case TrialKind::corridor: return 120.0;
  }
  return 120.0;
}

bool kind_uses_camera(TrialKind kind) { return kind != TrialKind::stair; }

}  // namespace s2d::trial
