#include "agent/nav/line/line_follow.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

namespace s2d {

const char* to_string(LineFollowMode m) {
  switch (m) {
    case LineFollowMode::waiting:
      return "waiting";
    case LineFollowMode::tracking:
      return "tracking";
    case LineFollowMode::extrapolating:
      return "extrapolating";
    case LineFollowMode::lost:
      return "lost";
  }
  return "?";
}

double line_follow_yaw_rate(const LineFollowParams& p, double offset, double offset_rate_ps, double slope) {
  const double w = p.kp_rps * offset + p.kd_rad * offset_rate_ps + p.k_slope_rps * slope;
  return std::clamp(w, -p.max_yaw_rate_rps, p.max_yaw_rate_rps);
}

namespace {

void on_valid_frame(const LineFollowParams& p, LineFollowState& s, const LineMeasurement& m, double t_s,
                    LineFollowOutput& out) {
  if (s.mode == LineFollowMode::extrapolating || s.mode == LineFollowMode::lost) {
    const double latency = t_s - s.lost_since_t_s;
    ++s.recoveries;
    s.last_recovery_latency_s = latency;
    s.max_recovery_latency_s = std::max(s.max_recovery_latency_s, latency);
    out.events.push_back(
        {t_s, "line_recovered",
         fmt::format("line re-acquired after {:.3f} s (recovery latency; lost at t={:.3f} s{})", latency,
                     s.lost_since_t_s, s.mode == LineFollowMode::lost ? ", after the timeout" : "")});
  }
  // The derivative needs two consecutive valid frames; across a dropout it restarts from zero.
  const bool consecutive = s.mode == LineFollowMode::tracking && t_s > s.last_valid_t_s;
  s.last_offset_rate_ps = consecutive ? (m.offset - s.last_offset) / (t_s - s.last_valid_t_s) : 0.0;
  s.mode = LineFollowMode::tracking;
  s.current_dropout_s = 0.0;
  s.last_valid_t_s = t_s;
  s.last_offset = m.offset;
  s.last_slope = m.slope;
  s.last_intercept_px = m.lookahead_u_px;
  s.yaw_since_valid_rad = 0.0;
  s.cmd_vx_mps = p.forward_speed_mps;
  s.cmd_vyaw_rps = line_follow_yaw_rate(p, m.offset, s.last_offset_rate_ps, m.slope);
  out.fresh = true;
}

void on_frame_without_line(const LineFollowParams& p, LineFollowState& s, const LineMeasurement& m,
                           double t_s, LineFollowOutput& out) {
  if (s.mode != LineFollowMode::tracking) return;  // still waiting, or already in a dropout
  s.mode = LineFollowMode::extrapolating;
  s.lost_since_t_s = t_s;
  ++s.lost_line_events;
  const std::string why = m.valid ? fmt::format("confidence {:.2f} < {:.2f}", m.confidence, p.min_confidence)
                                  : std::string(to_string(m.status));
  out.events.push_back(
      {t_s, "lost_line",
       fmt::format("no line in frame ({}); extrapolating the last line (offset {:+.3f}, slope "
                   "{:+.3f}, seen at t={:.3f} s) for up to {:.2f} s",
                   why, s.last_offset, s.last_slope, s.last_valid_t_s, p.lost_line_timeout_s)});
}

}  // namespace

LineFollowOutput line_follow_step(const LineFollowParams& p, LineFollowState& s, const LineMeasurement* fresh,
                                  double t_s) {
  LineFollowOutput out;
  // The command held since the previous step turned the robot; the carried-forward line turns with it.
  const double dt = s.has_prev_step ? std::max(0.0, t_s - s.prev_step_t_s) : 0.0;
  s.yaw_since_valid_rad += s.cmd_vyaw_rps * dt;
  s.has_prev_step = true;
  s.prev_step_t_s = t_s;

  if (fresh) {
    if (fresh->valid && fresh->confidence >= p.min_confidence)
      on_valid_frame(p, s, *fresh, t_s, out);
    else
      on_frame_without_line(p, s, *fresh, t_s, out);
  }

  switch (s.mode) {
    case LineFollowMode::waiting:
      s.cmd_vx_mps = 0.0;
      s.cmd_vyaw_rps = 0.0;
      break;
    case LineFollowMode::tracking:  // between frames the last frame's command holds
      out.offset = s.last_offset;
      out.slope = s.last_slope;
      break;
    case LineFollowMode::extrapolating:
    case LineFollowMode::lost:
      s.current_dropout_s = t_s - s.lost_since_t_s;
      if (s.current_dropout_s > p.lost_line_timeout_s) {
        if (s.mode != LineFollowMode::lost) {
          s.mode = LineFollowMode::lost;
          ++s.timeouts;
          out.events.push_back(
              {t_s, "info",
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

LineFollowParams parse_line_follow_params(const JsonObject& o) {
  o.only_keys({"forward_speed_mps", "kp_rps", "kd_rad", "k_slope_rps", "max_yaw_rate_rps",
               "lost_line_timeout_s", "min_confidence", "dropout_yaw_gain_per_rad"});
  LineFollowParams p;
  // Sport API: vx -2.5..3.8 m/s, vyaw +-4 rad/s. Following runs forward only.
  p.forward_speed_mps = o.number("forward_speed_mps", 0.0, 3.8);
  p.kp_rps = o.number("kp_rps", 0.0, 20.0);
  p.kd_rad = o.number("kd_rad", 0.0, 20.0);
  p.k_slope_rps = o.number("k_slope_rps", -20.0, 20.0);
  p.max_yaw_rate_rps = o.number("max_yaw_rate_rps", 0.01, 4.0);
  p.lost_line_timeout_s = o.number("lost_line_timeout_s", 0.0, 60.0);
  p.min_confidence = o.number("min_confidence", 0.0, 1.0);
  p.dropout_yaw_gain_per_rad = o.number("dropout_yaw_gain_per_rad", 0.0, 20.0);
  return p;
}

}  // namespace s2d
