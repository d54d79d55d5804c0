// Every navigation parameter, declared once: X(type, name, default, lo, hi, unit, meaning), one
// table per section of assets/params.json (shared/core/param_table.hpp says what is generated from
// them). The defaults are the values the product runs with (assets/params.json holds the same, a test
// checks it); the ones the paper gives are its Table 2 (tests/nav/test_params.cpp cites each). Where a
// value comes from and how the fitted ones were fitted: docs/calibration.md. Ranges bound what the
// loader accepts; rules relating two fields are in nav_params.cpp.
#pragma once
#include "shared/robot/robot_io.hpp"

#define S2D_VX_MAX ::s2d::SportLimits::vx_max_mps
#define S2D_VY_MAX ::s2d::SportLimits::vy_max_mps
#define S2D_YAW_MAX ::s2d::SportLimits::vyaw_max_rps

#define S2D_LOOP_PARAMS(X)                                                                               \
  X(double, rate_hz, 15.0, 0.5, 1000.0, "Hz", "imposed control-loop rate (the integrated stack's ~15 Hz)") \
  X(double, jitter_fraction, 0.0, 0.0, 0.9, "1", "optional period jitter, +- this fraction of the period")

#define S2D_OBSTACLE_PARAMS(X)                                                                          \
  X(double, obstacle_trigger_m, 0.80, 0.05, 5.0, "m", "front range below this: OBSTACLE_DETECTED")       \
  X(double, corridor_threshold_m, 0.45, 0.05, 5.0, "m", "corridor signature: left and right ranges both below this") \
  X(double, stair_trigger_m, 0.90, 0.05, 5.0, "m", "front range below this with a stair next on the route: stair encounter") \
  X(double, stopped_speed_mps, 0.03, 0.001, 1.0, "m/s", "odometry speed below this counts as stopped (OBSTACLE_DETECTED decides at a standstill)") \
  X(double, stop_timeout_s, 2.0, 0.0, 30.0, "s", "OBSTACLE_DETECTED decides anyway after this long")     \
  X(double, equal_clearance_m, 0.05, 0.0, 1.0, "m", "left and right ranges closer than this count as equal")

#define S2D_AVOIDANCE_PARAMS(X)                                                                          \
  X(double, arc_speed_mps, 0.30, 0.01, S2D_VX_MAX, "m/s", "forward speed on the arcs and straights of the detour") \
  X(double, arc_radius_m, 0.60, 0.05, 10.0, "m", "largest radius of the arc away (the geometric bound is used if smaller)") \
  X(double, clear_front_m, 1.2, 0.05, 10.0, "m", "the arc away ends only once the front range exceeds this") \
  X(double, min_turn_deg, 20.0, 0.0, 180.0, "deg", "the arc away turns at least this far")               \
  X(double, max_turn_deg, 80.0, 1.0, 180.0, "deg", "the arc away never turns further than this")         \
  X(double, footprint_length_m, 0.75, 0.1, 3.0, "m", "standing footprint the detour is planned on: length (Table 3)") \
  X(double, footprint_width_m, 0.35, 0.05, 3.0, "m", "standing footprint the detour is planned on: width (Table 3)") \
  X(double, clearance_m, 0.05, 0.0, 1.0, "m", "kept between the footprint and the obstacle")              \
  X(double, obstacle_half_width_m, 0.15, 0.01, 5.0, "m", "design obstacle: half its extent across the line") \
  X(double, obstacle_depth_m, 0.30, 0.01, 5.0, "m", "design obstacle: its extent along the line")         \
  X(double, min_arc_radius_m, 0.15, 0.01, 10.0, "m", "tighter arcs are not commanded (clearance then not guaranteed)") \
  X(double, yaw_lead_s, 0.15, 0.0, 2.0, "s", "an arc ends this long before its heading is reached (the trot's yaw lags)") \
  X(double, heading_gain_rps_per_rad, 4.0, 0.0, 50.0, "rad/s/rad", "yaw rate per rad of heading error on the straights")

