// The narrow-corridor maneuver (Section 4.3): walk the corridor holding the entry heading and centred
// on the lateral ranges; near the corner creep to the stop position (front range at the trigger,
// outer-wall range at its set-point once the opening shows on one side) and turn towards the
// opening — 45 deg yaw -> ~10 cm push -> 45 deg yaw, the yaws closed on integrated IMU yaw with
// vx = 0.02 m/s — or, as the paper's baseline, one in-place 90 deg yaw from the same stop; then walk
// on until the corridor signature disappears. Pure, on the sub-controller contract (behavior.hpp):
// succeeded at DONE, failed at FAILED (the maneuver's timeout).
#pragma once
#include <cstdint>
#include <vector>

#include "agent/nav/behavior.hpp"
#include "agent/nav/nav_inputs.hpp"
#include "agent/nav/nav_params.hpp"
#include "agent/nav/obstacle_params.hpp"
#include "shared/trace/sub_states.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::nav {

using s2d::CorridorPhase;
using s2d::to_string;

struct CorridorState {
  CorridorPhase phase = CorridorPhase::APPROACH;  // current segment
  double start_t_s = 0.0;        // maneuver entry time, s
  double phase_start_t_s = 0.0;  // current segment's entry time, s
  double heading_sp_rad = 0.0;   // heading held while walking (IMU yaw frame), rad
  double entry_yaw_rad = 0.0;    // IMU yaw at the maneuver entry: the yaws are closed against it, rad
  double phase_odom_x_m = 0.0, phase_odom_y_m = 0.0;  // odometry at the segment start, m
  int turn_sign = 0;                                  // +1 left, -1 right (the side the opening showed on)
  bool at_corner = false;            // APPROACH: the front trigger has fired, standing for the turn
  double corner_t_s = 0.0;           // when it fired, s
  int clear_readings = 0;            // consecutive range readings without the signature
  bool walls_again = false;          // after the turn: the signature seen again in the new leg
  bool turned = false;               // the corner turn is done
  double min_lateral_range_m = 1e9;  // smallest left/right range seen in the corridor, m
};

// Reads p.corridor and p.obstacle.corridor_threshold_m. on_enter holds the heading it is entered on.
std::vector<TrialEvent> on_enter(const NavParams& p, CorridorState& s, const NavInputs& in);
BehaviorOutput step(const NavParams& p, CorridorState& s, const NavInputs& in);

// Yaw closure that anticipates the rate response: with `remaining_rad` still to turn (in the turn's
// sense), the measured rate `rate_rps` (same sense) and `period_s` to the next decision, end the yaw
// command now if the turn the body makes after it (rate x lead_s) reaches the target nearer now than
// one period later.
bool yaw_closed(double remaining_rad, double rate_rps, double lead_s, double period_s);

}  // namespace s2d::nav
