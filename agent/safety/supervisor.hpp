// The per-iteration safety supervisor of a running trial: a function of (state, inputs, now) with no
// threads, sleeps or I/O. It decides what actually goes to the robot this iteration and whether the
// trial must end:
//   e-stop latched / stop requested / the lease holder's heartbeat lost / no rt/lowstate for 100 ms
//   -> StopMove now (repeated while holding) and the trial aborted with that reason;
//   otherwise the coordinator's command, checked (NaN/inf -> StopMove, values clamped to the API),
//   with an unchanged Move re-sent at least every move_resend_period_s and a changed one rate-limited.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "agent/safety/safety_params.hpp"
#include "shared/robot/robot_io.hpp"
#include "shared/trace/events.hpp"

namespace s2d::safety {

struct SupervisorState {
  bool holding = false;         // the trial was aborted: only StopMove goes out
  std::string abort_reason;     // why, once holding
  bool sent_any = false;        // a command has gone out
  SportCommand last_sent;       // the last command sent
  double last_sent_t_s = -1e9;  // when (agent steady clock, s)
  SportCommand in_force;        // the checked command the robot is following (telemetry)
  std::uint64_t commands_sent = 0;
  std::uint64_t commands_rejected = 0;  // non-finite values
  std::uint64_t commands_clamped = 0;   // outside the API limits
};

struct SupervisorInputs {
  double now_s = 0.0;            // agent steady clock, s
  double lowstate_rx_s = -1.0;   // last accepted rt/lowstate (-1 never)
  double heartbeat_rx_s = -1.0;  // the lease holder last heard
  bool estop_latched = false;
  bool stop_requested = false;  // by the lease holder
  std::string stop_by;          // who asked (for the reason)
  SportCommand desired;         // the coordinator's command this iteration
};

struct SupervisorOutput {
  std::optional<SportCommand> send;  // goes to the robot now
  std::optional<std::string> abort;  // set on the iteration the trial must end, with the reason
  EventReason abort_cause = EventReason::none;  // and its kind (estop | stopped | heartbeat_lost | stale_sensor)
  std::optional<std::string> note;   // a command clamped or rejected, to report
};

SupervisorOutput supervise(const SafetyParams& p, SupervisorState& s, const SupervisorInputs& in);

// Why the trial must end now, if it must: e-stop, stop, lost heartbeat, stale rt/lowstate (in that order).
// supervise() applies it each iteration; the runtime's safety watch (agent/runtime/safety_watch) applies
// the same rule at the robot stream's pace, so a slow imposed loop rate does not delay the stop.
struct AbortDecision {
  EventReason cause = EventReason::none;
  std::string text;
};
std::optional<AbortDecision> abort_check(const SafetyParams& p, const SupervisorInputs& in);

}  // namespace s2d::safety
