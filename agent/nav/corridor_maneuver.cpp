#include "agent/nav/corridor_maneuver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace s2d::nav {

const char* to_string(CorridorPhase p) {
  switch (p) {
    case CorridorPhase::APPROACH: return "APPROACH";
    case CorridorPhase::YAW1: return "YAW1";
    case CorridorPhase::PUSH: return "PUSH";
    case CorridorPhase::YAW2: return "YAW2";
    case CorridorPhase::INPLACE_YAW: return "INPLACE_YAW";
    case CorridorPhase::EXIT_WALK: return "EXIT_WALK";
    case CorridorPhase::DONE: return "DONE";
    case CorridorPhase::FAILED: return "FAILED";
  }
  return "?";
}

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void enter(CorridorState& s, CorridorPhase next, const NavInputs& in, CorridorOutput& out, const std::string& why) {
  out.events.push_back({in.t_s, "sub_transition", fmt::format("{} -> {}: {}", to_string(s.phase), to_string(next), why)});
  s.phase = next;
  s.phase_start_t_s = in.t_s;
  s.phase_yaw_rad = imu_yaw_rad(in);
  s.phase_odom_x_m = in.sensors->odom_position_m[0];
  s.phase_odom_y_m = in.sensors->odom_position_m[1];
}

// Walking: hold the heading set-point, steer away from the nearer wall.
SportCommand walk(const CorridorParams& p, const CorridorState& s, const NavInputs& in) {
  const auto& r = *in.sensors;
  double vyaw = 1.5 * (s.heading_sp_rad - imu_yaw_rad(in));
  if (r.range_left_m < 0.5 && r.range_right_m < 0.5) vyaw += 1.2 * (r.range_left_m - r.range_right_m);
  vyaw = std::clamp(vyaw, -0.6, 0.6);
  return {SportCommandKind::move, p.approach_speed_mps, 0.0, vyaw};
}

// A yaw segment closed on integrated IMU yaw. Returns true when the angle is reached.
bool yaw_segment(const CorridorParams& p, const CorridorState& s, const NavInputs& in, double angle_deg, double vx,
                 CorridorOutput& out) {
  const double turned = (imu_yaw_rad(in) - s.phase_yaw_rad) * s.turn_sign;
  if (turned >= angle_deg * kDeg - 0.01) {
    out.command = {SportCommandKind::move, vx, 0.0, 0.0};
    return true;
  }
  out.command = {SportCommandKind::move, vx, 0.0, s.turn_sign * p.yaw_rate_rps};
  return false;
}

}  // namespace

