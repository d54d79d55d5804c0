#include "agent/nav/coordinator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace s2d::nav {
namespace {

SportCommand stop() {
  return {SportCommandKind::stop_move, 0, 0, 0};
}

void go(CoordinatorState& s, UpperState next, const NavInputs& in, CoordinatorOutput& out,
        const std::string& why) {
  out.events.push_back(
      {in.t_s, "transition", fmt::format("{} -> {}: {}", to_string(s.upper), to_string(next), why)});
  s.upper = next;
  s.state_start_t_s = in.t_s;
  ++s.transitions;
  switch (next) {
    case UpperState::LINE_FOLLOW:
      s.line = LineFollowState{};
      break;
    case UpperState::AVOIDANCE:
      s.avoidance = AvoidanceState{};
      s.avoidance.side = s.avoid_side;
      s.avoidance.front_m = s.avoid_front_m;
      s.avoidance.line_yaw_known = s.line.leg_yaw_known;
      s.avoidance.line_yaw_rad = s.line.leg_yaw_rad;
      break;
    case UpperState::LINE_REACQUIRE:
      break;  // turn side set by the caller
    case UpperState::NARROW_CORRIDOR:
      s.corridor = CorridorState{};
      break;
    case UpperState::STAIR_TRAVERSAL:
      s.stair = StairState{};
      break;
    default:
      break;
  }
}

void fail(CoordinatorState& s, const NavInputs& in, CoordinatorOutput& out, const std::string& mode) {
  s.failed = true;
  s.failure_mode = mode;
  go(s, UpperState::EXIT, in, out, "failed: " + mode);
}

// An encounter is complete: advance the route; EXIT when it is exhausted.
void route_done(CoordinatorState& s, const std::vector<RouteStep>& route, const NavInputs& in,
                CoordinatorOutput& out, UpperState next_if_more) {
  ++s.route_index;
  if (s.route_index >= route.size()) {
    s.finished = true;
    go(s, UpperState::EXIT, in, out, "route complete");
  } else {
    go(s, next_if_more, in, out, fmt::format("next on the route: {}", to_string(route[s.route_index])));
  }
}

// LINE_REACQUIRE: along the avoidance plan when one is given, else straight ahead.
void reacquire_after(CoordinatorState& s, const AvoidanceState* avoidance, const NavInputs& in,
                     CoordinatorOutput& out, const std::string& why) {
  go(s, UpperState::LINE_REACQUIRE, in, out, why);
  s.reacquire = ReacquireState{};
  if (avoidance) {
    s.reacquire.planned = true;
    s.reacquire.plan = avoidance->plan;
    // An arc ended a yaw-lag early turns on to its planned heading.
    s.reacquire.away_turned_deg = std::max(avoidance->turned_deg, avoidance->plan.tangent_deg);
    s.reacquire.turn_sign = -avoidance->plan.side;
  }
}

}  // namespace

double summit_turn_deg(const Platform& p) {
  auto heading = [](Side from) {  // heading of travel when entering over that side
    switch (from) {
      case Side::north:
        return -90.0;
      case Side::south:
        return 90.0;
      case Side::east:
        return 180.0;
      case Side::west:
        return 0.0;
    }
    return 0.0;
  };
  const double climb = heading(p.climb_side);
  const double descend = heading(p.descend_side) + 180.0;  // leaving over that side
  double d = std::fmod(descend - climb + 540.0, 360.0) - 180.0;
  return d;
}

