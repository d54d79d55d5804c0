// Range-based obstacle handling, the corridor maneuver and line re-acquisition (Sections 4.2-4.3).
// The paper gives the corridor constants (Table 2) and leaves the rest to its reference
// implementation; the values here are this project's, chosen for the course (see assets/params.json).
#pragma once
#include <cstdint>

namespace s2d::nav {

enum class CorridorManeuver : std::uint8_t {
  split,    // 45 deg yaw -> ~10 cm push -> 45 deg yaw (the paper's maneuver)
  inplace,  // one in-place 90 deg yaw (the paper's baseline)
};

struct ObstacleParams {
  double obstacle_trigger_m = 0.55;   // front range below this: OBSTACLE_DETECTED
  double corridor_threshold_m = 0.45; // corridor signature: left and right both below this
  double stair_trigger_m = 0.80;      // front range below this with a stair next on the route
};

struct AvoidanceParams {
  double arc_speed_mps = 0.20;        // forward speed on the arc
  double arc_radius_m = 0.45;         // constant arc radius
  double clear_front_m = 1.2;         // the arc ends when the front range exceeds this ...
  double min_turn_deg = 35.0;         // ... and the heading has turned at least this far
  double max_turn_deg = 80.0;         // never turn further than this
};

struct ReacquireParams {
  double pass_m = 0.45;               // straight run past the obstacle before turning back
  double speed_mps = 0.20;
  double arc_radius_m = 0.55;         // arc back towards the line
  double max_turn_deg = 120.0;        // arc back at most this far
  int confirm_frames = 2;             // consecutive valid camera frames to accept the line
  double min_front_m = 0.6;           // accept only with this much free range ahead
  double timeout_s = 12.0;            // give up (the trial fails: late reacquisition)
};

struct CorridorParams {
  CorridorManeuver maneuver = CorridorManeuver::split;
  double approach_speed_mps = 0.20;   // walking in the corridor
  double corner_trigger_m = 0.42;     // front range below this at the corner: start the turn
  double corner_offset_m = 0.07;      // shift this far towards the inside of the corner before turning
  double strafe_speed_mps = 0.12;     // lateral speed of that shift
  double first_yaw_deg = 45.0;        // Table 2
  double push_m = 0.10;               // Table 2
  double push_speed_mps = 0.10;
  double second_yaw_deg = 45.0;       // Table 2
  double yaw_rate_rps = 0.5;
  double yaw_forward_mps = 0.02;      // Table 2: kept during the yaws (gait switching)
  double inplace_yaw_deg = 90.0;      // baseline
  int exit_clear_readings = 2;        // consecutive range readings without the signature to exit
  double timeout_s = 40.0;            // maneuver gives up
};

}  // namespace s2d::nav
