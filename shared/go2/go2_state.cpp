#include "shared/go2/go2_state.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <cstring>

#include "ros2_types.h"
#include "unitree_go.h"

namespace s2d::go2 {
namespace {

std::int16_t to_int16(float v) {
  if (!std::isfinite(v)) return 0;
  return static_cast<std::int16_t>(std::clamp(std::lround(v), -32768l, 32767l));
}

// ZYX (yaw, pitch, roll) to w, x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll), the convention of
// agent/sim/camera/camera_geometry.hpp (right-hand rule about body axes, + pitch = nose down).
void fill_imu(const RobotSensors& s, unitree_go_msg_dds__IMUState_& imu) {
  const double hr = 0.5 * s.imu_rpy_rad[0], hp = 0.5 * s.imu_rpy_rad[1], hy = 0.5 * s.imu_rpy_rad[2];
  const double cr = std::cos(hr), sr = std::sin(hr), cp = std::cos(hp), sp = std::sin(hp);
  const double cy = std::cos(hy), sy = std::sin(hy);
  imu.quaternion[0] = static_cast<float>(cr * cp * cy + sr * sp * sy);
  imu.quaternion[1] = static_cast<float>(sr * cp * cy - cr * sp * sy);
  imu.quaternion[2] = static_cast<float>(cr * sp * cy + sr * cp * sy);
  imu.quaternion[3] = static_cast<float>(cr * cp * sy - sr * sp * cy);
  for (int i = 0; i < 3; ++i) {
    imu.rpy[i] = s.imu_rpy_rad[i];
    imu.gyroscope[i] = s.gyro_rps[i];
  }
  imu.accelerometer[2] = 9.81f;  // standing still: the IMU reads gravity upward
}

const char* first_non_finite(const float* v, int n, const char* const* names) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return names[i];
  return nullptr;
}

}  // namespace

void set_time_spec(std::int64_t stamp_ns, unitree_go_msg_dds__TimeSpec_& out) {
  out.sec = static_cast<std::int32_t>(stamp_ns / 1000000000);
  out.nanosec = static_cast<std::uint32_t>(stamp_ns % 1000000000);
}

double time_spec_s(const unitree_go_msg_dds__TimeSpec_& t) {
  return t.sec + 1e-9 * t.nanosec;
}

void fill_low_state(const RobotSensors& s, std::uint32_t tick_ms, unitree_go_msg_dds__LowState_& out) {
  std::memset(&out, 0, sizeof out);
  fill_imu(s, out.imu_state);
  for (int i = 0; i < 4; ++i) out.foot_force[i] = to_int16(s.foot_force[i]);
  out.tick = tick_ms;
}

void fill_sport_mode_state(const RobotSensors& s, const SportStatus& status, std::int64_t stamp_ns,
                           unitree_go_msg_dds__SportModeState_& out) {
  std::memset(&out, 0, sizeof out);
  set_time_spec(stamp_ns, out.stamp);
  out.error_code = status.error_code;
  fill_imu(s, out.imu_state);
  out.mode = status.mode;
  out.gait_type = status.gait_type;
  out.body_height = status.body_height_m;
  for (int i = 0; i < 3; ++i) {
    out.position[i] = s.odom_position_m[i];
    out.velocity[i] = s.odom_velocity_mps[i];
  }
  out.yaw_speed = s.odom_yaw_speed_rps;
  for (int i = 0; i < 4; ++i) out.foot_force[i] = to_int16(s.foot_force[i]);
}

void fill_range_info(const RobotSensors& s, std::int64_t stamp_ns,
                     geometry_msgs_msg_dds__PointStamped_& out) {
  out = {};
  out.header.stamp.sec = static_cast<std::int32_t>(stamp_ns / 1000000000);
  out.header.stamp.nanosec = static_cast<std::uint32_t>(stamp_ns % 1000000000);
  out.header.frame_id = const_cast<char*>(kRangeFrameId);
  out.point.x = s.range_front_m;
  out.point.y = s.range_left_m;
  out.point.z = s.range_right_m;
}

void read_low_state(const unitree_go_msg_dds__LowState_& in, double stamp_s, RobotSensors& out) {
  out.lowstate_stamp_s = stamp_s;
  for (int i = 0; i < 3; ++i) {
    out.imu_rpy_rad[i] = in.imu_state.rpy[i];
    out.gyro_rps[i] = in.imu_state.gyroscope[i];
  }
  for (int i = 0; i < 4; ++i) out.foot_force[i] = in.foot_force[i];
}

void read_sport_mode_state(const unitree_go_msg_dds__SportModeState_& in, double stamp_s, RobotSensors& out) {
  out.sport_stamp_s = stamp_s;
  for (int i = 0; i < 3; ++i) {
    out.odom_position_m[i] = in.position[i];
    out.odom_velocity_mps[i] = in.velocity[i];
  }
  out.odom_yaw_speed_rps = in.yaw_speed;
}

void read_range_info(const geometry_msgs_msg_dds__PointStamped_& in, double stamp_s, RobotSensors& out) {
  out.range_stamp_s = stamp_s;
  out.range_front_m = static_cast<float>(in.point.x);
  out.range_left_m = static_cast<float>(in.point.y);
  out.range_right_m = static_cast<float>(in.point.z);
}

std::string low_state_problem(const unitree_go_msg_dds__LowState_& in) {
  static const char* const rpy[3] = {"imu_state.rpy[0]", "imu_state.rpy[1]", "imu_state.rpy[2]"};
  static const char* const gyro[3] = {"imu_state.gyroscope[0]", "imu_state.gyroscope[1]",
                                      "imu_state.gyroscope[2]"};
  if (const char* f = first_non_finite(in.imu_state.rpy, 3, rpy))
    return fmt::format("lowstate: {} not finite", f);
  if (const char* f = first_non_finite(in.imu_state.gyroscope, 3, gyro))
    return fmt::format("lowstate: {} not finite", f);
  return {};
}

std::string sport_mode_state_problem(const unitree_go_msg_dds__SportModeState_& in) {
  static const char* const pos[3] = {"position[0]", "position[1]", "position[2]"};
  static const char* const vel[3] = {"velocity[0]", "velocity[1]", "velocity[2]"};
  static const char* const yaw[1] = {"yaw_speed"};
  if (const char* f = first_non_finite(in.position, 3, pos))
    return fmt::format("sportmodestate: {} not finite", f);
  if (const char* f = first_non_finite(in.velocity, 3, vel))
    return fmt::format("sportmodestate: {} not finite", f);
  if (const char* f = first_non_finite(&in.yaw_speed, 1, yaw))
    return fmt::format("sportmodestate: {} not finite", f);
  return {};
}

std::string range_info_problem(const geometry_msgs_msg_dds__PointStamped_& in) {
  const double v[3] = {in.point.x, in.point.y, in.point.z};
  const char* names[3] = {"point.x (front)", "point.y (left)", "point.z (right)"};
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v[i])) return fmt::format("range_info: {} not finite", names[i]);
    if (v[i] < 0) return fmt::format("range_info: {} negative ({})", names[i], v[i]);
  }
  return {};
}

}  // namespace s2d::go2
