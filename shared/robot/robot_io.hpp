// What a robot backend (the simulated Go2, or a real one over DDS) hands the agent each control
// iteration, and what the agent sends back: the Go2 sport service's requests.
// Frames: body x forward, y left, z up. Attitude in the Unitree convention (+pitch = nose down).
#pragma once
#include <array>
#include <cstdint>

namespace s2d {

// The sport-service requests the agent uses (Unitree api ids in comments).
enum class SportCommandKind : std::uint8_t {
  move = 0,           // 1008 Move {x: vx, y: vy, z: vyaw}
  stop_move = 1,      // 1003 StopMove
  stand_up = 2,       // 1004 StandUp
  balance_stand = 3,  // 1002 BalanceStand
  damp = 4,           // 1001 Damp
};
const char* to_string(SportCommandKind k);

struct SportCommand {
  SportCommandKind kind = SportCommandKind::stop_move;
  double vx_mps = 0.0;     // forward, body frame
  double vy_mps = 0.0;     // left, body frame
  double vyaw_rps = 0.0;   // CCW
};

// Go2 sport API velocity limits (Unitree Motion Services V2.0, Move).
struct SportLimits {
  static constexpr double vx_min_mps = -2.5;
  static constexpr double vx_max_mps = 3.8;
  static constexpr double vy_max_mps = 1.0;
  static constexpr double vyaw_max_rps = 4.0;
};

// The latest value of every sensor stream with its stamp (robot clock, s). A stream that has not
// delivered yet has stamp < 0.
struct RobotSensors {
  double t_s = 0.0;                    // robot clock now
  // rt/lowstate (~500 Hz)
  double lowstate_stamp_s = -1.0;
  std::array<float, 3> imu_rpy_rad{};  // roll, pitch, yaw as the IMU reports them
  std::array<float, 3> gyro_rps{};     // body rates
  std::array<float, 4> foot_force{};   // FR, FL, RR, RL raw units
  // rt/sportmodestate (~50 Hz)
  double sport_stamp_s = -1.0;
  std::array<float, 3> odom_position_m{};  // position[3], odometry frame
  std::array<float, 3> odom_velocity_mps{};
  float odom_yaw_speed_rps = 0.0f;
  // rt/utlidar/range_info (~10 Hz)
  double range_stamp_s = -1.0;
  float range_front_m = 0.0f;
  float range_left_m = 0.0f;
  float range_right_m = 0.0f;
};

}  // namespace s2d
