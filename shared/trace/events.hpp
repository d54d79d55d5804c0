// What a trial event is, in types: its kind, whose states a transition moves between, and why.
// Code reads these fields; the detail text is for people. The store, DDS and CSV keep the kinds'
// names (event_kind_names), converted at those edges with to_string / parse_event_kind.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "shared/core/name_table.hpp"

namespace s2d {

enum class EventKind : std::uint8_t {
  transition,      // upper-state transition (machine = upper)
  sub_transition,  // a sub-controller's phase change (machine = that sub-controller)
  watchdog,        // the stair watchdog forced the summit
  arrival,         // the stair machine's arrival rule fired
  lost_line,       // a line dropout began
  line_recovered,  // a dropout ended (value = recovery latency, s)
  corner_stop,     // the corridor maneuver stopped at the corner
  stumble,         // simulator: a foot stepped down an edge
  contact_begin,   // simulator: footprint touching a wall or the obstacle
  contact_end,
  fall,            // simulator: the robot tipped or fell
  trial_end,       // the trial runner ended the trial early (reason = fall | timeout)
  finished,        // the trial is over (agent: with its summary)
  aborted,         // the trial was aborted or judged failed after the fact
  info,            // anything else worth a line in the log
  // The agent's command answers, on DDS only.
  accepted,
  rejected,
  started,
  estop,
  cleared,
};
inline constexpr NameTable<EventKind, 20> kEventKindNames{
    {"transition", "sub_transition", "watchdog", "arrival", "lost_line", "line_recovered", "corner_stop",
     "stumble", "contact_begin", "contact_end", "fall", "trial_end", "finished", "aborted", "info", "accepted",
     "rejected", "started", "estop", "cleared"}};
inline const char* to_string(EventKind k) { return kEventKindNames.name(k); }
inline std::optional<EventKind> parse_event_kind(std::string_view s) { return kEventKindNames.parse(s); }

// Whose states an event's from_state / to_state are.
enum class EventMachine : std::uint8_t { none, upper, line_follow, avoidance, reacquire, corridor, stair };
inline constexpr NameTable<EventMachine, 7> kEventMachineNames{
    {"none", "upper", "line_follow", "avoidance", "reacquire", "corridor", "stair"}};
inline const char* to_string(EventMachine m) { return kEventMachineNames.name(m); }

// Why a transition happened or a trial failed.
enum class EventReason : std::uint8_t {
  none,
  // upper transitions
  stair_encounter,     // front range below the stair trigger
  corridor_signature,  // both lateral ranges below the corridor threshold
  obstacle_ahead,      // front range below the obstacle trigger
  open_space,          // decided at a standstill: arc around the obstacle
  front_recovered,     // the avoidance arc is done
  corridor_complete,   // the corridor maneuver is done
  route_next,          // an encounter done, the route goes on
  route_complete,      // the route is done
  // failures (failure_mode_text gives the trial's failure_mode)
  line_lost,
  line_never_seen,
  corridor_timeout,
  late_reacquisition,
  fall,
  timeout,
  line_end_short,  // the route ended before the tape's end
  estop,
  stopped,
  heartbeat_lost,
  stale_sensor,
  supervisor_abort,
};
inline constexpr NameTable<EventReason, 21> kEventReasonNames{
    {"none", "stair_encounter", "corridor_signature", "obstacle_ahead", "open_space", "front_recovered",
     "corridor_complete", "route_next", "route_complete", "line_lost", "line_never_seen", "corridor_timeout",
     "late_reacquisition", "fall", "timeout", "line_end_short", "estop", "stopped", "heartbeat_lost",
     "stale_sensor", "supervisor_abort"}};
inline const char* to_string(EventReason r) { return kEventReasonNames.name(r); }
inline std::optional<EventReason> parse_event_reason(std::string_view s) { return kEventReasonNames.parse(s); }

// The trial summary's failure_mode for a failure reason ("" for a reason that is not a failure).
const char* failure_mode_text(EventReason r);

}  // namespace s2d
