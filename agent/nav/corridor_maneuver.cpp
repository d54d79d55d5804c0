#include "agent/nav/corridor_maneuver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace s2d::nav {

bool yaw_closed(double remaining_rad, double rate_rps, double lead_s, double period_s) {
  if (remaining_rad <= 0.0) return true;
  if (rate_rps <= 0.0) return false;
  return remaining_rad - rate_rps * lead_s <= 0.5 * rate_rps * period_s;
}

namespace {


void enter(CorridorState& s, CorridorPhase next, const NavInputs& in, BehaviorOutput& out,
           const std::string& why) {
  out.events.push_back(sub_transition(in.t_s, EventMachine::corridor, static_cast<std::uint8_t>(s.phase),
                                      static_cast<std::uint8_t>(next),
                                      fmt::format("{} -> {}: {}", to_string(s.phase), to_string(next), why)));
  s.phase = next;
  s.phase_start_t_s = in.t_s;
  s.phase_odom_x_m = in.sensors->odom_position_m[0];
  s.phase_odom_y_m = in.sensors->odom_position_m[1];
}

double hold(const CorridorParams& p, double heading_sp_rad, const NavInputs& in, double limit) {
  return std::clamp(p.heading_gain_rps_per_rad * (heading_sp_rad - imu_yaw_rad(in)), -limit, limit);
}

// Walking a leg: hold the heading set-point, steer away from the nearer wall.
SportCommand walk(const CorridorParams& p, double speed_mps, const CorridorState& s, const NavInputs& in) {
  const auto& r = *in.sensors;
  double vyaw = p.heading_gain_rps_per_rad * (s.heading_sp_rad - imu_yaw_rad(in));
  if (r.range_left_m < p.centring_range_m && r.range_right_m < p.centring_range_m)
    vyaw += p.centring_gain_rps_per_m * (r.range_left_m - r.range_right_m);
  return {SportCommandKind::move, speed_mps, 0.0, std::clamp(vyaw, -p.walk_yaw_limit_rps, p.walk_yaw_limit_rps)};
}

// The side the corner's opening shows on: one lateral beam past the threshold, the other on a wall.
int opening_side(const RobotSensors& r, double threshold_m) {
  if (r.range_right_m > threshold_m && r.range_left_m < threshold_m) return -1;
  if (r.range_left_m > threshold_m && r.range_right_m < threshold_m) return 1;
  return 0;
}

// A yaw segment closed on integrated IMU yaw against `target_rad` from the entry heading.
bool yaw_segment(const CorridorParams& p, const CorridorState& s, const NavInputs& in, double target_rad,
                 double vx, double period_s, BehaviorOutput& out) {
  const double turned = (imu_yaw_rad(in) - s.entry_yaw_rad) * s.turn_sign;
  const double rate = in.sensors->gyro_rps[2] * s.turn_sign;
  if (yaw_closed(target_rad - turned, rate, p.yaw_stop_lead_s, period_s)) {
    out.command = {SportCommandKind::move, vx, 0.0, 0.0};
    return true;
  }
  out.command = {SportCommandKind::move, vx, 0.0, s.turn_sign * p.yaw_rate_rps};
  return false;
}

// APPROACH: walk the leg, creep to the stop position, stand there, then start the turn.
void approach(const CorridorParams& p, double threshold_m, CorridorState& s, const NavInputs& in,
              BehaviorOutput& out) {
  const auto& r = *in.sensors;
  if (s.turn_sign == 0) s.turn_sign = opening_side(r, threshold_m);
  const bool slow = r.range_front_m < p.corner_slow_m;
  out.command = walk(p, slow ? p.corner_speed_mps : p.approach_speed_mps, s, in);
  double lateral_error = 0.0;  // m to shift towards the inside of the corner
  if (s.turn_sign != 0) {
    // The opening has shown: one beam looks into it, so stop steering on the ranges and hold the
    // heading. The split turn also stands off the outer wall: the stop position of its 45 deg poses
    // that the feasibility sweep optimizes (Section 4.3). The in-place baseline turns on the leg's
    // line, where it walked.
    out.command.vyaw_rps = hold(p, s.heading_sp_rad, in, p.walk_yaw_limit_rps);
    if (p.maneuver == CorridorManeuver::split) {
      const double outer = s.turn_sign < 0 ? r.range_left_m : r.range_right_m;
      lateral_error = p.corner_outer_range_m - outer;
      const double vy = std::clamp(p.strafe_gain_mps_per_m * lateral_error, -p.strafe_speed_mps, p.strafe_speed_mps);
      out.command.vy_mps = std::abs(lateral_error) > p.lateral_tolerance_m ? s.turn_sign * vy : 0.0;
    }
  }
  if (!s.at_corner && r.range_front_m < p.corner_trigger_m) {
    s.at_corner = true;
    s.corner_t_s = in.t_s;
    if (s.turn_sign == 0) s.turn_sign = r.range_left_m > r.range_right_m ? 1 : -1;
    out.events.push_back(
        {in.t_s, EventKind::corner_stop,
         fmt::format("front {:.3f} m < {:.3f} m: stop, turn {} (left {:.3f} m, right {:.3f} m)",
                     r.range_front_m, p.corner_trigger_m, s.turn_sign > 0 ? "left" : "right", r.range_left_m,
                     r.range_right_m)});
  }
  if (!s.at_corner) return;
  // Standing for the turn: no forward motion, the lateral shift finishing, the heading held gently
  // (a larger yaw command at a standstill would switch the gait to turn-in-place).
  out.command.vx_mps = 0.0;
  out.command.vyaw_rps = hold(p, s.heading_sp_rad, in, p.stand_yaw_limit_rps);
  if (out.command.vy_mps == 0.0 && std::abs(out.command.vyaw_rps) < 1e-3)
    out.command = {SportCommandKind::stop_move, 0, 0, 0};
  const bool placed =
      std::abs(lateral_error) <= p.lateral_tolerance_m || in.t_s - s.corner_t_s > 4.0 * p.corner_settle_s + 2.0;
  if (!placed || in.t_s - s.corner_t_s < p.corner_settle_s) return;
  const auto next = p.maneuver == CorridorManeuver::split ? CorridorPhase::YAW1 : CorridorPhase::INPLACE_YAW;
  enter(s, next, in, out,
        fmt::format("at the stop position (front {:.3f} m, left {:.3f} m, right {:.3f} m): turning {}",
                    r.range_front_m, r.range_left_m, r.range_right_m, s.turn_sign > 0 ? "left" : "right"));
}

}  // namespace

