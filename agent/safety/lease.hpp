// One commanding console at a time. The console whose `start` is accepted holds the lease until its
// trial ends or its heartbeat is lost; any other console's start or stop is rejected with the reason.
// The e-stop is separate: any console may latch it, any console may clear it. Pure.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "agent/safety/safety_params.hpp"

namespace s2d::safety {

struct Lease {
  std::string holder;            // console_id holding it, "" when free
  std::uint64_t start_seq = 0;   // command_seq of the start that took it
  double heartbeat_rx_s = -1.0;  // when the holder was last heard (agent steady clock, s)
};

struct EstopLatch {
  bool latched = false;
  std::string by;         // console that latched it
  double since_s = -1.0;  // when (agent steady clock, s)
};

// What the agent knows when a start arrives.
struct StartContext {
  std::string console_id;
  bool trial_running = false;
  std::uint64_t running_trial_uid = 0;
  double now_s = 0.0;
  double lowstate_rx_s = -1.0;  // last accepted rt/lowstate (-1 never)
};

// The reason the start must be rejected, or nothing if it may run.
std::optional<std::string> admit_start(const SafetyParams& p, const Lease& lease, const EstopLatch& estop,
                                       const StartContext& c);
// The reason a stop from `console_id` must be rejected, or nothing.
std::optional<std::string> admit_stop(const Lease& lease, const std::string& console_id);

void take_lease(Lease& lease, const std::string& console_id, std::uint64_t start_seq, double now_s);
void release_lease(Lease& lease);
// Any sample (heartbeat or command) from the holder refreshes it; others are ignored.
void note_alive(Lease& lease, const std::string& console_id, double now_s);
// The holder has been silent for longer than the heartbeat timeout.
bool heartbeat_lost(const SafetyParams& p, const Lease& lease, double now_s);

void latch_estop(EstopLatch& e, const std::string& console_id, double now_s);
// False (nothing changed) if the latch was not set.
bool clear_estop(EstopLatch& e);

}  // namespace s2d::safety
