// The simulated Go2's physical description, loaded once from assets/robot.json and validated.
// Every field is declared once in robot_param_table.hpp (unit in its name, default, range, meaning;
// one member per row, initialised to its default); where each value comes from is in
// docs/calibration.md.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "agent/sim/robot_param_table.hpp"
#include "shared/core/param_table.hpp"

namespace s2d {
struct CameraModel;
}

namespace s2d::sim {

struct BodyModel {
  S2D_BODY_PARAMS(S2D_PARAM_MEMBER)
};

struct SportModel {
  S2D_SPORT_PARAMS(S2D_PARAM_MEMBER)
};

struct GaitModel {
  S2D_GAIT_PARAMS(S2D_PARAM_MEMBER)
};

struct AttitudeModel {
  S2D_ATTITUDE_PARAMS(S2D_PARAM_MEMBER)
};

struct ImuModel {
  S2D_IMU_PARAMS(S2D_PARAM_MEMBER)
};

struct FootForceModel {
  S2D_FOOT_FORCE_PARAMS(S2D_PARAM_MEMBER)
};

struct RangeModel {
  S2D_RANGE_PARAMS(S2D_PARAM_MEMBER)
};

struct OdometryModel {
  S2D_ODOMETRY_PARAMS(S2D_PARAM_MEMBER)
};

struct ContactModel {
  S2D_CONTACT_PARAMS(S2D_PARAM_MEMBER)
};

struct RobotModel {
  std::string source_file;
  BodyModel body;
  SportModel sport;
  GaitModel gait;
  AttitudeModel attitude;
  ImuModel imu;
  FootForceModel foot_force;
  RangeModel ranges;
  OdometryModel odometry;
  ContactModel contact;

  // Nominal foot positions in the body frame (FR, FL, RR, RL), from the foot span and rows.
  std::array<std::array<double, 2>, 4> nominal_feet_body_m() const;
};

// Loads and validates robot.json (every declared key required, nothing else but the "camera" section,
// which parse_camera_model reads); throws ConfigError naming the file and field.
RobotModel load_robot_model(const std::string& path);
std::string default_robot_file();

// Every robot.json parameter as declared, camera included, in the file's order.
std::vector<ParamInfo> robot_param_list();
// The values of `m` and `camera` as a robot.json document.
std::string robot_model_json(const RobotModel& m, const CameraModel& camera);

}  // namespace s2d::sim