std::vector<TrialEvent> on_enter(const NavParams&, CorridorState& s, const NavInputs& in) {
  s = CorridorState{};
  s.start_t_s = s.phase_start_t_s = in.t_s;
  s.heading_sp_rad = s.entry_yaw_rad = imu_yaw_rad(in);
  s.phase_odom_x_m = in.sensors->odom_position_m[0];
  s.phase_odom_y_m = in.sensors->odom_position_m[1];
  return {};
}

BehaviorOutput step(const NavParams& np, CorridorState& s, const NavInputs& in) {
  const CorridorParams& p = np.corridor;
  const double corridor_threshold_m = np.obstacle.corridor_threshold_m;
  BehaviorOutput out;
  const auto& r = *in.sensors;
  const double period = in.dt_s;
  if (in.fresh_ranges && s.phase != CorridorPhase::EXIT_WALK)
    s.min_lateral_range_m =
        std::min({s.min_lateral_range_m, double(r.range_left_m), double(r.range_right_m)});
  if (in.t_s - s.start_t_s > p.timeout_s && s.phase != CorridorPhase::DONE) {
    out.command = {SportCommandKind::stop_move, 0, 0, 0};
    if (s.phase != CorridorPhase::FAILED) enter(s, CorridorPhase::FAILED, in, out, "corridor timeout");
    out.status = Status::failed;
    out.reason = EventReason::corridor_timeout;
    return out;
  }
  const double pushed =
      std::hypot(r.odom_position_m[0] - s.phase_odom_x_m, r.odom_position_m[1] - s.phase_odom_y_m);
  const double first = deg_to_rad(p.first_yaw_deg);
  switch (s.phase) {
    case CorridorPhase::APPROACH:
      approach(p, corridor_threshold_m, s, in, out);
      break;
    case CorridorPhase::YAW1:
      if (yaw_segment(p, s, in, first, p.yaw_forward_mps, period, out))
        enter(s, CorridorPhase::PUSH, in, out,
              fmt::format("yawed {:.1f} deg of {:.0f}",
                          rad_to_deg((imu_yaw_rad(in) - s.entry_yaw_rad) * s.turn_sign), p.first_yaw_deg));
      break;
    case CorridorPhase::PUSH:
      // Along the heading the first yaw aimed at: the residual turn after its closure is taken out.
      out.command = {SportCommandKind::move, p.push_speed_mps, 0.0,
                     hold(p, s.entry_yaw_rad + s.turn_sign * first, in, p.walk_yaw_limit_rps)};
      if (pushed >= p.push_m) enter(s, CorridorPhase::YAW2, in, out, fmt::format("pushed {:.3f} m", pushed));
      break;
    case CorridorPhase::YAW2:
      if (yaw_segment(p, s, in, first + deg_to_rad(p.second_yaw_deg), p.yaw_forward_mps, period, out)) {
        s.turned = true;
        s.heading_sp_rad = s.entry_yaw_rad + s.turn_sign * deg_to_rad(p.first_yaw_deg + p.second_yaw_deg);
        enter(s, CorridorPhase::EXIT_WALK, in, out,
              fmt::format("yawed {:.1f} deg of {:.0f}",
                          rad_to_deg((imu_yaw_rad(in) - s.entry_yaw_rad) * s.turn_sign),
                          p.first_yaw_deg + p.second_yaw_deg));
      }
      break;
    case CorridorPhase::INPLACE_YAW:
      if (yaw_segment(p, s, in, deg_to_rad(p.inplace_yaw_deg), 0.0, period, out)) {
        s.turned = true;
        s.heading_sp_rad = s.entry_yaw_rad + s.turn_sign * deg_to_rad(p.inplace_yaw_deg);
        enter(s, CorridorPhase::EXIT_WALK, in, out,
              fmt::format("yawed {:.1f} deg of {:.0f} in place",
                          rad_to_deg((imu_yaw_rad(in) - s.entry_yaw_rad) * s.turn_sign), p.inplace_yaw_deg));
      }
      break;
    case CorridorPhase::EXIT_WALK: {
      out.command = walk(p, p.approach_speed_mps, s, in);
      if (in.fresh_ranges) {
        // Right after the turn one beam still looks down the leg just left; the exit is the
        // signature disappearing after it has been seen again in the new leg.
        const bool signature =
            r.range_left_m < corridor_threshold_m && r.range_right_m < corridor_threshold_m;
        if (signature) s.walls_again = true;
        s.clear_readings = signature || !s.walls_again ? 0 : s.clear_readings + 1;
        if (signature)
          s.min_lateral_range_m =
              std::min({s.min_lateral_range_m, double(r.range_left_m), double(r.range_right_m)});
      }
      if (s.clear_readings >= p.exit_clear_readings) {
        enter(s, CorridorPhase::DONE, in, out,
              fmt::format("corridor signature gone (left {:.2f} m, right {:.2f} m)", r.range_left_m,
                          r.range_right_m));
        out.status = Status::succeeded;
        out.reason = EventReason::corridor_complete;
      }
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
