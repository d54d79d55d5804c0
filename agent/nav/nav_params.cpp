#include "agent/nav/nav_params.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "shared/core/error.hpp"
#include "shared/core/json_reader.hpp"
#include "shared/core/param_reader.hpp"
#include "shared/course/course.hpp"
#include "shared/robot/robot_io.hpp"

namespace s2d::nav {
namespace {

constexpr double kYawMax = SportLimits::vyaw_max_rps;

// Each section: the table's reads (declared keys only, types and ranges), then the rules that relate
// two fields.
LoopParams parse_loop(const JsonObject& o) {
  LoopParams p;
  S2D_PARAM_READ_ALL(S2D_LOOP_PARAMS);
  return p;
}

ObstacleParams parse_obstacle(const JsonObject& o) {
  ObstacleParams p;
  S2D_PARAM_READ_ALL(S2D_OBSTACLE_PARAMS);
  return p;
}

AvoidanceParams parse_avoidance(const JsonObject& o) {
  AvoidanceParams p;
  S2D_PARAM_READ_ALL(S2D_AVOIDANCE_PARAMS);
  if (p.min_arc_radius_m > p.arc_radius_m) o.fail("min_arc_radius_m", "must not exceed arc_radius_m");
  if (p.arc_speed_mps / p.arc_radius_m > kYawMax) o.fail("arc_radius_m", "arc needs a yaw rate above the Go2's 4 rad/s");
  if (p.max_turn_deg < p.min_turn_deg) o.fail("max_turn_deg", "must not be below min_turn_deg");
  return p;
}

ReacquireParams parse_reacquire(const JsonObject& o) {
  ReacquireParams p;
  S2D_PARAM_READ_ALL(S2D_REACQUIRE_PARAMS);
  if (p.speed_mps / p.arc_radius_m > kYawMax) o.fail("arc_radius_m", "arc needs a yaw rate above the Go2's 4 rad/s");
  return p;
}

CorridorParams parse_corridor(const JsonObject& o) {
  CorridorParams p;
  S2D_PARAM_READ_ALL(S2D_CORRIDOR_PARAMS);
  if (p.corner_slow_m < p.corner_trigger_m) o.fail("corner_slow_m", "must not be below corner_trigger_m");
  return p;
}

StairParams parse_stair(const JsonObject& o) {
  StairParams p;
  S2D_PARAM_READ_ALL(S2D_STAIR_PARAMS);
  if (p.settle_delay_s >= p.stop_s) o.fail("settle_delay_s", "must be shorter than stop_s, or no sample is ever settled");
  if (p.watchdog_s <= p.min_climb_s) o.fail("watchdog_s", "must exceed min_climb_s");
  return p;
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

std::vector<ParamInfo> nav_param_list() {
  std::vector<ParamInfo> v;
  S2D_PARAM_INFO(LoopParams, S2D_LOOP_PARAMS, "loop", v);
  S2D_PARAM_INFO(LinePipelineParams, S2D_LINE_PIPELINE_PARAMS, "line_pipeline", v);
  S2D_PARAM_INFO(LineFollowParams, S2D_LINE_FOLLOW_PARAMS, "line_follow", v);
  S2D_PARAM_INFO(ObstacleParams, S2D_OBSTACLE_PARAMS, "obstacle", v);
  S2D_PARAM_INFO(AvoidanceParams, S2D_AVOIDANCE_PARAMS, "avoidance", v);
  S2D_PARAM_INFO(ReacquireParams, S2D_REACQUIRE_PARAMS, "reacquire", v);
  S2D_PARAM_INFO(CorridorParams, S2D_CORRIDOR_PARAMS, "corridor", v);
  S2D_PARAM_INFO(StairParams, S2D_STAIR_PARAMS, "stair", v);
  return v;
}

std::string nav_params_json(const NavParams& all) {
  nlohmann::json doc;
  auto section = [&doc](const char* name, const auto& p, auto write) {
    nlohmann::json j = nlohmann::json::object();
    write(j, p);
    doc[name] = j;
  };
  section("loop", all.loop, [](nlohmann::json& j, const LoopParams& p) { S2D_PARAM_WRITE_ALL(S2D_LOOP_PARAMS); });
  section("line_pipeline", all.line_pipeline,
          [](nlohmann::json& j, const LinePipelineParams& p) { S2D_PARAM_WRITE_ALL(S2D_LINE_PIPELINE_PARAMS); });
  section("line_follow", all.line_follow,
          [](nlohmann::json& j, const LineFollowParams& p) { S2D_PARAM_WRITE_ALL(S2D_LINE_FOLLOW_PARAMS); });
  section("obstacle", all.obstacle,
          [](nlohmann::json& j, const ObstacleParams& p) { S2D_PARAM_WRITE_ALL(S2D_OBSTACLE_PARAMS); });
  section("avoidance", all.avoidance,
          [](nlohmann::json& j, const AvoidanceParams& p) { S2D_PARAM_WRITE_ALL(S2D_AVOIDANCE_PARAMS); });
  section("reacquire", all.reacquire,
          [](nlohmann::json& j, const ReacquireParams& p) { S2D_PARAM_WRITE_ALL(S2D_REACQUIRE_PARAMS); });
  section("corridor", all.corridor,
          [](nlohmann::json& j, const CorridorParams& p) { S2D_PARAM_WRITE_ALL(S2D_CORRIDOR_PARAMS); });
  section("stair", all.stair, [](nlohmann::json& j, const StairParams& p) { S2D_PARAM_WRITE_ALL(S2D_STAIR_PARAMS); });
  return doc.dump(2);
}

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
    doc.merge_patch(patch);  // an undeclared field is refused by the section's reader, with the nearest name
    p = parse_all(doc, "--set " + kv);
  }
  return p;
}

}  // namespace s2d::nav
