// The console's side of the trial link: holds the agent's lease by sending
// heartbeats (~10 Hz) on rt/s2d/heartbeat under its console_id, sends trial commands (start, stop,
// estop, clear) on rt/s2d/trial/command and collects the agent's events and status, so a caller can
// wait for the event answering a command or ending a trial. One thread does the heartbeat and the
// reading. The command/event semantics are the agent's (agent/agent_app/README.md).
#pragma once
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "console/dds/agent_status.hpp"

namespace s2d::dds {
class Participant;
}

namespace s2d::console {

// A trial event as the agent sent it.
struct AgentEvent {
  std::uint64_t trial_uid = 0;    // 0: about no trial
  std::string console_id;         // the console whose command it answers ("" if none)
  std::uint64_t command_seq = 0;  // that command's seq (0 if none)
  std::int64_t stamp_ns = 0;      // agent wall clock
  double t_s = 0.0;               // trial time
  std::string kind;               // accepted | rejected | started | ... | finished | aborted
  std::string detail;             // the reason, human-readable
  std::string json;               // started: the configuration; finished/aborted: the summary
};

// An agent seen on the domain: its newest status and how long ago it came.
struct AgentSeen {
  AgentStatusInfo status;
  double age_s = 0;  // since its newest status arrived, s
};

class TrialClient {
 public:
  // console_id: who this console is to the agent (the lease is held by it), 1..63 characters.
  TrialClient(const dds::Participant& pp, std::string console_id);
  ~TrialClient();
  TrialClient(const TrialClient&) = delete;
  TrialClient& operator=(const TrialClient&) = delete;

  const std::string& console_id() const;

  // Sends a command (kind: start | stop | estop | clear) and returns its command_seq.
  std::uint64_t send(const std::string& kind, const std::string& config_json = "");

  // Waits until the agent's command reader has matched ours; false on timeout.
  bool wait_for_agent(std::chrono::milliseconds timeout);
  // The first event answering command `seq` (this console, that seq) whose kind is one of `kinds`
  // (any kind if empty); nullopt on timeout.
  std::optional<AgentEvent> wait_answer(std::uint64_t seq, const std::vector<std::string>& kinds,
                                        std::chrono::milliseconds timeout);
  // The trial's finished or aborted event; nullopt on timeout.
  std::optional<AgentEvent> wait_trial_end(std::uint64_t trial_uid, std::chrono::milliseconds timeout);
  // The latest agent status received within the timeout (a transient-local sample arrives at once).
  std::optional<AgentStatusInfo> wait_status(std::chrono::milliseconds timeout);
  // The newest status, if any has arrived.
  std::optional<AgentStatusInfo> latest_status() const;

  // Seconds since the last status or event arrived from any agent (infinity if none yet).
  double seconds_since_agent_heard() const;

  std::vector<AgentEvent> events() const;  // every event received, in order
  // The events from index `first` of events() on (what a frame loop has not seen yet).
  std::vector<AgentEvent> events_from(std::size_t first) const;
  // Every agent whose status has arrived, by agent_id.
  std::vector<AgentSeen> agents() const;
  std::uint64_t heartbeats_sent() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace s2d::console
