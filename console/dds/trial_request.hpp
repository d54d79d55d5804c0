// A trial as the console asks the agent for it: the `start` command's config_json, in the schema the
// agent accepts (agent/agent_app/README.md): kind and seed required, the `s2d run` options when given,
// parameter overrides as "section.key=value" settings (an override file is read here and sent as
// settings, since the agent cannot read the console's files).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shared/trace/trial_kind.hpp"

namespace s2d::console {

struct TrialRequest {
  TrialKind kind = TrialKind::stair;
  std::uint64_t seed = 1;
  std::optional<std::string> cadence;    // settle | continuous
  std::optional<double> rate_hz;         // imposed loop rate, Hz
  std::optional<double> speed_mps;       // stair climb speed, m/s
  std::optional<double> margin_deg;      // stair recovery margin, deg
  std::optional<std::string> maneuver;   // split | inplace
  std::vector<std::string> settings;     // section.key=value, in order (override files first)
  std::optional<double> max_duration_s;  // stop the trial after this long, s
};

// The start command's JSON object.
std::string start_config_json(const TrialRequest& r);
// An override file ({"section": {"key": value, ...}, ...}) as section.key=value settings, in file
// section and key order (keys within a file are distinct, so order does not matter); keys starting with '_'
// are comments and skipped. Throws ConfigError naming the file.
std::vector<std::string> settings_from_params_file(const std::string& path);

}  // namespace s2d::console