CoordinatorOutput coordinator_step(const NavParams& p, const std::vector<RouteStep>& route,
                                   CoordinatorState& s, const NavInputs& in) {
  CoordinatorOutput out;
  const RobotSensors& r = *in.sensors;
  if (!s.sensors_ready) {
    s.sensors_ready = r.lowstate_stamp_s >= 0 && r.sport_stamp_s >= 0 && r.range_stamp_s >= 0;
    if (!s.sensors_ready) {
      out.command = stop();
      return out;
    }
    s.state_start_t_s = in.t_s;
  }
  NavInputs nin = in;
  nin.fresh_ranges = r.range_stamp_s != s.last_range_stamp_s;
  s.last_range_stamp_s = r.range_stamp_s;
  const RouteStep next = s.route_index < route.size() ? route[s.route_index] : RouteStep::line_end;
  const bool signature =
      r.range_left_m < p.obstacle.corridor_threshold_m && r.range_right_m < p.obstacle.corridor_threshold_m;
  if (nin.fresh_ranges) s.corridor_signature_readings = signature ? s.corridor_signature_readings + 1 : 0;

  switch (s.upper) {
    case UpperState::LINE_FOLLOW: {
      // Supervisory checks on the 1-D ranges, then the line follower.
      if (next == RouteStep::stair && r.range_front_m < p.obstacle.stair_trigger_m) {
        go(s, UpperState::STAIR_TRAVERSAL, nin, out,
           fmt::format("front range {:.2f} m < {:.2f} m: stair encounter", r.range_front_m,
                       p.obstacle.stair_trigger_m));
        out.command = stop();
        break;
      }
      if (next == RouteStep::corridor && s.corridor_signature_readings >= 2) {
        s.corridor_enter_t_s = in.t_s;
        go(s, UpperState::NARROW_CORRIDOR, nin, out,
           fmt::format("corridor signature: left {:.2f} m and right {:.2f} m < {:.2f} m", r.range_left_m,
                       r.range_right_m, p.obstacle.corridor_threshold_m));
        out.command = stop();
        break;
      }
      // Not while a line corner is being turned: the front beam then sweeps sideways across the course
      // (furniture beside the route, e.g. the obstacle on the next leg seen from the zigzag's last corner).
      const bool turning = s.line.mode == LineFollowMode::corner_turn;
      if ((next == RouteStep::obstacle || next == RouteStep::corridor) && !turning &&
          r.range_front_m < p.obstacle.obstacle_trigger_m) {
        go(s, UpperState::OBSTACLE_DETECTED, nin, out,
           fmt::format("front range {:.2f} m < {:.2f} m", r.range_front_m, p.obstacle.obstacle_trigger_m));
        out.command = stop();
        break;
      }
      const LineFollowOutput lf = line_follow_step(
          p.line_follow, s.line, in.line,
          LineFollowMotion{imu_yaw_rad(nin), r.odom_position_m[0], r.odom_position_m[1]}, in.t_s);
      out.events.insert(out.events.end(), lf.events.begin(), lf.events.end());
      out.command = {SportCommandKind::move, lf.vx_mps, 0.0, lf.vyaw_rps};
      if (lf.mode == LineFollowMode::waiting || lf.mode == LineFollowMode::lost) out.command = stop();
      out.sub_state = static_cast<std::uint8_t>(lf.mode);
      out.line_offset = static_cast<float>(lf.offset);
      out.line_slope = static_cast<float>(lf.slope);
      out.line_valid = lf.fresh;
      if (lf.mode == LineFollowMode::lost) {
        if (next == RouteStep::line_end)
          route_done(s, route, nin, out, UpperState::LINE_FOLLOW);
        else
          fail(s, nin, out, "line lost");
      } else if (lf.mode == LineFollowMode::waiting && in.t_s - s.state_start_t_s > p.reacquire.timeout_s) {
        fail(s, nin, out, "line never seen");
      }
      break;
    }
    case UpperState::OBSTACLE_DETECTED: {
      out.command = stop();
      // Decide on a range reading taken at a standstill: the detour is planned from the front range.
      const double speed = std::hypot(r.odom_velocity_mps[0], r.odom_velocity_mps[1]);
      const bool stopped =
          speed < p.obstacle.stopped_speed_mps || in.t_s - s.state_start_t_s > p.obstacle.stop_timeout_s;
      if (!stopped || !nin.fresh_ranges) break;
      if (signature) {
        s.corridor_enter_t_s = in.t_s;
        go(s, UpperState::NARROW_CORRIDOR, nin, out,
           fmt::format("corridor signature: left {:.2f} m and right {:.2f} m < {:.2f} m", r.range_left_m,
                       r.range_right_m, p.obstacle.corridor_threshold_m));
      } else {
        // Arc away from the side with less clearance.
        // Equal clearance (both beams in open space): the side the robot already points to off the line.
        const double skew = s.line.leg_yaw_known ? wrap_angle(imu_yaw_rad(nin) - s.line.leg_yaw_rad) : 0.0;
        if (std::abs(r.range_left_m - r.range_right_m) < p.obstacle.equal_clearance_m)
          s.avoid_side = skew > 0 ? 1 : -1;
        else
          s.avoid_side = r.range_left_m > r.range_right_m ? 1 : -1;
        s.avoid_front_m = r.range_front_m;
        go(s, UpperState::AVOIDANCE, nin, out,
           fmt::format(
               "open space (left {:.2f} m, right {:.2f} m, front {:.2f} m at a standstill): arc to the {}",
               r.range_left_m, r.range_right_m, r.range_front_m, s.avoid_side > 0 ? "left" : "right"));
      }
      break;
    }
    case UpperState::AVOIDANCE: {
      const AvoidanceOutput a = avoidance_step(p.avoidance, p.reacquire, s.avoidance, nin);
      out.events.insert(out.events.end(), a.events.begin(), a.events.end());
      out.command = a.command;
      if (a.done) {
        const AvoidanceState done = s.avoidance;
        reacquire_after(s, &done, nin, out, "front range recovered");
      }
      break;
    }
    case UpperState::NARROW_CORRIDOR: {
      const CorridorOutput c = corridor_step(p.corridor, p.obstacle.corridor_threshold_m, s.corridor, nin);
      out.events.insert(out.events.end(), c.events.begin(), c.events.end());
      out.command = c.command;
      out.sub_state = static_cast<std::uint8_t>(s.corridor.phase);
      if (s.corridor.phase == CorridorPhase::DONE) {
        s.corridor_exit_t_s = in.t_s;
        s.corridor_min_lateral_m = s.corridor.min_lateral_range_m;
        reacquire_after(s, nullptr, nin, out, "corridor maneuver complete");
      } else if (s.corridor.phase == CorridorPhase::FAILED) {
        s.corridor_min_lateral_m = s.corridor.min_lateral_range_m;
        fail(s, nin, out, "corridor maneuver timed out");
      }
      break;
    }
    case UpperState::LINE_REACQUIRE: {
      const ReacquireOutput q =
          reacquire_step(p.avoidance, p.reacquire, s.reacquire, nin, p.line_follow.min_confidence);
      out.events.insert(out.events.end(), q.events.begin(), q.events.end());
      out.command = q.command;
      out.sub_state = static_cast<std::uint8_t>(s.reacquire.phase);
      if (q.found)
        route_done(s, route, nin, out, UpperState::LINE_FOLLOW);
      else if (q.failed)
        fail(s, nin, out, "late line reacquisition");
      break;
    }
    case UpperState::STAIR_TRAVERSAL: {
      // The stair machine starts from a standstill, as in the stair trials: the line follower arrives
      // at 0.55 m/s, and climbing on that momentum carries the robot past where the detector can stop it.
      if (!s.stair.started) {
        const double speed = std::hypot(r.odom_velocity_mps[0], r.odom_velocity_mps[1]);
        if (speed >= p.obstacle.stopped_speed_mps && in.t_s - s.state_start_t_s < p.obstacle.stop_timeout_s) {
          out.command = stop();
          break;
        }
      }
      StairInputs si{imu_pitch_deg(nin), imu_yaw_rad(nin), r.foot_force, r.odom_position_m[0],
                     r.odom_position_m[1]};
      const StairOutput so = stair_step(p.stair, s.stair, si, in.t_s);
      out.events.insert(out.events.end(), so.events.begin(), so.events.end());
      out.command = so.command;
      out.sub_state = static_cast<std::uint8_t>(s.stair.phase);
      if (so.done) route_done(s, route, nin, out, UpperState::LINE_FOLLOW);
      break;
    }
    case UpperState::EXIT:
      out.command = stop();
      break;
  }
  return out;
}

}  // namespace s2d::nav
