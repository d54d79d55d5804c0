// The `start` command's config_json -> a validated trial request (the same options as `s2d run`).
// Schema: agent/agent_app/README.md. Every error names the key and the value (ConfigError).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agent/trial/trial_options.hpp"
#include "agent/nav/nav_params.hpp"
#include "shared/course/course.hpp"

namespace s2d::runtime {

// What the agent's own command line contributes to every trial.
struct AgentTrialDefaults {
  std::vector<std::string> param_files;  // --params, in order
  std::optional<double> loop_rate_hz;    // --loop-rate-hz (a trial's rate_hz overrides it)
  std::string course_file;               // default: the shipped course
  std::string robot_file;                // default: the shipped robot
};

struct TrialRequest {
  trial::TrialOptions options;
  double max_duration_s = 0.0;  // the trial is ended ("timeout") after this
  nav::NavParams params;        // resolved and validated
  Course course;                // the trial kind's course (its route is the task chain)
};

// Throws ConfigError naming the key ("config_json: rate_hz: value 0 is outside ...").
TrialRequest parse_trial_request(const std::string& config_json, const AgentTrialDefaults& d);
// The accepted configuration as published in the `started` event.
std::string accepted_config_json(const TrialRequest& r, std::uint64_t trial_uid, const std::string& backend);

}  // namespace s2d::runtime