CorridorOutput corridor_step(const CorridorParams& p, double corridor_threshold_m, CorridorState& s,
                             const NavInputs& in) {
  CorridorOutput out;
  const auto& r = *in.sensors;
  if (!s.started) {
    s.started = true;
    s.start_t_s = s.phase_start_t_s = in.t_s;
    s.heading_sp_rad = imu_yaw_rad(in);
    s.phase_yaw_rad = imu_yaw_rad(in);
  }
  if (in.fresh_ranges && s.phase != CorridorPhase::EXIT_WALK)
    s.min_lateral_range_m = std::min({s.min_lateral_range_m, double(r.range_left_m), double(r.range_right_m)});
  if (in.t_s - s.start_t_s > p.timeout_s && s.phase != CorridorPhase::DONE) {
    out.command = {SportCommandKind::stop_move, 0, 0, 0};
    if (s.phase != CorridorPhase::FAILED) enter(s, CorridorPhase::FAILED, in, out, "corridor timeout");
    return out;
  }
  const double pushed = std::hypot(r.odom_position_m[0] - s.phase_odom_x_m, r.odom_position_m[1] - s.phase_odom_y_m);
  switch (s.phase) {
    case CorridorPhase::APPROACH:
      out.command = walk(p, s, in);
      if (!s.turned && p.maneuver == CorridorManeuver::split) {
        // The corner's opening shows on one lateral beam: shift towards it, measured from the outer wall.
        const bool open_right = r.range_right_m > corridor_threshold_m && r.range_left_m < corridor_threshold_m;
        const bool open_left = r.range_left_m > corridor_threshold_m && r.range_right_m < corridor_threshold_m;
        if (open_right || open_left) {
          const double outer = open_right ? r.range_left_m : r.range_right_m;
          const double want = s.outer_range_at_opening_m < 0 ? (s.outer_range_at_opening_m = outer) + p.corner_offset_m
                                                             : s.outer_range_at_opening_m + p.corner_offset_m;
          const double side = open_right ? -1.0 : 1.0;  // +vy = left
          const double err = want - outer;
          out.command.vy_mps = err > 0.005 ? side * p.strafe_speed_mps : 0.0;
          out.command.vyaw_rps = std::clamp(1.5 * (s.heading_sp_rad - imu_yaw_rad(in)), -0.6, 0.6);
        }
      }
      if (!s.turned && r.range_front_m < p.corner_trigger_m) {
        s.turn_sign = r.range_left_m > r.range_right_m ? 1 : -1;
        const auto next = p.maneuver == CorridorManeuver::split ? CorridorPhase::YAW1 : CorridorPhase::INPLACE_YAW;
        enter(s, next, in, out,
              fmt::format("corner: front {:.2f} m < {:.2f} m, turning {} (left {:.2f} m, right {:.2f} m)",
                          r.range_front_m, p.corner_trigger_m, s.turn_sign > 0 ? "left" : "right", r.range_left_m,
                          r.range_right_m));
        out.command = {SportCommandKind::stop_move, 0, 0, 0};
      }
      break;
    case CorridorPhase::YAW1:
      if (yaw_segment(p, s, in, p.first_yaw_deg, p.yaw_forward_mps, out))
        enter(s, CorridorPhase::PUSH, in, out, fmt::format("yawed {:.0f} deg", p.first_yaw_deg));
      break;
    case CorridorPhase::PUSH:
      out.command = {SportCommandKind::move, p.push_speed_mps, 0.0, 0.0};
      if (pushed >= p.push_m) enter(s, CorridorPhase::YAW2, in, out, fmt::format("pushed {:.3f} m", pushed));
      break;
    case CorridorPhase::YAW2:
      if (yaw_segment(p, s, in, p.second_yaw_deg, p.yaw_forward_mps, out)) {
        s.turned = true;
        s.heading_sp_rad += s.turn_sign * (p.first_yaw_deg + p.second_yaw_deg) * kDeg;
        enter(s, CorridorPhase::EXIT_WALK, in, out, fmt::format("yawed {:.0f} deg", p.second_yaw_deg));
      }
      break;
    case CorridorPhase::INPLACE_YAW:
      if (yaw_segment(p, s, in, p.inplace_yaw_deg, 0.0, out)) {
        s.turned = true;
        s.heading_sp_rad += s.turn_sign * p.inplace_yaw_deg * kDeg;
        enter(s, CorridorPhase::EXIT_WALK, in, out, fmt::format("yawed {:.0f} deg in place", p.inplace_yaw_deg));
      }
      break;
    case CorridorPhase::EXIT_WALK: {
      out.command = walk(p, s, in);
      if (in.fresh_ranges) {
        // Right after the turn one beam still looks down the leg just left; the exit is the
        // signature disappearing after it has been seen again in the new leg.
        const bool signature = r.range_left_m < corridor_threshold_m && r.range_right_m < corridor_threshold_m;
        if (signature) s.walls_again = true;
        s.clear_readings = signature || !s.walls_again ? 0 : s.clear_readings + 1;
        if (signature) s.min_lateral_range_m = std::min({s.min_lateral_range_m, double(r.range_left_m), double(r.range_right_m)});
      }
      if (s.clear_readings >= p.exit_clear_readings)
        enter(s, CorridorPhase::DONE, in, out,
              fmt::format("corridor signature gone (left {:.2f} m, right {:.2f} m)", r.range_left_m, r.range_right_m));
      break;
    }
    case CorridorPhase::DONE:
    case CorridorPhase::FAILED:
      out.command = {SportCommandKind::stop_move, 0, 0, 0};
      break;
  }
  return out;
}

}  // namespace s2d::nav
