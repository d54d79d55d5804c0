#include "agent/safety/sample_checks.hpp"

#include <fmt/format.h>

#include <cmath>

namespace s2d::safety {
namespace {

using Reason = std::optional<std::string>;

Reason bad_value(const char* stream, const char* field, double v, double lo, double hi) {
  if (!std::isfinite(v)) return fmt::format("{}.{} is {}", stream, field, v);
  if (v < lo || v > hi) return fmt::format("{}.{} = {} is outside [{}, {}]", stream, field, v, lo, hi);
  return std::nullopt;
}

Reason bad_stamp(const char* stream, double stamp, double previous) {
  if (!std::isfinite(stamp)) return fmt::format("{} stamp is {}", stream, stamp);
  if (previous >= 0 && stamp < previous)
    return fmt::format("{} stamp {:.6f} s is older than the previous {:.6f} s (out of order)", stream, stamp,
                       previous);
  return std::nullopt;
}

}  // namespace

const char* to_string(Stream s) {
  switch (s) {
    case Stream::lowstate:
      return "lowstate";
    case Stream::sportstate:
      return "sportstate";
    case Stream::range:
      return "range";
    case Stream::camera:
      return "camera";
  }
  return "?";
}

Reason check_lowstate(const SampleLimits& l, const RobotSensors& c, double previous_stamp_s) {
  if (auto r = bad_stamp("lowstate", c.lowstate_stamp_s, previous_stamp_s)) return r;
  if (auto r =
          bad_value("lowstate", "imu.rpy[0]", c.imu_rpy_rad[0], -l.max_abs_angle_rad, l.max_abs_angle_rad))
    return r;
  if (auto r =
          bad_value("lowstate", "imu.rpy[1]", c.imu_rpy_rad[1], -l.max_abs_angle_rad, l.max_abs_angle_rad))
    return r;
  if (auto r = bad_value("lowstate", "imu.rpy[2]", c.imu_rpy_rad[2], -l.max_abs_yaw_rad, l.max_abs_yaw_rad))
    return r;
  static const char* gyro[3] = {"imu.gyroscope[0]", "imu.gyroscope[1]", "imu.gyroscope[2]"};
  for (int i = 0; i < 3; ++i)
    if (auto r = bad_value("lowstate", gyro[i], c.gyro_rps[i], -l.max_abs_gyro_rps, l.max_abs_gyro_rps))
      return r;
  static const char* foot[4] = {"foot_force[0]", "foot_force[1]", "foot_force[2]", "foot_force[3]"};
  for (int i = 0; i < 4; ++i)
    if (auto r = bad_value("lowstate", foot[i], c.foot_force[i], l.min_foot_force, l.max_foot_force))
      return r;
  return std::nullopt;
}

Reason check_sportstate(const SampleLimits& l, const RobotSensors& c, double previous_stamp_s) {
  if (auto r = bad_stamp("sportstate", c.sport_stamp_s, previous_stamp_s)) return r;
  static const char* pos[3] = {"position[0]", "position[1]", "position[2]"};
  static const char* vel[3] = {"velocity[0]", "velocity[1]", "velocity[2]"};
  for (int i = 0; i < 3; ++i) {
    if (auto r = bad_value("sportstate", pos[i], c.odom_position_m[i], -l.max_abs_position_m,
                           l.max_abs_position_m))
      return r;
    if (auto r = bad_value("sportstate", vel[i], c.odom_velocity_mps[i], -l.max_abs_velocity_mps,
                           l.max_abs_velocity_mps))
      return r;
  }
  return bad_value("sportstate", "yaw_speed", c.odom_yaw_speed_rps, -l.max_abs_angle_rad * 20,
                   l.max_abs_angle_rad * 20);
}

Reason check_range(const SampleLimits& l, const RobotSensors& c, double previous_stamp_s) {
  if (auto r = bad_stamp("range", c.range_stamp_s, previous_stamp_s)) return r;
  if (auto r = bad_value("range", "point.x (front)", c.range_front_m, 0.0, l.max_range_m)) return r;
  if (auto r = bad_value("range", "point.y (left)", c.range_left_m, 0.0, l.max_range_m)) return r;
  return bad_value("range", "point.z (right)", c.range_right_m, 0.0, l.max_range_m);
}

Reason check_image_bytes(const SampleLimits& l, long encoded_bytes) {
  if (encoded_bytes <= 0) return std::string("camera image is empty");
  if (encoded_bytes > l.max_image_bytes)
    return fmt::format("camera image of {} bytes exceeds {} bytes", encoded_bytes, l.max_image_bytes);
  return std::nullopt;
}

Reason check_image_size(const SampleLimits& l, int w, int h) {
  if (w <= 0 || h <= 0) return fmt::format("camera image {}x{} px is empty", w, h);
  if (w > l.max_image_side_px || h > l.max_image_side_px)
    return fmt::format("camera image {}x{} px exceeds {} px a side", w, h, l.max_image_side_px);
  return std::nullopt;
}

}  // namespace s2d::safety