#define S2D_REACQUIRE_PARAMS(X)                                                                          \
  X(double, pass_m, 0.0, 0.0, 5.0, "m", "extra straight run added to each planned straight of the detour") \
  X(double, speed_mps, 0.30, 0.01, S2D_VX_MAX, "m/s", "forward speed while returning to the line")      \
  X(double, arc_radius_m, 0.40, 0.05, 10.0, "m", "smallest radius of the arc around the obstacle")       \
  X(double, max_turn_deg, 120.0, 1.0, 360.0, "deg", "the arc around the obstacle turns at most this far") \
  X(int, confirm_frames, 2, 1, 100, "frames", "consecutive valid camera frames to accept the line")      \
  X(double, min_front_m, 0.6, 0.0, 10.0, "m", "accept the line only with this much free range ahead")     \
  X(double, timeout_s, 12.0, 0.5, 600.0, "s", "give up (the trial fails: late reacquisition)")           \
  X(double, search_gain_rad_per_m, 2.0, 0.0, 50.0, "rad/m", "heading change per m of lateral offset steering back onto the line by odometry")

#define S2D_CORRIDOR_PARAMS(X)                                                                           \
  X(CorridorManeuver, maneuver, CorridorManeuver::split, 0, 0, "", "split = 45 deg, push, 45 deg (the paper's maneuver); inplace = one 90 deg yaw (its baseline)") \
  X(double, approach_speed_mps, 0.20, 0.01, S2D_VX_MAX, "m/s", "walking the corridor legs")              \
  X(double, corner_slow_m, 0.70, 0.05, 5.0, "m", "front range below this: creep at corner_speed_mps")    \
  X(double, corner_speed_mps, 0.06, 0.01, S2D_VX_MAX, "m/s", "creeping up to the stop position")         \
  X(double, corner_trigger_m, 0.50, 0.05, 5.0, "m", "front range below this (creeping): stop for the turn") \
  X(double, corner_outer_range_m, 0.357, 0.05, 5.0, "m", "outer-wall range to stand at for the turn (once the opening shows)") \
  X(double, strafe_speed_mps, 0.12, 0.01, S2D_VY_MAX, "m/s", "top lateral speed of the shift to the stop position") \
  X(double, corner_settle_s, 0.4, 0.0, 10.0, "s", "stand at the stop position at least this long before turning") \
  X(double, first_yaw_deg, 45.0, 1.0, 180.0, "deg", "first yaw of the split maneuver (Table 2)")          \
  X(double, push_m, 0.10, 0.0, 2.0, "m", "forward push between the yaws (Table 2)")                      \
  X(double, push_speed_mps, 0.10, 0.01, S2D_VX_MAX, "m/s", "forward speed of the push")                 \
  X(double, second_yaw_deg, 45.0, 0.0, 180.0, "deg", "second yaw of the split maneuver (Table 2)")        \
  X(double, yaw_rate_rps, 0.5, 0.01, S2D_YAW_MAX, "rad/s", "commanded yaw rate of each yaw")             \
  X(double, yaw_stop_lead_s, 0.17, 0.0, 2.0, "s", "a yaw ends when the rest of the angle is within rate x this (the body turns on)") \
  X(double, yaw_forward_mps, 0.02, 0.0, 0.5, "m/s", "forward speed kept during the yaws, against the gait switch (Table 2)") \
  X(double, inplace_yaw_deg, 90.0, 1.0, 180.0, "deg", "the baseline's single in-place yaw")                \
  X(int, exit_clear_readings, 2, 1, 100, "readings", "consecutive range readings without the signature to exit") \
  X(double, timeout_s, 40.0, 1.0, 600.0, "s", "the maneuver gives up")                                    \
  X(double, heading_gain_rps_per_rad, 1.5, 0.0, 50.0, "rad/s/rad", "yaw rate per rad of heading error while walking or standing") \
  X(double, centring_gain_rps_per_m, 1.2, 0.0, 50.0, "rad/s/m", "yaw rate per m of left-right range difference walking a leg") \
  X(double, centring_range_m, 0.5, 0.0, 5.0, "m", "centre between the walls only while both lateral ranges are below this") \
  X(double, walk_yaw_limit_rps, 0.6, 0.01, S2D_YAW_MAX, "rad/s", "|vyaw| limit while walking a leg or pushing") \
  X(double, stand_yaw_limit_rps, 0.04, 0.0, S2D_YAW_MAX, "rad/s", "|vyaw| limit standing at the stop (below the turn-in-place gait switch)") \
  X(double, strafe_gain_mps_per_m, 2.0, 0.0, 50.0, "m/s/m", "strafe speed per m of outer-range error")   \
  X(double, lateral_tolerance_m, 0.006, 0.0, 0.5, "m", "at the outer-range set-point within this (range noise ~4 mm)")

