#include "agent/safety/supervisor.hpp"

#include <fmt/format.h>

#include "agent/safety/command_limits.hpp"

namespace s2d::safety {
namespace {

bool same(const SportCommand& a, const SportCommand& b) {
  return a.kind == b.kind && a.vx_mps == b.vx_mps && a.vy_mps == b.vy_mps && a.vyaw_rps == b.vyaw_rps;
}

using Abort = AbortDecision;

}  // namespace

std::optional<AbortDecision> abort_check(const SafetyParams& p, const SupervisorInputs& in) {
  if (in.estop_latched) return Abort{EventReason::estop, "e-stop"};
  if (in.stop_requested) return Abort{EventReason::stopped, fmt::format("stopped by console {}", in.stop_by)};
  const double hb_age = in.now_s - in.heartbeat_rx_s;
  if (in.heartbeat_rx_s < 0 || hb_age > p.heartbeat_timeout_s)
    return Abort{EventReason::heartbeat_lost, fmt::format("heartbeat lost: the commanding console was silent for {:.1f} ms (limit {:.0f} ms)",
                       hb_age * 1e3, p.heartbeat_timeout_s * 1e3)};
  const double ls_age = in.now_s - in.lowstate_rx_s;
  if (in.lowstate_rx_s < 0 || ls_age > p.lowstate_stale_s)
    return Abort{EventReason::stale_sensor, fmt::format("stale sensor stream: no rt/lowstate for {:.1f} ms (limit {:.0f} ms)", ls_age * 1e3,
                       p.lowstate_stale_s * 1e3)};
  return std::nullopt;
}

namespace {

void mark_sent(SupervisorState& s, SupervisorOutput& out, const SportCommand& c, double now_s) {
  out.send = c;
  s.last_sent = c;
  s.last_sent_t_s = now_s;
  s.sent_any = true;
  ++s.commands_sent;
}

}  // namespace

SupervisorOutput supervise(const SafetyParams& p, SupervisorState& s, const SupervisorInputs& in) {
  SupervisorOutput out;
  if (!s.holding) {
    if (auto why = abort_check(p, in)) {
      s.holding = true;
      s.abort_reason = why->text;
      out.abort = why->text;
      out.abort_cause = why->cause;
    }
  }
  if (s.holding) {
    const SportCommand stop{};
    s.in_force = stop;
    const bool due = !s.sent_any || s.last_sent.kind != SportCommandKind::stop_move ||
                     in.now_s - s.last_sent_t_s >= p.hold_resend_period_s;
    if (due) mark_sent(s, out, stop, in.now_s);
    return out;
  }

  const CheckedCommand checked = check_command(in.desired);
  if (checked.rejected) ++s.commands_rejected;
  if (checked.clamped) ++s.commands_clamped;
  if (checked.rejected || checked.clamped) out.note = checked.reason;
  const SportCommand& c = checked.command;
  s.in_force = c;

  const double since = in.now_s - s.last_sent_t_s;
  bool due;
  if (!s.sent_any || c.kind != s.last_sent.kind)
    due = true;
  else if (c.kind == SportCommandKind::move)
    due = same(c, s.last_sent) ? since >= p.move_resend_period_s : since >= p.min_send_interval_s;
  else if (c.kind == SportCommandKind::stop_move)
    due = since >= p.hold_resend_period_s;
  else
    due = false;  // StandUp, BalanceStand, Damp: once per change
  if (due) mark_sent(s, out, c, in.now_s);
  return out;
}

}  // namespace s2d::safety
