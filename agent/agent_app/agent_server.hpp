// The agent's command side: takes trial commands and heartbeats from DDS, applies the lease and the
// e-stop latch (agent/safety/lease), runs one RealtimeTrial at a time, publishes every event and the
// ~2 Hz status. Semantics: agent/agent_app/README.md. Runs on the caller's thread (run_for / poll).
#pragma once
#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "agent/agent_app/dds_sink.hpp"
#include "agent/robot/robot_backend.hpp"
#include "agent/runtime/realtime_trial.hpp"
#include "agent/runtime/trial_config.hpp"
#include "agent/safety/lease.hpp"
#include "shared/msg/s2d_convert.hpp"

namespace s2d::agent {

struct AgentOptions {
  std::string agent_id = "s2d-agent";
  int domain = 0;
  runtime::AgentTrialDefaults trial_defaults;
  double loop_rate_target_hz = 15.0;  // for the status while idle
  safety::SafetyParams safety;
  double command_max_age_s = 5.0;  // older commands (a transient-local replay) are refused
  double status_period_s = 0.5;
};

class AgentServer {
 public:
  AgentServer(AgentOptions o, robot::RobotBackend& backend);
  ~AgentServer();
  // One pass: commands, heartbeats, events, a finished trial, the status. Waits up to wait_ms for a command.
  void poll(int wait_ms);
  bool trial_running() const { return trial_ != nullptr; }

 private:
  void on_command(const msg::TrialCommandWire& c);
  void start_trial(const msg::TrialCommandWire& c);
  void finish_trial();
  void publish(EventKind kind, const std::string& detail, std::uint64_t trial_uid,
               const std::string& console_id, std::uint64_t command_seq, double t_s = 0.0,
               const std::string& json = "");
  void reject(const msg::TrialCommandWire& c, const std::string& why);
  void publish_status();

  AgentOptions o_;
  robot::RobotBackend& backend_;
  dds::Participant pp_;
  AgentWriters writers_;
  DdsSink sink_;
  dds::Reader<s2d_msg_TrialCommand> commands_;
  dds::Reader<s2d_msg_Heartbeat> heartbeats_;
  std::map<std::string, std::uint64_t> last_seq_;  // highest command_seq handled per console
  safety::Lease lease_;
  safety::EstopLatch estop_;
  runtime::ControlInputs controls_;
  std::unique_ptr<runtime::RealtimeTrial> trial_;
  std::uint64_t trial_uid_ = 0;
  std::string trial_kind_;
  double next_status_s_ = 0.0;
  double last_rate_hz_ = 0.0, last_max_period_s_ = 0.0;
  double trial_rate_hz_ = 0.0;
  std::uint64_t commands_hostile_ = 0;
};

}  // namespace s2d::agent
