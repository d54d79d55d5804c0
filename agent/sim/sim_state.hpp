// The simulated Go2's mutable state: plain data, one field a line, each with its unit, frame and
// the part of the simulator that computes it (in brackets). Everything immutable lives in SimModel.
#pragma once
#include <array>
#include <cstdint>
#include <deque>
#include <vector>

#include "agent/sim/rng.hpp"
#include "shared/math/vec2.hpp"
#include "shared/robot/robot_io.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::sim {

// What the sport service is doing.
enum class SportMode : std::uint8_t {
  damping,        // Damp: joints soft, the robot lies down
  locked_stand,   // StandUp: rigid stand, Move ignored
  balance_stand,  // BalanceStand / StopMove: balancing, accepts Move
  locomotion,     // walking on the last Move
  fallen,         // tipped over; ignores everything
};

struct PendingCommand {
  double deliver_t_s;  // when the sport service acts on it (sent + latency)
  SportCommand command;
};

struct FootState {
  Vec2 position_m;          // world xy of the last touchdown [gait]
  double height_m;          // terrain height under it [gait]
  int level;                // platform level under it, -1 = floor [gait]
  double edge_distance_m;   // foot centre to the nearest drop edge of its tread, m [gait]
  bool in_stance;           // on the ground now [gait]
  double touchdown_t_s;     // time of the last touchdown [gait]
  double liftoff_height_m;  // height it left from at the last lift-off [gait]
};

struct SimState {
  double t_s = 0.0;                  // simulated time since the trial started [step]
  std::uint64_t seed = 0;            // trial seed [init]

  // --- sport service ---
  std::deque<PendingCommand> in_flight;  // commands sent but not yet acted on [sport]
  SportMode mode = SportMode::balance_stand;  // [sport]
  double target_vx_mps = 0.0;        // held Move target, body frame [sport]
  double target_vy_mps = 0.0;        // [sport]
  double target_vyaw_rps = 0.0;      // [sport]
  double last_move_t_s = -1e9;       // when the last Move was acted on [sport]
  bool inplace_gait = false;         // turn-in-place gait engaged (low speed + yaw) [sport]
  double gait_pause_until_s = 0.0;   // standing while the gait switches [sport]
  std::uint32_t commands_received = 0;  // [sport]

  // --- base motion (body origin) ---
  Pose2 pose;                        // world position and heading [base]
  double z_m = 0.0;                  // body origin height above the floor, m [base]
  double vx_mps = 0.0;               // locomotion velocity, body frame [base]
  double vy_mps = 0.0;               // [base]
  double vyaw_rps = 0.0;             // [base]
  double ax_mps2 = 0.0;              // forward acceleration, body frame [base]
  double ground_speed_mps = 0.0;     // actual forward speed after stalls, body frame [base]
  double stall_fraction = 1.0;       // 1 = free walking, lower while stepping up stalls [base]
  double walking_for_s = 0.0;        // time the trot has been walking forward without a stop, s [base]

  // --- gait ---
  bool stepping = false;             // trot running [gait]
  double gait_phase = 0.0;           // [0, 1), pair FR+RL swings after stance_duty [gait]
  std::array<FootState, 4> feet{};   // FR, FL, RR, RL [gait]
  std::uint32_t step_ups = 0;        // touchdowns higher than their lift-off [gait]
  std::array<bool, 4> squared_up{};  // stopping: foot re-placed at its nominal stance [gait]

  // --- attitude (true body) ---
  double pitch_rad = 0.0;            // + nose down [attitude]
  double pitch_rate_rps = 0.0;       // [attitude]
  double roll_rad = 0.0;             // + right side down [attitude]
  double roll_rate_rps = 0.0;        // [attitude]
  double plane_pitch_rad = 0.0;      // pitch of the plane through the feet [attitude]
  double plane_roll_rad = 0.0;       // [attitude]

  // --- IMU estimator (what rpy reports) ---
  double est_pitch_rad = 0.0;        // [imu]
  double est_pitch_rate_rps = 0.0;   // [imu]
  double est_roll_rad = 0.0;         // [imu]
  double est_roll_rate_rps = 0.0;    // [imu]
  double yaw_bias_rps = 0.0;         // seed-drawn drift of the reported heading [imu]
  double est_yaw_rad = 0.0;          // reported heading, unwrapped [imu]

  // --- odometry ---
  Vec2 odom_m;                       // reported position, odometry frame = start pose frame [odometry]
  double odom_scale = 1.0;           // seed-drawn scale error [odometry]
  double odom_stair_slip_m = 0.0;    // seed-drawn signed error per step-up [odometry]

  // --- contact and falls ---
  bool in_contact = false;           // footprint touching a wall or the obstacle [contact]
  double penetration_m = 0.0;        // deepest penetration now [contact]
  double max_penetration_m = 0.0;    // deepest so far [contact]
  double yaw_jam_s = 0.0;            // how long the walls have held the commanded yaw stalled, s [contact]
  bool fallen = false;               // tipped over [attitude/contact]
  std::int8_t fall_direction = 0;    // +1 forward, -1 back, +2 right, -2 left [attitude]

  // --- sensor sampling ---
  RobotSensors sensors;              // latest sample of every stream [sensors]
  double next_sport_t_s = 0.0;       // next rt/sportmodestate sample [sensors]
  double next_range_t_s = 0.0;       // next range measurement [sensors]
  std::deque<std::pair<double, std::array<float, 3>>> ranges_in_flight;  // (deliver time, f/l/r) [sensors]

  // --- random streams ---
  Rng rng_gait;                      // touchdown scatter and slip [gait]
  Rng rng_sensor;                    // IMU, foot-force, range noise [sensors]
  Rng rng_odom;                      // odometry errors [odometry]

  // --- events the simulator raised since the caller last drained them ---
  std::vector<TrialEvent> events;    // contact_begin/contact_end/fall [contact/attitude]
};

}  // namespace s2d::sim
