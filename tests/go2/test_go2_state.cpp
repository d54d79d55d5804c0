// RobotSensors <-> the Go2's state messages, both directions.
#include <gtest/gtest.h>

#include <cmath>

#include "ros2_types.h"
#include "shared/go2/go2_state.hpp"
#include "unitree_go.h"

using namespace s2d;
using namespace s2d::go2;

namespace {

RobotSensors sample_sensors() {
  RobotSensors s;
  s.imu_rpy_rad = {0.01f, -0.2f, 1.5f};
  s.gyro_rps = {0.1f, 0.2f, -0.3f};
  s.foot_force = {20.4f, 19.6f, 0.0f, 31.5f};
  s.odom_position_m = {1.25f, -0.5f, 0.31f};
  s.odom_velocity_mps = {0.4f, 0.01f, 0.0f};
  s.odom_yaw_speed_rps = 0.2f;
  s.range_front_m = 0.8f;
  s.range_left_m = 0.3f;
  s.range_right_m = 1.9f;
  return s;
}

}  // namespace

TEST(Go2State, LowStateRoundTrip) {
  const RobotSensors s = sample_sensors();
  unitree_go_msg_dds__LowState_ m;
  fill_low_state(s, 4321, m);
  EXPECT_EQ(m.tick, 4321u);
  EXPECT_EQ(m.foot_force[0], 20);
  EXPECT_EQ(m.foot_force[1], 20);
  EXPECT_EQ(m.foot_force[3], 32);  // rounds half away from zero
  RobotSensors back;
  read_low_state(m, 7.5, back);
  EXPECT_EQ(back.lowstate_stamp_s, 7.5);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back.imu_rpy_rad[i], s.imu_rpy_rad[i]);
    EXPECT_EQ(back.gyro_rps[i], s.gyro_rps[i]);
  }
  EXPECT_EQ(back.foot_force[2], 0.0f);
  // Fields of the other topics untouched.
  EXPECT_EQ(back.sport_stamp_s, -1.0);
  EXPECT_EQ(back.range_stamp_s, -1.0);
  EXPECT_EQ(back.range_front_m, 0.0f);
}

TEST(Go2State, FootForceSaturatesToInt16) {
  RobotSensors s;
  s.foot_force = {40000.0f, -40000.0f, -5.2f, NAN};
  unitree_go_msg_dds__LowState_ m;
  fill_low_state(s, 0, m);
  EXPECT_EQ(m.foot_force[0], 32767);
  EXPECT_EQ(m.foot_force[1], -32768);
  EXPECT_EQ(m.foot_force[2], -5);
  EXPECT_EQ(m.foot_force[3], 0);
}

TEST(Go2State, QuaternionMatchesSingleAxisRotations) {
  // A rotation by a about one axis is (cos a/2, sin a/2 * axis).
  const double a = 0.7;
  for (int axis = 0; axis < 3; ++axis) {
    RobotSensors s;
    s.imu_rpy_rad = {0, 0, 0};
    s.imu_rpy_rad[axis] = static_cast<float>(a);
    unitree_go_msg_dds__LowState_ m;
    fill_low_state(s, 0, m);
    EXPECT_NEAR(m.imu_state.quaternion[0], std::cos(a / 2), 1e-6);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(m.imu_state.quaternion[1 + k], k == axis ? std::sin(a / 2) : 0.0, 1e-6) << axis << k;
  }
}

TEST(Go2State, QuaternionIsUnitForCombinedAttitude) {
  const RobotSensors s = sample_sensors();
  unitree_go_msg_dds__LowState_ m;
  fill_low_state(s, 0, m);
  double n = 0;
  for (float q : m.imu_state.quaternion) n += double(q) * q;
  EXPECT_NEAR(n, 1.0, 1e-6);
  // Yaw from the quaternion (ZYX) equals rpy[2].
  const auto& q = m.imu_state.quaternion;
  const double yaw = std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
  EXPECT_NEAR(yaw, 1.5, 1e-5);
  const double pitch = std::asin(2 * (q[0] * q[2] - q[3] * q[1]));
  EXPECT_NEAR(pitch, -0.2, 1e-5);
}

