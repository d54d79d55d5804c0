#include "agent/nav/coordinator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace s2d::nav {
namespace {

SportCommand stop() {
  return {SportCommandKind::stop_move, 0, 0, 0};
}

void go(CoordinatorState& s, UpperState next, EventReason reason, const NavInputs& in, CoordinatorOutput& out,
        const std::string& why) {
  out.events.push_back(upper_transition(in.t_s, s.upper, next, reason,
                                        fmt::format("{} -> {}: {}", to_string(s.upper), to_string(next), why)));
  s.upper = next;
  s.state_start_t_s = in.t_s;
  s.behavior_entered = false;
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

void fail(CoordinatorState& s, const NavInputs& in, CoordinatorOutput& out, EventReason why) {
  s.failed = true;
  s.failure = why;
  s.failure_mode = failure_mode_text(why);
  go(s, UpperState::EXIT, why, in, out, std::string("failed: ") + s.failure_mode);
}

// An encounter is complete: advance the route; EXIT when it is exhausted.
void route_done(CoordinatorState& s, const std::vector<RouteStep>& route, const NavInputs& in,
                CoordinatorOutput& out, UpperState next_if_more) {
  ++s.route_index;
  if (s.route_index >= route.size()) {
    s.finished = true;
    go(s, UpperState::EXIT, EventReason::route_complete, in, out, "route complete");
  } else {
    go(s, next_if_more, EventReason::route_next, in, out, fmt::format("next on the route: {}", to_string(route[s.route_index])));
  }
}

// LINE_REACQUIRE: along the avoidance plan when one is given, else straight ahead.
void reacquire_after(CoordinatorState& s, const AvoidanceState* avoidance, const NavInputs& in,
                     CoordinatorOutput& out, EventReason reason, const std::string& why) {
  go(s, UpperState::LINE_REACQUIRE, reason, in, out, why);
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

namespace {

// Ticks the active behaviour on the contract: entered once per upper state (on_enter on its first
// tick, dt 0), stepped every tick after.
template <class Params, class State, class Inputs>
BehaviorOutput tick(const Params& p, State& st, const Inputs& in, CoordinatorState& s, CoordinatorOutput& out) {
  BehaviorOutput b = tick_behavior(p, st, in, s.behavior_entered);
  out.events.insert(out.events.end(), b.events.begin(), b.events.end());
  out.command = b.command;
  return b;
}

LineFollowInputs line_inputs(const NavInputs& in) {
  const RobotSensors& r = *in.sensors;
  return {in.t_s, in.dt_s, in.line, LineFollowMotion{imu_yaw_rad(in), r.odom_position_m[0], r.odom_position_m[1]}};
}

void enter_corridor(CoordinatorState& s, const NavParams& p, const NavInputs& in, CoordinatorOutput& out) {
  const RobotSensors& r = *in.sensors;
  s.corridor_enter_t_s = in.t_s;
  go(s, UpperState::NARROW_CORRIDOR, EventReason::corridor_signature, in, out,
     fmt::format("corridor signature: left {:.2f} m and right {:.2f} m < {:.2f} m", r.range_left_m,
                 r.range_right_m, p.obstacle.corridor_threshold_m));
}

// OBSTACLE_DETECTED's decision, at a standstill: the corridor, or an arc away from the side with less
// clearance (equal clearance, both beams in open space: the side the robot already points to off the line).
void choose_detour(CoordinatorState& s, const NavParams& p, const NavInputs& in, bool signature,
                   CoordinatorOutput& out) {
  const RobotSensors& r = *in.sensors;
  if (signature) {
    enter_corridor(s, p, in, out);
    return;
  }
  const double skew = s.line.leg_yaw_known ? wrap_angle(imu_yaw_rad(in) - s.line.leg_yaw_rad) : 0.0;
  if (std::abs(r.range_left_m - r.range_right_m) < p.obstacle.equal_clearance_m)
    s.avoid_side = skew > 0 ? 1 : -1;
  else
    s.avoid_side = r.range_left_m > r.range_right_m ? 1 : -1;
  s.avoid_front_m = r.range_front_m;
  go(s, UpperState::AVOIDANCE, EventReason::open_space, in, out,
     fmt::format("open space (left {:.2f} m, right {:.2f} m, front {:.2f} m at a standstill): arc to the {}",
                 r.range_left_m, r.range_right_m, r.range_front_m, s.avoid_side > 0 ? "left" : "right"));
}

double speed_mps(const NavInputs& in) {
  return std::hypot(in.sensors->odom_velocity_mps[0], in.sensors->odom_velocity_mps[1]);
}

}  // namespace

// The coordinator as a table. Each upper state: the supervisory guards checked first (in order), the one
// behaviour it authorizes, and what follows that behaviour's success and failure.
//
// | state             | guards / entry                                   | behaviour    | succeeded                | failed                                  |
// |-------------------|--------------------------------------------------|--------------|--------------------------|-----------------------------------------|
// | LINE_FOLLOW       | route stair & front < stair_trigger -> STAIR;     | line follow  | -                        | route at line_end: next on the route;   |
// |                   | route corridor & signature twice -> CORRIDOR;     |              |                          | else EXIT (line lost)                   |
// |                   | route obstacle|corridor & front < trigger & not    |              |                          | waiting > reacquire timeout: EXIT       |
// |                   | turning a corner -> OBSTACLE_DETECTED             |              |                          | (line never seen)                       |
// | OBSTACLE_DETECTED | stop; at a standstill on fresh ranges: signature  | -            | -                        | -                                       |
// |                   | -> CORRIDOR, else -> AVOIDANCE (side chosen)      |              |                          |                                         |
// | AVOIDANCE         | -                                                | avoidance    | LINE_REACQUIRE (planned) | -                                       |
// | NARROW_CORRIDOR   | -                                                | corridor     | LINE_REACQUIRE (ahead)   | EXIT (corridor maneuver timed out)      |
// | LINE_REACQUIRE    | -                                                | reacquire    | next on the route        | EXIT (late line reacquisition)          |
// | STAIR_TRAVERSAL   | enter at a standstill (or after stop_timeout_s)  | stair        | next on the route        | -                                       |
// | EXIT              | stop                                             | -            | -                        | -                                       |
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
  nin.dt_s = s.prev_t_s >= 0 ? in.t_s - s.prev_t_s : 0.0;
  s.prev_t_s = in.t_s;
  const RouteStep next = s.route_index < route.size() ? route[s.route_index] : RouteStep::line_end;
  const bool signature =
      r.range_left_m < p.obstacle.corridor_threshold_m && r.range_right_m < p.obstacle.corridor_threshold_m;
  if (nin.fresh_ranges) s.corridor_signature_readings = signature ? s.corridor_signature_readings + 1 : 0;

  switch (s.upper) {
    case UpperState::LINE_FOLLOW: {
      out.command = stop();
      if (next == RouteStep::stair && r.range_front_m < p.obstacle.stair_trigger_m) {
        go(s, UpperState::STAIR_TRAVERSAL, EventReason::stair_encounter, nin, out,
           fmt::format("front range {:.2f} m < {:.2f} m: stair encounter", r.range_front_m,
                       p.obstacle.stair_trigger_m));
        break;
      }
      if (next == RouteStep::corridor && s.corridor_signature_readings >= 2) {
        enter_corridor(s, p, nin, out);
        break;
      }
      // Not while a line corner is being turned: the front beam then sweeps sideways across the course
      // (furniture beside the route, e.g. the obstacle on the next leg seen from the zigzag's last corner).
      const bool turning = s.line.mode == LineFollowMode::corner_turn;
      if ((next == RouteStep::obstacle || next == RouteStep::corridor) && !turning &&
          r.range_front_m < p.obstacle.obstacle_trigger_m) {
        go(s, UpperState::OBSTACLE_DETECTED, EventReason::obstacle_ahead, nin, out,
           fmt::format("front range {:.2f} m < {:.2f} m", r.range_front_m, p.obstacle.obstacle_trigger_m));
        break;
      }
      const BehaviorOutput b = tick(p.line_follow, s.line, line_inputs(nin), s, out);
      out.sub_state = static_cast<std::uint8_t>(s.line.mode);
      out.line_offset = static_cast<float>(s.line.used_offset);
      out.line_slope = static_cast<float>(s.line.used_slope);
      out.line_valid = s.line.used_fresh;
      if (b.status == Status::failed) {
        // A route that ends at the end of the tape ends on the final loss of the line.
        if (next == RouteStep::line_end)
          route_done(s, route, nin, out, UpperState::LINE_FOLLOW);
        else
          fail(s, nin, out, b.reason);
      } else if (s.line.mode == LineFollowMode::waiting && in.t_s - s.state_start_t_s > p.reacquire.timeout_s) {
        fail(s, nin, out, EventReason::line_never_seen);
      }
      break;
    }
    case UpperState::OBSTACLE_DETECTED:
      out.command = stop();
      // Decide on a range reading taken at a standstill: the detour is planned from the front range.
      if ((speed_mps(nin) < p.obstacle.stopped_speed_mps || in.t_s - s.state_start_t_s > p.obstacle.stop_timeout_s) &&
          nin.fresh_ranges)
        choose_detour(s, p, nin, signature, out);
      break;
    case UpperState::AVOIDANCE: {
      const BehaviorOutput b = tick(p, s.avoidance, nin, s, out);
      if (b.status == Status::succeeded) {
        const AvoidanceState done = s.avoidance;
        reacquire_after(s, &done, nin, out, b.reason, "front range recovered");
      }
      break;
    }
    case UpperState::NARROW_CORRIDOR: {
      const BehaviorOutput b = tick(p, s.corridor, nin, s, out);
      out.sub_state = static_cast<std::uint8_t>(s.corridor.phase);
      if (b.status != Status::running) s.corridor_min_lateral_m = s.corridor.min_lateral_range_m;
      if (b.status == Status::succeeded) {
        s.corridor_exit_t_s = in.t_s;
        reacquire_after(s, nullptr, nin, out, b.reason, "corridor maneuver complete");
      } else if (b.status == Status::failed) {
        fail(s, nin, out, b.reason);
      }
      break;
    }
    case UpperState::LINE_REACQUIRE: {
      const BehaviorOutput b = tick(p, s.reacquire, nin, s, out);
      out.sub_state = static_cast<std::uint8_t>(s.reacquire.phase);
      if (b.status == Status::succeeded)
        route_done(s, route, nin, out, UpperState::LINE_FOLLOW);
      else if (b.status == Status::failed)
        fail(s, nin, out, b.reason);
      break;
    }
    case UpperState::STAIR_TRAVERSAL: {
      // The stair machine starts from a standstill, as in the stair trials: the line follower arrives
      // at 0.55 m/s, and climbing on that momentum carries the robot past where the detector can stop it.
      if (!s.behavior_entered && speed_mps(nin) >= p.obstacle.stopped_speed_mps &&
          in.t_s - s.state_start_t_s < p.obstacle.stop_timeout_s) {
        out.command = stop();
        break;
      }
      const BehaviorOutput b = tick(p.stair, s.stair, stair_inputs(nin), s, out);
      out.sub_state = static_cast<std::uint8_t>(s.stair.phase);
      if (b.status == Status::succeeded) route_done(s, route, nin, out, UpperState::LINE_FOLLOW);
      break;
    }
    case UpperState::EXIT:
      out.command = stop();
      break;
  }
  return out;
}

}  // namespace s2d::nav
