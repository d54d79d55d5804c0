#include "agent/nav/line/line_follow.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "shared/math/vec2.hpp"

namespace s2d {

double line_follow_yaw_rate(const LineFollowParams& p, double offset, double offset_rate_ps, double slope) {
  const double w = p.kp_rps * offset + p.kd_rad * offset_rate_ps + p.k_slope_rps * slope;
  return std::clamp(w, -p.max_yaw_rate_rps, p.max_yaw_rate_rps);
}

namespace {

// How much of each new heading measurement enters the leg's heading — in full only for a stem this long
// on the floor (a short one near a corner gives a noisy direction) — and the largest disagreement still
// taken as a measurement of the same leg.
constexpr double kLegYawBlend = 0.25;
constexpr double kFullStem_m = 0.25;
constexpr double kLegYawGate_rad = 25.0 * kPi / 180.0;

const char* side_name(int side) {
  return side > 0 ? "left" : "right";
}

void sub_event(LineFollowOutput& out, double t_s, LineFollowMode from, LineFollowMode to,
               const std::string& why) {
  out.events.push_back(sub_transition(t_s, EventMachine::line_follow, static_cast<std::uint8_t>(from),
                                      static_cast<std::uint8_t>(to),
                                      fmt::format("line {} -> {}: {}", to_string(from), to_string(to), why)));
}

void enter(LineFollowState& s, LineFollowMode next, double t_s, LineFollowOutput& out,
           const std::string& why) {
  sub_event(out, t_s, s.mode, next, why);
  s.mode = next;
}

void end_dropout(LineFollowState& s, double t_s, LineFollowOutput& out) {
  if (s.mode != LineFollowMode::extrapolating && s.mode != LineFollowMode::lost) return;
  const double latency = t_s - s.lost_since_t_s;
  ++s.recoveries;
  s.last_recovery_latency_s = latency;
  s.max_recovery_latency_s = std::max(s.max_recovery_latency_s, latency);
  out.events.push_back(
      {t_s, EventKind::line_recovered,
       fmt::format("line re-acquired after {:.3f} s (recovery latency; lost at t={:.3f} s{})", latency,
                   s.lost_since_t_s, s.mode == LineFollowMode::lost ? ", after the timeout" : ""),
       EventMachine::line_follow, 0, 0, EventReason::none, latency});
  s.current_dropout_s = 0.0;
}

void on_valid_frame(const LineFollowParams& p, LineFollowState& s, const LineMeasurement& m, double yaw,
                    double t_s, LineFollowOutput& out) {
  end_dropout(s, t_s, out);
  // The derivative needs two consecutive valid frames; across a dropout or a corner it restarts from zero.
  const bool consecutive = s.mode == LineFollowMode::tracking && t_s > s.last_valid_t_s;
  s.last_offset_rate_ps = consecutive ? (m.offset - s.last_offset) / (t_s - s.last_valid_t_s) : 0.0;
  s.mode = LineFollowMode::tracking;
  s.current_dropout_s = 0.0;
  s.last_valid_t_s = t_s;
  s.last_offset = m.offset;
  s.last_slope = m.slope;
  s.last_intercept_px = m.lookahead_u_px;
  s.yaw_at_valid_rad = yaw;
  s.yaw_since_valid_rad = 0.0;
  const double leg = wrap_angle(yaw + m.heading_rad);
  if (!s.leg_yaw_known) {
    s.leg_yaw_rad = leg;
    s.leg_yaw_known = true;
  } else if (std::abs(wrap_angle(leg - s.leg_yaw_rad)) < kLegYawGate_rad) {
    const double weight = kLegYawBlend * std::clamp(m.stem_length_m / kFullStem_m, 0.0, 1.0);
    s.leg_yaw_rad = wrap_angle(s.leg_yaw_rad + weight * wrap_angle(leg - s.leg_yaw_rad));
  }
  s.cmd_vx_mps = p.forward_speed_mps;
  s.cmd_vyaw_rps = line_follow_yaw_rate(p, m.offset, s.last_offset_rate_ps, m.slope);
  out.fresh = true;
  // A line seen running on well past where the corner was expected: that corner was another tape.
  if (s.corner_side != 0 && !m.corner && m.stem_far_m > s.corner_at_m - s.travelled_m + p.corner_match_m) {
    out.events.push_back(
        sub_transition(t_s, EventMachine::line_follow, static_cast<std::uint8_t>(s.mode),
                       static_cast<std::uint8_t>(s.mode),
                       fmt::format("line corner cancelled: the line runs on to {:.2f} m ahead, past the corner "
                                   "expected {:.2f} m ahead",
                                   m.stem_far_m, s.corner_at_m - s.travelled_m)));
    s.corner_side = 0;
  }
}

void start_dropout(const LineFollowParams& p, LineFollowState& s, const std::string& why, double t_s,
                   LineFollowOutput& out) {
  s.mode = LineFollowMode::extrapolating;
  s.lost_since_t_s = t_s;
  ++s.lost_line_events;
  out.events.push_back(
      {t_s, EventKind::lost_line,
       fmt::format("no line in frame ({}); extrapolating the last line (offset {:+.3f}, slope "
                   "{:+.3f}, seen at t={:.3f} s) for up to {:.2f} s",
                   why, s.last_offset, s.last_slope, s.last_valid_t_s, p.lost_line_timeout_s)});
}

std::string no_line_reason(const LineFollowParams& p, const LineMeasurement& m) {
  return m.valid ? fmt::format("confidence {:.2f} < {:.2f}", m.confidence, p.min_confidence)
                 : std::string(to_string(m.status));
}

// A corner in the frame: a new one is remembered; one seen again near where it was predicted refines the
// estimate; anything else (another tape farther on) is ignored.
void note_corner(const LineFollowParams& p, LineFollowState& s, const LineMeasurement& m, double t_s,
                 LineFollowOutput& out) {
  if (!m.corner || m.corner_side == 0) return;
  const double at = s.travelled_m + m.corner_ahead_m;
  if (s.corner_side == 0) {
    s.corner_side = m.corner_side;
    s.corner_at_m = at;
    s.corner_seen_t_s = t_s;
    // Not a mode change (from == to): the follower now expects a corner.
    out.events.push_back(sub_transition(t_s, EventMachine::line_follow, static_cast<std::uint8_t>(s.mode),
                                        static_cast<std::uint8_t>(s.mode),
                                        fmt::format("line corner ahead: the tape turns {} {:.2f} m ahead",
                                                    side_name(m.corner_side), m.corner_ahead_m)));
  } else if (m.corner_side == s.corner_side && std::abs(at - s.corner_at_m) < p.corner_match_m) {
    s.corner_at_m = at;
  }
}

double hold_heading(const LineFollowParams& p, double target_yaw, double yaw, double limit) {
  return std::clamp(p.heading_gain_rps_per_rad * wrap_angle(target_yaw - yaw), -limit, limit);
}

void begin_turn(const LineFollowParams& p, LineFollowState& s, double yaw, double t_s,
                LineFollowOutput& out) {
  const double from = s.leg_yaw_known ? s.leg_yaw_rad : yaw;
  s.turn_target_yaw_rad = wrap_angle(from + s.corner_side * deg_to_rad(p.corner_angle_deg));
  enter(s, LineFollowMode::corner_turn, t_s, out,
        fmt::format("turning {} {:.0f} deg, {:.2f} m before the corner", side_name(s.corner_side),
                    p.corner_angle_deg, s.corner_at_m - s.travelled_m));
}

// A fresh camera result: what it means depends on what the follower is doing.
void on_frame(const LineFollowParams& p, LineFollowState& s, const LineMeasurement& m, double yaw, double t_s,
              LineFollowOutput& out) {
  const bool line = m.valid && m.confidence >= p.min_confidence;
  if (s.mode != LineFollowMode::corner_turn) note_corner(p, s, m, t_s, out);
  switch (s.mode) {
    case LineFollowMode::corner_turn:  // closed on the IMU yaw: frames wait until it is done
      break;
    case LineFollowMode::corner_approach:
      if (line) on_valid_frame(p, s, m, yaw, t_s, out);  // the stem showed again
      break;
    case LineFollowMode::corner_exit:
      if (line) {
        on_valid_frame(p, s, m, yaw, t_s, out);
      } else if (s.corner_side != 0) {
        enter(s, LineFollowMode::corner_approach, t_s, out, "the next corner is in view, its leg is not");
      } else {
        // Nothing on the new leg yet: carry a line straight along it.
        s.last_offset = 0.0;
        s.last_slope = 0.0;
        s.last_offset_rate_ps = 0.0;
        s.last_valid_t_s = t_s;
        s.yaw_at_valid_rad = s.leg_yaw_rad;
        s.yaw_since_valid_rad = wrap_angle(yaw - s.yaw_at_valid_rad);
        start_dropout(p, s, no_line_reason(p, m) + " after the corner", t_s, out);
      }
      break;
    case LineFollowMode::waiting:
    case LineFollowMode::tracking:
    case LineFollowMode::extrapolating:
    case LineFollowMode::lost:
      if (line) {
        on_valid_frame(p, s, m, yaw, t_s, out);
      } else if (s.corner_side != 0 && s.mode != LineFollowMode::lost) {
        // The stem has left the view below the corner: the rest is walked blind. (Once lost, only the
        // line itself brings the robot back.)
        end_dropout(s, t_s, out);
        if (!s.leg_yaw_known) {
          s.leg_yaw_rad = yaw;
          s.leg_yaw_known = true;
        }
        enter(s, LineFollowMode::corner_approach, t_s, out,
              fmt::format("stem out of view, corner {:.2f} m ahead", s.corner_at_m - s.travelled_m));
      } else if (s.mode == LineFollowMode::tracking) {
        start_dropout(p, s, no_line_reason(p, m), t_s, out);
      }
      break;
  }
}

}  // namespace

LineFollowOutput line_follow_step(const LineFollowParams& p, LineFollowState& s, const LineMeasurement* fresh,
                                  const LineFollowMotion& motion, double t_s) {
  LineFollowOutput out;
  if (s.has_prev_step)
    s.travelled_m += std::hypot(motion.odom_x_m - s.prev_odom_x_m, motion.odom_y_m - s.prev_odom_y_m);
  s.has_prev_step = true;
  s.prev_step_t_s = t_s;
  s.prev_odom_x_m = motion.odom_x_m;
  s.prev_odom_y_m = motion.odom_y_m;
  const double yaw = motion.yaw_rad;
  s.yaw_since_valid_rad = wrap_angle(yaw - s.yaw_at_valid_rad);

  if (fresh) on_frame(p, s, *fresh, yaw, t_s, out);

  if (s.corner_side != 0 && t_s - s.corner_seen_t_s > p.corner_timeout_s && s.mode != LineFollowMode::lost) {
    // The corner never came: the line is lost (and reported as a loss, so a later recovery pairs with it).
    out.events.push_back({t_s, EventKind::lost_line,
                          fmt::format("the corner seen at t={:.3f} s was not reached within {:.2f} s",
                                      s.corner_seen_t_s, p.corner_timeout_s)});
    out.events.push_back(
        {t_s, EventKind::info,
         fmt::format("line follower timeout: corner seen at t={:.3f} s not taken within {:.2f} s; stopped",
                     s.corner_seen_t_s, p.corner_timeout_s)});
    ++s.lost_line_events;
    ++s.timeouts;
    s.corner_side = 0;
    s.mode = LineFollowMode::lost;
    s.lost_since_t_s = t_s;
  }
  const bool turn_due = s.corner_side != 0 && s.travelled_m >= s.corner_at_m - p.corner_turn_in_m;
  if (turn_due && (s.mode == LineFollowMode::tracking || s.mode == LineFollowMode::corner_approach))
    begin_turn(p, s, yaw, t_s, out);

  switch (s.mode) {
    case LineFollowMode::waiting:
      s.cmd_vx_mps = 0.0;
      s.cmd_vyaw_rps = 0.0;
      break;
    case LineFollowMode::tracking:  // between frames the last frame's command holds
      out.offset = s.last_offset;
      out.slope = s.last_slope;
      break;
    case LineFollowMode::corner_approach:
    case LineFollowMode::corner_exit:
      s.cmd_vx_mps = p.forward_speed_mps;
      s.cmd_vyaw_rps = hold_heading(p, s.leg_yaw_rad, yaw, p.max_yaw_rate_rps);
      break;
    case LineFollowMode::corner_turn: {
      const double error = wrap_angle(s.turn_target_yaw_rad - yaw);
      if (std::abs(error) < deg_to_rad(p.corner_done_deg)) {
        s.leg_yaw_rad = s.turn_target_yaw_rad;
        s.leg_yaw_known = true;
        s.corner_side = 0;
        ++s.corners_taken;
        enter(s, LineFollowMode::corner_exit, t_s, out,
              fmt::format("turn done (heading {:+.1f} deg off its target)", rad_to_deg(error)));
        s.cmd_vx_mps = p.forward_speed_mps;
        s.cmd_vyaw_rps = hold_heading(p, s.leg_yaw_rad, yaw, p.max_yaw_rate_rps);
      } else {
        s.cmd_vx_mps = p.corner_speed_mps;
        s.cmd_vyaw_rps = hold_heading(p, s.turn_target_yaw_rad, yaw, p.corner_yaw_rate_rps);
      }
      break;
    }
    case LineFollowMode::extrapolating:
    case LineFollowMode::lost:
      s.current_dropout_s = t_s - s.lost_since_t_s;
      if (s.mode == LineFollowMode::lost || s.current_dropout_s > p.lost_line_timeout_s) {
        if (s.mode != LineFollowMode::lost) {
          s.mode = LineFollowMode::lost;
          ++s.timeouts;
          out.events.push_back(
              {t_s, EventKind::info,
               fmt::format("line follower timeout: no line for {:.3f} s (> {:.2f} s); stopped",
                           s.current_dropout_s, p.lost_line_timeout_s)});
        }
        s.cmd_vx_mps = 0.0;
        s.cmd_vyaw_rps = 0.0;
      } else {
        // The last valid line, moved by the robot's own yaw since it was seen (a pure rotation shifts
        // the image sideways by f * angle, i.e. angle / tan(hfov / 2) in normalised offset). No
        // derivative term: nothing new was measured.
        out.offset =
            std::clamp(s.last_offset - p.dropout_yaw_gain_per_rad * s.yaw_since_valid_rad, -1.0, 1.0);
        out.slope = s.last_slope;
        s.cmd_vx_mps = p.forward_speed_mps;
        s.cmd_vyaw_rps = line_follow_yaw_rate(p, out.offset, 0.0, out.slope);
      }
      break;
  }
  out.mode = s.mode;
  out.vx_mps = s.cmd_vx_mps;
  out.vyaw_rps = s.cmd_vyaw_rps;
  return out;
}

std::vector<TrialEvent> on_enter(const LineFollowParams&, LineFollowState& s, const LineFollowInputs& in) {
  s.has_prev_step = true;
  s.prev_step_t_s = in.t_s;
  s.prev_odom_x_m = in.motion.odom_x_m;
  s.prev_odom_y_m = in.motion.odom_y_m;
  return {};
}

nav::BehaviorOutput step(const LineFollowParams& p, LineFollowState& s, const LineFollowInputs& in) {
  LineFollowOutput lf = line_follow_step(p, s, in.line, in.motion, in.t_s);
  nav::BehaviorOutput out;
  out.events = std::move(lf.events);
  out.command = {SportCommandKind::move, lf.vx_mps, 0.0, lf.vyaw_rps};
  if (lf.mode == LineFollowMode::waiting || lf.mode == LineFollowMode::lost)
    out.command = {SportCommandKind::stop_move, 0, 0, 0};
  if (lf.mode == LineFollowMode::lost) {
    out.status = nav::Status::failed;
    out.reason = EventReason::line_lost;
  }
  s.used_offset = lf.offset;
  s.used_slope = lf.slope;
  s.used_fresh = lf.fresh;
  return out;
}

}  // namespace s2d
