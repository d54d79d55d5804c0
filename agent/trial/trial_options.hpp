// A trial as a user asks for it (s2d run, campaigns, the console): kind, seed and the parameter
// layers. Converted to validated parameters and a lockstep run in one place.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "agent/trial/lockstep.hpp"
#include "agent/nav/nav_params.hpp"
#include "shared/trace/trial_kind.hpp"

namespace s2d::trial {

struct TrialOptions {
  TrialKind kind = TrialKind::stair;           // also the course name
  std::uint64_t seed = 1;
  std::optional<std::string> cadence;          // settle | continuous  -> stair.cadence
  std::optional<double> rate_hz;               // -> loop.rate_hz
  std::optional<double> speed_mps;             // -> stair.climb_speed_mps (the v of the dose v/f)
  std::optional<double> margin_deg;            // -> stair.recovery_margin_deg
  std::optional<std::string> maneuver;         // split | inplace -> corridor.maneuver
  std::vector<std::string> param_files;        // override files, in order
  std::vector<std::string> settings;           // section.key=value, applied last
  std::string base_params_file = nav::default_params_file();
  std::string course_file;                     // default: the shipped course
  std::string robot_file;                      // default: the shipped robot
};

// Every value validated; errors name the option or file.
nav::NavParams resolve_params(const TrialOptions& o);
// The trial's full configuration as a JSON object (recorded with the trial).
std::string options_json(const TrialOptions& o);
// The kind named (ConfigError listing the kinds otherwise).
TrialKind trial_kind(const std::string& name);
double default_max_duration_s(TrialKind kind);
bool kind_uses_camera(TrialKind kind);
// The kinds' names (as the CLI, the store, DDS and JSON spell them), from the one name table.
const std::vector<std::string>& trial_kinds();

}  // namespace s2d::trial
