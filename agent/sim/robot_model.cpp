#include "agent/sim/robot_model.hpp"

#include <fmt/format.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "agent/sim/camera/camera_model.hpp"
#include "shared/core/param_reader.hpp"
#include "shared/course/course.hpp"

namespace s2d::sim {

std::array<std::array<double, 2>, 4> RobotModel::nominal_feet_body_m() const {
  const double x = body.foot_span_x_m / 2, y = body.foot_row_y_m;
  return {{{x, -y}, {x, y}, {-x, -y}, {-x, y}}};  // FR, FL, RR, RL
}

std::string default_robot_file() { return assets_dir() + "/robot.json"; }

namespace {

// `field` of `o` must not exceed `limit` (another field, named by `what`).
void at_most(const JsonObject& o, const char* field, double value, double limit, const std::string& what) {
  if (value > limit) o.fail(field, fmt::format("value {} exceeds {} ({})", value, what, limit));
}
void at_least(const JsonObject& o, const char* field, double value, double limit, const std::string& what) {
  if (value < limit) o.fail(field, fmt::format("value {} is below {} ({})", value, what, limit));
}

// The rules that relate two fields; the declared ranges have been checked.
void check_body(const JsonObject& o, const BodyModel& b) {
  at_most(o, "footprint_width_m", b.footprint_width_m, b.footprint_length_m, "footprint_length_m");
  at_most(o, "footprint_corner_radius_m", b.footprint_corner_radius_m, b.footprint_width_m / 2,
          "half footprint_width_m");
  at_most(o, "hip_x_m", b.hip_x_m, b.footprint_length_m / 2, "half footprint_length_m");
  at_most(o, "hip_y_m", b.hip_y_m, b.footprint_width_m / 2, "half footprint_width_m");
  at_most(o, "foot_row_y_m", b.foot_row_y_m, b.footprint_width_m / 2, "half footprint_width_m");
  at_most(o, "foot_span_x_m", b.foot_span_x_m, b.footprint_length_m, "footprint_length_m");
  at_least(o, "leg_reach_m", b.leg_reach_m, b.standing_height_m, "standing_height_m");
}

void check_sport(const JsonObject& o, const SportModel& s, const BodyModel& b) {
  if (std::abs(s.yaw_pivot_ahead_m) > b.hip_x_m)
    o.fail("yaw_pivot_ahead_m", fmt::format("value {} lies outside the hips (body.hip_x_m {})", s.yaw_pivot_ahead_m,
                                            b.hip_x_m));
}

void check_gait(const JsonObject& o, const GaitModel& g) {
  at_least(o, "stall_slope_deg", g.stall_slope_deg, g.free_slope_deg + 0.1, "free_slope_deg + 0.1");
}

void check_attitude(const JsonObject& o, const AttitudeModel& a, const SportModel& s) {
  if (a.stumble_braking_mps2 >= s.max_accel_mps2)
    o.fail("stumble_braking_mps2", fmt::format("must be below sport.max_accel_mps2 ({} m/s^2): the robot never "
                                               "brakes harder than that",
                                               s.max_accel_mps2));
}

void check_ranges(const JsonObject& o, const RangeModel& r, const BodyModel& b) {
  if (std::abs(r.origin_x_m) > b.footprint_length_m / 2)
    o.fail("origin_x_m", fmt::format("value {} lies outside the footprint (half body.footprint_length_m {})",
                                     r.origin_x_m, b.footprint_length_m / 2));
}

void check_contact(const JsonObject& o, const ContactModel& c, const BodyModel& b) {
  at_most(o, "shell_half_width_m", c.shell_half_width_m, 0.5 * b.footprint_width_m, "half body.footprint_width_m");
}

// Reads one section with its table; `check` applies that section's cross-field rules.
#define S2D_READ_SECTION(member, key, TABLE)   \
  [&] {                                        \
    const JsonObject o = top.object(key);      \
    auto& p = m.member;                        \
    S2D_PARAM_READ_ALL(TABLE);                 \
    return o;                                  \
  }()

}  // namespace

RobotModel load_robot_model(const std::string& path) {
  const auto j = load_json_file(path);
  const JsonObject top(j, path, "");
  top.only_keys({"body", "sport", "gait", "attitude", "imu", "foot_force", "ranges", "odometry", "contact", "camera"});
  RobotModel m;
  m.source_file = path;
  check_body(S2D_READ_SECTION(body, "body", S2D_BODY_PARAMS), m.body);
  check_sport(S2D_READ_SECTION(sport, "sport", S2D_SPORT_PARAMS), m.sport, m.body);
  check_gait(S2D_READ_SECTION(gait, "gait", S2D_GAIT_PARAMS), m.gait);
  check_attitude(S2D_READ_SECTION(attitude, "attitude", S2D_ATTITUDE_PARAMS), m.attitude, m.sport);
  S2D_READ_SECTION(imu, "imu", S2D_IMU_PARAMS);
  S2D_READ_SECTION(foot_force, "foot_force", S2D_FOOT_FORCE_PARAMS);
  check_ranges(S2D_READ_SECTION(ranges, "ranges", S2D_RANGE_PARAMS), m.ranges, m.body);
  S2D_READ_SECTION(odometry, "odometry", S2D_ODOMETRY_PARAMS);
  check_contact(S2D_READ_SECTION(contact, "contact", S2D_CONTACT_PARAMS), m.contact, m.body);
  return m;
}

std::vector<ParamInfo> robot_param_list() {
  std::vector<ParamInfo> v;
  S2D_PARAM_INFO(BodyModel, S2D_BODY_PARAMS, "body", v);
  S2D_PARAM_INFO(SportModel, S2D_SPORT_PARAMS, "sport", v);
  S2D_PARAM_INFO(GaitModel, S2D_GAIT_PARAMS, "gait", v);
  S2D_PARAM_INFO(AttitudeModel, S2D_ATTITUDE_PARAMS, "attitude", v);
  S2D_PARAM_INFO(ImuModel, S2D_IMU_PARAMS, "imu", v);
  S2D_PARAM_INFO(FootForceModel, S2D_FOOT_FORCE_PARAMS, "foot_force", v);
  S2D_PARAM_INFO(RangeModel, S2D_RANGE_PARAMS, "ranges", v);
  S2D_PARAM_INFO(OdometryModel, S2D_ODOMETRY_PARAMS, "odometry", v);
  S2D_PARAM_INFO(ContactModel, S2D_CONTACT_PARAMS, "contact", v);
  S2D_PARAM_INFO(CameraModel, S2D_CAMERA_PARAMS, "camera", v);
  return v;
}

std::string robot_model_json(const RobotModel& m, const CameraModel& camera) {
  nlohmann::json doc;
  auto section = [&doc](const char* name, const auto& p, auto write) {
    nlohmann::json j = nlohmann::json::object();
    write(j, p);
    doc[name] = j;
  };
  section("body", m.body, [](nlohmann::json& j, const BodyModel& p) { S2D_PARAM_WRITE_ALL(S2D_BODY_PARAMS); });
  section("sport", m.sport, [](nlohmann::json& j, const SportModel& p) { S2D_PARAM_WRITE_ALL(S2D_SPORT_PARAMS); });
  section("gait", m.gait, [](nlohmann::json& j, const GaitModel& p) { S2D_PARAM_WRITE_ALL(S2D_GAIT_PARAMS); });
  section("attitude", m.attitude,
          [](nlohmann::json& j, const AttitudeModel& p) { S2D_PARAM_WRITE_ALL(S2D_ATTITUDE_PARAMS); });
  section("imu", m.imu, [](nlohmann::json& j, const ImuModel& p) { S2D_PARAM_WRITE_ALL(S2D_IMU_PARAMS); });
  section("foot_force", m.foot_force,
          [](nlohmann::json& j, const FootForceModel& p) { S2D_PARAM_WRITE_ALL(S2D_FOOT_FORCE_PARAMS); });
  section("ranges", m.ranges, [](nlohmann::json& j, const RangeModel& p) { S2D_PARAM_WRITE_ALL(S2D_RANGE_PARAMS); });
  section("odometry", m.odometry,
          [](nlohmann::json& j, const OdometryModel& p) { S2D_PARAM_WRITE_ALL(S2D_ODOMETRY_PARAMS); });
  section("contact", m.contact,
          [](nlohmann::json& j, const ContactModel& p) { S2D_PARAM_WRITE_ALL(S2D_CONTACT_PARAMS); });
  section("camera", camera, [](nlohmann::json& j, const CameraModel& p) { S2D_PARAM_WRITE_ALL(S2D_CAMERA_PARAMS); });
  return doc.dump(2);
}

}  // namespace s2d::sim
