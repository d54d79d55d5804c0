#include "agent/trial/coordinator_results.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "shared/math/vec2.hpp"

namespace s2d::trial {

void record_coordinator_results(const nav::CoordinatorState& cs, const nav::NavParams& p, TrialRecord& r) {
  r.transitions = cs.transitions;
  r.corridor_enter_t_s = cs.corridor_enter_t_s;
  r.corridor_exit_t_s = cs.corridor_exit_t_s;
  r.corridor_min_lateral_m = cs.corridor_min_lateral_m < 1e8 ? cs.corridor_min_lateral_m : -1.0;
  r.corridor_turn_deg = cs.corridor.turn_sign * (p.corridor.maneuver == nav::CorridorManeuver::split
                                                     ? p.corridor.first_yaw_deg + p.corridor.second_yaw_deg
                                                     : p.corridor.inplace_yaw_deg);
  r.arrival_rule = nav::to_string(cs.stair.arrival);
  r.peak_events_at_arrival = cs.stair.peak_events_at_arrival;
  r.watchdog = cs.stair.arrival == nav::ArrivalReason::watchdog;
}

void judge_line_end(const Course& course, Vec2 at, TrialRecord& r) {
  if (course.route.empty() || course.route.back() != RouteStep::line_end || !course.track) return;
  const Track& t = *course.track;
  // Along and across the tape's last stretch, from its end (Track::project keeps to the laid part, so a
  // robot that walked on past the end would be matched to another leg).
  const Vec2 end = t.point_at(t.end_m);
  const double heading = t.heading_at(t.end_m);
  const Vec2 along{std::cos(heading), std::sin(heading)};
  const Vec2 d = at - end;
  const double progress = dot(d, along), across = std::abs(cross(along, d));
  r.line_end_progress_m = progress;
  // Reached: on the last stretch's line, no more than the camera's blind reach short of the end (the
  // follower walks on ~1 s on the carried-forward line before it stops, so an overrun is expected).
  const bool reached =
      across < line_end_reach_m && progress >= -line_end_reach_m && progress < 3 * line_end_reach_m;
  double off_m = 0.0;
  const double s = reached ? t.end_m : t.project(at, &off_m);
  if (!reached && r.finished) {
    r.finished = false;
    r.failed = true;
    r.failure = EventReason::line_end_short;
    r.failure_mode = failure_mode_text(r.failure);
    // In time order (the record's events are sorted).
    const auto pos = std::upper_bound(r.events.begin(), r.events.end(), r.duration_s,
                                      [](double t, const TrialEvent& e) { return t < e.t_s; });
    r.events.insert(
        pos, {r.duration_s, EventKind::aborted,
              fmt::format("route ended {:.2f} m along the tape ({:.2f} m off it), {:.2f} m short of its end",
                          s, off_m, t.end_m - s),
              EventMachine::none, 0, 0, EventReason::line_end_short, t.end_m - s});
  }
}

TelemetrySample telemetry_sample(double t, const nav::CoordinatorState& cs, const nav::CoordinatorOutput& out,
                             const RobotSensors& sensors, const SportCommand& in_force, double period_s) {
  TelemetrySample ts;
  ts.t_s = t;
  ts.upper_state = cs.upper;
  ts.sub_state = out.sub_state;
  ts.imu_roll_deg = static_cast<float>(sensors.imu_rpy_rad[0] * 57.29577951308232);
  ts.imu_pitch_deg = static_cast<float>(sensors.imu_rpy_rad[1] * 57.29577951308232);
  ts.imu_yaw_deg = static_cast<float>(sensors.imu_rpy_rad[2] * 57.29577951308232);
  ts.gyro_x_rps = sensors.gyro_rps[0];
  ts.gyro_y_rps = sensors.gyro_rps[1];
  ts.gyro_z_rps = sensors.gyro_rps[2];
  ts.foot_force = sensors.foot_force;
  ts.range_front_m = sensors.range_front_m;
  ts.range_left_m = sensors.range_left_m;
  ts.range_right_m = sensors.range_right_m;
  ts.odom_x_m = sensors.odom_position_m[0];
  ts.odom_y_m = sensors.odom_position_m[1];
  ts.cmd_vx_mps = static_cast<float>(in_force.vx_mps);
  ts.cmd_vy_mps = static_cast<float>(in_force.vy_mps);
  ts.cmd_vyaw_rps = static_cast<float>(in_force.vyaw_rps);
  ts.loop_period_s = static_cast<float>(period_s);
  ts.line_offset_m = out.line_offset;
  ts.line_slope = out.line_slope;
  ts.line_valid = out.line_valid ? 1 : 0;
  ts.stair_min_pitch_deg = static_cast<float>(cs.stair.min_pitch_deg);
  ts.stair_margin_deg = static_cast<float>(cs.stair.margin_deg);
  ts.stair_peak_events = static_cast<std::uint8_t>(std::min(cs.stair.peak_events, 255));
  return ts;
}

}  // namespace s2d::trial