#define S2D_STAIR_PARAMS(X)                                                                              \
  X(Cadence, cadence, Cadence::settle, 0, 0, "", "settle = burst, stop, evaluate the settled pitch (the paper's proposal); continuous = the ablation arm") \
  X(double, climb_speed_mps, 0.3, 0.01, S2D_VX_MAX, "m/s", "VX_UP: forward speed of the climb (Table 2)") \
  X(double, burst_s, 1.0, 0.05, 30.0, "s", "climb burst (Table 2)")                                       \
  X(double, stop_s, 2.0, 0.05, 30.0, "s", "stop between bursts (Table 2)")                                \
  X(double, settle_delay_s, 1.2, 0.0, 30.0, "s", "into a stop before a pitch sample counts as settled")     \
  X(double, pitch_filter_weight, 0.3, 0.01, 1.0, "1", "weight of the newest IMU pitch in the per-iteration low-pass the rule reads (1 = raw)") \
  X(double, pitch_deep_deg, -24.5, -89.0, 0.0, "deg", "PITCH_DEEP: the climb's nose-up excursion goes below this (Table 2)") \
  X(double, recovery_margin_deg, 12.0, 0.1, 89.0, "deg", "PITCH_RECOVERY: arrival when pitch - min exceeds this; 12 deployed, 16 in the ablation (Table 2)") \
  X(double, min_climb_s, 2.0, 0.0, 600.0, "s", "minimum climb time before an arrival (Table 2)")          \
  X(double, stuck_window_s, 1.2, 0.05, 60.0, "s", "stuck guard: window of climbing time (Table 2)")        \
  X(double, stuck_displacement_m, 0.05, 0.0, 5.0, "m", "stuck guard: less than this in the window (Table 2)") \
  X(double, stuck_speed_mps, 0.4, 0.01, S2D_VX_MAX, "m/s", "raised climb speed while stuck")             \
  X(double, watchdog_s, 18.0, 0.5, 600.0, "s", "arrival watchdog (Table 2)")                             \
  X(double, peak_hysteresis_deg, 3.0, 0.0, 45.0, "deg", "a deep-pitch excursion ends this far above PITCH_DEEP") \
  X(ArrivalRule, arrival_rule, ArrivalRule::relative, 0, 0, "", "relative = the paper's min-and-recovery rule; absolute = pitch above absolute_arrival_pitch_deg") \
  X(double, absolute_arrival_pitch_deg, -6.0, -89.0, 89.0, "deg", "arrival pitch of the absolute rule")    \
  X(bool, four_foot_gate, false, 0, 0, "", "arrival also needs all four feet down (the paper's future work)") \
  X(double, four_foot_gate_s, 0.3, 0.0, 30.0, "s", "for this long")                                      \
  X(double, contact_threshold, 24.0, 0.0, 1000.0, "units", "foot-force contact threshold, sensor units (Table 2)") \
  X(double, summit_stop_s, 3.5, 0.0, 60.0, "s", "SUMMIT_STOP (and SUMMIT_STOP2) hold after an arrival")   \
  X(double, summit_back_m, 0.0, 0.0, 1.0, "m", "optional SUMMIT_BACK micro-retreat (0 = skip)")            \
  X(double, summit_shift_level_deg, 4.0, 0.1, 45.0, "deg", "SUMMIT_SHIFT walks towards level until |pitch| is below this") \
  X(double, summit_shift_max_m, 0.15, 0.0, 1.0, "m", "and at most this far")                              \
  X(double, summit_recentre_m, 0.07, 0.0, 1.0, "m", "after backing the front feet off the far edge, back this much more") \
  X(double, summit_shift_speed_mps, 0.08, 0.01, S2D_VX_MAX, "m/s", "speed of SUMMIT_SHIFT")             \
  X(double, summit_turn_rate_rps, 0.6, 0.01, S2D_YAW_MAX, "rad/s", "yaw rate of the summit turn")        \
  X(double, yaw_forward_mps, 0.02, 0.0, 0.5, "m/s", "forward speed kept during the yaws, against the gait switch") \
  X(double, down_speed_mps, 0.10, 0.01, S2D_VX_MAX, "m/s", "slow deliberate descent")                   \
  X(double, down_nose_down_deg, 8.0, 0.5, 60.0, "deg", "DOWN ends after a nose-down excursion past this ...") \
  X(double, down_level_deg, 4.0, 0.1, 45.0, "deg", "... and the pitch back within this of level ...")     \
  X(double, down_level_s, 1.0, 0.0, 60.0, "s", "... for this long")                                       \
  X(double, down_max_m, 1.5, 0.05, 10.0, "m", "DOWN gives up after this distance")
