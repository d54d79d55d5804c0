// The narrow-corridor maneuver (Section 4.3): walk the corridor holding the entry heading and centred
// on the lateral ranges; at the corner (front range below the trigger) turn towards the open side —
// 45 deg yaw -> ~10 cm push -> 45 deg yaw, the yaws closed on integrated IMU yaw with vx = 0.02 m/s —
// or, as the paper's baseline, one in-place 90 deg yaw; then walk on until the corridor signature
// disappears. Pure step function.
#pragma once
#include <cstdint>
#include <vector>

#include "agent/nav/nav_inputs.hpp"
#include "agent/nav/obstacle_params.hpp"
#include "shared/trace/sub_states.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::nav {

using s2d::CorridorPhase;
const char* to_string(CorridorPhase p);

struct CorridorState {
  CorridorPhase phase = CorridorPhase::APPROACH;  // current segment
  bool started = false;
  double start_t_s = 0.0;          // maneuver entry time
  double phase_start_t_s = 0.0;
  double heading_sp_rad = 0.0;     // heading held while walking (IMU yaw frame)
  double phase_yaw_rad = 0.0;      // IMU yaw at the segment start
  double phase_odom_x_m = 0.0, phase_odom_y_m = 0.0;
  int turn_sign = 0;               // +1 left, -1 right (from the ranges at the corner)
  int clear_readings = 0;          // consecutive range readings without the signature
  double outer_range_at_opening_m = -1.0;  // outer wall range when the corner's opening appeared
  bool walls_again = false;        // after the turn: the signature seen again in the new leg
  bool turned = false;             // the corner turn is done
  double min_lateral_range_m = 1e9;  // smallest left/right range seen in the corridor
};

struct CorridorOutput {
  SportCommand command;
  std::vector<TrialEvent> events;
};

CorridorOutput corridor_step(const CorridorParams& p, double corridor_threshold_m, CorridorState& s,
                             const NavInputs& in);

}  // namespace s2d::nav