TEST(Go2State, SportModeStateRoundTrip) {
  const RobotSensors s = sample_sensors();
  SportStatus st;
  st.error_code = state_machine::kRegularWalk;
  st.mode = sport_mode_code::kLocomotion;
  st.gait_type = 1;
  st.body_height_m = 0.31f;
  unitree_go_msg_dds__SportModeState_ m;
  fill_sport_mode_state(s, st, 1700000000123456789LL, m);
  EXPECT_EQ(m.stamp.sec, 1700000000);
  EXPECT_EQ(m.stamp.nanosec, 123456789u);
  EXPECT_DOUBLE_EQ(time_spec_s(m.stamp), 1700000000.123456789);
  EXPECT_EQ(m.error_code, 1015u);
  EXPECT_EQ(m.mode, 3);
  EXPECT_EQ(m.gait_type, 1);
  EXPECT_EQ(m.body_height, 0.31f);
  EXPECT_EQ(m.imu_state.rpy[2], 1.5f);
  EXPECT_EQ(m.foot_force[0], 20);
  RobotSensors back;
  read_sport_mode_state(m, 3.0, back);
  EXPECT_EQ(back.sport_stamp_s, 3.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back.odom_position_m[i], s.odom_position_m[i]);
    EXPECT_EQ(back.odom_velocity_mps[i], s.odom_velocity_mps[i]);
  }
  EXPECT_EQ(back.odom_yaw_speed_rps, 0.2f);
  EXPECT_EQ(back.lowstate_stamp_s, -1.0);
}

TEST(Go2State, RangeInfoRoundTripFrontLeftRight) {
  const RobotSensors s = sample_sensors();
  geometry_msgs_msg_dds__PointStamped_ m;
  fill_range_info(s, 2500000000LL, m);
  EXPECT_STREQ(m.header.frame_id, "odom");
  EXPECT_EQ(m.header.stamp.sec, 2);
  EXPECT_EQ(m.header.stamp.nanosec, 500000000u);
  EXPECT_FLOAT_EQ(static_cast<float>(m.point.x), 0.8f);  // x front
  EXPECT_FLOAT_EQ(static_cast<float>(m.point.y), 0.3f);  // y left
  EXPECT_FLOAT_EQ(static_cast<float>(m.point.z), 1.9f);  // z right
  RobotSensors back;
  read_range_info(m, 1.0, back);
  EXPECT_EQ(back.range_stamp_s, 1.0);
  EXPECT_EQ(back.range_front_m, 0.8f);
  EXPECT_EQ(back.range_left_m, 0.3f);
  EXPECT_EQ(back.range_right_m, 1.9f);
  EXPECT_EQ(range_info_problem(m), "");
}

TEST(Go2State, HostileSamplesAreNamed) {
  RobotSensors s = sample_sensors();
  geometry_msgs_msg_dds__PointStamped_ r;
  s.range_left_m = NAN;
  fill_range_info(s, 0, r);
  EXPECT_NE(range_info_problem(r).find("left"), std::string::npos);
  s.range_left_m = -1.0f;
  fill_range_info(s, 0, r);
  EXPECT_NE(range_info_problem(r).find("negative"), std::string::npos);

  unitree_go_msg_dds__LowState_ l;
  fill_low_state(sample_sensors(), 0, l);
  EXPECT_EQ(low_state_problem(l), "");
  l.imu_state.gyroscope[1] = INFINITY;
  EXPECT_NE(low_state_problem(l).find("gyroscope[1]"), std::string::npos);

  unitree_go_msg_dds__SportModeState_ m;
  fill_sport_mode_state(sample_sensors(), {}, 0, m);
  EXPECT_EQ(sport_mode_state_problem(m), "");
  m.position[0] = NAN;
  EXPECT_NE(sport_mode_state_problem(m).find("position[0]"), std::string::npos);
}
