#include "console/dds/agent_status.hpp"

#include <nlohmann/json.hpp>

#include "shared/dds/topics.hpp"
#include "shared/msg/s2d_convert.hpp"

namespace s2d::console {
namespace {

template <std::size_t N>
std::string text(const char (&field)[N], const char* name) {
  return msg::bounded_string(field, N, name);
}

}  // namespace

AgentStatusInfo status_from_wire(const s2d_msg_AgentStatus& m) {  // throws msg::WireError
  AgentStatusInfo s;
  s.agent_id = text(m.agent_id, "agent_status.agent_id");
  s.version = text(m.version, "agent_status.version");
  s.robot_backend = text(m.robot_backend, "agent_status.robot_backend");
  s.lease_holder = text(m.lease_holder, "agent_status.lease_holder");
  s.stamp_ns = m.stamp_ns;
  s.trial_uid = m.trial_uid;
  s.trial_kind = text(m.trial_kind, "agent_status.trial_kind");
  s.upper_state = m.upper_state;
  s.estop_latched = m.estop_latched;
  s.loop_rate_target_hz = m.loop_rate_target_hz;
  s.loop_rate_measured_hz = m.loop_rate_measured_hz;
  s.loop_period_max_s = m.loop_period_max_s;
  s.lowstate_age_s = m.lowstate_age_s;
  s.sportstate_age_s = m.sportstate_age_s;
  s.range_age_s = m.range_age_s;
  s.camera_age_s = m.camera_age_s;
  s.hostile_samples = m.hostile_samples;
  s.telemetry_published = m.telemetry_published;
  return s;
}

std::optional<AgentStatusInfo> read_agent_status(const dds::Participant& pp,
                                                 std::chrono::milliseconds timeout) {
  dds::Reader<s2d_msg_AgentStatus> r(pp, s2d_msg_AgentStatus_desc, dds::topics::kAgentStatus,
                                     dds::topics::agent_status_qos());
  const auto until = std::chrono::steady_clock::now() + timeout;
  std::optional<AgentStatusInfo> got;
  while (!got) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    r.wait(left);
    r.take([&](const s2d_msg_AgentStatus& s, const dds_sample_info_t&) {
      try {
        got = status_from_wire(s);
      } catch (const msg::WireError&) {
      }
    });
  }
  return got;
}

std::string to_json(const AgentStatusInfo& s) {
  nlohmann::json j;
  j["agent_id"] = s.agent_id;
  j["version"] = s.version;
  j["robot_backend"] = s.robot_backend;
  j["lease_holder"] = s.lease_holder;
  j["stamp_ns"] = s.stamp_ns;
  j["trial_uid"] = s.trial_uid;
  j["trial_kind"] = s.trial_kind;
  j["upper_state"] = s.upper_state;
  j["estop_latched"] = s.estop_latched;
  j["loop_rate_target_hz"] = s.loop_rate_target_hz;
  j["loop_rate_measured_hz"] = s.loop_rate_measured_hz;
  j["loop_period_max_s"] = s.loop_period_max_s;
  j["lowstate_age_s"] = s.lowstate_age_s;
  j["sportstate_age_s"] = s.sportstate_age_s;
  j["range_age_s"] = s.range_age_s;
  j["camera_age_s"] = s.camera_age_s;
  j["hostile_samples"] = s.hostile_samples;
  j["telemetry_published"] = s.telemetry_published;
  return j.dump();
}

}  // namespace s2d::console
