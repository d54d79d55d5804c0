// Conversions between s2d's RobotSensors (shared/robot/robot_io.hpp) and the Go2's state topics:
// rt/lowstate (LowState_), rt/sportmodestate (SportModeState_), rt/utlidar/range_info (PointStamped_).
// fill_* is the robot side (s2d-sim), read_* the agent side; read_*(fill_*(x)) gives x back (foot
// forces rounded to the wire's int16). Stamps: SportModeState_.stamp and the range header carry the
// publisher's wall clock; LowState_.tick the robot's millisecond tick. The generated C structs are
// only forward-declared here.
#pragma once
#include <cstdint>
#include <string>

#include "shared/robot/robot_io.hpp"

struct unitree_go_msg_dds__LowState_;
struct unitree_go_msg_dds__SportModeState_;
struct unitree_go_msg_dds__TimeSpec_;
struct geometry_msgs_msg_dds__PointStamped_;

namespace s2d::go2 {

// What the sport service reports about itself beside the sensors (SportModeState_ codes, DOC-MS and
// the ROS2 README).
struct SportStatus {
  std::uint32_t error_code =
      1013;               // state machine id: 1001 damping, 1002 standing lock, 1013 balance stand, 1015 walk
  std::uint8_t mode = 1;  // 0 idle, 1 balanceStand, 3 locomotion, 5 lieDown, 6 jointLock, 7 damping
  std::uint8_t gait_type = 0;  // 0 idle, 1 trot
  float body_height_m = 0.0f;  // body origin above the ground
};
namespace state_machine {
inline constexpr std::uint32_t kDamping = 1001;
inline constexpr std::uint32_t kStandingLock = 1002;
inline constexpr std::uint32_t kBalanceStand = 1013;
inline constexpr std::uint32_t kRegularWalk = 1015;
}  // namespace state_machine
namespace sport_mode_code {
inline constexpr std::uint8_t kBalanceStand = 1;
inline constexpr std::uint8_t kLocomotion = 3;
inline constexpr std::uint8_t kJointLock = 6;
inline constexpr std::uint8_t kDamping = 7;
}  // namespace sport_mode_code

// The frame Unitree's range_info samples name.
inline constexpr const char* kRangeFrameId = "odom";

void set_time_spec(std::int64_t stamp_ns, unitree_go_msg_dds__TimeSpec_& out);
double time_spec_s(const unitree_go_msg_dds__TimeSpec_& t);

// --- robot side: every member not listed is zeroed ---
// imu_state (rpy, gyroscope, quaternion w,x,y,z from rpy), foot_force (rounded, saturated to int16), tick.
void fill_low_state(const RobotSensors& s, std::uint32_t tick_ms, unitree_go_msg_dds__LowState_& out);
// stamp, error_code/mode/gait_type/body_height from `status`, imu_state, position, velocity,
// yaw_speed, foot_force.
void fill_sport_mode_state(const RobotSensors& s, const SportStatus& status, std::int64_t stamp_ns,
                           unitree_go_msg_dds__SportModeState_& out);
// point = (front, left, right) range in metres; header.frame_id points at kRangeFrameId.
void fill_range_info(const RobotSensors& s, std::int64_t stamp_ns, geometry_msgs_msg_dds__PointStamped_& out);

// --- agent side: updates only the fields that topic carries, stamping them with `stamp_s` (the
// agent's robot clock when the sample arrived) ---
void read_low_state(const unitree_go_msg_dds__LowState_& in, double stamp_s, RobotSensors& out);
void read_sport_mode_state(const unitree_go_msg_dds__SportModeState_& in, double stamp_s, RobotSensors& out);
void read_range_info(const geometry_msgs_msg_dds__PointStamped_& in, double stamp_s, RobotSensors& out);

// Hostile-sample checks for the agent: "" if the fields read_* uses are usable, else one line naming
// the first bad field (non-finite values; negative ranges).
std::string low_state_problem(const unitree_go_msg_dds__LowState_& in);
std::string sport_mode_state_problem(const unitree_go_msg_dds__SportModeState_& in);
std::string range_info_problem(const geometry_msgs_msg_dds__PointStamped_& in);

}  // namespace s2d::go2
