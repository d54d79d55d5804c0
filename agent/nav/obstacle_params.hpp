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
  double obstacle_trigger_m = 0.80;   // front range below this: OBSTACLE_DETECTED (the robot then
                                      // stops ~0.6 m from the face: room for an arc that clears it)
  double corridor_threshold_m = 0.45; // corridor signature: left and right both below this
  double stair_trigger_m = 0.90;      // front range below this with a stair next on the route
  // OBSTACLE_DETECTED decides on a range reading taken at a standstill:
  double stopped_speed_mps = 0.03;    // odometry speed below this counts as stopped
  double stop_timeout_s = 2.0;        // decide anyway after this long
  double equal_clearance_m = 0.05;    // left and right closer than this: equal (range noise ~4 mm)
};

struct AvoidanceParams {
  double arc_speed_mps = 0.30;        // forward speed on the arcs and straights of the detour
  double arc_radius_m = 0.60;         // largest radius of the arc away (the geometric bound is used if smaller)
  double clear_front_m = 1.2;         // the arc away ends only once the front range exceeds this ...
  double min_turn_deg = 20.0;         // ... and it turns at least this far (the planned tangent angle is
  double max_turn_deg = 80.0;         // clamped to [min, max]; never turn further than max)
  // The geometry the detour is planned on:
  // the robot's standing footprint (Table 3), the clearance kept around it, and the largest obstacle the
  // detour is built for — the 1-D ranges give the obstacle's distance, never its width or depth.
  double footprint_length_m = 0.75;   // Table 3 standing body length
  double footprint_width_m = 0.35;    // Table 3 standing body width
  double clearance_m = 0.05;          // kept between the footprint and the obstacle
  double obstacle_half_width_m = 0.15;  // design obstacle: half its extent across the line ...
  double obstacle_depth_m = 0.30;       // ... and its extent along the line
  double min_arc_radius_m = 0.15;     // tighter arcs are not commanded (clearance then not guaranteed)
  double yaw_lead_s = 0.15;           // an arc is ended this long before its heading is reached: the
                                      // trot's yaw rate lags the command (latency + ~0.12 s response)
  double heading_gain_rps_per_rad = 4.0;  // yaw rate per rad of heading error on the straights
};

struct ReacquireParams {
  double pass_m = 0.0;                // extra straight run added to each planned straight of the detour
  double speed_mps = 0.30;            // forward speed while returning to the line
  double arc_radius_m = 0.40;         // smallest radius of the arc around the obstacle (the footprint's
                                      // clearance of the design obstacle sets it if larger)
  double max_turn_deg = 120.0;        // the arc around the obstacle turns at most this far
  int confirm_frames = 2;             // consecutive valid camera frames to accept the line
  double min_front_m = 0.6;           // accept only with this much free range ahead
  double timeout_s = 12.0;            // give up (the trial fails: late reacquisition)
};

struct CorridorParams {
  CorridorManeuver maneuver = CorridorManeuver::split;
  double approach_speed_mps = 0.20;   // walking the corridor legs
  double corner_slow_m = 0.70;        // front range below this: walk on at corner_speed_mps
  double corner_speed_mps = 0.06;     // creeping up to the stop position
  double corner_trigger_m = 0.50;     // front range below this (at corner_speed_mps): stop for the turn
  double corner_outer_range_m = 0.357; // outer-wall range to stand at for the turn (once the opening shows)
  double strafe_speed_mps = 0.12;     // top lateral speed of that shift
  double corner_settle_s = 0.4;       // standing at the stop position at least this long before turning
  double first_yaw_deg = 45.0;        // Table 2
  double push_m = 0.10;               // Table 2
  double push_speed_mps = 0.10;
  double second_yaw_deg = 45.0;       // Table 2
  double yaw_rate_rps = 0.5;
  double yaw_stop_lead_s = 0.17;      // the body keeps turning ~rate x this after the yaw command ends
  double yaw_forward_mps = 0.02;      // Table 2: kept during the yaws (gait switching)
  double inplace_yaw_deg = 90.0;      // baseline
  int exit_clear_readings = 2;        // consecutive range readings without the signature to exit
  double timeout_s = 40.0;            // maneuver gives up
};

}  // namespace s2d::nav
