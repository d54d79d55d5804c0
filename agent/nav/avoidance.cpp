#include "agent/nav/avoidance.hpp"

#include <fmt/format.h>

#include <cmath>

namespace s2d::nav {

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

const char* to_string(ReacquirePhase p) {
  switch (p) {
    case ReacquirePhase::PASS: return "PASS";
    case ReacquirePhase::ARC_BACK: return "ARC_BACK";
    case ReacquirePhase::SEARCH_STRAIGHT: return "SEARCH_STRAIGHT";
    case ReacquirePhase::FOUND: return "FOUND";
    case ReacquirePhase::FAILED: return "FAILED";
  }
  return "?";
}

AvoidanceOutput avoidance_step(const AvoidanceParams& p, AvoidanceState& s, const NavInputs& in) {
  AvoidanceOutput out;
  if (!s.started) {
    s.started = true;
    s.start_yaw_rad = imu_yaw_rad(in);
    s.start_t_s = in.t_s;
  }
  const double turned = (imu_yaw_rad(in) - s.start_yaw_rad) * s.side;
  const double front = in.sensors->range_front_m;
  const bool clear = front > p.clear_front_m && turned >= p.min_turn_deg * kDeg;
  if (clear || turned >= p.max_turn_deg * kDeg) {
    out.done = s.done = true;
    out.command = {SportCommandKind::move, p.arc_speed_mps, 0.0, 0.0};
    out.events.push_back({in.t_s, "info", fmt::format("avoidance arc done: turned {:.1f} deg, front {:.2f} m",
                                                      turned / kDeg, front)});
    return out;
  }
  out.command = {SportCommandKind::move, p.arc_speed_mps, 0.0, s.side * p.arc_speed_mps / p.arc_radius_m};
  return out;
}

ReacquireOutput reacquire_step(const ReacquireParams& p, ReacquireState& s, const NavInputs& in, double min_confidence) {
  ReacquireOutput out;
  const auto& r = *in.sensors;
  auto enter = [&](ReacquirePhase next, const std::string& why) {
    out.events.push_back({in.t_s, "sub_transition", fmt::format("{} -> {}: {}", to_string(s.phase), to_string(next), why)});
    s.phase = next;
    s.phase_yaw_rad = imu_yaw_rad(in);
    s.phase_odom_x_m = r.odom_position_m[0];
    s.phase_odom_y_m = r.odom_position_m[1];
  };
  if (!s.started) {
    s.started = true;
    s.start_t_s = in.t_s;
    s.phase = s.turn_sign == 0 ? ReacquirePhase::SEARCH_STRAIGHT : ReacquirePhase::PASS;
    s.phase_yaw_rad = imu_yaw_rad(in);
    s.phase_odom_x_m = r.odom_position_m[0];
    s.phase_odom_y_m = r.odom_position_m[1];
  }
  if (in.line) {
    const bool ok = in.line->valid && in.line->confidence >= min_confidence && r.range_front_m > p.min_front_m;
    s.confirmed = ok ? s.confirmed + 1 : 0;
  }
  if (s.confirmed >= p.confirm_frames && s.phase != ReacquirePhase::PASS) {
    out.found = true;
    out.command = {SportCommandKind::move, p.speed_mps, 0.0, 0.0};
    enter(ReacquirePhase::FOUND, fmt::format("line confirmed in {} frames", s.confirmed));
    return out;
  }
  if (in.t_s - s.start_t_s > p.timeout_s) {
    out.failed = true;
    out.command = {SportCommandKind::stop_move, 0, 0, 0};
    if (s.phase != ReacquirePhase::FAILED) enter(ReacquirePhase::FAILED, "line not found before the timeout");
    return out;
  }
  const double walked = std::hypot(r.odom_position_m[0] - s.phase_odom_x_m, r.odom_position_m[1] - s.phase_odom_y_m);
  switch (s.phase) {
    case ReacquirePhase::PASS:
      out.command = {SportCommandKind::move, p.speed_mps, 0.0, 0.0};
      if (walked >= p.pass_m) enter(ReacquirePhase::ARC_BACK, fmt::format("passed {:.2f} m", walked));
      break;
    case ReacquirePhase::ARC_BACK: {
      const double turned = (imu_yaw_rad(in) - s.phase_yaw_rad) * s.turn_sign;
      out.command = {SportCommandKind::move, p.speed_mps, 0.0, s.turn_sign * p.speed_mps / p.arc_radius_m};
      if (turned >= p.max_turn_deg * kDeg) enter(ReacquirePhase::SEARCH_STRAIGHT, "arc limit reached");
      break;
    }
    case ReacquirePhase::SEARCH_STRAIGHT:
      out.command = {SportCommandKind::move, p.speed_mps, 0.0, 0.0};
      break;
    case ReacquirePhase::FOUND:
    case ReacquirePhase::FAILED:
      out.command = {SportCommandKind::stop_move, 0, 0, 0};
      break;
  }
  return out;
}

}  // namespace s2d::nav
