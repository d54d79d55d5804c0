// The Go2 sport service as the agent sees it: requests act after the command latency, Move is
// clamped to the API limits and held for 1 s, and very slow walking with a yaw command switches to
// the turn-in-place gait (which the paper suppresses with vx = 0.02 m/s, Section 4.3).
#include <algorithm>
#include <cmath>

#include "agent/sim/sim.hpp"

namespace s2d::sim {
namespace {

void act_on(SimState& s, const SportCommand& c) {
  ++s.commands_received;
  if (s.mode == SportMode::fallen) return;
  switch (c.kind) {
    case SportCommandKind::move: {
      if (s.mode != SportMode::balance_stand && s.mode != SportMode::locomotion) return;  // not standing
      if (!std::isfinite(c.vx_mps) || !std::isfinite(c.vy_mps) || !std::isfinite(c.vyaw_rps)) return;
      s.target_vx_mps = std::clamp(c.vx_mps, SportLimits::vx_min_mps, SportLimits::vx_max_mps);
      s.target_vy_mps = std::clamp(c.vy_mps, -SportLimits::vy_max_mps, SportLimits::vy_max_mps);
      s.target_vyaw_rps = std::clamp(c.vyaw_rps, -SportLimits::vyaw_max_rps, SportLimits::vyaw_max_rps);
      s.last_move_t_s = s.t_s;
      s.mode = SportMode::locomotion;
      return;
    }
    case SportCommandKind::stop_move:
      s.target_vx_mps = s.target_vy_mps = s.target_vyaw_rps = 0.0;
      if (s.mode == SportMode::locomotion) s.mode = SportMode::balance_stand;
      return;
    case SportCommandKind::stand_up:
      s.target_vx_mps = s.target_vy_mps = s.target_vyaw_rps = 0.0;
      s.mode = SportMode::locked_stand;
      return;
    case SportCommandKind::balance_stand:
      if (s.mode == SportMode::damping) return;  // must stand up first
      s.mode = SportMode::balance_stand;
      return;
    case SportCommandKind::damp:
      s.target_vx_mps = s.target_vy_mps = s.target_vyaw_rps = 0.0;
      s.mode = SportMode::damping;
      return;
  }
}

}  // namespace

void sport_update(const SimModel& m, SimState& s, double /*dt_s*/) {
  while (!s.in_flight.empty() && s.in_flight.front().deliver_t_s <= s.t_s + 1e-12) {
    act_on(s, s.in_flight.front().command);
    s.in_flight.pop_front();
  }
  const SportModel& sp = m.robot.sport;
  if (s.mode == SportMode::locomotion && s.t_s - s.last_move_t_s > sp.command_hold_s) {
    s.target_vx_mps = s.target_vy_mps = s.target_vyaw_rps = 0.0;
    s.mode = SportMode::balance_stand;
  }
  const bool want_inplace = s.mode == SportMode::locomotion && std::abs(s.target_vx_mps) < sp.gait_switch_speed_mps &&
                            std::abs(s.target_vy_mps) < sp.gait_switch_speed_mps &&
                            std::abs(s.target_vyaw_rps) > 0.05;
  if (want_inplace != s.inplace_gait) {
    s.inplace_gait = want_inplace;
    s.gait_pause_until_s = s.t_s + sp.gait_switch_pause_s;
  }
}

}  // namespace s2d::sim
