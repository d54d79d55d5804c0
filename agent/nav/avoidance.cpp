#include "agent/nav/avoidance.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "shared/math/vec2.hpp"

namespace s2d::nav {

AvoidancePlan plan_avoidance(const AvoidanceParams& p, const ReacquireParams& r, double front_m, int side,
                             double start_yaw_rad, double robot_yaw_rad) {
  AvoidancePlan plan;
  plan.side = side >= 0 ? 1 : -1;
  plan.front_m = front_m;
  plan.start_yaw_rad = start_yaw_rad;
  const double l = p.footprint_length_m / 2 + p.clearance_m, w = p.footprint_width_m / 2 + p.clearance_m;
  const double depth = p.obstacle_depth_m;
  // A robot not heading along the line sees the obstacle (on the line) off its beam: by d sin(angle) towards
  // the side it leaves to when it points away from that side, which that much more width to clear.
  const double skew = side * wrap_angle(start_yaw_rad - robot_yaw_rad);
  const double b = p.obstacle_half_width_m + std::max(0.0, front_m * std::sin(skew));
  // 1. The largest radius whose whole circle keeps the footprint off the face (header comment).
  const double bound = (front_m * front_m + b * b - l * l - w * w) / (2.0 * (w + b));
  plan.away_radius_m = std::min(p.arc_radius_m, bound);
  if (plan.away_radius_m < p.min_arc_radius_m) {
    plan.away_radius_m = p.min_arc_radius_m;
    plan.clearance_guaranteed = false;
  }
  // 3. Around the obstacle's centre, the footprint's inner side outside its circumcircle.
  plan.around_radius_m = std::max(std::hypot(b, depth / 2) + w, r.arc_radius_m);
  // 2. The inner tangent from circle A (centre (0, R_A)) to circle B (centre (X, 0)): with V = B - A,
  // |V|^2 = straight^2 + (R_A + R_B)^2 and the straight's heading is angle(V) + atan2(R_A + R_B, straight).
  const double x = front_m + depth / 2, ra = plan.away_radius_m, rb = plan.around_radius_m;
  const double centres2 = x * x + ra * ra, sum = ra + rb;
  double straight = 0.0;
  if (centres2 > sum * sum) {
    straight = std::sqrt(centres2 - sum * sum);
  } else {
    plan.clearance_guaranteed = false;  // the circles overlap: no tangent, switch arcs directly
  }
  double tangent = rad_to_deg(std::atan2(sum, straight) - std::atan2(ra, x));
  if (tangent < p.min_turn_deg || tangent > p.max_turn_deg) {
    tangent = std::clamp(tangent, p.min_turn_deg, p.max_turn_deg);
    plan.clearance_guaranteed = false;
  }
  plan.tangent_deg = tangent;
  plan.straight_m = straight + r.pass_m;
  return plan;
}

std::vector<TrialEvent> on_enter(const NavParams& np, AvoidanceState& s, const NavInputs& in) {
  const AvoidanceParams& p = np.avoidance;
  const ReacquireParams& r = np.reacquire;
  const double yaw = imu_yaw_rad(in);
  const double front = in.sensors->range_front_m;
  s.start_t_s = in.t_s;
  std::vector<TrialEvent> events;
  {
    s.plan = plan_avoidance(p, r, s.front_m > 0 ? s.front_m : front, s.side,
                            s.line_yaw_known ? s.line_yaw_rad : yaw, yaw);
    s.plan.start_odom_x_m = in.sensors->odom_position_m[0];
    s.plan.start_odom_y_m = in.sensors->odom_position_m[1];
    events.push_back(
        {in.t_s, EventKind::info,
         fmt::format("avoidance plan: front {:.2f} m, arc away R {:.2f} m to {:.1f} deg, straights {:.2f} m, "
                     "around the obstacle R {:.2f} m{}",
                     s.plan.front_m, s.plan.away_radius_m, s.plan.tangent_deg, s.plan.straight_m,
                     s.plan.around_radius_m,
                     s.plan.clearance_guaranteed ? "" : " (clearance not guaranteed)")});
  }
  return events;
}

BehaviorOutput step(const NavParams& np, AvoidanceState& s, const NavInputs& in) {
  const AvoidanceParams& p = np.avoidance;
  BehaviorOutput out;
  const double yaw = imu_yaw_rad(in);
  const double front = in.sensors->range_front_m;
  const int side = s.plan.side;
  const double omega = p.arc_speed_mps / s.plan.away_radius_m;
  s.turned_deg = rad_to_deg(wrap_angle(yaw - s.plan.start_yaw_rad) * side);
  const double lead_deg = rad_to_deg(omega * p.yaw_lead_s);
  const bool clear = front > p.clear_front_m;
  if ((clear && s.turned_deg >= s.plan.tangent_deg - lead_deg) || s.turned_deg >= p.max_turn_deg - lead_deg) {
    out.status = Status::succeeded;
    out.reason = EventReason::front_recovered;
    out.command = {SportCommandKind::move, p.arc_speed_mps, 0.0, 0.0};
    out.events.push_back(
        {in.t_s, EventKind::info,
         fmt::format("avoidance arc done: turned {:.1f} deg, front {:.2f} m", s.turned_deg, front)});
    return out;
  }
  // Curvature, not yaw rate: the robot sets off from a standstill and its speed builds up more slowly
  // than its yaw rate, so a fixed yaw rate would turn it on a tighter circle, towards the obstacle. The
  // yaw rate follows the measured speed (odometry), so the path is the planned circle from the stop.
  const double speed = std::hypot(in.sensors->odom_velocity_mps[0], in.sensors->odom_velocity_mps[1]);
  out.command = {SportCommandKind::move, p.arc_speed_mps, 0.0,
                 side * std::min(speed, p.arc_speed_mps) / s.plan.away_radius_m};
  return out;
}

namespace {

double hold(const AvoidanceParams& a, double target, double yaw, double limit) {
  return std::clamp(a.heading_gain_rps_per_rad * wrap_angle(target - yaw), -limit, limit);
}

}  // namespace

std::vector<TrialEvent> on_enter(const NavParams&, ReacquireState& s, const NavInputs& in) {
  const auto& r = *in.sensors;
  const double yaw = imu_yaw_rad(in);
  const int side = s.plan.side;
  s.start_t_s = in.t_s;
  s.phase = s.planned ? ReacquirePhase::PASS : ReacquirePhase::SEARCH_STRAIGHT;
  s.phase_yaw_rad = yaw;
  s.target_yaw_rad = s.planned ? wrap_angle(s.plan.start_yaw_rad + side * deg_to_rad(s.away_turned_deg)) : yaw;
  s.phase_odom_x_m = r.odom_position_m[0];
  s.phase_odom_y_m = r.odom_position_m[1];
  return {};
}

BehaviorOutput step(const NavParams& np, ReacquireState& s, const NavInputs& in) {
  const AvoidanceParams& a = np.avoidance;
  const ReacquireParams& p = np.reacquire;
  const double min_confidence = np.line_follow.min_confidence;
  BehaviorOutput out;
  const auto& r = *in.sensors;
  const double yaw = imu_yaw_rad(in);
  const int side = s.plan.side;
  auto enter = [&](ReacquirePhase next, double target_yaw, const std::string& why) {
    out.events.push_back(sub_transition(in.t_s, EventMachine::reacquire, static_cast<std::uint8_t>(s.phase),
                                        static_cast<std::uint8_t>(next),
                                        fmt::format("{} -> {}: {}", to_string(s.phase), to_string(next), why)));
    s.phase = next;
    s.phase_yaw_rad = yaw;
    s.target_yaw_rad = target_yaw;
    s.phase_odom_x_m = r.odom_position_m[0];
    s.phase_odom_y_m = r.odom_position_m[1];
  };
  const double away = deg_to_rad(s.away_turned_deg);
  // Lateral offset from the line (+ = towards the side the detour left to), in the stop's frame.
  const double dx = r.odom_position_m[0] - s.plan.start_odom_x_m,
               dy = r.odom_position_m[1] - s.plan.start_odom_y_m;
  const double lateral = side * (-std::sin(s.plan.start_yaw_rad) * dx + std::cos(s.plan.start_yaw_rad) * dy);
  if (in.line) {
    const bool ok =
        in.line->valid && in.line->confidence >= min_confidence && r.range_front_m > p.min_front_m;
    s.confirmed = ok ? s.confirmed + 1 : 0;
  }
  if (s.confirmed >= p.confirm_frames && s.phase == ReacquirePhase::SEARCH_STRAIGHT) {
    out.status = Status::succeeded;
    out.reason = EventReason::route_next;
    out.command = {SportCommandKind::move, p.speed_mps, 0.0, 0.0};
    enter(ReacquirePhase::FOUND, s.target_yaw_rad, fmt::format("line confirmed in {} frames", s.confirmed));
    return out;
  }
  if (in.t_s - s.start_t_s > p.timeout_s) {
    out.status = Status::failed;
    out.reason = EventReason::late_reacquisition;
    out.command = {SportCommandKind::stop_move, 0, 0, 0};
    if (s.phase != ReacquirePhase::FAILED)
      enter(ReacquirePhase::FAILED, yaw, "line not found before the timeout");
    return out;
  }
  const double walked =
      std::hypot(r.odom_position_m[0] - s.phase_odom_x_m, r.odom_position_m[1] - s.phase_odom_y_m);
  const double v = p.speed_mps;
  // An arc towards `dir` (+ left) ends a yaw-lag before its heading.
  auto arc_done = [&](int dir, double radius) {
    const double remaining = dir * wrap_angle(s.target_yaw_rad - yaw);
    return remaining <= v / radius * a.yaw_lead_s;
  };
  const double limit = v / s.plan.away_radius_m;
  switch (s.phase) {
    case ReacquirePhase::PASS:
      out.command = {SportCommandKind::move, v, 0.0, hold(a, s.target_yaw_rad, yaw, limit)};
      // The arc around starts a yaw-lag after its command: command it that much early.
      if (walked >= s.plan.straight_m - v * a.yaw_lead_s) {
        const double back = std::min(2 * away, deg_to_rad(p.max_turn_deg));
        enter(ReacquirePhase::ARC_BACK, wrap_angle(s.target_yaw_rad - side * back),
              fmt::format("passed {:.2f} m: around the obstacle", walked));
      }
      break;
    case ReacquirePhase::ARC_BACK:
      out.command = {SportCommandKind::move, v, 0.0, -side * v / s.plan.around_radius_m};
      if (arc_done(-side, s.plan.around_radius_m))
        enter(ReacquirePhase::RETURN, s.target_yaw_rad, "past the obstacle: straight back towards the line");
      break;
    case ReacquirePhase::RETURN: {
      out.command = {SportCommandKind::move, v, 0.0, hold(a, s.target_yaw_rad, yaw, limit)};
      // The last arc (radius R_A, from the return heading to the line's) drops R_A (1 - cos) sideways;
      // it starts a yaw-lag late, i.e. v * lead further along the straight.
      const double ra = s.plan.away_radius_m;
      const double start_at = ra * (1.0 - std::cos(away)) + v * a.yaw_lead_s * std::sin(away);
      if (lateral <= start_at)
        enter(ReacquirePhase::ALIGN, s.plan.start_yaw_rad,
              fmt::format("returned {:.2f} m, {:.2f} m off the line: turning onto it", walked, lateral));
      break;
    }
    case ReacquirePhase::ALIGN:
      out.command = {SportCommandKind::move, v, 0.0, side * v / s.plan.away_radius_m};
      if (arc_done(side, s.plan.away_radius_m))
        enter(ReacquirePhase::SEARCH_STRAIGHT, s.plan.start_yaw_rad,
              fmt::format("on the line's heading, {:.2f} m off it: looking for it", lateral));
      break;
    case ReacquirePhase::SEARCH_STRAIGHT:
      if (s.planned) {
        // Steer onto the line by odometry (the camera usually confirms it within two frames).
        const double target =
            wrap_angle(s.plan.start_yaw_rad - side * std::atan(p.search_gain_rad_per_m * lateral));
        out.command = {SportCommandKind::move, v, 0.0, hold(a, target, yaw, limit)};
      } else {
        out.command = {SportCommandKind::move, v, 0.0, 0.0};
      }
      break;
    case ReacquirePhase::FOUND:
    case ReacquirePhase::FAILED:
      out.command = {SportCommandKind::stop_move, 0, 0, 0};
      break;
  }
  return out;
}

}  // namespace s2d::nav
