#include "shared/trace/trace.hpp"

#include <stdexcept>

namespace s2d {

const char* failure_mode_text(EventReason r) {
  switch (r) {
    case EventReason::line_lost: return "line lost";
    case EventReason::line_never_seen: return "line never seen";
    case EventReason::corridor_timeout: return "corridor maneuver timed out";
    case EventReason::late_reacquisition: return "late line reacquisition";
    case EventReason::fall: return "fall";
    case EventReason::timeout: return "timeout";
    case EventReason::line_end_short: return "line lost before the track's end";
    case EventReason::estop: return "estop";
    case EventReason::stopped: return "stopped";
    case EventReason::heartbeat_lost: return "heartbeat_lost";
    case EventReason::stale_sensor: return "stale_sensor";
    case EventReason::supervisor_abort: return "aborted";
    default: return "";
  }
}

TrialEvent upper_transition(double t_s, UpperState from, UpperState to, EventReason reason, std::string detail) {
  TrialEvent e;
  e.t_s = t_s;
  e.kind = EventKind::transition;
  e.detail = std::move(detail);
  e.machine = EventMachine::upper;
  e.from_state = static_cast<std::uint8_t>(from);
  e.to_state = static_cast<std::uint8_t>(to);
  e.reason = reason;
  return e;
}

TrialEvent sub_transition(double t_s, EventMachine machine, std::uint8_t from, std::uint8_t to, std::string detail) {
  TrialEvent e;
  e.t_s = t_s;
  e.kind = EventKind::sub_transition;
  e.detail = std::move(detail);
  e.machine = machine;
  e.from_state = from;
  e.to_state = to;
  return e;
}

TrialEvent event_from_text(double t_s, std::string_view kind, std::string detail) {
  const auto k = parse_event_kind(kind);
  if (!k) throw std::invalid_argument("'" + std::string(kind) + "' is not an event kind");
  TrialEvent e;
  e.t_s = t_s;
  e.kind = *k;
  if (e.kind == EventKind::transition) {
    const std::string_view d = detail;
    const auto arrow = d.find(" -> ");
    if (arrow != std::string_view::npos) {
      const auto from = parse_upper_state(d.substr(0, arrow));
      const std::string_view rest = d.substr(arrow + 4);
      const auto to = parse_upper_state(rest.substr(0, rest.find(':')));
      if (from && to) {
        e.machine = EventMachine::upper;
        e.from_state = static_cast<std::uint8_t>(*from);
        e.to_state = static_cast<std::uint8_t>(*to);
      }
    }
  }
  e.detail = std::move(detail);
  return e;
}

}  // namespace s2d
