// s2d-sim's command line as validated values: which world, which DDS domain, how fast, and the
// fault schedule (drop / freeze a topic, NaN ranges) the agent's safety tests inject.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "shared/trace/trial_kind.hpp"

namespace s2d::sim_dds {

// A bad command-line value: main prints the one-line message and exits 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The streams s2d-sim publishes (names as on the command line; "rt/..." accepted too).
enum class SimTopic : std::uint8_t { lowstate, sportmodestate, range_info, truth };
const char* to_string(SimTopic t);  // "lowstate" | "sportmodestate" | "range_info" | "truth"

struct DropFault {
  SimTopic topic;
  double start_s;     // simulated time the topic goes silent
  double duration_s;  // how long it stays silent
};

struct FreezeFault {
  SimTopic topic;
  double start_s;  // from then on the last sample before it is re-published unchanged
};

struct SimDdsOptions {
  TrialKind course = TrialKind::stair;
  std::string course_file;       // default: the shipped assets/course.json
  std::string robot_file;        // default: the shipped assets/robot.json
  std::uint64_t seed = 1;
  int domain = 1;              // as unitree_mujoco: never the real robot's 0 by default
  double time_scale = 1.0;     // simulated seconds per wall second
  double duration_s = -1.0;    // simulated seconds until exit; < 0 = until SIGINT/SIGTERM
  double sportstate_hz = 0.0;  // rt/sportmodestate rate; 0 = the robot file's odometry rate
  std::vector<DropFault> drops;
  std::vector<FreezeFault> freezes;
  double nan_ranges_start_s = -1.0;  // from then on range_info carries NaN; < 0 = never
};

// Parses "TOPIC:START_MS:DURATION_MS" / "TOPIC:START_MS"; throws UsageError naming the flag and value.
DropFault parse_drop(const std::string& value);
FreezeFault parse_freeze(const std::string& value);
SimTopic parse_topic(const std::string& flag, const std::string& name);

// Parses and validates the whole command line (files exist, ranges). Throws UsageError; for --help it
// prints the help and throws HelpRequested.
struct HelpRequested {};
SimDdsOptions parse_sim_dds_options(int argc, char** argv);

}  // namespace s2d::sim_dds
