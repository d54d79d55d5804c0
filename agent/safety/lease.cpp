#include "agent/safety/lease.hpp"

#include <fmt/format.h>

namespace s2d::safety {

std::optional<std::string> admit_start(const SafetyParams& p, const Lease& lease, const EstopLatch& estop,
                                       const StartContext& c) {
  if (c.console_id.empty()) return std::string("start without a console_id");
  if (estop.latched) return fmt::format("e-stop latched by console {}: send clear first", estop.by);
  if (!lease.holder.empty() && lease.holder != c.console_id)
    return fmt::format("lease held by console {}: one commanding console at a time", lease.holder);
  if (c.trial_running) return fmt::format("trial {} is already running", c.running_trial_uid);
  if (c.lowstate_rx_s < 0) return std::string("robot not ready: no rt/lowstate received yet");
  const double age = c.now_s - c.lowstate_rx_s;
  if (age > p.lowstate_stale_s)
    return fmt::format("robot not ready: no rt/lowstate for {:.0f} ms (limit {:.0f} ms)", age * 1e3,
                       p.lowstate_stale_s * 1e3);
  return std::nullopt;
}

std::optional<std::string> admit_stop(const Lease& lease, const std::string& console_id) {
  if (lease.holder.empty()) return std::string("no trial is running");
  if (lease.holder != console_id)
    return fmt::format("lease held by console {}: only it may stop the trial", lease.holder);
  return std::nullopt;
}

void take_lease(Lease& lease, const std::string& console_id, std::uint64_t start_seq, double now_s) {
  lease.holder = console_id;
  lease.start_seq = start_seq;
  lease.heartbeat_rx_s = now_s;  // the start itself is the first sign of life
}

void release_lease(Lease& lease) {
  lease = Lease{};
}

void note_alive(Lease& lease, const std::string& console_id, double now_s) {
  if (!lease.holder.empty() && console_id == lease.holder && now_s > lease.heartbeat_rx_s)
    lease.heartbeat_rx_s = now_s;
}

bool heartbeat_lost(const SafetyParams& p, const Lease& lease, double now_s) {
  return !lease.holder.empty() && now_s - lease.heartbeat_rx_s > p.heartbeat_timeout_s;
}

void latch_estop(EstopLatch& e, const std::string& console_id, double now_s) {
  if (e.latched) return;  // the first latch is the one reported
  e.latched = true;
  e.by = console_id;
  e.since_s = now_s;
}

bool clear_estop(EstopLatch& e) {
  if (!e.latched) return false;
  e = EstopLatch{};
  return true;
}

}  // namespace s2d::safety
