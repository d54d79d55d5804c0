#include "agent/nav/stair_traversal.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "agent/nav/stair_arrival.hpp"
#include "shared/math/vec2.hpp"

namespace s2d::nav {

namespace {

SportCommand move(double vx, double vyaw = 0.0) {
  return {SportCommandKind::move, vx, 0.0, vyaw};
}
SportCommand stop() {
  return {SportCommandKind::stop_move, 0.0, 0.0, 0.0};
}

void enter(StairState& s, StairPhase next, const StairInputs& in, double t, BehaviorOutput& out,
           const std::string& why) {
  out.events.push_back(sub_transition(t, EventMachine::stair, static_cast<std::uint8_t>(s.phase),
                                      static_cast<std::uint8_t>(next),
                                      fmt::format("{} -> {}: {}", to_string(s.phase), to_string(next), why)));
  s.phase = next;
  s.phase_start_t_s = t;
  s.phase_odom_x_m = in.odom_x_m;
  s.phase_odom_y_m = in.odom_y_m;
  s.phase_yaw_rad = in.yaw_rad;
  if (next == StairPhase::SUMMIT_SHIFT) s.shift_backed_off = s.shift_recentring = false;
}

double travelled(const StairState& s, const StairInputs& in) {
  return std::hypot(in.odom_x_m - s.phase_odom_x_m, in.odom_y_m - s.phase_odom_y_m);
}

// Stuck guard: planar displacement during the last stuck_window_s of climbing time.
void stuck_update(const StairParams& p, StairState& s, const StairInputs& in, double dt, double t,
                  BehaviorOutput& out) {
  s.climbing_time_s += dt;
  s.climb_track.push_back({s.climbing_time_s, in.odom_x_m, in.odom_y_m});
  while (s.climb_track.size() > 2 && s.climb_track[1][0] <= s.climbing_time_s - p.stuck_window_s)
    s.climb_track.erase(s.climb_track.begin());
  const auto& first = s.climb_track.front();
  if (s.climbing_time_s - first[0] < p.stuck_window_s - 1e-9) return;
  const double moved = std::hypot(in.odom_x_m - first[1], in.odom_y_m - first[2]);
  const bool stuck = moved < p.stuck_displacement_m;
  if (stuck && !s.stuck) {
    ++s.stuck_events;
    out.events.push_back({t, EventKind::info,
                          fmt::format("stair stuck guard: {:.3f} m in {:.1f} s of climbing, climb velocity "
                                      "raised to {:.2f} m/s",
                                      moved, p.stuck_window_s, p.stuck_speed_mps)});
  }
  s.stuck = stuck;
}

// A timed phase ends at the iteration nearest its nominal end. The cadence's durations are whole
// numbers of periods at every tested rate (1.0 s = 15 periods at 15 Hz), so `elapsed >= duration`
// would flip between N and N + 1 iterations on microseconds of loop jitter or float rounding: a burst
// 1/15 s longer carries the robot ~2 cm further and can move the arrival by a whole cadence cycle.
bool reached(double elapsed_s, double duration_s, double period_s) {
  return elapsed_s >= duration_s - 0.5 * period_s;
}

void up_step(const StairParams& p, StairState& s, const StairInputs& in, double t, double dt,
             BehaviorOutput& out) {
  bool settled = true;
  double v = s.stuck ? p.stuck_speed_mps : p.climb_speed_mps;
  if (p.cadence == Cadence::settle) {
    const double since = t - s.cadence_start_t_s;
    if (s.in_burst && reached(since, p.burst_s, dt)) {
      s.in_burst = false;
      s.cadence_start_t_s = t;
    } else if (!s.in_burst && reached(since, p.stop_s, dt)) {
      s.in_burst = true;
      s.cadence_start_t_s = t;
    }
    settled = !s.in_burst && reached(t - s.cadence_start_t_s, p.settle_delay_s, dt);
    if (!s.in_burst) v = 0.0;
  }
  if (v > 0.0) stuck_update(p, s, in, dt, t, out);
  out.command = v > 0.0 ? move(v) : stop();

  // The rule reads a low-pass of the pitch updated once per iteration (the paper's "settled
  // signal"): its lag is a number of loop periods, so it grows as the loop slows.
  const double w = s.have_filtered ? p.pitch_filter_weight : 1.0;
  s.filtered_pitch_deg = w * in.pitch_deg + (1.0 - w) * s.filtered_pitch_deg;
  s.have_filtered = true;
  ArrivalReason fired = arrival_update(p, s, s.filtered_pitch_deg, in.foot_force, t, settled);
  if (fired == ArrivalReason::none && t - s.up_start_t_s >= p.watchdog_s) {
    fired = ArrivalReason::watchdog;
    out.events.push_back(
        {t, EventKind::watchdog, fmt::format("no arrival after {:.1f} s: forcing SUMMIT_STOP", p.watchdog_s)});
  }
  if (fired != ArrivalReason::none) {
    s.arrival = fired;
    s.arrival_t_s = t;
    s.peak_events_at_arrival = s.peak_events;
    out.events.push_back(
        {t, EventKind::arrival,
         fmt::format("rule {}: min pitch {:.2f} deg, pitch {:.2f} deg, margin {:.2f} deg, "
                     "peak events {}",
                     to_string(fired), s.min_pitch_deg, s.filtered_pitch_deg, s.margin_deg, s.peak_events)});
    out.command = stop();
    enter(s, StairPhase::SUMMIT_STOP, in, t, out, fmt::format("arrival ({})", to_string(fired)));
  }
}

}  // namespace

StairInputs stair_inputs(const NavInputs& in) {
  const RobotSensors& r = *in.sensors;
  return {in.t_s, in.dt_s, imu_pitch_deg(in), imu_yaw_rad(in), r.foot_force, r.odom_position_m[0],
          r.odom_position_m[1]};
}

std::vector<TrialEvent> on_enter(const StairParams&, StairState& s, const StairInputs& in) {
  s = StairState{};
  s.phase = StairPhase::UP;
  s.phase_start_t_s = s.up_start_t_s = s.cadence_start_t_s = in.t_s;
  s.in_burst = true;
  s.phase_odom_x_m = in.odom_x_m;
  s.phase_odom_y_m = in.odom_y_m;
  s.phase_yaw_rad = in.yaw_rad;
  return {};
}

BehaviorOutput step(const StairParams& p, StairState& s, const StairInputs& in) {
  BehaviorOutput out;
  const double t = in.t_s;
  const double dt = std::max(0.0, in.dt_s);
  const double in_phase = t - s.phase_start_t_s;
  switch (s.phase) {
    case StairPhase::UP:
      up_step(p, s, in, t, dt, out);
      break;
    case StairPhase::SUMMIT_STOP:
      out.command = stop();
      if (reached(in_phase, p.summit_stop_s, dt)) {
        if (p.summit_back_m > 0.0)
          enter(s, StairPhase::SUMMIT_BACK, in, t, out, "hold done, re-centring back");
        else
          enter(s, StairPhase::SUMMIT_SHIFT, in, t, out, "hold done");
      }
      break;
    case StairPhase::SUMMIT_BACK:
      out.command = move(-p.summit_shift_speed_mps);
      if (travelled(s, in) >= p.summit_back_m) enter(s, StairPhase::SUMMIT_STOP2, in, t, out, "retreat done");
      break;
    case StairPhase::SUMMIT_STOP2:
      out.command = stop();
      if (reached(in_phase, p.summit_stop_s, dt)) enter(s, StairPhase::SUMMIT_SHIFT, in, t, out, "hold done");
      break;
    case StairPhase::SUMMIT_SHIFT:
      // Towards level, at most summit_shift_max_m: nose-up (negative pitch), the rear feet are still
      // below the top, so walk them up; nose-down, the front feet are past the far edge, so back off,
      // and once level back summit_recentre_m more: level again, the front feet stand at the edge.
      if (s.shift_recentring) {
        if (std::hypot(in.odom_x_m - s.recentre_odom_x_m, in.odom_y_m - s.recentre_odom_y_m) >= p.summit_recentre_m ||
            travelled(s, in) >= p.summit_shift_max_m) {
          out.command = stop();
          enter(s, StairPhase::SUMMIT_TURN, in, t, out, "re-centred after backing off the far edge");
        } else {
          out.command = move(-p.summit_shift_speed_mps);
        }
      } else if (std::abs(in.pitch_deg) < p.summit_shift_level_deg) {
        if (s.shift_backed_off && p.summit_recentre_m > 0.0) {
          s.shift_recentring = true;
          s.recentre_odom_x_m = in.odom_x_m;
          s.recentre_odom_y_m = in.odom_y_m;
          out.command = move(-p.summit_shift_speed_mps);
        } else {
          out.command = stop();
          enter(s, StairPhase::SUMMIT_TURN, in, t, out, fmt::format("level ({:.1f} deg)", in.pitch_deg));
        }
      } else if (travelled(s, in) >= p.summit_shift_max_m) {
        out.command = stop();
        enter(s, StairPhase::SUMMIT_TURN, in, t, out, "shift limit reached");
      } else {
        if (in.pitch_deg > 0.0) s.shift_backed_off = true;
        out.command = move(in.pitch_deg < 0.0 ? p.summit_shift_speed_mps : -p.summit_shift_speed_mps);
      }
      break;
    case StairPhase::SUMMIT_TURN: {
      const double turned = in.yaw_rad - s.phase_yaw_rad;
      const double goal = deg_to_rad(p.summit_turn_deg);
      if (std::abs(turned) >= std::abs(goal) - 0.02) {
        out.command = stop();
        enter(s, StairPhase::DOWN, in, t, out,
              fmt::format("turned {:.1f} deg", rad_to_deg(turned)));
        s.down_max_pitch_deg = 0.0;
        s.down_level_since_t_s = -1.0;
      } else {
        out.command = move(p.yaw_forward_mps, goal > 0 ? p.summit_turn_rate_rps : -p.summit_turn_rate_rps);
      }
      break;
    }
    case StairPhase::DOWN: {
      s.down_max_pitch_deg = std::max(s.down_max_pitch_deg, in.pitch_deg);
      const bool level = std::abs(in.pitch_deg) < p.down_level_deg;
      if (s.down_max_pitch_deg > p.down_nose_down_deg && level) {
        if (s.down_level_since_t_s < 0) s.down_level_since_t_s = t;
      } else {
        s.down_level_since_t_s = -1.0;
      }
      if (s.down_level_since_t_s >= 0 && t - s.down_level_since_t_s >= p.down_level_s) {
        out.command = stop();
        enter(s, StairPhase::EXIT, in, t, out, "descended: level again after the nose-down excursion");
      } else if (travelled(s, in) >= p.down_max_m) {
        out.command = stop();
        enter(s, StairPhase::EXIT, in, t, out, "descent distance limit reached");
      } else {
        out.command = move(p.down_speed_mps);
      }
      break;
    }
    case StairPhase::EXIT:
      out.command = stop();
      out.status = Status::succeeded;
      out.reason = EventReason::route_next;
      break;
  }
  return out;
}

}  // namespace s2d::nav
