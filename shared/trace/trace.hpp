// What a trial leaves behind: one telemetry sample per control-loop iteration, the simulator's
// ground truth beside it (never shown to the agent), and discrete events. Shared by the agent
// (which produces them), the trial store (which records them) and the analysis (which labels them).
// Frames: world = course frame (x east, y north); body = x forward, y left, z up.
// Angles in the Unitree convention: positive pitch = nose down (a climb is negative pitch).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "shared/trace/events.hpp"

namespace s2d {

// The seven upper states of the coordinator (Section 3.4).
enum class UpperState : std::uint8_t {
  LINE_FOLLOW = 0,
  OBSTACLE_DETECTED = 1,
  AVOIDANCE = 2,
  NARROW_CORRIDOR = 3,
  LINE_REACQUIRE = 4,
  STAIR_TRAVERSAL = 5,
  EXIT = 6,
};
inline constexpr NameTable<UpperState, 7> kUpperStateNames{
    {"LINE_FOLLOW", "OBSTACLE_DETECTED", "AVOIDANCE", "NARROW_CORRIDOR", "LINE_REACQUIRE", "STAIR_TRAVERSAL", "EXIT"}};
inline const char* to_string(UpperState s) { return kUpperStateNames.name(s); }
inline std::optional<UpperState> parse_upper_state(std::string_view s) { return kUpperStateNames.parse(s); }

// Foot order of every foot array: FR, FL, RR, RL (Unitree's order).
enum Foot : int { kFR = 0, kFL = 1, kRR = 2, kRL = 3 };
inline constexpr std::array<const char*, 4> kFootNames{"fr", "fl", "rr", "rl"};

// One control-loop iteration as the agent saw and decided it. Written by the loop driver.
struct TelemetrySample {
  double t_s = 0.0;                 // trial time at the iteration, s (loop driver clock)
  UpperState upper_state = UpperState::LINE_FOLLOW;  // coordinator state after this iteration
  std::uint8_t sub_state = 0;       // active sub-controller's own phase (its enum), coordinator
  float imu_pitch_deg = 0;          // IMU rpy[1], + nose down, from the robot's state stream
  float imu_roll_deg = 0;           // IMU rpy[0], + right side down
  float imu_yaw_deg = 0;            // IMU rpy[2], CCW, unwrapped by the robot
  float gyro_x_rps = 0;             // body angular rate about x, rad/s
  float gyro_y_rps = 0;             // body angular rate about y, rad/s
  float gyro_z_rps = 0;             // body angular rate about z, rad/s
  std::array<float, 4> foot_force{};  // raw foot_force[4], sensor units (~0 air, >~28 standing)
  float range_front_m = 0;          // rt/utlidar/range_info point.x, m from the body origin
  float range_left_m = 0;           // point.y
  float range_right_m = 0;          // point.z
  float odom_x_m = 0;               // SportModeState position[0], odometry frame
  float odom_y_m = 0;               // SportModeState position[1]
  float cmd_vx_mps = 0;             // Move command sent this iteration (body frame)
  float cmd_vy_mps = 0;
  float cmd_vyaw_rps = 0;
  float loop_period_s = 0;          // measured time since the previous iteration, s
  float line_offset_m = 0;          // line follower: lateral tape offset at the look-ahead row, m (+ left)
  float line_slope = 0;             // line follower: tape direction in the ROI, dx/dy (+ turning left)
  std::uint8_t line_valid = 0;      // 1 if this iteration's offset came from a fresh detection
  float stair_min_pitch_deg = 0;    // stair detector: deepest settled pitch so far
  float stair_margin_deg = 0;       // stair detector: pitch - min pitch
  std::uint8_t stair_peak_events = 0;  // stair detector: deep-pitch excursions counted so far
};

// The simulator's ground truth at the same instant. Never visible to the agent. Written by the sim.
struct TruthSample {
  double t_s = 0.0;                 // trial time, s
  float x_m = 0, y_m = 0, z_m = 0;  // body origin, world frame
  float yaw_deg = 0;                // heading, CCW from +x
  float pitch_deg = 0;              // true body pitch, + nose down
  float roll_deg = 0;               // true body roll
  float vx_mps = 0;                 // forward speed, body frame
  std::array<std::int8_t, 4> foot_level{};  // level under each foot: -1 floor, 0 L1, 1 L2, 2 L3
  std::uint8_t on_top = 0;          // all four feet on the top level
  std::uint8_t contact = 0;         // footprint touching a wall or the obstacle
  float penetration_m = 0;          // deepest footprint penetration this instant, m
  std::uint8_t fall = 0;            // the robot has tipped or fallen
  float far_edge_m = 0;             // distance from the front foot row to the top level's far edge, m (+ inside)
  // Where each foot stands (foot order above), world frame, from the sim's gait: the point of its last
  // touchdown (a foot in swing: the point it lifted from, until it lands), so a render can show a foot
  // past an edge. NaN: not recorded (a trial recorded before the store kept them).
  std::array<float, 4> foot_x_m{};  // foot position x, m, world frame [sim gait]
  std::array<float, 4> foot_y_m{};  // foot position y, m, world frame [sim gait]
  std::array<float, 4> foot_z_m{};  // terrain height under the foot, m above the floor, world frame [sim gait]
};

// A discrete thing that happened, with its reason. Producers: coordinator, sub-controllers, trial
// runner, simulator. Code reads the typed fields; `detail` is the human text and is never parsed
// (except by event_from_text, at the store's and the wire's edge).
struct TrialEvent {
  double t_s = 0.0;
  EventKind kind = EventKind::info;
  std::string detail;                         // e.g. "LINE_FOLLOW -> OBSTACLE_DETECTED: front range 0.48 m < 0.50 m"
  EventMachine machine = EventMachine::none;  // transition: upper; sub_transition: the sub-controller
  std::uint8_t from_state = 0;                // the machine's state before (UpperState, StairPhase, ...)
  std::uint8_t to_state = 0;                  // and after
  EventReason reason = EventReason::none;     // why (transitions, failures, trial_end)
  double value = 0.0;                         // the kind's figure: line_recovered = recovery latency, s
};

// An upper-state transition event.
TrialEvent upper_transition(double t_s, UpperState from, UpperState to, EventReason reason, std::string detail);
// A sub-controller's phase change; `from` and `to` are values of that machine's phase enum.
TrialEvent sub_transition(double t_s, EventMachine machine, std::uint8_t from, std::uint8_t to, std::string detail);
inline bool is_transition_to(const TrialEvent& e, UpperState to) {
  return e.kind == EventKind::transition && e.machine == EventMachine::upper &&
         e.to_state == static_cast<std::uint8_t>(to);
}

// An event as the store, the wire or a CSV file hold it (kind name, detail text): the kind parsed
// (std::invalid_argument naming it if unknown) and an upper transition's states read back from its
// detail's "FROM -> TO" prefix, the form upper_transition events are written in.
TrialEvent event_from_text(double t_s, std::string_view kind, std::string detail);

}  // namespace s2d
