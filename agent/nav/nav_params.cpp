#include "agent/nav/nav_params.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "shared/core/error.hpp"
#include "shared/core/json_reader.hpp"
#include "shared/course/course.hpp"
#include "shared/robot/robot_io.hpp"

namespace s2d::nav {
namespace {

constexpr double kVxMax = SportLimits::vx_max_mps;
constexpr double kYawMax = SportLimits::vyaw_max_rps;

LoopParams parse_loop(const JsonObject& o) {
  o.only_keys({"rate_hz", "jitter_fraction"});
  return {o.number("rate_hz", 0.5, 1000.0), o.number("jitter_fraction", 0.0, 0.9)};
}

ObstacleParams parse_obstacle(const JsonObject& o) {
  o.only_keys({"obstacle_trigger_m", "corridor_threshold_m", "stair_trigger_m", "stopped_speed_mps", "stop_timeout_s",
               "equal_clearance_m"});
  return {o.number("obstacle_trigger_m", 0.05, 5.0), o.number("corridor_threshold_m", 0.05, 5.0),
          o.number("stair_trigger_m", 0.05, 5.0),    o.number("stopped_speed_mps", 0.001, 1.0),
          o.number("stop_timeout_s", 0.0, 30.0),     o.number("equal_clearance_m", 0.0, 1.0)};
}

AvoidanceParams parse_avoidance(const JsonObject& o) {
  o.only_keys({"arc_speed_mps", "arc_radius_m", "clear_front_m", "min_turn_deg", "max_turn_deg", "footprint_length_m",
               "footprint_width_m", "clearance_m", "obstacle_half_width_m", "obstacle_depth_m", "min_arc_radius_m",
               "yaw_lead_s", "heading_gain_rps_per_rad"});
  AvoidanceParams a{o.number("arc_speed_mps", 0.01, kVxMax),
                    o.number("arc_radius_m", 0.05, 10.0),
                    o.number("clear_front_m", 0.05, 10.0),
                    o.number("min_turn_deg", 0.0, 180.0),
                    o.number("max_turn_deg", 1.0, 180.0),
                    o.number("footprint_length_m", 0.1, 3.0),
                    o.number("footprint_width_m", 0.05, 3.0),
                    o.number("clearance_m", 0.0, 1.0),
                    o.number("obstacle_half_width_m", 0.01, 5.0),
                    o.number("obstacle_depth_m", 0.01, 5.0),
                    o.number("min_arc_radius_m", 0.01, 10.0),
                    o.number("yaw_lead_s", 0.0, 2.0),
                    o.number("heading_gain_rps_per_rad", 0.0, 50.0)};
  if (a.min_arc_radius_m > a.arc_radius_m) o.fail("min_arc_radius_m", "must not exceed arc_radius_m");
  if (a.arc_speed_mps / a.arc_radius_m > kYawMax) o.fail("arc_radius_m", "arc needs a yaw rate above the Go2's 4 rad/s");
  if (a.max_turn_deg < a.min_turn_deg) o.fail("max_turn_deg", "must not be below min_turn_deg");
  return a;
}

ReacquireParams parse_reacquire(const JsonObject& o) {
  o.only_keys({"pass_m", "speed_mps", "arc_radius_m", "max_turn_deg", "confirm_frames", "min_front_m", "timeout_s"});
  ReacquireParams r{o.number("pass_m", 0.0, 5.0),        o.number("speed_mps", 0.01, kVxMax),
                    o.number("arc_radius_m", 0.05, 10.0), o.number("max_turn_deg", 1.0, 360.0),
                    o.integer("confirm_frames", 1, 100),  o.number("min_front_m", 0.0, 10.0),
                    o.number("timeout_s", 0.5, 600.0)};
  if (r.speed_mps / r.arc_radius_m > kYawMax) o.fail("arc_radius_m", "arc needs a yaw rate above the Go2's 4 rad/s");
  return r;
}

CorridorParams parse_corridor(const JsonObject& o) {
  o.only_keys({"maneuver", "approach_speed_mps", "corner_slow_m", "corner_speed_mps", "corner_trigger_m",
               "corner_outer_range_m", "strafe_speed_mps", "corner_settle_s", "first_yaw_deg", "push_m",
               "push_speed_mps", "second_yaw_deg", "yaw_rate_rps", "yaw_stop_lead_s", "yaw_forward_mps",
               "inplace_yaw_deg", "exit_clear_readings", "timeout_s"});
  CorridorParams c;
  c.maneuver = o.one_of("maneuver", {"split", "inplace"}) == "split" ? CorridorManeuver::split : CorridorManeuver::inplace;
  c.approach_speed_mps = o.number("approach_speed_mps", 0.01, kVxMax);
  c.corner_trigger_m = o.number("corner_trigger_m", 0.05, 5.0);
  c.corner_slow_m = o.number("corner_slow_m", c.corner_trigger_m, 5.0);
  c.corner_speed_mps = o.number("corner_speed_mps", 0.01, kVxMax);
  c.corner_outer_range_m = o.number("corner_outer_range_m", 0.05, 5.0);
  c.strafe_speed_mps = o.number("strafe_speed_mps", 0.01, SportLimits::vy_max_mps);
  c.corner_settle_s = o.number("corner_settle_s", 0.0, 10.0);
  c.first_yaw_deg = o.number("first_yaw_deg", 1.0, 180.0);
  c.push_m = o.number("push_m", 0.0, 2.0);
  c.push_speed_mps = o.number("push_speed_mps", 0.01, kVxMax);
  c.second_yaw_deg = o.number("second_yaw_deg", 0.0, 180.0);
  c.yaw_rate_rps = o.number("yaw_rate_rps", 0.01, kYawMax);
  c.yaw_stop_lead_s = o.number("yaw_stop_lead_s", 0.0, 2.0);
  c.yaw_forward_mps = o.number("yaw_forward_mps", 0.0, 0.5);
  c.inplace_yaw_deg = o.number("inplace_yaw_deg", 1.0, 180.0);
  c.exit_clear_readings = o.integer("exit_clear_readings", 1, 100);
  c.timeout_s = o.number("timeout_s", 1.0, 600.0);
  return c;
}

StairParams parse_stair(const JsonObject& o) {
  o.only_keys({"cadence", "climb_speed_mps", "burst_s", "stop_s", "settle_delay_s", "pitch_filter_weight", "pitch_deep_deg",
               "recovery_margin_deg", "min_climb_s", "stuck_window_s", "stuck_displacement_m", "stuck_speed_mps",
               "watchdog_s", "peak_hysteresis_deg", "arrival_rule", "absolute_arrival_pitch_deg", "four_foot_gate",
               "four_foot_gate_s", "contact_threshold", "summit_stop_s", "summit_back_m", "summit_shift_level_deg",
               "summit_shift_max_m", "summit_recentre_m", "summit_shift_speed_mps", "summit_turn_rate_rps", "yaw_forward_mps",
               "down_speed_mps", "down_nose_down_deg", "down_level_deg", "down_level_s", "down_max_m"});
  StairParams s;
  s.cadence = o.one_of("cadence", {"settle", "continuous"}) == "settle" ? Cadence::settle : Cadence::continuous;
  s.climb_speed_mps = o.number("climb_speed_mps", 0.01, kVxMax);
  s.burst_s = o.number("burst_s", 0.05, 30.0);
  s.stop_s = o.number("stop_s", 0.05, 30.0);
  s.settle_delay_s = o.number("settle_delay_s", 0.0, 30.0);
  if (s.settle_delay_s >= s.stop_s) o.fail("settle_delay_s", "must be shorter than stop_s, or no sample is ever settled");
  s.pitch_filter_weight = o.number("pitch_filter_weight", 0.01, 1.0);
  s.pitch_deep_deg = o.number("pitch_deep_deg", -89.0, 0.0);
  s.recovery_margin_deg = o.number("recovery_margin_deg", 0.1, 89.0);
  s.min_climb_s = o.number("min_climb_s", 0.0, 600.0);
  s.stuck_window_s = o.number("stuck_window_s", 0.05, 60.0);
  s.stuck_displacement_m = o.number("stuck_displacement_m", 0.0, 5.0);
  s.stuck_speed_mps = o.number("stuck_speed_mps", 0.01, kVxMax);
  s.watchdog_s = o.number("watchdog_s", 0.5, 600.0);
  if (s.watchdog_s <= s.min_climb_s) o.fail("watchdog_s", "must exceed min_climb_s");
  s.peak_hysteresis_deg = o.number("peak_hysteresis_deg", 0.0, 45.0);
  s.arrival_rule = o.one_of("arrival_rule", {"relative", "absolute"}) == "relative" ? ArrivalRule::relative : ArrivalRule::absolute;
  s.absolute_arrival_pitch_deg = o.number("absolute_arrival_pitch_deg", -89.0, 89.0);
  s.four_foot_gate = o.boolean("four_foot_gate");
  s.four_foot_gate_s = o.number("four_foot_gate_s", 0.0, 30.0);
  s.contact_threshold = o.number("contact_threshold", 0.0, 1000.0);
  s.summit_stop_s = o.number("summit_stop_s", 0.0, 60.0);
  s.summit_back_m = o.number("summit_back_m", 0.0, 1.0);
  s.summit_shift_level_deg = o.number("summit_shift_level_deg", 0.1, 45.0);
  s.summit_shift_max_m = o.number("summit_shift_max_m", 0.0, 1.0);
  s.summit_recentre_m = o.number("summit_recentre_m", 0.0, 1.0);
  s.summit_shift_speed_mps = o.number("summit_shift_speed_mps", 0.01, kVxMax);
  s.summit_turn_rate_rps = o.number("summit_turn_rate_rps", 0.01, kYawMax);
  s.yaw_forward_mps = o.number("yaw_forward_mps", 0.0, 0.5);
  s.down_speed_mps = o.number("down_speed_mps", 0.01, kVxMax);
  s.down_nose_down_deg = o.number("down_nose_down_deg", 0.5, 60.0);
  s.down_level_deg = o.number("down_level_deg", 0.1, 45.0);
  s.down_level_s = o.number("down_level_s", 0.0, 60.0);
  s.down_max_m = o.number("down_max_m", 0.05, 10.0);
  return s;
}

NavParams parse_all(const nlohmann::json& doc, const std::string& origin) {
  const JsonObject top(doc, origin, "");
  top.only_keys({"loop", "line_pipeline", "line_follow", "obstacle", "avoidance", "reacquire", "corridor", "stair"});
  NavParams p;
  p.loop = parse_loop(top.object("loop"));
  p.line_pipeline = parse_line_pipeline_params(top.object("line_pipeline"));
  p.line_follow = parse_line_follow_params(top.object("line_follow"));
  p.obstacle = parse_obstacle(top.object("obstacle"));
  p.avoidance = parse_avoidance(top.object("avoidance"));
  p.reacquire = parse_reacquire(top.object("reacquire"));
  p.corridor = parse_corridor(top.object("corridor"));
  p.stair = parse_stair(top.object("stair"));
  return p;
}

// "stair.recovery_margin_deg=16" -> {"stair": {"recovery_margin_deg": 16}}
nlohmann::json setting_patch(const std::string& kv) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(fmt::format("--set {}: expected section.key=value", kv));
  const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
  const auto dot = key.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size() || key.find('.', dot + 1) != std::string::npos)
    throw ConfigError(fmt::format("--set {}: the key must be section.field, e.g. stair.recovery_margin_deg", kv));
  nlohmann::json v;
  try {
    v = nlohmann::json::parse(value);
  } catch (const nlohmann::json::parse_error&) {
    v = value;  // a bare word such as continuous
  }
  nlohmann::json patch;
  patch[key.substr(0, dot)][key.substr(dot + 1)] = v;
  return patch;
}

}  // namespace

