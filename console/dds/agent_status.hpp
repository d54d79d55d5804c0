// The agent's status (rt/s2d/agent/status, reliable + transient-local, depth 1, ~2 Hz) as a plain
// record, read once by `s2d status` and continuously by the trial client.
#pragma once
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "s2d.h"

namespace s2d::dds {
class Participant;
}

namespace s2d::console {

// The agent's status (rt/s2d/agent/status), one field a line as the wire has them.
struct AgentStatusInfo {
  std::string agent_id;
  std::string version;
  std::string robot_backend;  // go2 | sim
  std::string lease_holder;   // console_id holding the lease, "" if none
  std::int64_t stamp_ns = 0;
  std::uint64_t trial_uid = 0;  // running trial, 0 if idle
  std::string trial_kind;
  int upper_state = 0;
  bool estop_latched = false;
  double loop_rate_target_hz = 0;
  double loop_rate_measured_hz = 0;
  double loop_period_max_s = 0;
  double lowstate_age_s = -1;  // -1: never received
  double sportstate_age_s = -1;
  double range_age_s = -1;
  double camera_age_s = -1;
  std::uint32_t hostile_samples = 0;
  std::uint32_t telemetry_published = 0;
};

// Throws msg::WireError if a string field has no terminating NUL.
AgentStatusInfo status_from_wire(const s2d_msg_AgentStatus& m);
// Waits up to `timeout` for the agent's status on the participant's domain; nullopt if none arrived
// (no agent running, or a different domain or network).
std::optional<AgentStatusInfo> read_agent_status(const dds::Participant& pp,
                                                 std::chrono::milliseconds timeout);
// One JSON object, the field names as keys.
std::string to_json(const AgentStatusInfo& s);

}  // namespace s2d::console