std::string default_params_file() { return assets_dir() + "/params.json"; }

NavParams load_nav_params(const std::string& path, const std::vector<std::string>& override_files,
                          const std::vector<std::string>& settings) {
  nlohmann::json doc = load_json_file(path);
  NavParams p = parse_all(doc, path);
  // Each layer is merged and the whole re-validated under the layer's name, so an error names the
  // file or setting that caused it.
  for (const auto& f : override_files) {
    const nlohmann::json patch = load_json_file(f);
    if (!patch.is_object()) throw ConfigError(fmt::format("{}: an override file must be a JSON object", f));
    for (auto it = patch.begin(); it != patch.end(); ++it)
      if (!doc.contains(it.key())) throw ConfigError(fmt::format("{}: {}: unknown section", f, it.key()));
    doc.merge_patch(patch);
    p = parse_all(doc, f);
  }
  for (const auto& kv : settings) {
    const nlohmann::json patch = setting_patch(kv);
    const std::string section = patch.begin().key();
    if (!doc.contains(section)) throw ConfigError(fmt::format("--set {}: unknown section '{}'", kv, section));
    const std::string field = patch.begin()->begin().key();
    if (!doc[section].contains(field))
      throw ConfigError(fmt::format("--set {}: unknown field '{}' in section '{}'", kv, field, section));
    doc.merge_patch(patch);
    p = parse_all(doc, "--set " + kv);
  }
  return p;
}

}  // namespace s2d::nav
